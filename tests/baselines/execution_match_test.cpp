// The cost-proportional frontier and planner execution choose exactly what the full-field
// implementation they replaced chose (tests/baselines/reference/): every robot's action at every
// joint step and the final EpisodeStats, on every library scenario and the paper field, in the
// grid world (whole episodes, also with more robots and the diagonal moves) and the physics
// world (a bounded number of joint steps). execution_match_slow_test.cpp runs large fields.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "baselines/execution_match.h"
#include "core/scenario.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "support/paper_field.h"

namespace fieldcov::baselines {
namespace {

namespace fs = std::filesystem;

const fs::path kLibrary = fs::path(FIELDCOV_SOURCE_DIR) / "scenarios";

/// The library's scenarios (scenarios/*.toml), sorted by name, as the library test lists them.
std::vector<std::string> library_scenarios() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kLibrary)) {
    if (e.is_regular_file() && e.path().extension() == ".toml") {
      names.push_back(e.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

core::Scenario load(const std::string& name, const std::vector<core::Override>& overrides = {}) {
  return core::load_scenario((kLibrary / (name + ".toml")).string(), overrides);
}

std::string param_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return s;
}

/// 20 joint steps per cell to cover, the library test's cap.
std::int64_t cap(int targets) { return 20 * static_cast<std::int64_t>(targets); }
/// Physics joint steps compared per episode (a physics step is slow).
constexpr std::int64_t kPhysicsSteps = 60;

/// The variants run in the grid world: as written, 8 robots placed at random, and 8 robots with
/// the diagonal moves (more robots meet, so the mover's make-way and patience rules run).
const std::vector<std::vector<core::Override>> kGridVariants = {
    {},
    {{"robots.placement", "\"random\"", ""}, {"robots.count", "8", ""}},
    {{"robots.placement", "\"random\"", ""},
     {"robots.count", "8", ""},
     {"robots.actions", "8", ""}},
};

class ExecutionMatch : public ::testing::TestWithParam<std::string> {};

TEST_P(ExecutionMatch, FrontierInTheGridWorld) {
  for (std::size_t v = 0; v < kGridVariants.size(); ++v) {
    const env::GridWorld world(load(GetParam(), kGridVariants[v]));
    const std::string what = GetParam() + " variant " + std::to_string(v);
    const std::int64_t steps =
        testing::expect_frontier_matches(world, cap(world.target_cells()), what);
    EXPECT_GT(steps, 0) << what;
  }
}

TEST_P(ExecutionMatch, PlannerInTheGridWorld) {
  for (std::size_t v = 0; v < kGridVariants.size(); ++v) {
    const env::GridWorld world(load(GetParam(), kGridVariants[v]));
    const std::string what = GetParam() + " variant " + std::to_string(v);
    const std::int64_t steps =
        testing::expect_planner_matches(world, cap(world.target_cells()), what);
    EXPECT_GT(steps, 0) << what;
  }
}

// Voronoi regions without balancing: robots finish at different times, so the helpers' rule runs.
TEST_P(ExecutionMatch, PlannerWithUnbalancedRegionsInTheGridWorld) {
  PlannerOptions options;
  options.balance_routes = false;
  for (std::size_t v = 0; v < kGridVariants.size(); ++v) {
    const env::GridWorld world(load(GetParam(), kGridVariants[v]));
    const std::string what = GetParam() + " unbalanced, variant " + std::to_string(v);
    const std::int64_t steps =
        testing::expect_planner_matches(world, cap(world.target_cells()), what, options);
    EXPECT_GT(steps, 0) << what;
  }
}

TEST_P(ExecutionMatch, FrontierInThePhysicsWorld) {
  const env::PhysicsCoverageWorld world(load(GetParam()));
  EXPECT_GT(testing::expect_frontier_matches(world, kPhysicsSteps, GetParam()), 0);
}

TEST_P(ExecutionMatch, PlannerInThePhysicsWorld) {
  const env::PhysicsCoverageWorld world(load(GetParam()));
  EXPECT_GT(testing::expect_planner_matches(world, kPhysicsSteps, GetParam()), 0);
}

INSTANTIATE_TEST_SUITE_P(Library, ExecutionMatch, ::testing::ValuesIn(library_scenarios()),
                         param_name);

TEST(ExecutionMatchPaper, BothPoliciesInBothWorlds) {
  const core::Scenario s = fieldcov::testing::paper_scenario();
  const env::GridWorld grid(s);
  const env::PhysicsCoverageWorld physics(s);
  EXPECT_GT(testing::expect_frontier_matches(grid, cap(grid.target_cells()), "paper grid"), 0);
  EXPECT_GT(testing::expect_planner_matches(grid, cap(grid.target_cells()), "paper grid"), 0);
  EXPECT_GT(testing::expect_frontier_matches(physics, kPhysicsSteps, "paper physics"), 0);
  EXPECT_GT(testing::expect_planner_matches(physics, kPhysicsSteps, "paper physics"), 0);
}

/// The library test's list, so a scenario that goes missing from the folder is noticed here too.
TEST(ExecutionMatchPaper, CoversTheWholeLibrary) {
  const std::vector<std::string> names = library_scenarios();
  EXPECT_GE(names.size(), 11u);
  EXPECT_NE(std::find(names.begin(), names.end(), "paper-12x12"), names.end());
}

}  // namespace
}  // namespace fieldcov::baselines
