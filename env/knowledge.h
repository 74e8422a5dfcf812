#pragma once
// Limited communication's merges at the cost of what changed (issue 15, env/realism.h).
//
// Each robot's coverage knowledge is a bitmap over padded cells (robot-major, as
// GridState::know). Merging a group of linked robots gives every member the union of the
// members' bitmaps (merge_knowledge, env/realism.h, rescans every cell for every member). Here
// each robot also keeps the log of the cells it learned itself (learn_own: only cells it did not
// know, in order), and a clock per other robot: how much of that robot's log it has merged. A
// robot's bitmap is then always its own log plus, for every other robot j, the first clock[j]
// entries of j's log (a bit is set only by learn_own or by a merge, which copies log entries).
// So the union of a group's bitmaps is, for every robot j, the first max-over-members clock[j]
// entries of j's log, and a merge reads only the entries some member has not merged yet: about
// (members - 1) cells per member and joint step for a group that stays together, instead of
// every cell. The bitmaps and the bytes counted are exactly merge_knowledge's.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace fieldcov::env {

/// The logs and clocks beside the knowledge bitmaps (empty: communication unlimited).
struct KnowledgeLog {
  std::vector<std::vector<std::int32_t>> own;  ///< per robot: cells it learned itself, in order
  /// Robots x robots, row-major: clock[i * robots + j] = entries of own[j] robot i has merged
  /// (the diagonal is unused: a robot knows its own log).
  std::vector<std::uint32_t> clock;

  /// Empty logs and clocks for `robots` robots.
  void reset(int robots);
  bool operator==(const KnowledgeLog&) const = default;
};

/// Robot `robot` knows padded cell `p` covered (it covered or visited it): sets its bit in
/// `know` (`cells` per robot) and logs the cell when the robot did not know it.
inline void learn_own(std::vector<std::uint8_t>& know, std::size_t cells, KnowledgeLog& log,
                      int robot, std::int32_t p) {
  std::uint8_t& k = know[static_cast<std::size_t>(robot) * cells + static_cast<std::size_t>(p)];
  if (k != 0) return;
  k = 1;
  log.own[static_cast<std::size_t>(robot)].push_back(p);
}

/// merge_knowledge (env/realism.h) from the logs: the same bitmaps and the same bytes (4 per
/// cell a robot learned from its group), reading only what the members have not merged yet.
/// `top` is scratch.
void merge_knowledge_logged(int robots, std::size_t cells, std::span<const int> group,
                            std::vector<std::uint8_t>& know, KnowledgeLog& log,
                            std::vector<std::uint32_t>& top, std::int64_t& bytes);

}  // namespace fieldcov::env
