#pragma once
// Turns what each robot wants (its distances to its goal around its cell, or nothing) into one
// action per robot that the world will carry out as intended, shared by the frontier and planner
// baselines.
//
// The rules, applied in robot order each joint step:
//   - A robot may enter a neighbour cell that is free (a diagonal must not cut an obstacle's
//     corner), that no earlier robot has chosen as its next cell, and that no other robot stands
//     on, except, in a sequential world (GridWorld), a cell an earlier robot leaves in this step.
//     So every move the mover emits is carried out by the grid world; in the physics world no two
//     robots head for one cell, none follows or swaps with another.
//   - A robot with a goal takes the allowed neighbour nearest its goal that is nearer than its own
//     cell (ties: an uncovered cell first, then action order). When there is none it waits.
//   - Waiting: there is no "stay" action. In the grid world a waiting robot moves into a
//     statically blocked neighbour, or one where a robot that does not move this step stands (the
//     world refuses both), failing that it steps to an allowed neighbour (covered first). In the
//     physics world, where bumping into a wall is a contact and a failed primitive, it steps to
//     an allowed covered neighbour (and back later), failing that bumps into a wall.
//   - Deadlock breaking: a robot without a goal, or one whose best move (ignoring other robots)
//     is into a cell held by a robot that wants its cell in turn, makes way (the higher index of
//     the two): it steps to an allowed neighbour off the requester's way, if it can. A robot that
//     has waited kPatience steps in a row side-steps to its allowed neighbour nearest its goal
//     (ties in an action order that rotates with the step and the robot), so no standoff lasts.
//   - Livelock breaking: two robots side by side that have to pass each other, each on a way
//     round the other (as the planner's ways, which other robots block), can step aside to the
//     same side together and back, a 2-step cycle in which nobody waits. When, for kCycle steps
//     in a row, every robot has stood where it stood two steps before (so nothing new was
//     covered), a robot that has gone back to the cell it came from by its best move kCycle
//     steps in a row is in a cycle; one that has no robot in a cycle with a higher index in its
//     3 x 3 box waits one step instead of its best move, so the other goes round it. Nothing else
//     reads these counts: an episode in which they never reach kCycle together moves exactly as
//     without this rule.
#include <array>
#include <functional>
#include <span>
#include <vector>

#include "baselines/field.h"
#include "env/actions.h"

namespace fieldcov::baselines {

/// What one robot wants this step. The mover reads a robot's distances to its goal only at its
/// cell, its neighbours and (when another robot makes way for it) the neighbours of those, so an
/// intent holds the 3 x 3 box around the robot's cell and the rest is asked of a FarDistance.
struct Intent {
  bool idle = true;  ///< no goal: it waits, unless it stands in another robot's way
  int center = -1;   ///< with a goal: the robot's cell, the middle of `near`
  /// With a goal: steps to it from center + (dc, dr), dc and dr in -1 .. 1, at index
  /// (dr + 1) * 3 + (dc + 1) (kUnreached: no way; kNotSettled: not filled, ask the FarDistance).
  std::array<int, 9> near{};

  /// The box index of `cell`, or -1 when it lies outside the box.
  int box_index(const Field& field, int cell) const {
    const int dc = cell % field.cols - center % field.cols;
    const int dr = cell / field.cols - center / field.cols;
    if (dc < -1 || dc > 1 || dr < -1 || dr > 1) return -1;
    return (dr + 1) * 3 + (dc + 1);
  }
};

/// Steps from `cell` (outside the robot's 3 x 3 box) to robot `robot`'s goal this step,
/// kUnreached when there is no way: what the policy's search from the goal gives there.
using FarDistance = std::function<int(int robot, int cell)>;

/// Move resolution with per-robot wait counters (state across the steps of one episode).
class Mover {
 public:
  /// Consecutive waits after which a robot with a goal side-steps.
  static constexpr int kPatience = 3;
  /// Goal-directed moves in a row back to the cell the robot came from after which it is taken
  /// to be in a livelock cycle (see the header).
  static constexpr int kCycle = 8;

  /// Starts an episode.
  void reset(const Field& field);
  /// Writes one action per robot for `intents` (one per robot, each with a goal centred on its
  /// robot's cell) in the team's `view`; `far` gives distances outside an intent's box.
  void resolve(const Field& field, const View& view, std::span<const Intent> intents,
               const FarDistance& far, std::span<env::Action> out);

 private:
  std::vector<int> m_waits;
  std::vector<int> m_back;       // per robot: goal-directed moves in a row back where it came from
  std::vector<int> m_came_from;  // per robot: its cell at the previous step, or -1
  std::vector<int> m_two_back;   // per robot: its cell two steps before, or -1
  int m_team_cycle = 0;          // steps in a row at which every robot's cell was two steps before
  std::vector<std::uint8_t> m_in_cycle;  // per robot, this step: in a livelock cycle
  // Per-step scratch. The per-cell arrays stay all zero between steps: a step clears the cells
  // it set (m_touched), so a step costs nothing per cell of the field.
  std::vector<int> m_occupant;  // per cell: 1 + robot standing on it, or 0
  std::vector<std::uint8_t> m_reserved;
  std::vector<int> m_touched;  // cells whose m_reserved this step may have set
  std::vector<int> m_next;
  std::vector<int> m_desired;
  std::vector<int> m_make_way;  // per robot: the robot it makes way for, or -1
};

}  // namespace fieldcov::baselines
