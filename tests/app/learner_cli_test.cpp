// `train --learner tuned` and the other state designs through the built binary: the run records
// the variant, its table evaluates in both worlds and draws its coverage map and frames, and bad
// flags and keys are bad input with one line.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.h"

namespace fieldcov::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::expect_bad_input;
using testing::kPaper;
using testing::quote;
using testing::read_json;
using testing::Result;
using testing::run;
using testing::slurp;
using testing::TestDir;

TEST(LearnerCli, TunedRunRecordsItsVariantAndEvaluatesInBothWorlds) {
  const TestDir dir;
  Result r = run(dir, "train " + quote(kPaper) + " --learner tuned --episodes 40 --quiet --out " +
                          quote(dir / "t"));
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = read_json(dir / "t/summary.json");
  EXPECT_EQ(j["learner"]["name"], "tuned");
  EXPECT_EQ(j["learner"]["state"], "observation+claimed");
  EXPECT_EQ(j["learner"]["alpha"], 0.02);
  EXPECT_EQ(j["episodes"], 40) << "--episodes wins over the variant's 3000";
  const json p = read_json([&] {
    EXPECT_EQ(run(dir, "train " + quote(kPaper) + " --episodes 5 --quiet --out " + quote(dir / "p"))
                  .status,
              0);
    return dir / "p/summary.json";
  }());
  EXPECT_EQ(p["learner"]["name"], "paper");
  EXPECT_EQ(p["learner"]["state"], "observation");
  // 40 episodes are enough for the tuned learner on the paper field: its greedy episode covers
  // the field in 29 joint steps, the parity bound, so no policy can do better. The table runs
  // that same episode in either world (the physics world executes the grid moves as motion
  // primitives, none of which fails here): 29 steps, complete, the same rewards and cells.
  EXPECT_EQ(j["final_greedy_steps"], 29);
  EXPECT_EQ(j["bound_parity"], 29);
  std::string grid_row;
  for (const char* world : {"grid", "physics"}) {
    const fs::path out = dir / (std::string("e-") + world);
    r = run(dir, "eval " + quote(kPaper) + " --world " + world + " --policy " +
                     quote(dir / "t/qtable.bin") + " --episodes 1 --max-steps 300 --out " +
                     quote(out));
    ASSERT_EQ(r.status, 0) << world << ": " << r.err;
    const json e = read_json(out / "summary.json");
    EXPECT_EQ(e["world"], world);
    EXPECT_EQ(e["completed_fraction"], 1.0) << world;
    EXPECT_EQ(e["steps_mean"], 29.0) << world;
    EXPECT_EQ(e["ratio_parity"], 1.0) << world;
    const auto rows = testing::lines(slurp(out / "episodes.csv"));
    ASSERT_EQ(rows.size(), 2u) << world;
    // episode,steps,reward,epsilon,covered,free,q_states: the physics-only columns follow.
    const auto f = testing::fields(rows[1]);
    ASSERT_GE(f.size(), 7u) << rows[1];
    const std::string row = f[0] + "," + f[1] + "," + f[2] + "," + f[3] + "," + f[4] + "," + f[5];
    if (grid_row.empty()) {
      grid_row = row;
    } else {
      EXPECT_EQ(row, grid_row) << "the physics episode is the grid's";
      EXPECT_EQ(e["failed_primitives"], 0);
    }
  }
  EXPECT_EQ(grid_row, "1,29,815,0,85,85");
}

TEST(LearnerCli, LocationStateHasOneStatePerCell) {
  // learner.state = "location": the authors' location-based variant; one shared table, so at most
  // one state per free cell (85 on the paper field) whatever the robot count.
  const TestDir dir;
  const Result r = run(dir, "train " + quote(kPaper) +
                                " --set learner.state=location --set learner.max_steps=2000 "
                                "--episodes 20 --quiet --out " +
                                quote(dir / "l"));
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = read_json(dir / "l/summary.json");
  EXPECT_EQ(j["learner"]["state"], "location");
  EXPECT_GT(j["q_states"].get<int>(), 0);
  EXPECT_LE(j["q_states"].get<int>(), 85);
}

// Tables of every state design replay in the drawing loop: the coverage map after training and
// eval's frames, one per state of the very episode eval runs.
TEST(LearnerCli, EveryStateDesignDrawsItsCoverageMapAndFrames) {
  const TestDir dir;
  struct Run {
    std::string name, args;
  } runs[] = {
      {"tuned", "--learner tuned --episodes 200"},
      {"location", "--set learner.state=location --set learner.max_steps=2000 --episodes 20"},
      {"direction", "--set learner.state=observation+direction --episodes 50"}};
  for (const Run& t : runs) {
    const fs::path out = dir / t.name;
    Result r = run(dir, "train " + quote(kPaper) + " " + t.args + " --quiet --out " + quote(out));
    ASSERT_EQ(r.status, 0) << t.name << ": " << r.err;
    EXPECT_TRUE(fs::exists(out / "coverage.png")) << t.name;
    r = run(dir, "eval " + quote(kPaper) + " --policy " + quote(out / "qtable.bin") +
                     " --episodes 1 --max-steps 200 --size 64x64 --frames " + quote(out / "f") +
                     " --out " + quote(out / "e"));
    ASSERT_EQ(r.status, 0) << t.name << ": " << r.err;
    const auto rows = testing::lines(slurp(out / "e/episodes.csv"));
    ASSERT_EQ(rows.size(), 2u) << t.name;
    const int steps = std::stoi(testing::fields(rows[1])[1]);
    int pngs = 0;
    for (const auto& e : fs::directory_iterator(out / "f")) pngs += e.path().extension() == ".png";
    EXPECT_EQ(pngs, steps + 1) << t.name << ": the reset state and every joint step";
  }
}

const std::string kRandom = std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/random-12x12.toml";

TEST(LearnerCli, TheExactClaimsOnALargeFieldGetANoteOnTheIncrementalOnes) {
  // A 64 x 64 generated field: --learner tuned (the exact claims) prints the note on stderr, once;
  // the incremental claims, --quiet, and the paper learner do not; a 63 x 64 field does not.
  const TestDir dir;
  const std::string field = " --set field.random.cols=64 --set field.random.rows=64";
  const std::string run_args = " --robots 2 --episodes 1 --set learner.max_steps=20 --no-figures";
  const std::string note = "fieldcov: note: the tuned learner's exact claims search the whole";
  const std::string base = "train " + quote(kRandom) + field + run_args;
  Result r = run(dir, base + " --learner tuned --out " + quote(dir / "exact"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto at = r.err.find(note);
  ASSERT_NE(at, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(note, at + 1), std::string::npos) << "once";
  EXPECT_NE(r.err.find("64 x 64 field"), std::string::npos) << r.err;
  int k = 0;
  for (const std::string& other :
       {std::string(" --learner tuned --set learner.state=observation+claimed-incremental"),
        std::string(" --learner tuned --quiet"), std::string(" --learner paper")}) {
    r = run(dir, base + other + " --out " + quote(dir / ("other" + std::to_string(k++))));
    ASSERT_EQ(r.status, 0) << other << ": " << r.err;
    EXPECT_EQ(r.err.find(note), std::string::npos) << other << ": " << r.err;
  }
  r = run(dir, "train " + quote(kRandom) +
                   " --set field.random.cols=63 --set field.random.rows=64" + run_args +
                   " --learner tuned --out " + quote(dir / "smaller"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find(note), std::string::npos) << r.err;
}

TEST(LearnerCli, BadInputExitsTwoWithOneLine) {
  const TestDir dir;
  expect_bad_input(run(dir, "train " + quote(kPaper) + " --learner fancy"), {"--learner", "fancy"});
  expect_bad_input(run(dir, "train " + quote(kPaper) + " --set learner.state=locaton"),
                   {"learner.state", "locaton", "observation+direction"});
}

}  // namespace
}  // namespace fieldcov::app
