#pragma once
// The physics soak (issue 14, item 8): random motion primitives in the physics world on many
// fields and team sizes, with every robot checked after every joint step. A robot is
//   - lost when its position or velocity is NaN or infinite;
//   - outside the field when its centre lies outside the field: beyond the map's array or in an
//     outside ('@') cell of a map field, outside the boundary or inside a hole of a metric field;
//   - inside an obstacle when its centre lies in a blocked cell (map) or an obstacle polygon
//     (metric), or its disc overlaps the static geometry given to Box2D (boxes, chains) by more
//     than kOverlapTolerance of its radius. Box2D keeps resting contacts a few millimetres deep
//     (linear slop); the deepest overlap seen is reported beside the count.
// All three counts must be zero. bench/physics_soak.cpp runs the full soak (docs/soak.md);
// tests/env/physics_soak_test.cpp runs a reduced one. Each robot is checked with its own radius
// (mixed fleets); a differential robot's heading must be finite too. The variants (Variant) run
// today's holonomic robots, differential robots with every kind of noise, and a mixed fleet of
// holonomic and smaller differential robots with noise.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/geometry.h"
#include "core/rng.h"
#include "core/scenario.h"
#include "env/actions.h"
#include "env/physics_world.h"
#include "physics/world.h"

namespace fieldcov::soak {

/// Overlap with static geometry, as a share of the robot radius, beyond which a robot counts as
/// inside an obstacle.
inline constexpr double kOverlapTolerance = 0.1;

/// What a soak run saw.
struct Counts {
  std::int64_t primitives = 0;     ///< motion primitives run (robots x joint steps)
  std::int64_t joint_steps = 0;    ///< joint steps run
  std::int64_t episodes = 0;       ///< resets (a new episode each time one ends or reaches its cap)
  std::int64_t failed = 0;         ///< primitives that stalled or timed out (and drove back)
  std::int64_t wall_contacts = 0;  ///< robot-field contact begins
  std::int64_t robot_contacts = 0;  ///< robot-robot contact begins
  std::int64_t checks = 0;          ///< robot checks made (robots x checked instants)
  std::int64_t outside = 0;         ///< robot checks with the centre outside the field
  std::int64_t inside = 0;          ///< robot checks inside an obstacle (centre or deep overlap)
  std::int64_t lost = 0;            ///< robot checks with a NaN or infinite pose
  double max_overlap = 0.0;         ///< deepest overlap with static geometry / robot radius
  /// Smallest gap between a robot disc and static geometry, metres (negative: an overlap).
  double min_gap_m = INFINITY;
  double max_robot_overlap = 0.0;  ///< deepest overlap of two robots / robot radius
  double seconds = 0.0;            ///< wall time

  void add(const Counts& o) {
    primitives += o.primitives;
    joint_steps += o.joint_steps;
    episodes += o.episodes;
    failed += o.failed;
    wall_contacts += o.wall_contacts;
    robot_contacts += o.robot_contacts;
    outside += o.outside;
    inside += o.inside;
    lost += o.lost;
    checks += o.checks;
    max_overlap = std::max(max_overlap, o.max_overlap);
    min_gap_m = std::min(min_gap_m, o.min_gap_m);
    max_robot_overlap = std::max(max_robot_overlap, o.max_robot_overlap);
    seconds += o.seconds;
  }
  bool clean() const { return outside == 0 && inside == 0 && lost == 0; }
};

namespace detail {

inline double distance_to_segment(const core::Point& p, const core::Point& a,
                                  const core::Point& b) {
  const core::Point ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

inline double distance_to_box(const core::Point& p, const physics::Box& b) {
  const double dx = std::max({b.lo.x() - p.x(), 0.0, p.x() - b.hi.x()});
  const double dy = std::max({b.lo.y() - p.y(), 0.0, p.y() - b.hi.y()});
  return std::hypot(dx, dy);
}

inline bool finite(const core::Point& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

}  // namespace detail

/// Checks every robot of `world` (built from `field`) once and adds to the counts.
inline void check_robots(const physics::PhysicsWorld& world, const core::FieldSpec& field,
                         Counts& counts) {
  const physics::StaticGeometry& geometry = world.geometry();
  const discretizer::GridFrame& frame = world.frame();
  std::vector<core::Point> positions;
  std::vector<double> radii;
  positions.reserve(static_cast<std::size_t>(world.robots()));
  for (int i = 0; i < world.robots(); ++i) {
    const core::Point p = world.position(i);
    const double radius = world.radius(i);
    ++counts.checks;
    if (!detail::finite(p) || !detail::finite(world.velocity(i)) ||
        !std::isfinite(world.heading(i)) || !detail::finite(world.estimate(i))) {
      ++counts.lost;
      continue;
    }
    positions.push_back(p);
    radii.push_back(radius);
    bool outside = false;
    bool inside = false;
    if (field.has_map()) {
      const core::Cell c = frame.cell_at(p);
      if (!frame.contains(c) || field.at(c.col, c.row) == core::MapCell::Outside) {
        outside = true;
      } else if (field.at(c.col, c.row) == core::MapCell::Blocked) {
        inside = true;
      }
    } else {
      outside = !core::point_in_polygon(p, field.boundary);
      for (const core::Polygon& hole : field.holes)
        outside = outside || core::point_in_polygon(p, hole);
      for (const core::Polygon& o : field.obstacles)
        inside = inside || core::point_in_polygon(p, o);
    }
    // The disc against the static geometry. A map field's geometry is its blocked and outside
    // cells and the frame around the array (merged into boxes for Box2D); a disc of at most half
    // a cell reaches only the 3 x 3 cells around its centre's. A metric field's is its chains.
    double nearest = INFINITY;
    if (field.has_map()) {
      const core::Cell c = frame.cell_at(p);
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          const core::Cell n{c.col + dc, c.row + dr};
          if (frame.contains(n) && field.at(n.col, n.row) == core::MapCell::Free) continue;
          const core::Point half(frame.cell_size / 2, frame.cell_size / 2);
          const core::Point centre = frame.centre(n);
          nearest = std::min(nearest, detail::distance_to_box(p, {centre - half, centre + half}));
        }
      }
    }
    for (const physics::Loop& loop : geometry.loops) {
      const core::Polygon& v = loop.vertices;
      for (std::size_t k = 0; k < v.size(); ++k) {
        nearest = std::min(nearest, detail::distance_to_segment(p, v[k], v[(k + 1) % v.size()]));
      }
    }
    counts.min_gap_m = std::min(counts.min_gap_m, nearest - radius);
    const double overlap = std::max(0.0, radius - nearest) / radius;
    counts.max_overlap = std::max(counts.max_overlap, overlap);
    if (overlap > kOverlapTolerance) inside = true;
    if (outside) {
      ++counts.outside;
    } else if (inside) {
      ++counts.inside;
    }
  }
  for (std::size_t i = 0; i < positions.size(); ++i) {
    for (std::size_t j = i + 1; j < positions.size(); ++j) {
      const double d = (positions[i] - positions[j]).norm();
      const double reach = radii[i] + radii[j];
      if (d < reach) {
        const double smaller = std::min(radii[i], radii[j]);
        counts.max_robot_overlap = std::max(counts.max_robot_overlap, (reach - d) / smaller);
      }
    }
  }
}

/// The robots of a soak run: today's holonomic discs; differential robots with every kind of
/// noise; a mixed fleet (half holonomic, half differential at 0.7 of the radius) with noise.
enum class Variant : std::uint8_t { Holonomic, DifferentialNoisy, MixedNoisy };

/// The name of a variant in the soak's table.
inline const char* variant_name(Variant v) {
  switch (v) {
    case Variant::Holonomic:
      return "holonomic";
    case Variant::DifferentialNoisy:
      return "differential + noise";
    case Variant::MixedNoisy:
      return "mixed + noise";
  }
  return "";
}

/// `robots` robots placed at random (seeded by `seed`) on `base`'s field: the scenario a soak
/// run uses. Throws core::InputError when the field cannot hold them.
inline core::Scenario with_team(const std::string& text, const std::string& name, int robots,
                                std::uint64_t seed, Variant variant = Variant::Holonomic) {
  std::vector<core::Override> overrides{
      {"robots.count", std::to_string(robots), "soak"},
      {"robots.placement", "\"random\"", "soak"},
      {"robots.min_separation", "1", "soak"},
      {"seed", std::to_string(seed), "soak"},
  };
  if (variant == Variant::Holonomic) return core::load_scenario_string(text, name, overrides);
  for (const char* set :
       {"noise.actuation.velocity=0.1", "noise.actuation.slip=0.05",
        "noise.sensing.missed_obstacle=0.05", "noise.sensing.phantom_obstacle=0.05",
        "noise.sensing.stale_coverage=0.05", "noise.localisation.drift=0.1",
        "noise.localisation.correction_rate=0.5"}) {
    overrides.push_back(core::parse_override(set));
  }
  if (variant == Variant::DifferentialNoisy) {
    overrides.push_back({"robots.drive", "\"differential\"", "soak"});
    return core::load_scenario_string(text, name, overrides);
  }
  const double radius = core::load_scenario_string(text, name, overrides).robots.radius;
  const int holonomic = robots / 2;
  std::string groups = "[";
  if (holonomic > 0) groups += "{count=" + std::to_string(holonomic) + "},";
  groups += "{count=" + std::to_string(robots - holonomic) +
            ",drive=\"differential\",radius=" + std::to_string(0.7 * radius) + "}]";
  overrides.push_back({"robots.group", groups, "soak"});
  return core::load_scenario_string(text, name, overrides);
}

/// Runs about `primitives` random primitives (whole joint steps of `world.robots()` each) in
/// episodes of at most `episode_steps` joint steps, checking every robot after every reset and
/// every joint step, and with `every_physics_step` also after each fixed physics step inside it.
inline Counts soak_world(const env::PhysicsCoverageWorld& world, std::int64_t primitives,
                         int episode_steps, std::uint64_t seed, bool every_physics_step = true) {
  const auto t0 = std::chrono::steady_clock::now();
  Counts counts;
  core::Rng rng(seed, "soak");
  const int n = world.robots();
  std::vector<env::Action> actions(static_cast<std::size_t>(n));
  std::vector<double> rewards(static_cast<std::size_t>(n));
  env::PhysicsCoverageState state;
  const core::FieldSpec& field = world.scenario().field;
  while (counts.primitives < primitives) {
    world.reset(state);
    ++counts.episodes;
    check_robots(*state.physics, field, counts);
    for (int s = 0; s < episode_steps && counts.primitives < primitives; ++s) {
      for (env::Action& a : actions) {
        a = static_cast<env::Action>(rng.below(static_cast<std::uint64_t>(world.actions())));
      }
      const bool done = every_physics_step ? world.step(state, actions, rewards,
                                                        [&](const env::PhysicsCoverageState& now) {
                                                          check_robots(*now.physics, field, counts);
                                                        })
                                           : world.step(state, actions, rewards);
      ++counts.joint_steps;
      counts.primitives += n;
      counts.wall_contacts += state.last.robot_static_contacts;
      counts.robot_contacts += state.last.robot_robot_contacts;
      for (const physics::PrimitiveOutcome& o : state.last.robots) {
        counts.failed += o.arrived ? 0 : 1;
      }
      check_robots(*state.physics, field, counts);
      if (done) break;
    }
  }
  counts.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return counts;
}

/// A field of the soak: a library scenario or a generated one, as TOML text.
struct Field {
  std::string name;  ///< e.g. "paper-12x12", "generated/maze-48"
  std::string text;  ///< the scenario file's text
  std::string path;  ///< where `text` was read from (relative map files are found from it)
};

/// A generated field: `[field.random]` of `kind` ("scatter", "rooms", "maze", "warehouse",
/// "cave") on a side x side array with the kind's default parameters (scatter: 10% obstacles).
inline Field generated_field(const std::string& kind, int side) {
  std::string text = "name = \"soak-" + kind + "-" + std::to_string(side) + "\"\n[field.random]\n" +
                     "cols = " + std::to_string(side) + "\nrows = " + std::to_string(side) + "\n";
  if (kind == "scatter") {
    text += "obstacles = " + std::to_string(side * side / 10) + "\nconnected = true\n";
  } else {
    text += "kind = \"" + kind + "\"\n";
  }
  return {"generated/" + kind + "-" + std::to_string(side), text,
          "soak-" + kind + "-" + std::to_string(side) + ".toml"};
}

/// The generated kinds.
inline const std::vector<std::string>& generated_kinds() {
  static const std::vector<std::string> kinds{"scatter", "rooms", "maze", "warehouse", "cave"};
  return kinds;
}

}  // namespace fieldcov::soak
