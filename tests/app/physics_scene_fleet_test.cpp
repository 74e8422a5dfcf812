// Scenes of the physics world (app/physics_scene.h) draw each robot at its own radius: a
// [[robots.group]] fleet of two sizes gives discs of two sizes, in robot order; a uniform team
// keeps robots.radius for every disc; differential robots' discs carry their heading.
#include <gtest/gtest.h>

#include <string>

#include "app/physics_scene.h"
#include "core/scenario.h"
#include "env/physics_world.h"

namespace fieldcov::app {
namespace {

const std::string kPaper = std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/paper-12x12.toml";

render::Scene scene_with(const std::vector<core::Override>& overrides) {
  const core::Scenario s = core::load_scenario(kPaper, overrides);
  const env::PhysicsCoverageWorld world(s);
  env::PhysicsCoverageState state;
  world.reset(state);
  return physics_scene(world, state);
}

TEST(PhysicsSceneFleet, ATwoGroupFleetIsDrawnAtEachRobotsSize) {
  const render::Scene s = scene_with(
      {{"robots.count", "3", ""},
       {"robots.group", "[{count=1,radius=0.2},{count=2,drive=\"differential\",radius=0.4}]", ""}});
  ASSERT_EQ(s.robots.size(), 3u);
  EXPECT_EQ(s.robots[0].radius, 0.2);
  EXPECT_EQ(s.robots[1].radius, 0.4);
  EXPECT_EQ(s.robots[2].radius, 0.4);
  EXPECT_EQ(s.robots[0].id, 1);
  EXPECT_EQ(s.robots[2].id, 3);
  // The differential group's discs show their heading (robots start facing +x), the holonomic
  // robot's does not.
  EXPECT_FALSE(s.robots[0].has_heading);
  EXPECT_TRUE(s.robots[1].has_heading);
  EXPECT_TRUE(s.robots[2].has_heading);
  EXPECT_EQ(s.robots[1].heading, 0.0);
}

TEST(PhysicsSceneFleet, AUniformTeamKeepsTheScenariosRadius) {
  const render::Scene s = scene_with({{"robots.count", "2", ""}, {"robots.radius", "0.35", ""}});
  ASSERT_EQ(s.robots.size(), 2u);
  for (const render::SceneRobot& r : s.robots) {
    EXPECT_EQ(r.radius, 0.35);
    EXPECT_FALSE(r.has_heading);
  }
}

}  // namespace
}  // namespace fieldcov::app
