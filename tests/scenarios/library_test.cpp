// The scenario library (scenarios/*.toml, scenarios/maps/*.map): every file loads, validates,
// builds both worlds, trains a few episodes in each, and both baselines cover it completely in
// both worlds. The folder is globbed, so a new library file is tested without touching this
// file; the expected list below makes sure none goes missing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "baselines/baseline.h"
#include "core/scenario.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "learner/qtable.h"
#include "learner/runner.h"
#include "support/cli.h"

namespace fieldcov {
namespace {

namespace fs = std::filesystem;

const fs::path kLibrary = fs::path(FIELDCOV_SOURCE_DIR) / "scenarios";

/// Library files with the given extension (".toml" in scenarios/, ".map" in scenarios/maps/),
/// sorted by name.
std::vector<fs::path> library_files(const fs::path& folder, const std::string& ext) {
  std::vector<fs::path> out;
  if (!fs::is_directory(folder)) return out;
  for (const auto& e : fs::directory_iterator(folder)) {
    if (e.is_regular_file() && e.path().extension() == ext) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> library_scenarios() {
  std::vector<std::string> names;
  for (const fs::path& p : library_files(kLibrary, ".toml")) names.push_back(p.stem().string());
  return names;
}

std::string scenario_path(const std::string& name) {
  return (kLibrary / (name + ".toml")).string();
}

/// gtest parameter names allow only letters, digits and '_'.
std::string param_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return s;
}

TEST(ScenarioLibrary, HoldsTheDocumentedScenarios) {
  const std::vector<std::string> names = library_scenarios();
  for (const char* expected :
       {"paper-12x12", "authors-13x13", "empty-12x12", "l-hall", "pond", "concave-obstacles",
        "warehouse", "office", "cave", "random-12x12", "movingai-garden"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end())
        << "scenarios/" << expected << ".toml is missing";
  }
}

TEST(ScenarioLibrary, EveryScenarioIsInTheReadme) {
  const std::string readme = testing::slurp(kLibrary / "README.md");
  ASSERT_FALSE(readme.empty()) << "scenarios/README.md is missing";
  for (const std::string& name : library_scenarios()) {
    EXPECT_NE(readme.find(name + ".toml"), std::string::npos) << name << " is not in the README";
  }
}

TEST(ScenarioLibrary, MovingAiMapsLoadAsScenarios) {
  const std::vector<fs::path> maps = library_files(kLibrary / "maps", ".map");
  ASSERT_FALSE(maps.empty());
  for (const fs::path& p : maps) {
    SCOPED_TRACE(p.string());
    const core::Scenario s = core::load_scenario(p.string());
    EXPECT_TRUE(s.field.has_map());
    const env::GridWorld world(s);
    EXPECT_GT(world.target_cells(), 0);
    EXPECT_EQ(world.target_cells(), world.free_cells());
  }
}

class LibraryScenario : public ::testing::TestWithParam<std::string> {
 protected:
  core::Scenario load() const { return core::load_scenario(scenario_path(GetParam())); }
};

TEST_P(LibraryScenario, LoadsWithItsOwnName) {
  const core::Scenario s = load();
  EXPECT_EQ(s.name, GetParam());
  EXPECT_FALSE(s.description.empty());
  EXPECT_GE(s.robots.count, 1);
}

TEST_P(LibraryScenario, ValidatesInBothWorldsFromTheCommandLine) {
  const testing::TestDir dir;
  for (const std::string world : {"grid", "physics"}) {
    const testing::Result r = testing::run(
        dir, "validate " + testing::quote(scenario_path(GetParam())) + " --world " + world);
    EXPECT_EQ(r.status, 0) << world << ": " << r.err;
    EXPECT_NE(r.out.find("ok"), std::string::npos) << r.out;
    // The library's fields are connected: nothing a robot cannot reach.
    EXPECT_NE(r.out.find(" 0 unreachable"), std::string::npos) << r.out;
  }
}

TEST_P(LibraryScenario, BothWorldsHaveCellsToCoverAndFewerRobotsThanCells) {
  const core::Scenario s = load();
  const env::GridWorld grid(s);
  const env::PhysicsCoverageWorld physics(s);
  for (const int targets : {grid.target_cells(), physics.target_cells()}) {
    EXPECT_GT(targets, 0);
    EXPECT_LE(grid.robots(), targets);
  }
  EXPECT_EQ(grid.robots(), s.robots.count);
  EXPECT_EQ(physics.robots(), s.robots.count);
  EXPECT_EQ(grid.target_cells(), grid.free_cells());
  EXPECT_EQ(physics.target_cells(), physics.free_cells());
  // Kept small enough that a 2-core machine trains it quickly.
  EXPECT_GE(grid.target_cells(), 80);
  EXPECT_LE(grid.target_cells(), 400);
  EXPECT_GE(grid.bounds().parity, grid.bounds().counting);
  EXPECT_GT(grid.bounds().counting, 0);
}

/// The per-episode stats of a short training run make sense.
void expect_sane(const learner::TrainResult& r, int episodes, std::int64_t max_steps, int robots,
                 int targets, bool physics) {
  ASSERT_EQ(r.episodes.size(), static_cast<std::size_t>(episodes));
  std::int64_t steps = 0;
  for (const learner::EpisodeStats& e : r.episodes) {
    EXPECT_GT(e.steps, 0);
    EXPECT_LE(e.steps, max_steps);
    EXPECT_EQ(e.target, targets);
    EXPECT_GE(e.covered, robots);  // the start cells at least
    EXPECT_LE(e.covered, targets);
    EXPECT_EQ(e.completed, e.covered == targets);
    EXPECT_TRUE(std::isfinite(e.reward));
    EXPECT_GT(e.epsilon, 0.0);
    EXPECT_LT(e.epsilon, 1.0);
    EXPECT_GT(e.q_states, 0u);
    EXPECT_EQ(e.physics, physics);
    if (physics) {
      EXPECT_GT(e.sim_time_s, 0.0);
      EXPECT_GT(e.energy_j, 0.0);
    }
    steps += e.steps;
  }
  EXPECT_EQ(r.moves, steps * robots);
  EXPECT_GE(r.train_seconds, 0.0);
}

TEST_P(LibraryScenario, TrainsAFewEpisodesInTheGridWorld) {
  core::Scenario s = load();
  s.learner.episodes = 3;
  s.learner.max_steps = 3000;
  const env::GridWorld world(s);
  learner::TrainOptions o;
  o.learner = s.learner;
  o.seed = 5;
  o.greedy_max_steps = 200;
  learner::AnyQTable table = learner::make_qtable(world.delta(), world.actions());
  const learner::TrainResult r = learner::train_grid(world, o, table);
  expect_sane(r, 3, s.learner.max_steps, world.robots(), world.target_cells(), false);
  EXPECT_LE(r.greedy.steps, 200);
  EXPECT_GT(learner::table_states(table), 0u);
}

TEST_P(LibraryScenario, TrainsAFewEpisodesInThePhysicsWorld) {
  core::Scenario s = load();
  s.learner.episodes = 2;
  s.learner.max_steps = 100;
  const env::PhysicsCoverageWorld world(s);
  learner::TrainOptions o;
  o.learner = s.learner;
  o.seed = 5;
  o.greedy_max_steps = 30;
  learner::AnyQTable table = learner::make_qtable(world.delta(), world.actions());
  const learner::TrainResult r = learner::train_physics(world, o, table);
  expect_sane(r, 2, s.learner.max_steps, world.robots(), world.target_cells(), true);
  EXPECT_LE(r.greedy.steps, 30);
}

/// A generous cap: 20 joint steps per cell to cover (the CLI's physics cap).
std::int64_t cap(int targets) { return 20 * static_cast<std::int64_t>(targets); }

void expect_complete(const learner::EpisodeStats& e, std::int64_t bound, const char* what) {
  EXPECT_TRUE(e.completed) << what << ": covered " << e.covered << " of " << e.target << " in "
                           << e.steps << " steps";
  EXPECT_EQ(e.covered, e.target) << what;
  EXPECT_GE(e.steps, bound) << what << ": faster than the parity bound";
}

TEST_P(LibraryScenario, BaselinesCompleteCoverageInTheGridWorld) {
  const core::Scenario s = load();
  const env::GridWorld world(s);
  for (const auto kind : {baselines::BaselineKind::Frontier, baselines::BaselineKind::Planner}) {
    const learner::EpisodeStats e =
        baselines::baseline_episode_grid(world, kind, cap(world.target_cells()));
    expect_complete(e, world.bounds().parity, baselines::baseline_name(kind).data());
    RecordProperty(std::string("grid_") + baselines::baseline_name(kind).data(),
                   std::to_string(e.steps));
  }
}

TEST_P(LibraryScenario, BaselinesCompleteCoverageInThePhysicsWorld) {
  const core::Scenario s = load();
  const env::PhysicsCoverageWorld world(s);
  for (const auto kind : {baselines::BaselineKind::Frontier, baselines::BaselineKind::Planner}) {
    const learner::EpisodeStats e =
        baselines::baseline_episode_physics(world, kind, cap(world.target_cells()));
    expect_complete(e, world.bounds().parity, baselines::baseline_name(kind).data());
    EXPECT_TRUE(e.physics);
    EXPECT_GT(e.sim_time_s, 0.0);
    RecordProperty(std::string("physics_") + baselines::baseline_name(kind).data(),
                   std::to_string(e.steps));
  }
}

INSTANTIATE_TEST_SUITE_P(Library, LibraryScenario, ::testing::ValuesIn(library_scenarios()),
                         param_name);

}  // namespace
}  // namespace fieldcov
