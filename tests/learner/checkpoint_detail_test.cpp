// Checkpoints of version 2 (learner/checkpoint.h) carry every field of an episode's stats: the
// turning figures and the study metrics ([failures], [communication], [metrics] detail) with
// their per-robot and per-step lists, so a resumed run's episodes are the uninterrupted run's in
// full; a version 1 checkpoint is refused, naming both versions.
#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "core/rng.h"
#include "env/grid_world.h"
#include "learner/checkpoint.h"
#include "learner/qtable.h"
#include "learner/runner.h"
#include "support/paper_field.h"

namespace fieldcov::learner {
namespace {

core::Scenario realism_scenario() {
  core::Scenario s = testing::paper_scenario();
  s.learner.episodes = 6;
  s.failures.rate = 0.02;
  s.communication.range = 3.0;
  s.metrics.detail = true;
  return s;
}

TrainOptions options_of(const core::Scenario& s) {
  const std::string keys[] = {"learner.episodes"};
  return make_train_options(s.learner, LearnerName::Paper, keys, 4, 1000);
}

// The checkpoint bytes of `world`'s training after `stop` episodes, and the episodes done then.
std::string checkpoint_after(const env::GridWorld& world, const TrainOptions& options, int stop,
                             std::vector<EpisodeStats>& done) {
  AnyQTable table = make_qtable(world.delta(), world.actions());
  TrainOptions o = options;
  std::string bytes;
  o.control.at_boundary = [&](const TrainPoint& p) {
    if (p.done != stop) return false;
    bytes = serialize_checkpoint("run\n", p, table);
    done = p.result.episodes;
    return true;
  };
  train_on(world, o, table);
  return bytes;
}

TEST(CheckpointDetail, EveryEpisodeFieldRoundTrips) {
  const core::Scenario s = realism_scenario();
  const env::GridWorld world(s);
  std::vector<EpisodeStats> done;
  const std::string bytes = checkpoint_after(world, options_of(s), 4, done);
  ASSERT_EQ(done.size(), 4u);
  const Checkpoint c = parse_checkpoint(bytes, "checkpoint.bin");
  ASSERT_EQ(c.progress.episodes.size(), done.size());
  for (std::size_t e = 0; e < done.size(); ++e) {
    SCOPED_TRACE("episode " + std::to_string(e + 1));
    const EpisodeStats& want = done[e];
    const EpisodeStats& got = c.progress.episodes[e];
    ASSERT_TRUE(want.detail);  // the scenario's realism filled them
    EXPECT_FALSE(want.trace.empty());
    EXPECT_EQ(got.detail, want.detail);
    EXPECT_EQ(got.redundant_cells, want.redundant_cells);
    EXPECT_EQ(got.path, want.path);
    EXPECT_EQ(got.idle, want.idle);
    EXPECT_EQ(got.move_failures, want.move_failures);
    EXPECT_EQ(got.messages, want.messages);
    EXPECT_EQ(got.bytes, want.bytes);
    EXPECT_EQ(got.failed_robots, want.failed_robots);
    EXPECT_EQ(got.lost_cells, want.lost_cells);
    EXPECT_EQ(got.trace, want.trace);
    EXPECT_EQ(got.turn_time_s, want.turn_time_s);
    EXPECT_EQ(got.steps, want.steps);
    EXPECT_EQ(got.reward, want.reward);
  }
  // The run really communicated and counted (the lists are not trivially equal).
  EXPECT_GT(done.back().messages, 0);
  EXPECT_EQ(done.back().path.size(), static_cast<std::size_t>(world.robots()));
}

TEST(CheckpointDetail, TurningFiguresRoundTrip) {
  const core::Scenario s = realism_scenario();
  const env::GridWorld world(s);
  std::vector<EpisodeStats> done;
  const std::string bytes = checkpoint_after(world, options_of(s), 2, done);
  // Give the records turning figures (the grid world has none) and write them again.
  const Checkpoint c = parse_checkpoint(bytes, "checkpoint.bin");
  TrainResult result;
  result.episodes = c.progress.episodes;
  result.episodes[1].turn_time_s = 1.25;
  result.episodes[1].turn_energy_j = 0.5;
  core::Rng rng(1, "exploration");
  ASSERT_TRUE(rng.set_state(c.progress.rng));
  const TrainPoint point{2, c.progress.epsilon, rng, result, 0.0};
  const Checkpoint back =
      parse_checkpoint(serialize_checkpoint("run\n", point, c.table), "checkpoint.bin");
  EXPECT_EQ(back.progress.episodes[1].turn_time_s, 1.25);
  EXPECT_EQ(back.progress.episodes[1].turn_energy_j, 0.5);
  EXPECT_EQ(back.progress.episodes[0].turn_time_s, 0.0);
}

TEST(CheckpointDetail, AVersionOneCheckpointIsRefusedNamingBothVersions) {
  const core::Scenario s = realism_scenario();
  const env::GridWorld world(s);
  std::vector<EpisodeStats> done;
  std::string bytes = checkpoint_after(world, options_of(s), 1, done);
  bytes[8] = 1;  // the version field (little-endian u32 after the magic)
  try {
    parse_checkpoint(bytes, "old.bin");
    ADD_FAILURE() << "accepted";
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("old.bin"), std::string::npos) << what;
    EXPECT_NE(what.find("format version 1, this fieldcov reads version 2"), std::string::npos)
        << what;
    EXPECT_NE(what.find("older fieldcov"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace fieldcov::learner
