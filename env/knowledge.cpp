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

// The union's prefix of every robot's log over `members`: top[j] = max over the members k of
// what k has of own[j] (all of it when k = j).
void group_top(std::size_t robots, std::span<const std::size_t> members, const KnowledgeLog& log,
               std::vector<std::uint32_t>& top) {
  top.assign(robots, 0);
  for (const std::size_t k : members) {
    const std::uint32_t* row = log.clock.data() + k * robots;
    for (std::size_t j = 0; j < robots; ++j) top[j] = std::max(top[j], row[j]);
    top[k] = static_cast<std::uint32_t>(log.own[k].size());
  }
}

// Member i of a group takes the entries of the others' logs it has not merged, up to `top`;
// returns the cells it did not know.
std::int64_t catch_up(std::size_t robots, std::size_t i, std::uint8_t* know, KnowledgeLog& log,
                      std::span<const std::uint32_t> top) {
  std::uint32_t* clock = log.clock.data() + i * robots;
  std::int64_t learned = 0;
  for (std::size_t j = 0; j < robots; ++j) {
    if (j == i) continue;
    const std::vector<std::int32_t>& from = log.own[j];
    for (std::uint32_t e = clock[j]; e < top[j]; ++e) {
      std::uint8_t& bit = know[static_cast<std::size_t>(from[e])];
      learned += 1 - bit;
      bit = 1;
    }
    clock[j] = top[j];
  }
  return learned;
}

}  // namespace

void merge_knowledge_logged(int robots, std::size_t cells, std::span<const int> group,
                            std::vector<std::uint8_t>& know, KnowledgeLog& log,
                            std::vector<std::uint32_t>& top, std::int64_t& bytes) {
  const auto n = static_cast<std::size_t>(robots);
  // The robots by group (a counting sort on the root); a robot alone learns nothing.
  std::vector<std::size_t> first(n + 1, 0), members(n);
  for (std::size_t i = 0; i < n; ++i) ++first[static_cast<std::size_t>(group[i]) + 1];
  for (std::size_t g = 0; g < n; ++g) first[g + 1] += first[g];
  std::vector<std::size_t> next(first.begin(), first.end() - 1);
  for (std::size_t i = 0; i < n; ++i) members[next[static_cast<std::size_t>(group[i])]++] = i;
  for (std::size_t g = 0; g < n; ++g) {
    if (first[g + 1] - first[g] < 2) continue;
    const std::span<const std::size_t> in(members.data() + first[g], first[g + 1] - first[g]);
    group_top(n, in, log, top);
    for (const std::size_t i : in) bytes += 4 * catch_up(n, i, know.data() + i * cells, log, top);
  }
}

}  // namespace fieldcov::env
