#pragma once
// What both worlds share of issue 15's failures, communication and study metrics (the drive and
// noise models live with the physics): the failure schedule of an episode, the cells the
// surviving robots can still reach, the per-step study metrics, and the communication links.
//
// Failures ([failures], core::FailureSpec). At reset, each robot gets the joint step after which
// it fails: the given one (failures.robots / failures.at), else, with failures.rate p > 0, a
// geometric draw (the first joint step k >= 1 at which a coin of probability p comes up, one
// uniform per robot from the stream "failures" seeded from failures.seed; the worlds draw the
// schedule of episode 0 at every reset, so every episode of a run, and a replay of it from a fresh
// state, has the same failure times: failures.seed draws others).
// Failures apply in time order, robot order at a tie; a drawn failure that would stop the last
// surviving robot is dropped (a given one never is). A failed robot stops for good: it takes no
// more actions, gets reward 0, and its cell is an obstacle to the others (in the grid world its
// cell reads Obstacle; in the physics world the disc holds its place and its cell reads Obstacle).
// The episode then ends when every target cell the surviving robots can still reach is covered:
// the reachable set is recomputed at each failure (reachable_targets), and the target cells cut
// off by failed robots count as lost (EpisodeStats::lost_cells).
//
// Communication ([communication], core::CommunicationSpec). With a finite range, each robot keeps
// its own coverage knowledge (the cells it knows to be covered: those it covered itself, those
// in its window, and those merged from others); after each joint step, every pair of robots within
// range (centre to centre; cells in the grid world, metres in the physics world; blocked by a wall
// between them with line_of_sight) exchanges what it knows, transitively within the step's
// connected groups of robots. Coverage is knowledge, not sensed: a robot's window reads Covered
// only for the cells it knows to be covered (obstacles and robots are sensed as before). Counted
// per joint step: one message per robot and linked neighbour (8 bytes of header each), and 4 bytes
// (a cell index) per cell a robot learned from its group. Infinite range is the team's one shared
// map, exactly as without the section.
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/scenario.h"
#include "discretizer/grid_map.h"

namespace fieldcov::env {

/// A robot that never fails.
inline constexpr std::int64_t kNeverFails = std::numeric_limits<std::int64_t>::max();

/// The failures of a scenario for a team of `robots`.
class FailureModel {
 public:
  FailureModel() = default;
  /// Throws core::InputError (failures.robots) when a given robot number exceeds `robots`.
  FailureModel(const core::Scenario& scenario, int robots);

  bool enabled() const { return m_enabled; }
  /// Per robot, the joint step after which it fails in episode `episode` (kNeverFails: never).
  void schedule(std::uint64_t episode, std::vector<std::int64_t>& at) const;

 private:
  bool m_enabled = false;
  int m_robots = 0;
  std::vector<std::int64_t> m_given;  ///< per robot: given step, or kNeverFails
  double m_rate = 0.0;
  std::uint64_t m_seed = 0;
};

/// One point of the coverage curve: after joint step `step`, `sim_time_s` simulated seconds
/// (0 in the grid world), `covered` target cells covered.
struct CoveragePoint {
  std::int64_t step = 0;
  double sim_time_s = 0.0;
  std::int32_t covered = 0;
  bool operator==(const CoveragePoint&) const = default;
};

/// Why a move did not happen (grid world: a refused move; physics world: a primitive that did not
/// arrive), counted per cause.
struct MoveFailures {
  std::int64_t blocked = 0;    ///< grid: into an obstacle, the field's edge or a failed robot
  std::int64_t robot = 0;      ///< grid: into a cell a robot stands on
  std::int64_t corner = 0;     ///< grid: a diagonal cutting a corner
  std::int64_t stalled = 0;    ///< physics: stopped making progress, drove back
  std::int64_t timed_out = 0;  ///< physics: a phase ran out of time
  bool operator==(const MoveFailures&) const = default;
};

/// The study metrics of an episode so far ([metrics] detail, or any realism option on).
struct StudyMetrics {
  std::vector<double> path;          ///< per robot: cells moved (grid; diagonals sqrt 2) or metres
  std::vector<std::int64_t> idle;    ///< per robot: joint steps alive without leaving its cell
  MoveFailures failures;             ///< refused / failed moves by cause
  std::int64_t messages = 0;         ///< communication: messages sent
  std::int64_t bytes = 0;            ///< communication: bytes sent
  std::vector<CoveragePoint> trace;  ///< the coverage curve: reset, then every joint step
  bool operator==(const StudyMetrics&) const = default;
};

/// Per map cell (row-major), 1 for the target cells reachable from the cells `from` with
/// `actions` moves over free cells of `map` that are not `blocked` (per map cell, may be empty)
/// and are `target`s; a diagonal may not cut a corner of a non-free or blocked cell.
std::vector<std::uint8_t> reachable_targets(const discretizer::GridMap& map,
                                            std::span<const std::uint8_t> target,
                                            std::span<const std::uint8_t> blocked,
                                            std::span<const core::Cell> from, int actions);

/// Groups of robots linked after a joint step: robots i and j are linked when `linked(i, j)`;
/// `group[i]` gets the smallest robot index of i's connected group, `links` the number of
/// linked (unordered) pairs.
template <class Linked>
void link_groups(int robots, const Linked& linked, std::vector<int>& group, std::int64_t& links) {
  group.resize(static_cast<std::size_t>(robots));
  for (int i = 0; i < robots; ++i) group[static_cast<std::size_t>(i)] = i;
  // Union-find with path halving; the root of a group is its smallest index.
  auto find = [&](int x) {
    while (group[static_cast<std::size_t>(x)] != x) {
      group[static_cast<std::size_t>(x)] =
          group[static_cast<std::size_t>(group[static_cast<std::size_t>(x)])];
      x = group[static_cast<std::size_t>(x)];
    }
    return x;
  };
  links = 0;
  for (int i = 0; i < robots; ++i) {
    for (int j = i + 1; j < robots; ++j) {
      if (!linked(i, j)) continue;
      ++links;
      const int a = find(i), b = find(j);
      if (a != b) group[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    }
  }
  for (int i = 0; i < robots; ++i) group[static_cast<std::size_t>(i)] = find(i);
}

/// Merges the coverage knowledge `know` (robot-major, `cells` per robot) within each group of
/// `group` (link_groups); adds 4 bytes per cell a robot learned to `bytes`.
void merge_knowledge(int robots, std::size_t cells, std::span<const int> group,
                     std::vector<std::uint8_t>& know, std::vector<std::uint8_t>& scratch,
                     std::int64_t& bytes);

}  // namespace fieldcov::env
