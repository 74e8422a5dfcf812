// `eval --policy planner` in the physics world through the built binary (label "slow": a whole
// physics episode, twice, about a minute under the sanitizers): it completes, and recording
// frames does not change the episode.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.h"

namespace fieldcov::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::eval_summary;
using testing::quote;
using testing::run;
using testing::slurp;
using testing::TestDir;

TEST(BaselineCli, PhysicsWorldPlannerCompletesAndRecordsTheSameEpisode) {
  const TestDir dir;
  const std::string args = "--world physics --policy planner --episodes 1";
  const json plain = eval_summary(dir, "plain", args);
  EXPECT_EQ(plain["world"], "physics");
  EXPECT_EQ(plain["completed_fraction"], 1.0);
  EXPECT_GT(plain["sim_time_s_mean"].get<double>(), 0.0);
  const json rec = eval_summary(dir, "rec", args + " --size 64x64 --frames " + quote(dir / "f"));
  EXPECT_EQ(slurp(dir / "plain/episodes.csv"), slurp(dir / "rec/episodes.csv"));
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(dir / "f")) pngs += e.path().extension() == ".png";
  EXPECT_GT(pngs, plain["steps_mean"].get<double>()) << "several frames per primitive";
}

}  // namespace
}  // namespace fieldcov::app
