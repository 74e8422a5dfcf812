// [noise] applies in the physics world only (docs/scenario-format.md): the grid world refuses a
// scenario with any noise level above 0 with an input error naming the key, rather than run it
// as if it were noiseless.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/scenario.h"
#include "env/grid_world.h"
#include "support/paper_field.h"

namespace fieldcov::env {
namespace {

core::Scenario paper_with(const std::string& set) {
  return core::load_scenario(testing::paper_scenario().source, {core::parse_override(set)});
}

TEST(GridNoise, AnyNoiseLevelIsRefusedNamingTheKey) {
  for (const char* set : {"noise.actuation.slip=0.05", "noise.actuation.velocity=0.1",
                          "noise.sensing.missed_obstacle=0.1", "noise.sensing.stale_coverage=0.2",
                          "noise.localisation.drift=0.1"}) {
    const core::Scenario s = paper_with(set);
    try {
      const GridWorld w(s);
      ADD_FAILURE() << set << " was accepted by the grid world";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("noise"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("physics"), std::string::npos) << e.what();
    }
  }
  // Zero levels are no noise: accepted.
  EXPECT_NO_THROW(GridWorld(paper_with("noise.actuation.slip=0")));
}

}  // namespace
}  // namespace fieldcov::env
