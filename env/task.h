#pragma once
// What every world of the coverage task shares: the team (size, radius, move set, rewards) and
// the targets (the reachable free cells to cover and the lower bounds on doing it).
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "core/scenario.h"
#include "discretizer/grid_map.h"
#include "env/realism.h"

namespace fieldcov::env {

/// The team as a run uses it.
struct Team {
  int robots = 1;          ///< robots in the team
  int delta = 2;           ///< observation radius, cells
  int actions = 4;         ///< 4 or 8 moves
  double new_cell = 10.0;  ///< reward for an uncovered cell
  double revisit = 1.0;    ///< penalty per visit of a covered cell
};

/// The scenario's team, with `robots` / `delta` overriding it when > 0. Throws core::InputError
/// for a radius outside 1..kMaxDelta or a team outside 1..core::limits::kMaxRobots robots.
Team resolve_team(const core::Scenario& scenario, int robots, int delta);

/// The cells an episode must cover and the bounds on the joint steps it takes.
struct Targets {
  std::vector<std::uint8_t> mask;  ///< over map cells: 1 = reachable free cell
  int cells = 0;                   ///< reachable free cells
  discretizer::LowerBounds bounds;
};

/// Targets of `map` for robots starting at `starts` with `actions` moves.
Targets find_targets(const discretizer::GridMap& map, const std::vector<core::Cell>& starts,
                     int actions);

/// A world's visit counts: per padded cell (the map with delta cells of padding on every side,
/// `stride` cells per padded row, as both worlds' to_padded).
struct VisitView {
  std::span<const std::int32_t> visits;
  int stride = 0;
};

/// The target cells not yet covered after a failure: those the surviving robots can still
/// reach, and those they cannot (lost).
struct Recount {
  std::int32_t uncovered = 0;
  std::int32_t lost = 0;
};

/// The part of a world both worlds share: the team, the raster, the start cells and the
/// targets, with their accessors (a world derives from it and fills it in its constructor).
class CoverageTask {
 public:
  /// Number of robots.
  int robots() const { return m_robots; }
  /// Observation radius delta, in cells.
  int delta() const { return m_delta; }
  /// Action count: 4 (cardinal) or 8 (with diagonals).
  int actions() const { return m_actions; }
  /// The raster the world runs on (map cells or the C-space raster of a metric field).
  const discretizer::GridMap& map() const { return m_map; }
  /// Start cell of each robot.
  const std::vector<core::Cell>& starts() const { return m_starts; }
  /// Reachable free cells: the cells an episode must cover.
  int target_cells() const { return m_target_cells; }
  /// Free cells of the raster, reachable or not.
  int free_cells() const { return m_map.free_count(); }
  /// Lower bounds on joint steps to full coverage.
  const discretizer::LowerBounds& bounds() const { return m_bounds; }
  /// Mask over map cells of the target (reachable free) cells.
  const std::vector<std::uint8_t>& target_mask() const { return m_target; }

  /// After a failure (env/realism.h): the uncovered target cells the surviving robots (robot i
  /// on map cell cells[i], failed when failed[i]) can reach over free cells, the failed robots'
  /// cells blocked, and those they cannot. With `reach`, also per padded cell of `view` 1 for the
  /// reachable target cells.
  Recount recount_after_failure(VisitView view, std::span<const core::Cell> cells,
                                std::span<const std::uint8_t> failed,
                                std::vector<std::uint8_t>* reach = nullptr) const;

  /// The communication groups after a joint step (env/realism.h): robots i and j are linked when
  /// neither has failed (`failed` may be empty: none has) and in_range(i, j); group[i] gets the
  /// smallest robot of i's connected group. Counts 2 messages and 16 bytes per link in `study`.
  template <class InRange>
  void link_team(std::span<const std::uint8_t> failed, const InRange& in_range,
                 std::vector<int>& group, StudyMetrics& study) const {
    auto linked = [&](int i, int j) {
      // A failed robot is dead: it neither sends nor relays.
      if (!failed.empty() &&
          (failed[static_cast<std::size_t>(i)] != 0 || failed[static_cast<std::size_t>(j)] != 0)) {
        return false;
      }
      return in_range(i, j);
    };
    std::int64_t links = 0;
    link_groups(m_robots, linked, group, links);
    study.messages += 2 * links;
    study.bytes += 16 * links;
  }

 protected:
  CoverageTask() = default;
  explicit CoverageTask(discretizer::GridMap map) : m_map(std::move(map)) {}
  /// Takes the team's sizes and rewards.
  void set_team(const Team& team);
  /// Finds the targets of the map for the start cells (m_map, m_starts, m_actions set).
  void find_targets_of_starts();

  discretizer::GridMap m_map;
  std::vector<core::Cell> m_starts;
  std::vector<std::uint8_t> m_target;
  discretizer::LowerBounds m_bounds;
  int m_robots = 0;
  int m_delta = 0;
  int m_actions = 4;
  int m_target_cells = 0;
  double m_new_cell = 10.0;
  double m_revisit = 1.0;
};

}  // namespace fieldcov::env
