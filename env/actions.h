#pragma once
// The robots' move set: the paper's four cardinal moves, optionally the four diagonals.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace fieldcov::env {

/// A robot's action. The order fixes greedy tie-breaks: the first maximal action wins.
enum class Action : std::uint8_t {
  Left = 0,
  Up = 1,
  Right = 2,
  Down = 3,
  UpLeft = 4,
  UpRight = 5,
  DownLeft = 6,
  DownRight = 7,
};
/// Largest action count (with diagonals).
inline constexpr int kMaxActions = 8;

/// Column step of each action (right positive).
inline constexpr std::array<int, kMaxActions> kActionDCol = {-1, 0, 1, 0, -1, 1, -1, 1};
/// Row step of each action (down positive, row 0 at the top).
inline constexpr std::array<int, kMaxActions> kActionDRow = {0, -1, 0, 1, -1, -1, 1, 1};

/// The action's name as in replay files ("left", "up_right", ...).
std::string_view action_name(Action a);
/// Parses an action name; nullopt when unknown or not allowed with `actions` moves.
std::optional<Action> parse_action(std::string_view name, int actions);

}  // namespace fieldcov::env
