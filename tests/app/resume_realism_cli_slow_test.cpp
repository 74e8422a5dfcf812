// A physics-world training run with issue 15's realism on (differential drive, failures at a
// rate, a finite communication range, [metrics] detail) stopped by SIGINT at a checkpoint and
// resumed ends with the files of the run never stopped: the checkpoint (version 2) carries the
// turning figures and the study metrics of every episode done, so episodes.csv (with its
// turn_time_s and turn_energy_j columns) and summary.json are the same.
#include <signal.h>

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/cli.h"
#include "support/spawn.h"

namespace fieldcov::app {
namespace {

using testing::kPaper;
using testing::read_json;
using testing::slurp;
using testing::TestDir;

TEST(ResumeRealismCliSlow, ADifferentialRunWithFailuresAndRangeResumesToTheSameFiles) {
  const TestDir dir;
  const std::vector<std::string> args = {"train",
                                         kPaper,
                                         "--world",
                                         "physics",
                                         "--episodes",
                                         "12",
                                         "--set",
                                         "robots.drive=differential",
                                         "--set",
                                         "failures.rate=0.01",
                                         "--set",
                                         "communication.range=3",
                                         "--set",
                                         "metrics.detail=true",
                                         "--set",
                                         "learner.max_steps=150",
                                         "--quiet",
                                         "--no-figures",
                                         "--checkpoint-every",
                                         "3"};
  ASSERT_NO_FATAL_FAILURE(testing::stop_at_checkpoint_and_resume(dir, args));
  testing::expect_same_training(dir / "run", dir / "ref");
  // The new figures are there, so the comparison above covers them.
  const std::string csv = slurp(dir / "run" / "episodes.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "episode,steps,reward,epsilon,covered,free,q_states,sim_time_s,collisions,energy_j,"
            "turn_time_s,turn_energy_j");
  const auto summary = read_json(dir / "run" / "summary.json");
  EXPECT_GT(summary.at("turn_time_s").get<double>(), 0.0);
  EXPECT_TRUE(summary.contains("study"));
}

}  // namespace
}  // namespace fieldcov::app
