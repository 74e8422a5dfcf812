// Thousands of random primitives with several robots; after EVERY physics step no robot centre may
// leave the field or enter an obstacle, and no disc may sink into the geometry by more than
// Box2D's slop allows.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>

#include "core/rng.h"
#include "discretizer/grid_map.h"
#include "physics/fields.h"
#include "physics/world.h"
#include "support/paper_field.h"

namespace fieldcov::physics {
namespace {

constexpr std::array<Move, 8> kMoves = {
    {{-1, 0}, {0, -1}, {1, 0}, {0, 1}, {-1, -1}, {1, -1}, {-1, 1}, {1, 1}}};

// Box2D resolves contacts to within its linear slop (5 mm); allow a little more.
constexpr double kMargin = 0.02;
// Two robots pushing into each other at full actuator force overlap a few centimetres (soft
// position correction between two dynamic bodies).
constexpr double kPairMargin = 0.05;

struct Tally {
  int primitives = 0;
  int arrived = 0;
  int stalled = 0;
  int timed_out = 0;
  std::int64_t physics_steps = 0;
  double deepest = -1.0;  // metres a disc reached into the geometry (< 0: clear)
  double closest_pair = 1e9;
  double fastest_step = 0.0;  // metres a robot moved in one physics step
};

Tally run_random(const core::Scenario& s, std::vector<core::Cell> starts, int actions,
                 int joint_steps, std::uint64_t seed) {
  PhysicsWorld world(s, starts);
  core::Rng rng(seed, "invariants");
  const int n = world.robots();
  std::vector<Move> moves(n);
  Tally t;
  for (int step = 0; step < joint_steps; ++step) {
    for (Move& m : moves) m = kMoves[rng.below(static_cast<std::uint64_t>(actions))];
    world.begin_step(moves);
    bool running = true;
    while (running) {
      std::vector<core::Point> before(n);
      for (int r = 0; r < n; ++r) before[r] = world.position(r);
      running = world.advance();
      for (int r = 0; r < n; ++r) {
        const core::Point p = world.position(r);
        // Velocity actuation only: the speed governor holds, and nothing jumps.
        EXPECT_LE(world.velocity(r).norm(), s.robots.max_speed * (1.0 + 1e-6));
        const double moved = (p - before[r]).norm();
        t.fastest_step = std::max(t.fastest_step, moved);
        if (moved > 1.5 * s.robots.max_speed * world.dt()) {
          ADD_FAILURE() << "robot " << r << " jumped " << moved << " m in one physics step";
          return t;
        }
        const double depth = test::penetration(s.field, p, world.radius());
        t.deepest = std::max(t.deepest, depth);
        if (depth > kMargin) {
          ADD_FAILURE() << "robot " << r << " at (" << p.x() << ", " << p.y() << ") reaches "
                        << depth << " m into the geometry at physics step " << world.steps();
          return t;
        }
        for (int q = r + 1; q < n; ++q) {
          t.closest_pair = std::min(t.closest_pair, (p - world.position(q)).norm());
        }
      }
    }
    const StepReport report = world.end_step();
    t.physics_steps += report.physics_steps;
    for (const PrimitiveOutcome& o : report.robots) {
      ++t.primitives;
      t.arrived += o.arrived;
      t.stalled += o.stalled;
      t.timed_out += o.timed_out;
    }
  }
  std::printf(
      "%d robots, %d primitives: %d arrived, %d stalled, %d timed out; %lld physics steps; "
      "deepest %.4f m (radius %.2f), closest centres %.3f m, longest physics step %.4f m\n",
      n, t.primitives, t.arrived, t.stalled, t.timed_out, static_cast<long long>(t.physics_steps),
      t.deepest, world.radius(), t.closest_pair, t.fastest_step);
  return t;
}

void expect_sound(const Tally& t, int primitives, double radius) {
  EXPECT_GE(t.primitives, primitives);
  EXPECT_LE(t.deepest, kMargin);
  EXPECT_GT(t.arrived, t.primitives / 4);                 // the random walk does get somewhere
  EXPECT_GT(t.closest_pair, 2.0 * radius - kPairMargin);  // discs never overlap deeply
}

std::vector<core::Cell> random_starts(const core::Scenario& s, int n, std::uint64_t seed) {
  core::Rng rng(seed, "starts");
  return test::random_free_cells(discretizer::rasterize(s), n, rng);
}

TEST(PhysicsInvariants, PaperField) {
  const core::Scenario s = testing::paper_scenario();
  const Tally t = run_random(s, discretizer::start_cells(s, 3), 4, 700, 1);
  expect_sound(t, 2000, s.robots.radius);
}

TEST(PhysicsInvariants, LShapedField) {
  const core::Scenario s = test::metric_scenario(test::kLField);
  const Tally t = run_random(s, random_starts(s, 2, 2), 8, 1000, 2);
  expect_sound(t, 2000, s.robots.radius);
}

TEST(PhysicsInvariants, ConcaveObstacle) {
  const core::Scenario s = test::metric_scenario(test::kConcaveField);
  const Tally t = run_random(s, random_starts(s, 4, 3), 4, 500, 3);
  expect_sound(t, 2000, s.robots.radius);
}

TEST(PhysicsInvariants, FieldWithAHole) {
  const core::Scenario s = test::metric_scenario(test::kHoleField);
  const Tally t = run_random(s, random_starts(s, 5, 4), 8, 400, 4);
  expect_sound(t, 2000, s.robots.radius);
}

}  // namespace
}  // namespace fieldcov::physics
