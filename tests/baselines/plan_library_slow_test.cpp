// The planner at full size against the plan it replaced (issue 13): on every library scenario
// and the paper field (N = 1..5) its makespan in the grid world is no worse than the old plan's,
// and its longest route no longer than the old make_plan's (kept as
// tests/baselines/reference/plan_reference.h); and a valid, complete plan of a 128 x 128
// generated field with 32 robots.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "baselines/baseline.h"
#include "baselines/plan.h"
#include "baselines/plan_checks.h"
#include "baselines/reference/plan_reference.h"
#include "core/scenario.h"
#include "env/grid_world.h"
#include "support/paper_field.h"

namespace fieldcov::baselines {
namespace {

namespace fs = std::filesystem;

// Joint steps of the planner's grid-world episode with the old plan, per library scenario (its
// own robot count) and per robot count on the paper field. Recorded from the code at commit
// 2d2c72c (make_plan before the full-size rewrite) by a small program that loads each
// scenarios/*.toml, builds env::GridWorld(scenario) and prints
// baselines::baseline_episode_grid(world, BaselineKind::Planner, 20 * target cells).steps.
const std::map<std::string, std::int64_t> kOldMakespan = {
    {"authors-13x13", 36}, {"cave", 43},        {"concave-obstacles", 61},
    {"empty-12x12", 33},   {"l-hall", 57},      {"movingai-garden", 62},
    {"office", 58},        {"paper-12x12", 30}, {"pond", 51},
    {"random-12x12", 30},  {"warehouse", 60},
};
constexpr std::int64_t kOldPaperMakespan[] = {89, 44, 30, 22, 18};  // N = 1..5

std::int64_t longest(const std::vector<std::int64_t>& steps) {
  return *std::max_element(steps.begin(), steps.end());
}

void expect_no_worse(const env::GridWorld& world, std::int64_t old_makespan,
                     const std::string& what) {
  const Field f = make_field(world);
  const Plan plan = make_plan(f);
  plan_testing::check_plan(f, plan, what);
  const reference_plan::Plan old = reference_plan::make_plan(f);
  EXPECT_LE(longest(plan.route_steps), longest(old.route_steps)) << what;
  const env::EpisodeStats e = baseline_episode_grid(
      world, BaselineKind::Planner, 20 * static_cast<std::int64_t>(world.target_cells()));
  EXPECT_TRUE(e.completed) << what;
  EXPECT_LE(e.steps, old_makespan) << what;
}

TEST(PlanLibrary, NoWorseThanTheOldPlanOnEveryLibraryScenario) {
  const fs::path library = fs::path(FIELDCOV_SOURCE_DIR) / "scenarios";
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(library)) {
    if (e.is_regular_file() && e.path().extension() == ".toml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  for (const fs::path& p : files) {
    const std::string name = p.stem().string();
    const auto it = kOldMakespan.find(name);
    // A scenario added to the library later needs its old makespan recorded here.
    ASSERT_NE(it, kOldMakespan.end()) << name << " has no recorded makespan";
    expect_no_worse(env::GridWorld(core::load_scenario(p.string())), it->second, name);
  }
}

TEST(PlanLibrary, NoWorseThanTheOldPlanOnThePaperField) {
  const core::Scenario s = testing::paper_scenario();
  for (int n = 1; n <= 5; ++n) {
    env::GridWorldConfig c;
    c.robots = n;
    expect_no_worse(env::GridWorld(s, c), kOldPaperMakespan[n - 1], "paper N=" + std::to_string(n));
  }
}

TEST(PlanLibrary, GeneratedField128With32Robots) {
  // 128 x 128 with 10 % random obstacles (the [field.random] generator), 32 robots.
  const env::GridWorld world(plan_testing::generated(128, 32, 1111));
  const Field f = make_field(world);
  const Plan plan = make_plan(f);
  plan_testing::check_plan(f, plan, "128x128 N=32");
  // Within 15 % of the counting bound (the best possible joint steps).
  EXPECT_LE(static_cast<double>(longest(plan.route_steps)),
            1.15 * static_cast<double>(world.bounds().counting));
  const env::EpisodeStats e = baseline_episode_grid(
      world, BaselineKind::Planner, 20 * static_cast<std::int64_t>(world.target_cells()));
  EXPECT_TRUE(e.completed);
  EXPECT_EQ(e.covered, e.target);
}

}  // namespace
}  // namespace fieldcov::baselines
