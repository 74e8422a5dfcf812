// The large fields of the scenario library (scenarios/large/*.toml): generated floor plans of 64²
// to 128² cells with 8 to 16 robots. Too large for the library's training and baseline tests
// (library_test.cpp keeps to a few hundred cells); here every file loads, is one connected floor,
// validates from the command line, builds a grid world with every free cell to cover and draws a
// different floor for another layout seed. large_library_slow_test.cpp runs the baselines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "core/layout.h"
#include "core/scenario.h"
#include "env/grid_world.h"
#include "support/cli.h"

namespace fieldcov {
namespace {

namespace fs = std::filesystem;

const fs::path kLibrary = fs::path(FIELDCOV_SOURCE_DIR) / "scenarios";

std::vector<std::string> large_scenarios() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kLibrary / "large")) {
    if (e.is_regular_file() && e.path().extension() == ".toml") {
      names.push_back(e.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string path_of(const std::string& name) {
  return (kLibrary / "large" / (name + ".toml")).string();
}

std::string param_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return s;
}

TEST(LargeLibrary, HoldsOneFloorOfEachKind) {
  const std::vector<std::string> names = large_scenarios();
  for (const char* expected : {"office-128", "maze-64", "warehouse-128", "cave-128"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end())
        << "scenarios/large/" << expected << ".toml is missing";
  }
  const std::string readme = testing::slurp(kLibrary / "README.md");
  for (const std::string& name : names) {
    EXPECT_NE(readme.find("large/" + name + ".toml"), std::string::npos)
        << name << " is not in scenarios/README.md";
  }
}

class LargeScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(LargeScenario, LoadsAsOneConnectedFloorOfItsKind) {
  const core::Scenario s = core::load_scenario(path_of(GetParam()));
  EXPECT_EQ(s.name, GetParam());
  EXPECT_FALSE(s.description.empty());
  ASSERT_TRUE(s.field.has_random_layout());
  EXPECT_NE(s.field.random->kind, core::LayoutKind::Scatter);
  const env::GridWorld world(s);
  EXPECT_EQ(world.robots(), s.robots.count);
  EXPECT_GE(world.robots(), 8);
  // Every free cell is to be covered: one connected floor.
  EXPECT_EQ(world.target_cells(), world.free_cells());
  EXPECT_GT(world.target_cells(), 1000);
  // Another layout seed, another floor, still connected.
  const env::GridWorld other(core::with_layout_seed(s, s.seed + 1));
  EXPECT_EQ(other.target_cells(), other.free_cells());
  EXPECT_NE(core::with_layout_seed(s, s.seed + 1).field.cells, s.field.cells);
}

TEST_P(LargeScenario, ValidatesFromTheCommandLine) {
  const testing::TestDir dir;
  const testing::Result r = testing::run(dir, "validate " + testing::quote(path_of(GetParam())));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(" 0 unreachable"), std::string::npos) << r.out;
}

INSTANTIATE_TEST_SUITE_P(Large, LargeScenario, ::testing::ValuesIn(large_scenarios()), param_name);

}  // namespace
}  // namespace fieldcov
