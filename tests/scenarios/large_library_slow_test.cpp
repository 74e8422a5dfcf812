// The floors of the large library fields (scenarios/large/*.toml) are covered completely by both
// baselines in the grid world: each scenario's kind and settings on a 32 x 32 field with 4 robots,
// on three layout seeds (slow). At the scenarios' own size (2 000 to 12 000 cells) an episode of
// the baselines takes too long for the test suite.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "baselines/baseline.h"
#include "core/layout.h"
#include "core/scenario.h"
#include "env/grid_world.h"

namespace fieldcov {
namespace {

namespace fs = std::filesystem;

const fs::path kLarge = fs::path(FIELDCOV_SOURCE_DIR) / "scenarios" / "large";

std::vector<std::string> large_scenarios() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kLarge)) {
    if (e.is_regular_file() && e.path().extension() == ".toml") {
      names.push_back(e.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string param_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return s;
}

class LargeScenarioBaselines : public ::testing::TestWithParam<std::string> {};

TEST_P(LargeScenarioBaselines, CompleteCoverageInTheGridWorld) {
  const core::Scenario s = core::load_scenario(
      (kLarge / (GetParam() + ".toml")).string(),
      {core::parse_override("field.random.cols=32"), core::parse_override("field.random.rows=32"),
       core::parse_override("robots.count=4")});
  ASSERT_EQ(s.field.cols, 32);
  for (const std::uint64_t seed : {s.seed, s.seed + 1, s.seed + 2}) {
    const env::GridWorld world(core::with_layout_seed(s, seed));
    for (const auto kind : {baselines::BaselineKind::Frontier, baselines::BaselineKind::Planner}) {
      const env::EpisodeStats e = baselines::baseline_episode_grid(
          world, kind, 20 * static_cast<std::int64_t>(world.target_cells()));
      EXPECT_TRUE(e.completed) << baselines::baseline_name(kind) << " on seed " << seed
                               << ": covered " << e.covered << " of " << e.target;
      EXPECT_GE(e.steps, world.bounds().parity);
      EXPECT_EQ(world.target_cells(), world.free_cells());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Large, LargeScenarioBaselines, ::testing::ValuesIn(large_scenarios()),
                         param_name);

}  // namespace
}  // namespace fieldcov
