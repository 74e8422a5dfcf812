#include "env/actions.h"

namespace fieldcov::env {

namespace {
constexpr std::array<std::string_view, kMaxActions> kNames = {
    "left", "up", "right", "down", "up_left", "up_right", "down_left", "down_right"};
}

std::string_view action_name(Action a) { return kNames[static_cast<std::size_t>(a)]; }

std::optional<Action> parse_action(std::string_view name, int actions) {
  for (int i = 0; i < actions && i < kMaxActions; ++i) {
    if (kNames[i] == name) return static_cast<Action>(i);
  }
  return std::nullopt;
}

}  // namespace fieldcov::env
