#pragma once
// The frontier baseline: every robot heads along a shortest path over the known map to the
// nearest known uncovered cell, claiming it so no two robots chase one cell.
//
// Knowledge. A cell is known once it has been inside some robot's (2 delta + 1)^2 square window
// (the paper's window, shared by the team, as the grid world's shared coverage is); the policy
// records the windows itself every step, so it needs nothing from the world but robot cells and
// coverage. Coverage itself is always shared. Known cells are what the raster says they are;
// unknown cells inside the map are taken as passable (optimistic): the robot finds out when
// they come into its window, well before it could try to enter them. (In the physics world with
// disc sensing or occlusion this knows a little more than the robots' sensors see: it uses the
// square window all the same.)
//
// Limited communication ([communication], env/realism.h): each robot runs the policy on what it
// knows covered (its own copy of the policy, with its own known map and claims, fed with a view
// whose coverage is its knowledge), and takes its own action from it; robot positions are known
// to all (the mover needs them).
//
// One joint step, in robot order:
//   1. Search (BFS) from the robot over known free and unknown cells, other robots' cells
//      blocked. Goal: the nearest known uncovered cell no earlier robot has claimed. Among equally
//      near cells the one with the fewest uncovered or unknown open neighbours wins (so the robot
//      does not leave single cells behind), then the BFS order: neighbours are expanded left, up,
//      right, down (then the diagonals when the field has them).
//   2. If there is none: the nearest unclaimed unknown cell (exploration).
//   3. If still none, the same search with other robots' cells passable: the nearest unclaimed
//      uncovered cell, then any uncovered cell, then any unknown cell.
//   4. Nothing left: the robot has no goal.
// The goal is claimed; the moves towards it are resolved by baselines::Mover (mover.h), which
// also breaks standoffs between robots.
//
// Cost. A joint step costs what its searches reach, not N times the field: each search is a
// LevelSearch (field.h) that stops at the level where its goal is settled (the nearest wanted
// cell's level, whose tie-break is then decided), and none runs when counts kept of uncovered,
// unclaimed and unknown cells show there is nothing to find; the mover's distances come from a
// search from the goal that stops once the robot's cell and neighbours are settled. The known map
// and its counts are updated where a window or the coverage changed. The choices are exactly
// those of the full-field searches described above.
#include <cstdint>
#include <span>
#include <vector>

#include "baselines/field.h"
#include "baselines/mover.h"
#include "env/actions.h"

namespace fieldcov::baselines {

/// The frontier policy. Call reset() after the world's reset, then act() before every step.
class FrontierPolicy {
 public:
  /// Starts an episode of `world` from `state` (just reset).
  template <class World>
  void reset(const World& world, const typename World::State& state) {
    m_field = make_field(world);
    read_view(world, state, m_field, m_view);
    begin(m_field, m_view);
  }
  /// One action per robot for the state's joint step.
  template <class World>
  void act(const World& world, const typename World::State& state, std::span<env::Action> out) {
    FIELDCOV_ASSERT(m_field.robots == world.robots());
    read_view(world, state, m_field, m_view);
    choose(m_view, out);
  }

  /// The world-free core of reset(): `field` is kept.
  void begin(const Field& field, const View& view);
  /// The world-free core of act().
  void choose(const View& view, std::span<env::Action> out);

  /// Per map cell: known to the team so far.
  const std::vector<std::uint8_t>& known() const { return m_known; }
  /// Per robot: the goal cell chosen at the last step, or -1 when it had none.
  const std::vector<int>& goals() const { return m_goals; }

 private:
  void observe(const View& view);
  /// Takes the robots failed since the last view out of the team: their cells become obstacles.
  void note_failures(const View& view);
  /// Sets a cell's known and covered flags, keeping m_open and the counts in step.
  void set_cell(int cell, bool known, bool covered);
  /// Claims a goal for this step.
  void claim(int cell);
  /// Steps from `cell` to robot `robot`'s goal over the map its search used this step.
  int far_distance(const View& view, int robot, int cell);

  Field m_field;
  View m_view;
  Mover m_mover;
  std::vector<std::uint8_t> m_known;
  std::vector<int> m_goals;
  std::vector<Intent> m_intents;
  std::vector<std::uint8_t> m_through;  // per robot: its goal was found through other robots
  std::vector<std::uint8_t> m_failed;   // per robot: failed (seen in a view)
  std::vector<FrontierPolicy> m_own;    // limited communication: each robot's own policy
  View m_own_view;
  std::vector<env::Action> m_own_out;
  std::vector<std::uint8_t> m_covered;  // the coverage this policy last saw (its view's)
  std::vector<std::uint8_t> m_open;     // known free or unknown in-map cells
  std::vector<std::uint8_t> m_loose;    // known free, not covered
  // m_open without the robots' cells (all of them while a step is chosen: a robot's own cell is
  // opened while its searches run).
  std::vector<std::uint8_t> m_clear;
  std::int64_t m_uncovered = 0;  // known free cells not covered
  std::int64_t m_unknown = 0;    // cells not known
  // Per step; the per-cell arrays are cleared where they were set.
  std::vector<std::uint8_t> m_claimed;
  std::vector<int> m_claims;  // cells claimed this step
  std::int64_t m_claimed_uncovered = 0, m_claimed_unknown = 0;
  std::vector<int> m_occupied;  // per cell: robots standing on it
  LevelSearch m_search;         // from a robot: its goal
  LevelSearch m_back;           // from a goal: distances around its robot
  LevelSearch m_far;            // from robot m_far_robot's goal: what the mover asks farther out
  int m_far_robot = -1;
};

}  // namespace fieldcov::baselines
