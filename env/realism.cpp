#include "env/realism.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "env/actions.h"

namespace fieldcov::env {

FailureModel::FailureModel(const core::Scenario& scenario, int robots)
    : m_robots(robots), m_rate(scenario.failures.rate), m_seed(scenario.failures.seed) {
  const core::FailureSpec& f = scenario.failures;
  m_enabled = f.enabled();
  m_given.assign(static_cast<std::size_t>(robots), kNeverFails);
  for (std::size_t k = 0; k < f.robots.size(); ++k) {
    if (f.robots[k] > robots) {
      throw core::InputError({scenario.source, 0, 0}, "failures.robots",
                             "robot numbers in [1, " + std::to_string(robots) + "]",
                             std::to_string(f.robots[k]));
    }
    m_given[static_cast<std::size_t>(f.robots[k] - 1)] = f.at[k];
  }
}

void FailureModel::schedule(std::uint64_t episode, std::vector<std::int64_t>& at) const {
  const auto n = static_cast<std::size_t>(m_robots);
  at = m_given;
  if (m_rate <= 0.0) return;
  core::Rng rng(core::mix64(m_seed) ^ core::mix64(episode + 0x9e3779b97f4a7c15ULL), "failures");
  std::vector<std::int64_t> drawn(n, kNeverFails);
  const double log_survive = std::log1p(-m_rate);
  for (std::size_t i = 0; i < n; ++i) {
    // The first joint step k >= 1 whose coin of probability rate comes up: 1 + floor(ln u /
    // ln(1 - rate)) for u uniform in (0, 1].
    const double u = 1.0 - rng.uniform();
    const double k = 1.0 + std::floor(std::log(u) / log_survive);
    drawn[i] = k < 1e15 ? static_cast<std::int64_t>(k) : kNeverFails;
  }
  // In time order (robot order at a tie), a drawn failure that would stop the last survivor is
  // dropped; a given one is kept.
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  auto when = [&](std::size_t i) { return std::min(at[i], drawn[i]); };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return when(a) < when(b); });
  std::size_t alive = n;
  for (const std::size_t i : order) {
    if (when(i) == kNeverFails) break;
    if (at[i] <= drawn[i]) {
      --alive;  // a given failure, first
      continue;
    }
    if (alive <= 1) continue;  // dropped: the last survivor
    at[i] = drawn[i];
    --alive;
  }
}

std::vector<std::uint8_t> reachable_targets(const discretizer::GridMap& map,
                                            std::span<const std::uint8_t> target,
                                            std::span<const std::uint8_t> blocked,
                                            std::span<const core::Cell> from, int actions) {
  const std::size_t cells = static_cast<std::size_t>(map.cols) * map.rows;
  std::vector<std::uint8_t> out(cells, 0);
  auto open = [&](int c, int r) {
    if (c < 0 || r < 0 || c >= map.cols || r >= map.rows) return false;
    const std::size_t k = static_cast<std::size_t>(map.index({c, r}));
    return map.at(c, r) == discretizer::CellClass::Free && (blocked.empty() || !blocked[k]);
  };
  std::vector<std::uint8_t> seen(cells, 0);
  std::vector<core::Cell> queue;
  for (const core::Cell& s : from) {
    const std::size_t k = static_cast<std::size_t>(map.index(s));
    if (seen[k]) continue;
    seen[k] = 1;
    queue.push_back(s);
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const core::Cell p = queue[head];
    const std::size_t k = static_cast<std::size_t>(map.index(p));
    if (target[k]) out[k] = 1;
    for (int a = 0; a < actions; ++a) {
      const int c = p.col + kActionDCol[a], r = p.row + kActionDRow[a];
      if (!open(c, r)) continue;
      if (a >= 4 &&
          (!open(p.col + kActionDCol[a], p.row) || !open(p.col, p.row + kActionDRow[a]))) {
        continue;
      }
      const std::size_t q = static_cast<std::size_t>(map.index({c, r}));
      if (seen[q]) continue;
      seen[q] = 1;
      queue.push_back({c, r});
    }
  }
  return out;
}

void merge_knowledge(int robots, std::size_t cells, std::span<const int> group,
                     std::vector<std::uint8_t>& know, std::vector<std::uint8_t>& merged,
                     std::int64_t& bytes) {
  merged.resize(cells);
  for (int g = 0; g < robots; ++g) {
    if (group[static_cast<std::size_t>(g)] != g) continue;
    int members = 0;
    std::fill(merged.begin(), merged.end(), 0);
    for (int i = 0; i < robots; ++i) {
      if (group[static_cast<std::size_t>(i)] != g) continue;
      ++members;
      const std::uint8_t* k = know.data() + static_cast<std::size_t>(i) * cells;
      for (std::size_t p = 0; p < cells; ++p) merged[p] |= k[p];
    }
    if (members < 2) continue;
    for (int i = 0; i < robots; ++i) {
      if (group[static_cast<std::size_t>(i)] != g) continue;
      std::uint8_t* k = know.data() + static_cast<std::size_t>(i) * cells;
      std::int64_t learned = 0;
      for (std::size_t p = 0; p < cells; ++p) {
        learned += merged[p] & ~k[p] & 1;
        k[p] = merged[p];
      }
      bytes += 4 * learned;
    }
  }
}

}  // namespace fieldcov::env
