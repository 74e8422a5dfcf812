// Training checkpoints (learner/checkpoint.h) and resuming (TrainControl): a run stopped between
// two episodes, checkpointed, read back and continued ends exactly as the run that was never
// stopped (episodes, table bytes, greedy episode), in both worlds and for every learner; a
// damaged, truncated or foreign checkpoint is refused. And the cycle watch of greedy grid-world
// episodes (learner::CycleWatch).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "learner/checkpoint.h"
#include "learner/qtable.h"
#include "learner/runner.h"
#include "support/paper_field.h"
#include "support/resume.h"

namespace fieldcov::learner {
namespace {

using testing::expect_resume_matches;
using testing::expect_same_episode;

TrainOptions options_of(const core::Scenario& s, LearnerName name, std::uint64_t seed,
                        std::int64_t greedy_cap) {
  const std::string keys[] = {"learner.episodes"};  // the test's episode count wins
  return make_train_options(s.learner, name, keys, seed, greedy_cap);
}

TEST(Checkpoint, ResumedGridTrainingMatchesTheUninterruptedRun) {
  core::Scenario s = testing::paper_scenario();
  s.learner.episodes = 60;
  const env::GridWorld world(s);
  expect_resume_matches(world, options_of(s, LearnerName::Paper, 3, s.learner.max_steps),
                        {1, 17, 40});
}

TEST(Checkpoint, ResumedTunedTrainingMatchesTheUninterruptedRun) {
  // The claimed design's key makers (exact and incremental) start each episode afresh.
  for (const StateDesign state :
       {StateDesign::ObservationClaimed, StateDesign::ObservationClaimedIncremental,
        StateDesign::ObservationDirection, StateDesign::Location}) {
    SCOPED_TRACE(state_design_name(state));
    core::Scenario s = testing::paper_scenario();
    s.learner.episodes = 25;
    TrainOptions o = options_of(s, LearnerName::Tuned, 5, 2000);
    o.variant.state = state;
    const env::GridWorld world(s);
    expect_resume_matches(world, o, {9, 18});
  }
}

TEST(Checkpoint, ResumedPhysicsTrainingMatchesTheUninterruptedRun) {
  core::Scenario s = testing::paper_scenario();
  s.learner.episodes = 4;
  s.learner.max_steps = 60;
  const env::PhysicsCoverageWorld world(s);
  expect_resume_matches(world, options_of(s, LearnerName::Paper, 7, 60), {2});
}

std::string sample_checkpoint() {
  core::Scenario s = testing::paper_scenario();
  s.learner.episodes = 3;
  const env::GridWorld world(s);
  AnyQTable table = make_qtable(world.delta(), world.actions());
  TrainOptions o = options_of(s, LearnerName::Paper, 1, 1000);
  std::string bytes;
  o.control.at_boundary = [&](const TrainPoint& p) {
    bytes = serialize_checkpoint("scenario x\n", p, table);
    return p.done == 2;
  };
  train_on(world, o, table);
  return bytes;
}

std::string refusal(const std::string& bytes) {
  try {
    parse_checkpoint(bytes, "checkpoint.bin");
  } catch (const core::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return "";
}

TEST(Checkpoint, DamagedTruncatedOrForeignFilesAreRefused) {
  const std::string good = sample_checkpoint();
  const Checkpoint c = parse_checkpoint(good, "checkpoint.bin");
  EXPECT_EQ(c.progress.episodes.size(), 2u);
  EXPECT_EQ(c.run_text, "scenario x\n");

  EXPECT_NE(refusal("").find("not a fieldcov checkpoint"), std::string::npos);
  EXPECT_NE(refusal("hello world, not a checkpoint at all").find("not a fieldcov checkpoint"),
            std::string::npos);
  EXPECT_NE(refusal(good.substr(0, good.size() - 1)).find("the header states"), std::string::npos);
  EXPECT_NE(refusal(good + "x").find("the header states"), std::string::npos);
  std::string version = good;
  version[8] = 9;
  EXPECT_NE(refusal(version).find("format version 9"), std::string::npos);
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x40;
  EXPECT_NE(refusal(flipped).find("digest"), std::string::npos);
  // Every message names the file and the checkpoint.
  EXPECT_NE(refusal(flipped).find("checkpoint.bin"), std::string::npos);
}

TEST(Checkpoint, RandomStreamStateRoundTrips) {
  core::Rng a(42, "exploration");
  for (int i = 0; i < 1000; ++i) a.bits();
  core::Rng b(1, "other");
  ASSERT_TRUE(b.set_state(a.state()));
  EXPECT_EQ(a, b);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.bits(), b.bits());
  EXPECT_FALSE(b.set_state("not a state"));
  EXPECT_FALSE(b.set_state(a.state() + " 7"));
}

// An untrained table: every robot always takes the first action (left) greedily, so the team
// piles up against the left wall and its state stops changing: a cycle of period 1.
TEST(CycleWatch, AnUntrainedGreedyPolicyIsReportedAtOnce) {
  core::Scenario s = testing::paper_scenario();
  const env::GridWorld world(s);
  AnyQTable table = make_qtable(world.delta(), world.actions());
  const auto t0 = std::chrono::steady_clock::now();
  const EpisodeStats e = greedy_episode_grid(world, table, 100000);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(e.completed);
  EXPECT_GT(e.cycle_after, 0);
  EXPECT_LT(e.cycle_after, 1000);
  EXPECT_EQ(e.cycle_period, 1);
  EXPECT_EQ(e.steps, e.cycle_after);
  EXPECT_LT(seconds, 0.1);
}

TEST(CycleWatch, FindsLongerPeriodsAndOnlyWhileCoverageStands) {
  CycleWatch w;
  // Coverage grows for 100 steps (no cycle can be reported), then the robots go round a loop of
  // period 7 from step 300 on.
  std::int64_t found = 0, at = 0;
  for (std::int64_t step = 1; step <= 2000 && found == 0; ++step) {
    const int covered = step < 100 ? static_cast<int>(step) : 100;
    const std::int32_t phase =
        step < 300 ? static_cast<std::int32_t>(step) * 13 : static_cast<std::int32_t>(step % 7);
    const std::int32_t pos[2] = {phase, 1000 + phase};
    found = w.watch(pos, covered, step);
    at = step;
  }
  EXPECT_EQ(found, 7);
  EXPECT_GE(at, 300 + 7);
  EXPECT_LE(at, 300 + 3 * 7 + 2 * 64);
}

TEST(CycleWatch, ExploringOrPhysicsEpisodesAreNotWatched) {
  core::Scenario s = testing::paper_scenario();
  s.learner.max_steps = 500;
  const env::GridWorld world(s);
  AnyQTable table = make_qtable(world.delta(), world.actions());
  core::Rng rng(1, "evaluation");
  // Without the watch the untrained greedy episode runs to the cap with the same coverage.
  EpisodeParams p;
  p.learn = false;
  p.max_steps = 500;
  p.stop_cycles = false;
  constexpr int kCells = discretizer::key_cells(2);
  ObservationKeys<kCells> keys;
  env::GridState state;
  const EpisodeStats capped = run_episode_with<ObservationKeys<kCells>, false>(
      world, std::get<QTable<discretizer::key_words(2), 4>>(table), state, rng, p, keys);
  EXPECT_EQ(capped.steps, 500);
  EXPECT_EQ(capped.cycle_after, 0);
  const EpisodeStats watched = greedy_episode_grid(world, table, 500);
  EXPECT_EQ(watched.covered, capped.covered);
  EXPECT_LT(watched.steps, 500);
  // An exploring evaluation is not deterministic: never watched.
  const EpisodeStats exploring = evaluate_grid(world, table, rng, 0.1, 500);
  EXPECT_EQ(exploring.cycle_after, 0);
}

// With noise, failures or limited communication a grid world is not decided by its cells
// (GridWorld::cells_decide): robots standing still may slip, misread or fail later, so the
// untrained team against the wall is not a cycle and runs to the cap; without them it is one.
TEST(CycleWatch, WorldsNotDecidedByTheirCellsAreNotWatched) {
  const core::Scenario ideal = testing::paper_scenario();
  std::vector<std::pair<std::string, core::Scenario>> cases(4, {"", ideal});
  cases[0].first = "slip";
  cases[0].second.noise.actuation.slip = 0.1;
  cases[1].first = "stale coverage";
  cases[1].second.noise.sensing.stale_coverage = 0.1;
  cases[2].first = "failures";
  cases[2].second.failures.rate = 0.0001;
  cases[3].first = "communication";
  cases[3].second.communication.range = 3.0;
  for (const auto& [what, s] : cases) {
    const env::GridWorld world(s);
    EXPECT_FALSE(world.cells_decide()) << what;
    AnyQTable table = make_qtable(world.delta(), world.actions());
    const EpisodeStats e = greedy_episode_grid(world, table, 400);
    EXPECT_EQ(e.cycle_after, 0) << what;
    EXPECT_EQ(e.steps, 400) << what;
  }
  const env::GridWorld world(ideal);
  EXPECT_TRUE(world.cells_decide());
  AnyQTable table = make_qtable(world.delta(), world.actions());
  EXPECT_GT(greedy_episode_grid(world, table, 400).cycle_after, 0);
}

}  // namespace
}  // namespace fieldcov::learner
