#include "env/knowledge.h"

#include <algorithm>

namespace fieldcov::env {

void KnowledgeLog::reset(int robots) {
  const auto n = static_cast<std::size_t>(robots);
  own.resize(n);
  for (auto& cells : own) cells.clear();
  clock.assign(n * n, 0);
}

namespace {

// The union's prefix of every robot's log over the members of group g: top[j] = max over the
// members k of what k has of own[j] (all of it when k = j).
void group_top(int robots, std::span<const int> group, int g, const KnowledgeLog& log,
               std::vector<std::uint32_t>& top) {
  const auto n = static_cast<std::size_t>(robots);
  top.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    if (group[k] != g) continue;
    const std::uint32_t* row = log.clock.data() + k * n;
    for (std::size_t j = 0; j < n; ++j) top[j] = std::max(top[j], row[j]);
    top[k] = static_cast<std::uint32_t>(log.own[k].size());
  }
}

}  // namespace

void merge_knowledge_logged(int robots, std::size_t cells, std::span<const int> group,
                            std::vector<std::uint8_t>& know, KnowledgeLog& log,
                            std::vector<std::uint32_t>& top, std::int64_t& bytes) {
  const auto n = static_cast<std::size_t>(robots);
  for (std::size_t g = 0; g < n; ++g) {
    if (group[g] != static_cast<int>(g)) continue;
    // A robot alone (its group's root, no other member) learns nothing.
    const bool alone = std::none_of(group.begin() + static_cast<std::ptrdiff_t>(g) + 1, group.end(),
                                    [&](int x) { return x == static_cast<int>(g); });
    if (alone) continue;
    group_top(robots, group, static_cast<int>(g), log, top);
    for (std::size_t i = 0; i < n; ++i) {
      if (group[i] != static_cast<int>(g)) continue;
      std::uint8_t* k = know.data() + i * cells;
      std::uint32_t* clock = log.clock.data() + i * n;
      std::int64_t learned = 0;
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i) continue;
        const std::vector<std::int32_t>& from = log.own[j];
        for (std::uint32_t e = clock[j]; e < top[j]; ++e) {
          std::uint8_t& bit = k[static_cast<std::size_t>(from[e])];
          learned += 1 - bit;
          bit = 1;
        }
        clock[j] = top[j];
      }
      bytes += 4 * learned;
    }
  }
}

}  // namespace fieldcov::env
