#pragma once
// Words about a world for titles, overlays and summary.md.
#include <string>
#include <type_traits>

#include "app/format.h"
#include "env/grid_world.h"
#include "env/world.h"

namespace fieldcov::app {

/// "grid world" or "physics world".
template <env::CoverageWorld World>
constexpr const char* world_name() {
  return std::is_same_v<World, env::GridWorld> ? "grid world" : "physics world";
}

/// "N = 3, δ = 2".
template <env::CoverageWorld World>
std::string team_text(const World& world) {
  return "N = " + std::to_string(world.robots()) + ", δ = " + std::to_string(world.delta());
}

/// A fraction as a percentage with one decimal: "97.5 %".
inline std::string fmt_pct(double fraction) { return fmt_fixed(100.0 * fraction, 1) + " %"; }

}  // namespace fieldcov::app
