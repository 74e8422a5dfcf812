// Training and evaluating across generated layouts: the LayoutCycle wrapper, `train --layouts K`,
// `eval --layout-seed S --layouts K`, `eval --epsilon`, and their bad input.
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/layouts.h"
#include "core/scenario.h"
#include "env/grid_world.h"
#include "learner/state_keys.h"
#include "support/cli.h"

namespace fieldcov::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::expect_bad_input;
using testing::fields;
using testing::kPaper;
using testing::lines;
using testing::quote;
using testing::read_json;
using testing::Result;
using testing::run;
using testing::slurp;
using testing::TestDir;

const std::string kRandom = std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/random-12x12.toml";

std::vector<discretizer::CellClass> cells_of(const env::GridWorld& w) { return w.map().cells; }

TEST(LayoutCycle, EpisodeERunsOnLayoutEMinusOneModK) {
  const core::Scenario s = core::load_scenario(kRandom);
  const LayoutCycle<env::GridWorld> cycle(s, s.layout_seed, 3);
  ASSERT_EQ(cycle.size(), 3);
  // Three different layouts, the first the scenario's own.
  EXPECT_EQ(cells_of(cycle.world(0)), cells_of(env::GridWorld(s)));
  EXPECT_NE(cells_of(cycle.world(0)), cells_of(cycle.world(1)));
  EXPECT_NE(cells_of(cycle.world(1)), cells_of(cycle.world(2)));
  env::GridState state;
  for (int e = 1; e <= 7; ++e) {
    EXPECT_EQ(cycle.next(), (e - 1) % 3);
    cycle.reset(state);
    // The reset state is the layout's own: the robots stand on its starts.
    const env::GridWorld& w = cycle.world((e - 1) % 3);
    for (int r = 0; r < w.robots(); ++r) EXPECT_EQ(w.cell_of(state, r), w.starts()[r]);
    EXPECT_EQ(cycle.target_cells(), w.target_cells());
  }
}

TEST(LayoutCycle, DirectionKeysFollowTheCurrentLayout) {
  // The direction feature (ObservationDirection) runs a BFS over the target cells: across
  // layouts it must use the current layout's, never a cell that is an obstacle there.
  const core::Scenario s = core::load_scenario(kRandom);
  const LayoutCycle<env::GridWorld> cycle(s, s.layout_seed, 3);
  learner::DirectionKeys<discretizer::key_cells(2)> keys(cycle, true);
  env::GridState state;
  for (int e = 1; e <= 6; ++e) {
    cycle.reset(state);
    keys.prepare(cycle, state);
    const env::GridWorld& w = cycle.world((e - 1) % 3);
    int reached = 0;
    for (int r = 0; r < w.map().rows; ++r) {
      for (int c = 0; c < w.map().cols; ++c) {
        const std::int32_t d = keys.distances()[static_cast<std::size_t>(w.to_padded({c, r}))];
        const bool target = w.target_mask()[static_cast<std::size_t>(w.map().index({c, r}))] != 0;
        if (d != learner::kFar) {
          EXPECT_TRUE(target) << "episode " << e << " cell " << c << "," << r;
          ++reached;
        }
      }
    }
    EXPECT_EQ(reached, w.target_cells()) << "every target cell has a distance";
  }
}

TEST(LayoutsCli, TunedLearnerTrainsAcrossLayouts) {
  const TestDir dir;
  const std::string args =
      "train " + quote(kRandom) + " --learner tuned --layouts 3 --episodes 6 --quiet --out ";
  ASSERT_EQ(run(dir, args + quote(dir / "a")).status, 0);
  ASSERT_EQ(run(dir, args + quote(dir / "b")).status, 0);
  EXPECT_EQ(slurp(dir / "a/episodes.csv"), slurp(dir / "b/episodes.csv"));
  const json j = read_json(dir / "a/summary.json");
  EXPECT_EQ(j["layouts"], 3);
  EXPECT_EQ(j["learner"]["state"], "observation+claimed");
  // Its table covers two layouts it never saw (seeds 900 and 901; it trained on 1111..1113), each
  // within the cap: 38 and 35 joint steps against a parity bound of 28 on both, so ratio_parity
  // is their mean over 28. The greedy policy and the layouts are fixed by the seeds: these are
  // the exact episodes.
  const Result e = run(dir, "eval " + quote(kRandom) + " --policy " + quote(dir / "a/qtable.bin") +
                                " --layout-seed 900 --layouts 2 --max-steps 200 --quiet --out " +
                                quote(dir / "e"));
  ASSERT_EQ(e.status, 0) << e.err;
  const json s = read_json(dir / "e/summary.json");
  EXPECT_EQ(s["layouts"], 2);
  EXPECT_EQ(s["layout_seed"], 900);
  EXPECT_EQ(s["episodes"], 2) << "one episode per layout";
  EXPECT_EQ(s["completed_fraction"], 1.0);
  EXPECT_EQ(s["coverage_mean"], 1.0);
  EXPECT_EQ(s["bound_parity"], 28);
  EXPECT_EQ(s["steps_min"], 35);
  EXPECT_EQ(s["steps_max"], 38);
  EXPECT_DOUBLE_EQ(s["ratio_parity"].get<double>(), (38.0 / 28.0 + 35.0 / 28.0) / 2.0);
  const std::vector<std::string> rows = lines(slurp(dir / "e/episodes.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(fields(rows[1])[1], "38") << "layout 900";
  EXPECT_EQ(fields(rows[2])[1], "35") << "layout 901";
  for (std::size_t k = 1; k < rows.size(); ++k) EXPECT_EQ(fields(rows[k])[4], "85") << rows[k];
}

TEST(LayoutsCli, TrainAcrossLayoutsIsDeterministicAndDiffersFromOneLayout) {
  const TestDir dir;
  auto train = [&](const std::string& name, const std::string& extra) {
    const Result r = run(dir, "train " + quote(kRandom) + " --episodes 6 --quiet --out " +
                                  quote(dir / name) + " " + extra);
    EXPECT_EQ(r.status, 0) << r.err;
  };
  train("a", "--layouts 3");
  train("b", "--layouts 3");
  train("one", "");
  EXPECT_EQ(slurp(dir / "a/episodes.csv"), slurp(dir / "b/episodes.csv"));
  EXPECT_TRUE(slurp(dir / "a/qtable.bin") == slurp(dir / "b/qtable.bin"));
  EXPECT_NE(slurp(dir / "a/episodes.csv"), slurp(dir / "one/episodes.csv"));
  const json j = read_json(dir / "a/summary.json");
  EXPECT_EQ(j["layouts"], 3);
  EXPECT_EQ(j["final_greedy_layout_seed"], 1111 + 6 % 3);
  EXPECT_EQ(read_json(dir / "one/summary.json")["layouts"], 1);
}

TEST(LayoutsCli, EvalCyclesThroughUnseenLayouts) {
  const TestDir dir;
  const std::string base = "eval " + quote(kRandom) + " --policy frontier --quiet --out ";
  ASSERT_EQ(run(dir, base + quote(dir / "e") + " --layout-seed 777 --layouts 5").status, 0);
  ASSERT_EQ(run(dir, base + quote(dir / "f") + " --layout-seed 777 --layouts 5").status, 0);
  EXPECT_EQ(slurp(dir / "e/episodes.csv"), slurp(dir / "f/episodes.csv"));
  const std::vector<std::string> rows = lines(slurp(dir / "e/episodes.csv"));
  ASSERT_EQ(rows.size(), 6u) << "one episode per layout by default";
  std::set<std::string> steps;
  for (std::size_t k = 1; k < rows.size(); ++k) steps.insert(fields(rows[k])[1]);
  EXPECT_GT(steps.size(), 1u) << "the deterministic frontier differs between layouts";
  const json j = read_json(dir / "e/summary.json");
  EXPECT_EQ(j["layouts"], 5);
  EXPECT_EQ(j["layout_seed"], 777);
  EXPECT_EQ(j["completed_fraction"], 1.0);
  EXPECT_GE(j["ratio_parity"].get<double>(), 1.0) << "each episode against its own bound";
  // Another first layout, other episodes.
  ASSERT_EQ(run(dir, base + quote(dir / "g") + " --layout-seed 778 --layouts 5").status, 0);
  EXPECT_NE(slurp(dir / "e/episodes.csv"), slurp(dir / "g/episodes.csv"));
}

TEST(LayoutsCli, EvalEpsilonExploresAndStaysSeeded) {
  const TestDir dir;
  ASSERT_EQ(run(dir, "train " + quote(kPaper) + " --episodes 20 --quiet --out " + quote(dir / "t"))
                .status,
            0);
  const std::string base = "eval " + quote(kPaper) + " --policy " + quote(dir / "t/qtable.bin") +
                           " --episodes 3 --max-steps 3000 --quiet --out ";
  ASSERT_EQ(run(dir, base + quote(dir / "g")).status, 0);
  ASSERT_EQ(run(dir, base + quote(dir / "x") + " --epsilon 0.3").status, 0);
  ASSERT_EQ(run(dir, base + quote(dir / "y") + " --epsilon 0.3").status, 0);
  const std::vector<std::string> greedy = lines(slurp(dir / "g/episodes.csv"));
  const std::vector<std::string> eps = lines(slurp(dir / "x/episodes.csv"));
  EXPECT_EQ(greedy[1].substr(1), greedy[2].substr(1)) << "greedy episodes repeat";
  EXPECT_NE(eps[1].substr(1), eps[2].substr(1)) << "exploring episodes differ";
  EXPECT_EQ(slurp(dir / "x/episodes.csv"), slurp(dir / "y/episodes.csv")) << "same seed";
  EXPECT_EQ(read_json(dir / "x/summary.json")["epsilon"], 0.3);
}

TEST(LayoutsCli, BadInputExitsTwoWithOneLine) {
  const TestDir dir;
  expect_bad_input(run(dir, "train " + quote(kPaper) + " --layouts 3"),
                   {"field.random", "--layouts 3"});
  expect_bad_input(run(dir, "train " + quote(kRandom) + " --layouts 0"), {"--layouts", "0"});
  expect_bad_input(run(dir, "eval " + quote(kPaper) + " --policy random --epsilon 0.2"),
                   {"--epsilon"});
  expect_bad_input(run(dir, "eval " + quote(kPaper) + " --policy frontier --epsilon 1.5"),
                   {"--epsilon", "1.5"});
}

}  // namespace
}  // namespace fieldcov::app
