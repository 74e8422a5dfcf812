// A reduced physics soak (bench/physics_soak.h; the full one is bench/physics_soak.cpp and
// docs/soak.md): random primitives on map, metric and generated fields with 1 to 64 robots, every
// robot checked after every joint step; and the checks themselves on robots put where they must
// not be.
#include "bench/physics_soak.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/io.h"
#include "physics/world.h"

namespace fieldcov::soak {
namespace {

std::string library(const std::string& name) {
  return std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/" + name + ".toml";
}

TEST(PhysicsSoak, NoRobotLeavesTheFieldEntersAnObstacleOrIsLost) {
  std::vector<Field> fields;
  // A map with start digits, a MovingAI map with outside cells, metric fields (an irregular
  // outline with pillars; a yard with a hole and a circle), generated floor plans.
  for (const char* name : {"paper-12x12", "movingai-garden", "cave", "pond"}) {
    fields.push_back({name, core::read_file(library(name), "scenario"), library(name)});
  }
  for (const char* kind : {"maze", "warehouse", "cave"})
    fields.push_back(generated_field(kind, 24));
  Counts all;
  std::uint64_t seed = 7;
  for (const Field& field : fields) {
    for (const int robots : {1, 8, 64}) {
      SCOPED_TRACE(field.name + " with " + std::to_string(robots) + " robots");
      const env::PhysicsCoverageWorld world(with_team(field.text, field.path, robots, ++seed));
      ASSERT_EQ(world.robots(), robots);
      const Counts c = soak_world(world, 240, 40, seed);
      EXPECT_GE(c.primitives, 240);
      EXPECT_GT(c.checks, c.primitives);  // after every physics step, not only each joint step
      EXPECT_EQ(c.primitives, c.joint_steps * robots);
      EXPECT_EQ(c.outside, 0);
      EXPECT_EQ(c.inside, 0);
      EXPECT_EQ(c.lost, 0);
      all.add(c);
    }
  }
  EXPECT_GE(all.primitives, 7 * 3 * 240);
  EXPECT_GT(all.wall_contacts, 0);  // robots did run into walls
  // Resting contacts stay within Box2D's slop, far from the tolerance.
  EXPECT_LT(all.max_overlap, kOverlapTolerance / 2);
}

TEST(PhysicsSoak, ChecksCountRobotsWhereTheyMustNotBe) {
  // The paper field: (1, 2) is free with the wall ring on its left, (2, 3) is blocked; 12 x 12
  // cells of 1 m.
  const core::Scenario paper = core::load_scenario(library("paper-12x12"));
  physics::PhysicsWorld world(paper, {{1, 2}, {5, 6}, {6, 6}});
  Counts c;
  check_robots(world, paper.field, c);
  EXPECT_TRUE(c.clean());
  const discretizer::GridFrame& f = world.frame();
  world.place(0, f.centre({2, 3}));  // in a blocked cell
  world.place(1, {-3.0, 5.5});       // beyond the array
  // Half a radius into the wall ring left of (1, 2): overlapping, centre in a free cell.
  world.place(2, f.centre({1, 2}) + core::Point(-0.5 + world.radius() / 2, 0.0));
  c = Counts{};
  check_robots(world, paper.field, c);
  EXPECT_EQ(c.inside, 2);
  EXPECT_EQ(c.outside, 1);
  EXPECT_EQ(c.lost, 0);
  EXPECT_NEAR(c.max_overlap, 1.0, 1e-9);  // the one in the blocked cell: its centre in the wall

  // A metric field whose boundary is wound the wrong way (counter-clockwise) lets robots out,
  // which the checks see.
  const core::Scenario square = core::load_scenario_string(
      "[field]\ncell_size = 1.0\nboundary = [[0,0],[4,0],[4,4],[0,4]]\n[robots]\nradius = 0.3\n",
      "square.toml");
  for (const bool ccw : {false, true}) {
    physics::WorldConfig config;
    config.geometry.counter_clockwise_boundary = ccw;
    physics::PhysicsWorld metric(square, {{0, 1}}, config);
    const std::vector<physics::Move> left{{-1, 0}};
    for (int i = 0; i < 3; ++i) metric.joint_step(left);
    Counts m;
    check_robots(metric, square.field, m);
    EXPECT_EQ(m.outside, ccw ? 1 : 0) << (ccw ? "counter-clockwise" : "clockwise");
  }
}

}  // namespace
}  // namespace fieldcov::soak
