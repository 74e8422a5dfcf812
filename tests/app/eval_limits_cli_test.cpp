// eval's limits through the built binary: a greedy policy that cycles is stopped and reported at
// once ("cycle" in summary.json) instead of running to its cap, and the default cap of a large
// field is never below app::kCapPerBound times its counting bound (issues 13 and 14).
#include <chrono>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/train_run.h"
#include "learner/qtable.h"
#include "support/cli.h"

namespace fieldcov::app {
namespace {

namespace fs = std::filesystem;
using testing::kPaper;
using testing::quote;
using testing::read_json;
using testing::run;
using testing::spit;
using testing::TestDir;

TEST(EvalLimits, AnUntrainedGreedyTableIsReportedAsACycleWellUnderASecond) {
  TestDir dir;
  // An empty table: every robot goes left for ever once it stops covering.
  learner::save_qtable(learner::make_qtable(2, 4), (dir / "empty.bin").string());
  const auto t0 = std::chrono::steady_clock::now();
  const testing::Result r = run(dir, "eval " + quote(kPaper) + " --policy empty.bin --episodes 5 "
                                     "--max-steps 100000000 --out eval");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_LT(seconds, 1.0);
  const nlohmann::json j = read_json(dir / "eval/summary.json");
  ASSERT_TRUE(j.contains("cycle")) << j.dump(2);
  EXPECT_EQ(j["cycle"]["episodes"], 5);
  EXPECT_EQ(j["cycle"]["period"], 1);
  EXPECT_LT(j["cycle"]["after"].get<std::int64_t>(), 1000);
  EXPECT_EQ(j["max_steps"], 100000000);
  EXPECT_NE(r.out.find("5 of 5 episodes stopped in a cycle"), std::string::npos) << r.out;
}

TEST(EvalLimits, BaselinesAndFinishingPoliciesHaveNoCycleKey) {
  TestDir dir;
  ASSERT_EQ(run(dir, "eval " + quote(kPaper) + " --policy frontier --episodes 1 --out eval").status,
            0);
  const nlohmann::json j = read_json(dir / "eval/summary.json");
  EXPECT_FALSE(j.contains("cycle"));
  // The library scenarios keep learner.max_steps as their cap (far above 10x their bound).
  EXPECT_EQ(j["max_steps"], 100000);
}

TEST(EvalLimits, TheDefaultCapOfALargeFieldIsAMultipleOfItsCountingBound) {
  TestDir dir;
  spit(dir / "big.toml", R"(name = "big"
seed = 3
[field]
cell_size = 1.0
[field.random]
cols = 256
rows = 256
obstacles = 3000
margin = 1
connected = true
[robots]
count = 2
placement = "random"
[sensing]
radius = 1
[learner]
max_steps = 5000
)");
  const testing::Result r =
      run(dir, "eval big.toml --policy random --episodes 1 --seed 2 --out eval");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(dir / "eval/summary.json");
  const std::int64_t bound = j["bound_counting"];
  EXPECT_GT(bound, 5000) << "learner.max_steps is below the counting bound";
  EXPECT_EQ(j["max_steps"], kCapPerBound * bound);
  // An explicit --max-steps is taken as given.
  ASSERT_EQ(run(dir, "eval big.toml --policy frontier --episodes 1 --max-steps 7 --out eval7").status,
            0);
  EXPECT_EQ(read_json(dir / "eval7/summary.json")["max_steps"], 7);
}

}  // namespace
}  // namespace fieldcov::app
