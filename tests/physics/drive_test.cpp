// Differential drive and mixed fleets in the physics world (issue 15): the turn-then-drive
// primitive arrives within the tolerance from any heading, on several fields and robot sizes,
// never leaves the field or enters an obstacle; turning time and energy are counted; a mixed
// fleet builds each robot with its own body; actuation and localisation noise draw from their
// own streams.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/rng.h"
#include "discretizer/grid_map.h"
#include "physics/fields.h"
#include "physics/world.h"
#include "support/paper_field.h"

namespace fieldcov::physics {
namespace {

constexpr std::array<Move, 4> kMoves = {{{-1, 0}, {0, -1}, {1, 0}, {0, 1}}};  // left up right down
constexpr double kPi = 3.141592653589793;

// Every physics step of a joint step: the robot's centre stays in the field and clear of the
// geometry (penetration at most a tenth of the radius), and its pose is finite.
StepReport checked_step(PhysicsWorld& world, const core::Scenario& s, std::span<const Move> moves,
                        double& deepest) {
  world.begin_step(moves);
  bool running = true;
  while (running) {
    running = world.advance();
    for (int r = 0; r < world.robots(); ++r) {
      const core::Point p = world.position(r);
      EXPECT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(world.heading(r)));
      const double depth = test::penetration(s.field, p, world.radius(r));
      EXPECT_LT(depth, 0.1 * world.radius(r)) << "robot " << r << " at " << p.transpose();
      deepest = std::max(deepest, depth);
    }
  }
  return world.end_step();
}

TEST(DifferentialDrive, TurnsThenDrivesAndArrivesFromEveryHeading) {
  const core::Scenario s = testing::map_scenario("#####\n#...#\n#.1.#\n#...#\n#####\n",
                                                 "[robots]\ndrive = \"differential\"\n");
  ASSERT_EQ(s.robots.drive, core::Drive::Differential);
  for (int h = 0; h < 8; ++h) {
    for (const Move m : kMoves) {
      PhysicsWorld world(s, {{2, 2}});
      ASSERT_EQ(world.model(0).drive, core::Drive::Differential);
      world.set_heading(0, h * kPi / 4.0);
      double deepest = -1.0;
      const std::array<Move, 1> moves = {m};
      const StepReport report = checked_step(world, s, moves, deepest);
      const PrimitiveOutcome& out = report.robots[0];
      const core::Cell to{2 + m.dcol, 2 + m.drow};
      EXPECT_TRUE(out.arrived) << "heading " << h << " move " << m.dcol << "," << m.drow;
      EXPECT_EQ(out.end, to);
      EXPECT_LT((world.position(0) - world.frame().centre(to)).norm(),
                world.config().arrive_tolerance * world.frame().cell_size);
      // Facing the move's direction, or the opposite one (it drove backwards), afterwards.
      const double want = std::atan2(-m.drow, m.dcol);
      EXPECT_LT(std::abs(std::remainder(world.heading(0) - want, kPi)), 0.2);
      // A turn of at most a quarter turn was needed unless the robot was lined up already.
      const double need = std::abs(std::remainder(h * kPi / 4.0 - want, kPi));
      ASSERT_LE(need, kPi / 2.0 + 1e-9);
      if (need > 0.1) {
        EXPECT_GT(report.turn_time_s, 0.0);
        EXPECT_GT(report.turn_energy_j, 0.0);
        EXPECT_LE(report.turn_energy_j, report.energy_j);
      } else {
        EXPECT_EQ(report.turn_time_s, 0.0);
      }
    }
  }
}

TEST(DifferentialDrive, TurningTakesTimeHolonomicDoesNot) {
  const std::string map = "#####\n#...#\n#.1.#\n#...#\n#####\n";
  const core::Scenario holo = testing::map_scenario(map);
  const core::Scenario diff = testing::map_scenario(map, "[robots]\ndrive = \"differential\"\n");
  PhysicsWorld h(holo, {{2, 2}});
  PhysicsWorld d(diff, {{2, 2}});
  const std::array<Move, 1> up = {kMoves[1]};  // facing +x: a quarter turn first
  const StepReport rh = h.joint_step(up);
  const StepReport rd = d.joint_step(up);
  EXPECT_TRUE(rh.robots[0].arrived);
  EXPECT_TRUE(rd.robots[0].arrived);
  EXPECT_EQ(rh.turn_time_s, 0.0);
  EXPECT_EQ(rh.turn_energy_j, 0.0);
  // A quarter turn at 2 x 1 m/s / 0.6 m and 2 m/s^2 wheels takes about a second.
  EXPECT_GT(rd.turn_time_s, 0.5);
  EXPECT_GT(rd.sim_time_s, rh.sim_time_s + 0.5);
  EXPECT_EQ(d.state().turn_time_s, rd.turn_time_s);
  EXPECT_EQ(h.heading(0), 0.0);
  EXPECT_NEAR(d.heading(0), kPi / 2.0, 0.1);
  // The target behind it: no turn, it drives backwards.
  PhysicsWorld back(diff, {{2, 2}});
  const std::array<Move, 1> left = {kMoves[0]};
  const StepReport rb = back.joint_step(left);
  EXPECT_TRUE(rb.robots[0].arrived);
  EXPECT_EQ(rb.turn_time_s, 0.0);
  EXPECT_EQ(back.heading(0), 0.0);
  EXPECT_EQ(rb.robots[0].end, (core::Cell{1, 2}));
}

// Random moves of differential robots of several sizes on map and metric fields: every primitive
// ends (arrived, or stalled / timed out and back), no robot leaves the field or enters geometry,
// and most moves into free cells arrive.
TEST(DifferentialDrive, RandomMovesStayInsideOnSeveralFieldsAndSizes) {
  struct Case {
    std::string name;
    core::Scenario s;
  };
  const core::Scenario room = testing::map_scenario(
      "############\n#..........#\n#..#.......#\n#..#...##..#\n#......##..#\n#..........#\n"
      "#....#.....#\n#..........#\n############\n");
  struct Size {
    double radius, wheel_base, wheel_speed;
  };
  std::vector<Case> cases;
  for (const Size size : {Size{0.2, 0.3, 0.0}, Size{0.3, 0.0, 0.0}, Size{0.45, 0.8, 0.8}}) {
    for (core::Scenario s :
         {room, test::metric_scenario(test::kLField), test::metric_scenario(test::kConcaveField)}) {
      s.robots.drive = core::Drive::Differential;
      s.robots.radius = size.radius;
      s.robots.wheel_base = size.wheel_base;
      s.robots.max_wheel_speed = size.wheel_speed;
      cases.push_back({s.name + " radius " + std::to_string(size.radius), s});
    }
  }
  core::Rng rng(5, "test");
  for (const Case& c : cases) {
    const discretizer::GridMap map = discretizer::rasterize(c.s);
    const std::vector<core::Cell> starts = test::random_free_cells(map, 3, rng);
    PhysicsWorld world(c.s, starts);
    double deepest = -1.0;
    int arrived = 0;
    int free_targets = 0;
    for (int k = 0; k < 40; ++k) {
      std::array<Move, 3> moves{};
      for (Move& m : moves) m = kMoves[rng.below(4)];
      std::array<core::Cell, 3> targets{};
      for (int r = 0; r < 3; ++r) {
        const core::Cell at = world.cell_of(r);
        targets[r] = {at.col + moves[r].dcol, at.row + moves[r].drow};
      }
      const StepReport report = checked_step(world, c.s, moves, deepest);
      for (int r = 0; r < 3; ++r) {
        const PrimitiveOutcome& out = report.robots[r];
        EXPECT_TRUE(out.arrived || out.stalled || out.timed_out);
        if (out.arrived) {
          ++arrived;
          // Within the tolerance, unless another robot pushed it off after it arrived (it then
          // drives back while the others finish, as a holonomic robot does).
          const double tolerance = world.config().arrive_tolerance * world.frame().cell_size;
          EXPECT_LT(out.end_error_m, report.robot_robot_contacts == 0 ? tolerance : 5 * tolerance)
              << c.name << " contacts " << report.robot_robot_contacts;
        }
        const core::Cell t = targets[r];
        free_targets += map.at(t.col, t.row) == discretizer::CellClass::Free;
      }
    }
    EXPECT_GT(arrived, free_targets / 2) << c.name;
  }
}

TEST(MixedFleet, EachRobotHasItsGroupsBody) {
  const core::Scenario s = testing::map_scenario(
      "########\n#1.2.3.#\n#......#\n#......#\n########\n",
      "[robots]\nmax_speed = 1.2\n"
      "[[robots.group]]\ncount = 2\nradius = 0.25\n"
      "[[robots.group]]\ncount = 1\ndrive = \"differential\"\nradius = 0.4\nwheel_base = 0.5\n");
  ASSERT_EQ(s.robots.count, 3);
  PhysicsWorld world(s, {{1, 1}, {3, 1}, {5, 1}});
  EXPECT_EQ(world.radius(0), 0.25);
  EXPECT_EQ(world.radius(1), 0.25);
  EXPECT_EQ(world.radius(2), 0.4);
  EXPECT_EQ(world.radius(), 0.4);  // the largest
  EXPECT_EQ(world.model(0).drive, core::Drive::Holonomic);
  EXPECT_EQ(world.model(2).drive, core::Drive::Differential);
  EXPECT_EQ(world.model(2).wheel_base, 0.5);
  EXPECT_EQ(world.model(2).max_speed, 1.2);  // from [robots]
  // All three drive down together; the differential one turns first and arrives last.
  const std::array<Move, 3> down = {kMoves[3], kMoves[3], kMoves[3]};
  double deepest = -1.0;
  const StepReport report = checked_step(world, s, down, deepest);
  for (const PrimitiveOutcome& out : report.robots) EXPECT_TRUE(out.arrived);
  EXPECT_GT(report.turn_time_s, 0.0);
  EXPECT_NEAR(std::abs(world.heading(2)), kPi / 2.0, 0.2);
  EXPECT_EQ(world.heading(0), 0.0);
}

// Actuation noise: the same seed gives the same run, another seed another; slip makes progress
// slower. Localisation noise: the estimate leaves the truth and the primitive's cells follow it.
TEST(PhysicsNoise, ActuationIsSeededAndSlipSlows) {
  const std::string map = "#######\n#.....#\n#..1..#\n#.....#\n#######\n";
  auto run = [&](const std::string& extra, std::uint64_t seed, int steps) {
    const core::Scenario s = testing::map_scenario(map, extra);
    WorldConfig config;
    config.noise_seed = seed;
    PhysicsWorld world(s, {{3, 2}}, config);
    const std::array<Move, 4> path = {kMoves[2], kMoves[3], kMoves[0], kMoves[1]};
    double sim = 0.0;
    for (int k = 0; k < steps; ++k) {
      const std::array<Move, 1> m = {path[k % 4]};
      sim += world.joint_step(m).sim_time_s;
    }
    return std::pair(world.state(), sim);
  };
  const std::string velocity = "[noise.actuation]\nvelocity = 0.3\n";
  const auto a = run(velocity, 7, 8);
  EXPECT_EQ(a.first, run(velocity, 7, 8).first);
  EXPECT_NE(a.first, run(velocity, 8, 8).first);
  EXPECT_NE(a.first, run("", 7, 8).first);
  // Noise levels of zero are the noise-free world, bit for bit.
  EXPECT_EQ(
      run("", 7, 8).first,
      run("[noise.actuation]\nvelocity = 0.0\nslip = 0.0\n[noise.localisation]\ndrift = 0\n", 7, 8)
          .first);
  const double calm = run("", 1, 8).second;
  const double slippery = run("[noise.actuation]\nslip = 0.6\n", 1, 8).second;
  EXPECT_GT(slippery, 1.3 * calm);
}

TEST(PhysicsNoise, LocalisationDriftsFromTheTruthAndIsCorrected) {
  const std::string map = "########\n#......#\n#..1...#\n#......#\n#......#\n########\n";
  const core::Scenario drifting = testing::map_scenario(map, "[noise.localisation]\ndrift = 0.3\n");
  WorldConfig config;
  config.noise_seed = 3;
  PhysicsWorld world(drifting, {{3, 2}}, config);
  core::Rng rng(1, "test");
  double largest = 0.0;
  bool differed = false;
  for (int k = 0; k < 60; ++k) {
    const std::array<Move, 1> m = {kMoves[rng.below(4)]};
    const StepReport report = world.joint_step(m);
    const PrimitiveOutcome& out = report.robots[0];
    largest = std::max(largest, (world.estimate(0) - world.position(0)).norm());
    EXPECT_EQ(out.end, world.cell_of(0));             // the truth
    EXPECT_EQ(out.believed, world.believed_cell(0));  // the estimate
    differed = differed || !(out.end == out.believed);
    // The estimate always lies in a free cell.
    const core::Cell b = world.believed_cell(0);
    EXPECT_EQ(world.raster().at(b.col, b.row), discretizer::CellClass::Free);
    if (out.arrived) {
      // It arrived where it believes the target is.
      EXPECT_LT((world.estimate(0) - world.frame().centre(out.target)).norm(),
                world.config().arrive_tolerance * world.frame().cell_size);
    }
  }
  EXPECT_GT(largest, 0.1);
  EXPECT_TRUE(differed);
  // A high correction rate keeps the estimate close to the truth.
  const core::Scenario corrected =
      testing::map_scenario(map, "[noise.localisation]\ndrift = 0.3\ncorrection_rate = 60\n");
  PhysicsWorld fixed(corrected, {{3, 2}}, config);
  double worst = 0.0;
  for (int k = 0; k < 60; ++k) {
    const std::array<Move, 1> m = {kMoves[rng.below(4)]};
    fixed.joint_step(m);
    worst = std::max(worst, (fixed.estimate(0) - fixed.position(0)).norm());
  }
  EXPECT_LT(worst, largest);
}

// Own streams: the actuation draws do not depend on localisation noise being on (the poses of a
// robot whose estimate is always corrected at once are the same), and differential wheels draw
// only from the actuation stream.
TEST(PhysicsNoise, KindsDrawFromTheirOwnStreams) {
  const std::string map = "#######\n#.....#\n#..1..#\n#.....#\n#######\n";
  auto poses = [&](const std::string& extra) {
    const core::Scenario s =
        testing::map_scenario(map, "[robots]\ndrive = \"differential\"\n" + extra);
    WorldConfig config;
    config.noise_seed = 11;
    PhysicsWorld world(s, {{3, 2}}, config);
    std::vector<core::Point> out;
    for (int k = 0; k < 6; ++k) {
      const std::array<Move, 1> m = {kMoves[k % 4]};
      world.joint_step(m);
      out.push_back(world.position(0));
    }
    return out;
  };
  const std::string act = "[noise.actuation]\nvelocity = 0.2\nslip = 0.1\n";
  // correction_rate 1000 at 60 Hz corrects every step: the estimate equals the truth when the
  // controller reads it, yet the localisation stream is drawn from at every step.
  const auto with_loc = poses(act + "[noise.localisation]\ndrift = 0.5\ncorrection_rate = 1000\n");
  const auto without = poses(act);
  EXPECT_EQ(with_loc, without);
  EXPECT_NE(without, poses(""));
}

}  // namespace
}  // namespace fieldcov::physics
