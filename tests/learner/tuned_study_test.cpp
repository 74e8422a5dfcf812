// The tables of docs/tuned-learner.md, asserted: each test recomputes rows of a table under the
// document's protocol and checks them against the figures printed there (means to their printed
// rounding, completion counts exactly; every run here is deterministic for its seed). The tuned
// learner's own rows take longer: tuned_study_slow_test.cpp.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "baselines/baseline.h"
#include "core/layout.h"
#include "env/grid_world.h"
#include "learner/runner.h"
#include "support/paper_field.h"
#include "support/study.h"

namespace fieldcov::learner {
namespace {

using testing::expect_row;
using testing::greedy_row;
using testing::Row;
using testing::Tally;

// "paper's learner (α 0.01, γ 0.6, 1000 ep.), seeds 1–5": 112.6 (5/5), 63.0 (4/5), 40.3 (3/5),
// 31.2 (5/5), 68.6 (5/5).
TEST(TunedStudy, PaperLearnerRowSeedsOneToFive) {
  const std::array<Row, 5> doc = {{{112.6, 5}, {63.0, 4}, {40.3, 3}, {31.2, 5}, {68.6, 5}}};
  for (int n = 1; n <= 5; ++n)
    expect_row(greedy_row(n, paper_options(), 1, 5), doc[n - 1], "paper, N = " + std::to_string(n));
}

// The baseline rows of the same table: frontier 89 / 51 / 36 / 29 / 21, planner 89 / 44 / 30 /
// 22 / 18 (both deterministic).
TEST(TunedStudy, BaselineRowsOnThePaperField) {
  const core::Scenario s = testing::paper_scenario();
  const int frontier[] = {89, 51, 36, 29, 21}, planner[] = {89, 44, 30, 22, 18};
  for (int n = 1; n <= 5; ++n) {
    const env::GridWorld world(s, {.robots = n, .delta = 2});
    const auto f = baselines::baseline_episode(world, baselines::BaselineKind::Frontier, 1000);
    const auto p = baselines::baseline_episode(world, baselines::BaselineKind::Planner, 1000);
    EXPECT_TRUE(f.completed && p.completed) << "N = " << n;
    EXPECT_EQ(f.steps, frontier[n - 1]) << "frontier, N = " << n;
    EXPECT_EQ(p.steps, planner[n - 1]) << "planner, N = " << n;
  }
}

// "Follower" rows: an untrained claimed table, whose every state is new, so its greedy move is the
// pointed one. Paper field N = 1..5: 89 / 49 / 29 / 26 / 21; the 50 random layouts of the
// generalisation check (layout seeds 100000-100049 of scenarios/random-12x12.toml), with the
// chosen balance: 35.2 steps (N = 3) and 22.6 (N = 5), every layout completed.
TEST(TunedStudy, ClaimedFollowerOnPaperFieldAndRandomLayouts) {
  const int paper_field[] = {89, 49, 29, 26, 21};
  for (int n = 1; n <= 5; ++n) {
    const env::GridWorld world(testing::paper_scenario(), {.robots = n, .delta = 2});
    AnyQTable t = make_qtable(2, 4, StateDesign::ObservationClaimed);
    const auto g = greedy_episode_grid(world, t, 2000);
    EXPECT_TRUE(g.completed) << "N = " << n;
    EXPECT_EQ(g.steps, paper_field[n - 1]) << "N = " << n;
  }
  const core::Scenario base =
      core::load_scenario(FIELDCOV_SOURCE_DIR "/scenarios/random-12x12.toml");
  for (const auto& [n, doc] : {std::pair{3, 35.2}, std::pair{5, 22.6}}) {
    Tally r;
    for (int l = 0; l < 50; ++l) {
      const env::GridWorld world(core::with_layout_seed(base, 100000 + static_cast<unsigned>(l)),
                                 {.robots = n, .delta = 2});
      AnyQTable t = make_qtable(2, 4, StateDesign::ObservationClaimed);
      r.add(greedy_episode_grid(world, t, 2000));
    }
    expect_row(r.row(), {doc, 50}, "follower on random layouts, N = " + std::to_string(n));
  }
}

// An empty walled field of side m with robots 1..3 in the top row.
core::Scenario empty_field(int m) {
  std::string map;
  for (int r = 0; r < m; ++r) {
    for (int c = 0; c < m; ++c) {
      const bool wall = r == 0 || c == 0 || r == m - 1 || c == m - 1;
      map += wall ? '#' : (r == 1 && c >= 1 && c <= 3) ? static_cast<char>('0' + c) : '.';
    }
    map += '\n';
  }
  return testing::map_scenario(map, "[robots]\ncount = 3\n[sensing]\nradius = 2\n");
}

// First episode whose trailing 50-episode mean of steps is within 10 % of the mean of the last
// 100 episodes (the plateau).
int episodes_to_convergence(const TrainResult& r) {
  const auto& e = r.episodes;
  const std::size_t n = e.size();
  double plateau = 0.0;
  for (std::size_t i = n - 100; i < n; ++i) plateau += static_cast<double>(e[i].steps) / 100.0;
  double window = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    window += static_cast<double>(e[i].steps);
    if (i >= 50) window -= static_cast<double>(e[i - 50].steps);
    if (i >= 49 && window / 50.0 <= 1.1 * plateau) return static_cast<int>(i + 1);
  }
  return static_cast<int>(n);
}

// One row of the location-vs-observation table: means over seeds 1..3.
struct SizeRow {
  double states = 0.0, convergence = 0.0, plateau = 0.0;
  int completed = 0;
  double greedy = 0.0;  // mean over the completed greedy episodes
  int free_cells = 0;
};

// The document's protocol: the paper's hyperparameters (1000 episodes), step cap `max_steps`,
// seeds 1..3, greedy cap 20 joint steps per cell.
SizeRow size_row(int side, StateDesign design, std::int64_t max_steps) {
  core::Scenario s = empty_field(side);
  s.learner.max_steps = max_steps;
  const env::GridWorld world(s);
  SizeRow row;
  row.free_cells = world.target_cells();
  for (int seed = 1; seed <= 3; ++seed) {
    TrainOptions o;
    o.learner = s.learner;
    o.seed = static_cast<std::uint64_t>(seed);
    o.greedy_max_steps = 20 * world.target_cells();
    o.variant.state = design;
    AnyQTable t = make_qtable(2, 4);
    const TrainResult r = train_grid(world, o, t);
    row.states += static_cast<double>(table_states(t)) / 3.0;
    row.convergence += episodes_to_convergence(r) / 3.0;
    for (std::size_t i = r.episodes.size() - 100; i < r.episodes.size(); ++i)
      row.plateau += static_cast<double>(r.episodes[i].steps) / 300.0;
    if (r.greedy.completed) {
      ++row.completed;
      row.greedy += static_cast<double>(r.greedy.steps);
    }
  }
  if (row.completed) row.greedy /= row.completed;
  std::printf(
      "%dx%d %s: %d free cells, %.0f states, convergence %.0f, plateau %.0f, greedy %.1f "
      "(%d/3)\n",
      side, side, design == StateDesign::Location ? "location" : "observation", row.free_cells,
      row.states, row.convergence, row.plateau, row.greedy, row.completed);
  return row;
}

// The observation rows of the 12x12 and 24x24 fields, as printed (integers rounded, the greedy
// steps truncated): 100 cells, 46 829 states, convergence at 640, plateau 39, greedy 38 (3/3);
// 484 cells, 121 061 states, 624, 315, 195 (1/3).
TEST(LocationStudy, ObservationRowsOfTheSmallerFields) {
  struct Doc {
    int side, cells;
    double states, convergence, plateau;
    int greedy, completed;
  };
  for (const Doc& d :
       {Doc{12, 100, 46829, 640, 39, 38, 3}, Doc{24, 484, 121061, 624, 315, 195, 1}}) {
    const SizeRow r = size_row(d.side, StateDesign::Observation, 100000);
    const std::string what = std::to_string(d.side) + "x" + std::to_string(d.side);
    EXPECT_EQ(r.free_cells, d.cells) << what;
    EXPECT_NEAR(r.states, d.states, 0.5) << what;
    EXPECT_NEAR(r.convergence, d.convergence, 0.5) << what;
    EXPECT_NEAR(r.plateau, d.plateau, 0.5) << what;
    EXPECT_EQ(r.completed, d.completed) << what;
    EXPECT_EQ(static_cast<int>(r.greedy), d.greedy) << what;
  }
}

// The location rows' claims on all four fields: the table is one state per free cell, and the
// design does not learn to cover: once exploration has decayed every episode runs
// to the step cap, and no greedy episode completes. The document ran them to the default cap of
// 100 000 joint steps (minutes); the claims do not depend on the cap, so a cap of 3000 keeps
// this test in seconds.
TEST(LocationStudy, LocationTableIsOneStatePerCellAndNeverLearnsToCover) {
  constexpr std::int64_t kCap = 3000;
  for (const int side : {12, 24, 48, 64}) {
    const SizeRow r = size_row(side, StateDesign::Location, kCap);
    const std::string what = std::to_string(side) + "x" + std::to_string(side);
    EXPECT_EQ(r.free_cells, (side - 2) * (side - 2)) << what;
    EXPECT_EQ(r.states, r.free_cells) << what << ": every cell was visited";
    EXPECT_EQ(r.plateau, static_cast<double>(kCap)) << what;
    EXPECT_EQ(r.completed, 0) << what;
  }
}

}  // namespace
}  // namespace fieldcov::learner
