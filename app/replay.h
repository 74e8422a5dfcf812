#pragma once
// Replays of given action sequences, for step-by-step checks against other implementations.
#include <cstdint>
#include <string>
#include <vector>

#include "env/actions.h"
#include "env/grid_world.h"
#include "env/physics_world.h"

namespace fieldcov::app {

/// Actions per step: steps[s][i] is robot i's action at step s + 1.
using ActionScript = std::vector<std::vector<env::Action>>;

/// The largest action CSV `replay --actions` reads (64 MiB: millions of rows).
inline constexpr std::uint64_t kMaxActionsBytes = 64u << 20;

/// Parses a `step,robot,action` CSV (steps from 1, robots from 1, every robot once per step).
/// Throws core::InputError naming file:line:column and the column name.
ActionScript parse_action_csv(const std::string& text, const std::string& name, int robots,
                              int actions);

/// Plays the script from reset and returns the trace CSV
/// (`step,robot,action,col,row,reward,done`). Steps after the episode ends are ignored.
std::string replay_trace(const env::GridWorld& world, const ActionScript& script);
/// The same in the physics world: `col,row` is the cell of the robot's centre after the step.
std::string replay_trace(const env::PhysicsCoverageWorld& world, const ActionScript& script);

}  // namespace fieldcov::app
