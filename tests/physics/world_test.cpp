#include "physics/world.h"

#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>

#include "core/rng.h"
#include "discretizer/grid_map.h"
#include "physics/fields.h"
#include "support/paper_field.h"

namespace fieldcov::physics {
namespace {

constexpr std::array<Move, 8> kMoves = {{{-1, 0},
                                         {0, -1},
                                         {1, 0},
                                         {0, 1},  // left up right down
                                         {-1, -1},
                                         {1, -1},
                                         {-1, 1},
                                         {1, 1}}};
constexpr Move kLeft = kMoves[0];
constexpr Move kUp = kMoves[1];
constexpr Move kRight = kMoves[2];
constexpr Move kDown = kMoves[3];

StepReport step_one(PhysicsWorld& world, Move move) {
  const std::array<Move, 1> moves = {move};
  return world.joint_step(moves);
}

TEST(PhysicsWorld, PrimitivesArriveAtTheNeighbouringCentre) {
  // Cell (5, 6) of the paper field has free cells on all four sides.
  PhysicsWorld world(testing::paper_scenario(), {{5, 6}});
  const double cs = world.frame().cell_size;
  for (Move m : {kLeft, kRight, kUp, kDown, kRight, kUp, kLeft, kDown}) {
    const core::Cell from = world.cell_of(0);
    const StepReport report = step_one(world, m);
    const PrimitiveOutcome& out = report.robots[0];
    const core::Cell to{from.col + m.dcol, from.row + m.drow};
    EXPECT_TRUE(out.arrived);
    EXPECT_FALSE(out.stalled);
    EXPECT_EQ(out.start, from);
    EXPECT_EQ(out.end, to);
    EXPECT_LT((world.position(0) - world.frame().centre(to)).norm(), 0.05 * cs);
    EXPECT_EQ(out.swept, (std::vector<core::Cell>{from, to}));
    EXPECT_EQ(report.robot_static_contacts, 0);
    EXPECT_GT(report.energy_j, 0.0);
    // One cell at 1 m/s and 2 m/s^2 with a settling tail: about two seconds, within the time-out.
    EXPECT_GT(report.sim_time_s, 1.0);
    EXPECT_LT(report.sim_time_s, 3.0 * cs / 1.0 + 1.0);
    EXPECT_EQ(report.sim_time_s, static_cast<double>(report.physics_steps) * world.dt());
  }
}

TEST(PhysicsWorld, DiagonalPrimitiveArrives) {
  core::Scenario s = testing::paper_scenario();
  s.robots.actions = 8;
  PhysicsWorld world(s, {{5, 6}});
  const StepReport report = step_one(world, kMoves[5]);  // up-right
  EXPECT_TRUE(report.robots[0].arrived);
  EXPECT_EQ(report.robots[0].end, (core::Cell{6, 5}));
  EXPECT_LT(report.robots[0].end_error_m, 0.05);
}

TEST(PhysicsWorld, PrimitiveIntoAWallStallsAndReturns) {
  // (1, 2) of the paper field has the wall (0, 2) on its left.
  PhysicsWorld world(testing::paper_scenario(), {{1, 2}});
  const core::Point centre = world.frame().centre({1, 2});
  const StepReport report = step_one(world, kLeft);
  const PrimitiveOutcome& out = report.robots[0];
  EXPECT_FALSE(out.arrived);
  EXPECT_TRUE(out.stalled);
  EXPECT_FALSE(out.timed_out);
  EXPECT_EQ(out.end, (core::Cell{1, 2}));
  EXPECT_EQ(out.swept, (std::vector<core::Cell>{{1, 2}}));
  EXPECT_LT((world.position(0) - centre).norm(), 0.05);
  EXPECT_LT(world.velocity(0).norm(), 0.05);
  EXPECT_EQ(report.robot_static_contacts, 1);
  // It touched the wall: its centre came within a radius (plus Box2D's skin) of x = 1.
  EXPECT_LT(report.sim_time_s, 2.0 * (3.0 + 1.0));
}

TEST(PhysicsWorld, ArrayEdgeOfAMapWithoutWallsHoldsRobots) {
  // No wall ring: the frame of boxes around the array stops the robot.
  const core::Scenario s = testing::map_scenario(
      "1..\n"
      "...\n");
  PhysicsWorld world(s, {{0, 0}});
  for (Move m : {kLeft, kUp}) {
    const StepReport report = step_one(world, m);
    EXPECT_FALSE(report.robots[0].arrived);
    EXPECT_TRUE(report.robots[0].stalled);
    EXPECT_EQ(report.robots[0].end, (core::Cell{0, 0}));
  }
  EXPECT_TRUE(step_one(world, kRight).robots[0].arrived);
}

TEST(PhysicsWorld, MetricFieldPrimitivesArrive) {
  const core::Scenario s = test::metric_scenario(test::kLField);
  PhysicsWorld world(s, {{1, 6}});  // bottom-left of the L: x in [1, 2], y in [1, 2]
  EXPECT_EQ(world.frame().centre({1, 6}), core::Point(1.5, 1.5));
  for (Move m : {kRight, kRight, kRight, kUp, kLeft, kDown}) {
    const core::Cell from = world.cell_of(0);
    const StepReport report = step_one(world, m);
    EXPECT_TRUE(report.robots[0].arrived);
    EXPECT_EQ(report.robots[0].end, (core::Cell{from.col + m.dcol, from.row + m.drow}));
    EXPECT_LT(report.robots[0].end_error_m, 0.05);
  }
  // Now at (3, 6); (3, 7) is the bottom row: centre (3.5, 0.5), 0.5 m from the boundary y = 0.
  EXPECT_EQ(world.cell_of(0), (core::Cell{3, 6}));
  EXPECT_TRUE(step_one(world, kDown).robots[0].arrived);
  // Down again leaves the field: the boundary stops the robot and it returns.
  const StepReport out = step_one(world, kDown);
  EXPECT_TRUE(out.robots[0].stalled);
  EXPECT_EQ(out.robots[0].end, (core::Cell{3, 7}));
  EXPECT_EQ(out.robot_static_contacts, 1);
}

TEST(PhysicsWorld, TimeOutEndsTheJointStep) {
  WorldConfig config;
  config.timeout_factor = 0.2;  // 0.2 s + no margin: far too short to cross a cell
  config.timeout_margin = 0.0;
  PhysicsWorld world(testing::paper_scenario(), {{5, 6}}, config);
  const StepReport report = step_one(world, kRight);
  EXPECT_FALSE(report.robots[0].arrived);
  EXPECT_TRUE(report.robots[0].timed_out);
  // Drive and return both time out: 2 x 12 steps.
  EXPECT_EQ(report.physics_steps, 24);
  // The joint step ended, so a new one can start.
  EXPECT_EQ(step_one(world, kLeft).robots[0].timed_out, true);
}

TEST(PhysicsWorld, RobotsCollideAndBothReturn) {
  // Robots in (3, 2) and (5, 2) both drive into (4, 2).
  PhysicsWorld world(testing::paper_scenario(), {{3, 2}, {5, 2}});
  const std::array<Move, 2> moves = {kRight, kLeft};
  const StepReport report = world.joint_step(moves);
  EXPECT_GE(report.robot_robot_contacts, 1);
  const bool both_arrived = report.robots[0].arrived && report.robots[1].arrived;
  EXPECT_FALSE(both_arrived);
  // Head-on and symmetric: both stall and drive back to where they set out from.
  EXPECT_EQ(report.robots[0].end, (core::Cell{3, 2}));
  EXPECT_EQ(report.robots[1].end, (core::Cell{5, 2}));
  for (int r = 0; r < 2; ++r) {
    EXPECT_TRUE(report.robots[r].stalled) << "robot " << r;
    EXPECT_LT(report.robots[r].end_error_m, 0.05) << "robot " << r;
    // Both centres entered (4, 2) before the discs met at x = 4.5 +- 0.3.
    EXPECT_EQ(report.robots[r].swept.size(), 2u) << "robot " << r;
  }
}

TEST(PhysicsWorld, StaticGeometryOfTheMapIsMergedBoxes) {
  PhysicsWorld world(testing::paper_scenario(), {{5, 6}});
  // The 59 blocked cells of the paper field and the frame around the array.
  EXPECT_EQ(world.geometry().boxes.size(), world.geometry().rects.size() + 4);
  EXPECT_LE(world.geometry().rects.size(), 30u);
  EXPECT_TRUE(world.geometry().loops.empty());
}

TEST(PhysicsWorld, RayCastSeesWallsNotOpenSpace) {
  PhysicsWorld world(testing::paper_scenario(), {{5, 6}});
  const discretizer::GridFrame& f = world.frame();
  // Row 2 is free from column 1 to 10; row 3 has a block at column 2.
  EXPECT_FALSE(world.segment_blocked(f.centre({1, 2}), f.centre({10, 2})));
  EXPECT_TRUE(world.segment_blocked(f.centre({1, 3}), f.centre({3, 3})));
  EXPECT_TRUE(world.segment_blocked(f.centre({5, 6}), {-3.0, 5.5}));  // through the outer wall
  // Robots do not block sight: robot 0 sits at (5, 6) on this segment.
  EXPECT_FALSE(world.segment_blocked(f.centre({4, 6}), f.centre({6, 6})));

  PhysicsWorld metric(test::metric_scenario(test::kHoleField), {{1, 1}});
  EXPECT_TRUE(metric.segment_blocked({1.0, 4.0}, {7.0, 4.0}));  // across the hole
  EXPECT_FALSE(metric.segment_blocked({1.0, 1.0}, {7.0, 1.0}));
  EXPECT_TRUE(metric.segment_blocked({1.0, 1.0}, {9.0, 1.0}));  // out through the boundary
}

TEST(PhysicsWorld, BoundaryWindingDecidesWhetherRobotsStayIn) {
  // Box2D 2.4.1 chains collide only on the right of each edge: a clockwise boundary holds robots
  // in, a counter-clockwise one (built here on purpose) lets them through.
  const core::Scenario s = test::metric_scenario("boundary = [[0,0],[4,0],[4,4],[0,4]]");
  for (const bool ccw : {false, true}) {
    WorldConfig config;
    config.geometry.counter_clockwise_boundary = ccw;
    PhysicsWorld world(s, {{0, 1}}, config);
    for (int i = 0; i < 3; ++i) step_one(world, kLeft);
    const bool inside = core::point_in_polygon(world.position(0), s.field.boundary);
    EXPECT_EQ(inside, !ccw) << (ccw ? "counter-clockwise" : "clockwise");
    if (ccw) {
      EXPECT_LT(world.position(0).x(), -2.0);  // three cells out, arrived every time
    } else {
      EXPECT_GT(world.position(0).x(), 0.3 - 0.02);
      EXPECT_EQ(world.cell_of(0), (core::Cell{0, 1}));
    }
  }
}

std::uint64_t hash_state(const PhysicsState& s, std::uint64_t h) {
  for (const RobotPose& p : s.robots) {
    for (const double v : {p.position.x(), p.position.y(), p.velocity.x(), p.velocity.y()}) {
      std::uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      h = core::mix64(h ^ bits);
    }
  }
  return core::mix64(h ^ static_cast<std::uint64_t>(s.steps));
}

std::uint64_t random_run_hash(int primitives) {
  const core::Scenario s = testing::paper_scenario();
  PhysicsWorld world(s, discretizer::start_cells(s, 3));
  core::Rng rng(42, "physics-test");
  std::uint64_t h = 0;
  std::vector<Move> moves(3);
  for (int done = 0; done < primitives; done += 3) {
    for (Move& m : moves) m = kMoves[rng.below(4)];
    world.joint_step(moves);
    h = hash_state(world.state(), h);
  }
  return h;
}

TEST(PhysicsWorld, DeterministicBitForBit) {
  const std::uint64_t a = random_run_hash(200);
  const std::uint64_t b = random_run_hash(200);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, random_run_hash(50));
}

TEST(PhysicsWorld, StateIsACopyableSnapshot) {
  PhysicsWorld world(testing::paper_scenario(), {{5, 6}, {8, 8}});
  const PhysicsState before = world.state();
  const std::array<Move, 2> moves = {kUp, kDown};
  const StepReport report = world.joint_step(moves);
  const PhysicsState after = world.state();
  EXPECT_NE(before, after);
  EXPECT_EQ(after.steps, before.steps + report.physics_steps);
  EXPECT_DOUBLE_EQ(after.energy_j, before.energy_j + report.energy_j);
  EXPECT_EQ(after.robots[0].position, world.position(0));
}

TEST(PhysicsWorld, Throughput) {
  // Not a benchmark (bench/ has those): prints the figures for the record.
  const core::Scenario s = testing::paper_scenario();
  PhysicsWorld world(s, discretizer::start_cells(s, 3));
  core::Rng rng(7, "throughput");
  std::vector<Move> moves(3);
  const auto t0 = std::chrono::steady_clock::now();
  int joint_steps = 0;
  while (world.steps() < 20000) {
    for (Move& m : moves) m = kMoves[rng.below(4)];
    world.joint_step(moves);
    ++joint_steps;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "3 discs, paper field: %.0f physics steps/s, %.1f us per joint step (%.1f physics "
      "steps, %.2f s simulated per joint step)\n",
      static_cast<double>(world.steps()) / seconds, 1e6 * seconds / joint_steps,
      static_cast<double>(world.steps()) / joint_steps, world.time() / joint_steps);
  EXPECT_GT(joint_steps, 0);
}

TEST(PhysicsWorld, Box2DProfileTimerIsSwitchedOff) {
  // physics/world.cpp replaces Box2D's b2Timer (its clock reads were half of a step with many
  // robots): Box2D's own calls bind to it, so its per-step profile stays zero however long the
  // steps take. With libbox2d's timer, 100 steps of 64 bodies report well over 0 ms.
  b2World world(b2Vec2(0.0f, 0.0f));
  world.SetAllowSleeping(false);
  for (int i = 0; i < 64; ++i) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position.Set(static_cast<float>(i % 8), static_cast<float>(i / 8));
    b2CircleShape circle;
    circle.m_radius = 0.3f;
    world.CreateBody(&def)->CreateFixture(&circle, 1.0f);
  }
  float profiled = 0.0f;
  for (int k = 0; k < 100; ++k) {
    for (b2Body* b = world.GetBodyList(); b != nullptr; b = b->GetNext()) {
      b->ApplyForceToCenter(b2Vec2(1.0f, 0.5f), true);
    }
    world.Step(1.0f / 60.0f, 8, 3);
    profiled += world.GetProfile().step + world.GetProfile().solveVelocity;
  }
  EXPECT_EQ(profiled, 0.0f);
  EXPECT_GT(world.GetBodyList()->GetPosition().x, 0.0f);  // the bodies did move
}

}  // namespace
}  // namespace fieldcov::physics
