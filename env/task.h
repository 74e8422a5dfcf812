#pragma once
// What every world of the coverage task shares: the team (size, radius, move set, rewards) and
// the targets (the reachable free cells to cover and the lower bounds on doing it).
#include <cstdint>
#include <vector>

#include "core/scenario.h"
#include "discretizer/grid_map.h"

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
/// for a radius outside 1..kMaxDelta or a team outside 1..254 robots.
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

}  // namespace fieldcov::env
