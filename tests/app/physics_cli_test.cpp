// `--world physics` through the built binary: the run directory with the physics columns and
// figures, determinism, policy transfer between the worlds in both directions, videos timed in
// simulated seconds, replay traces, validate and render, and the physics world's bad input.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.h"
#include "support/ffprobe.h"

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
using testing::spit;
using testing::TestDir;

// Short physics episodes: two robots, a cap far below the thousand-odd joint steps an untrained
// team needs, so each run takes a fraction of a second.
const std::string kShort = " --world physics --robots 2 --set learner.max_steps=150 --quiet";

Result train_physics(const fs::path& dir, const fs::path& out, const std::string& extra = "") {
  return run(dir, "train " + quote(kPaper) + kShort + " --out " + quote(out) + " " + extra);
}

TEST(PhysicsCli, TrainWritesPhysicsColumnsAndTotals) {
  const TestDir dir;
  const fs::path out = dir / "run";
  const Result r = train_physics(dir, out, "--episodes 4 --seed 3");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> rows = lines(slurp(out / "episodes.csv"));
  ASSERT_EQ(rows.size(), 5u);
  double sim = 0.0, energy = 0.0;
  std::int64_t collisions = 0, steps = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const std::vector<std::string> f = fields(rows[k]);
    ASSERT_EQ(f.size(), 10u) << rows[k];
    steps += std::stoll(f[1]);
    EXPECT_EQ(f[1], "150") << "an untrained team does not cover the field in 150 joint steps";
    ASSERT_FALSE(f[7].empty() || f[8].empty() || f[9].empty()) << rows[k];
    // Every joint step takes simulated time: at least one physics step of 1/60 s per primitive.
    EXPECT_GT(std::stod(f[7]), 150.0 / 60.0);
    sim += std::stod(f[7]);
    collisions += std::stoll(f[8]);
    EXPECT_GT(std::stod(f[9]), 0.0) << "driving costs actuator work";
    energy += std::stod(f[9]);
  }
  const json j = read_json(out / "summary.json");
  EXPECT_EQ(j["world"], "physics");
  EXPECT_EQ(j["robots"], 2);
  EXPECT_EQ(j["moves"], 2 * steps);
  EXPECT_NEAR(j["sim_time_s"].get<double>(), sim, 1e-6 * sim);
  EXPECT_EQ(j["collisions"].get<std::int64_t>(), collisions);
  EXPECT_NEAR(j["energy_j"].get<double>(), energy, 1e-6 * energy);
  // Random moves on a field with walls fail often: some primitives must have failed, none can
  // have failed more often than there were primitives.
  const std::int64_t failed = j["failed_primitives"];
  EXPECT_GT(failed, 0);
  EXPECT_LE(failed, 2 * steps);
  EXPECT_TRUE(j.contains("final_greedy_failed_primitives"));
  EXPECT_EQ(j["greedy_max_steps"], 150) << "the cap is min(max_steps, 20 per target cell)";
  EXPECT_EQ(j["physics"]["sensing_shape"], "square");
  EXPECT_GT(j["real_time_factor"].get<double>(), 0.0);
  for (const char* f : {"qtable.bin", "learning-curve.png", "coverage.png", "summary.md"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_NE(slurp(out / "summary.md").find("physics world"), std::string::npos);
}

TEST(PhysicsCli, DefaultRunDirectoryNamesTheWorld) {
  const TestDir dir;
  const Result r = run(dir, "train " + quote(kPaper) + kShort + " --episodes 1 --seed 4", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "runs/paper-12x12-physics-N2-d2-s4/episodes.csv"));
}

TEST(PhysicsCli, SameSeedSameFiles) {
  const TestDir dir;
  ASSERT_EQ(train_physics(dir, dir / "a", "--episodes 3 --seed 7").status, 0);
  ASSERT_EQ(train_physics(dir, dir / "b", "--episodes 3 --seed 7").status, 0);
  ASSERT_EQ(train_physics(dir, dir / "c", "--episodes 3 --seed 8").status, 0);
  EXPECT_EQ(slurp(dir / "a/episodes.csv"), slurp(dir / "b/episodes.csv"));
  EXPECT_TRUE(slurp(dir / "a/qtable.bin") == slurp(dir / "b/qtable.bin"));
  EXPECT_NE(slurp(dir / "a/episodes.csv"), slurp(dir / "c/episodes.csv"));
}

TEST(PhysicsCli, GridPolicyRunsInThePhysicsWorldAndBack) {
  const TestDir dir;
  ASSERT_EQ(run(dir, "train " + quote(kPaper) + " --episodes 200 --seed 2 --quiet --out " +
                         quote(dir / "grid"))
                .status,
            0);
  ASSERT_EQ(train_physics(dir, dir / "phys", "--episodes 2").status, 0);

  // Grid-trained table, evaluated in the physics world.
  Result r = run(dir, "eval " + quote(kPaper) + " --world physics --policy " +
                          quote(dir / "grid/qtable.bin") + " --episodes 2 --max-steps 120 --out " +
                          quote(dir / "g2p"));
  ASSERT_EQ(r.status, 0) << r.err;
  json j = read_json(dir / "g2p/summary.json");
  EXPECT_EQ(j["world"], "physics");
  EXPECT_EQ(j["policy"], "qtable");
  EXPECT_EQ(j["robots"], 3);
  EXPECT_GT(j["coverage_mean"].get<double>(), 0.3) << "a trained table covers most of the field";
  EXPECT_TRUE(j.contains("sim_time_s_mean"));
  const std::vector<std::string> rows = lines(slurp(dir / "g2p/episodes.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_FALSE(fields(rows[1])[7].empty()) << "physics columns filled";
  EXPECT_EQ(rows[1].substr(1), rows[2].substr(1)) << "greedy physics episodes are deterministic";

  // Physics-trained table (two robots), evaluated in the grid world.
  r = run(dir, "eval " + quote(kPaper) + " --robots 2 --policy " + quote(dir / "phys/qtable.bin") +
                   " --episodes 1 --max-steps 100 --out " + quote(dir / "p2g"));
  ASSERT_EQ(r.status, 0) << r.err;
  j = read_json(dir / "p2g/summary.json");
  EXPECT_EQ(j["world"], "grid");
  EXPECT_FALSE(j.contains("sim_time_s_mean"));
}

TEST(PhysicsCli, VideoFramesFollowSimulatedTime) {
  const TestDir dir;
  const Result r =
      run(dir, "eval " + quote(kPaper) +
                   " --world physics --robots 2 --policy random --episodes 1 --max-steps 4 "
                   "--fps 10 --speed 1 --size 96x96 --video " +
                   quote(dir / "v.mp4") + " --frames " + quote(dir / "f") + " --out " +
                   quote(dir / "e"));
  ASSERT_EQ(r.status, 0) << r.err;
  const double sim = std::stod(fields(lines(slurp(dir / "e/episodes.csv"))[1])[7]);
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(dir / "f")) pngs += e.path().extension() == ".png";
  // One frame per 0.1 simulated seconds, plus the first and the last state (and at most one
  // frame lost to rounding per joint step, whose last physics step is drawn as the step's end).
  EXPECT_GE(pngs, static_cast<int>(sim * 10.0) - 4);
  EXPECT_LE(pngs, static_cast<int>(sim * 10.0) + 6);
  EXPECT_GT(pngs, 5) << "more than one frame per joint step: the motion is shown";
  EXPECT_EQ(testing::ffprobe_summary(dir / "v.mp4"), "h264,96,96,yuv420p," + std::to_string(pngs));
  EXPECT_NE(r.out.find(std::to_string(pngs) + " frames"), std::string::npos) << r.out;
}

TEST(PhysicsCli, ReplayOfAFreeWalkMatchesTheGridTrace) {
  // One robot walking through free cells and once into a wall: both worlds give the same cells,
  // rewards and done flags (the wall move fails and the robot stays, as in the grid world).
  const TestDir dir;
  spit(dir / "acts.csv",
       "step,robot,action\n1,1,left\n2,1,left\n3,1,up\n4,1,right\n5,1,down\n6,1,down\n");
  const std::string base =
      "replay " + quote(kPaper) + " --robots 1 --actions " + quote(dir / "acts.csv");
  ASSERT_EQ(run(dir, base + " --out " + quote(dir / "grid.csv")).status, 0);
  const Result r = run(dir, base + " --world physics --out " + quote(dir / "phys.csv"));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string grid = slurp(dir / "grid.csv");
  EXPECT_EQ(slurp(dir / "phys.csv"), grid);
  // Robot 1 starts at (5,6); the second left reaches (3,6); up from there is (3,5).
  EXPECT_NE(grid.find("2,1,left,3,6,10,0"), std::string::npos) << grid;
}

TEST(PhysicsCli, ValidateAndRenderInThePhysicsWorld) {
  const TestDir dir;
  const Result v = run(dir, "validate " + quote(kPaper) + " --world physics");
  ASSERT_EQ(v.status, 0) << v.err;
  EXPECT_NE(v.out.find("robot radius 0.3 m"), std::string::npos) << v.out;
  EXPECT_NE(v.out.find("world        physics"), std::string::npos) << v.out;
  const Result p = run(dir, "render " + quote(kPaper) + " --world physics --out " +
                                quote(dir / "field.png") + " --size 120x120");
  ASSERT_EQ(p.status, 0) << p.err;
  EXPECT_GT(fs::file_size(dir / "field.png"), 100u);
}

TEST(PhysicsCli, BadInputExitsTwoWithOneLine) {
  const TestDir dir;
  expect_bad_input(
      run(dir, "eval " + quote(kPaper) + " --world physics --policy random --speed -2 --frames " +
                   quote(dir / "f")),
      {"--speed", "-2"});
  // A robot wider than a cell cannot run in the physics world.
  expect_bad_input(run(dir, "train " + quote(kPaper) + " --world physics --set robots.radius=0.7"),
                   {"robots.radius"});
}

}  // namespace
}  // namespace fieldcov::app
