// Field shapes through the built binary: a MovingAI .map file is a scenario for validate, train
// and eval; a broken one is one line naming the file, line and column; validate reports free
// cells no robot can reach.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.h"

namespace fieldcov::app {
namespace {

namespace fs = std::filesystem;
using testing::expect_bad_input;
using testing::quote;
using testing::Result;
using testing::run;
using testing::slurp;
using testing::spit;
using testing::TestDir;

constexpr const char* kMap =
    "type octile\r\nheight 4\r\nwidth 6\r\nmap\r\n@@@@@@\r\n@..T.@\r\n@.S..@  \r\n@@@@@@\r\n";

TEST(ShapesCli, MovingAiMapIsAScenario) {
  const TestDir dir;
  spit(dir / "tiny.map", kMap);  // CRLF and a trailing blank, both tolerated
  Result r = run(dir, "validate " + quote(dir / "tiny.map") + " --robots 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("grid         6 x 4 cells"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("free cells   7 "), std::string::npos) << "S passable, T blocked: " << r.out;
  r = run(dir, "train " + quote(dir / "tiny.map") + " --robots 2 --episodes 5 --quiet --out " +
                   quote(dir / "t"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = testing::read_json(dir / "t/summary.json");
  EXPECT_EQ(j["scenario"], "tiny");
  EXPECT_EQ(j["free_cells"], 7);
  // The planner in the physics world: 7 free cells, 2 of them covered at the start, and a parity
  // bound of 3 joint steps, which the planner's routes meet in every one of the 10 (alike)
  // episodes, without a failed primitive.
  r = run(dir, "eval " + quote(dir / "tiny.map") +
                   " --robots 2 --policy planner --world physics --out " + quote(dir / "e"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto e = testing::read_json(dir / "e/summary.json");
  EXPECT_EQ(e["world"], "physics");
  EXPECT_EQ(e["free_cells"], 7);
  EXPECT_EQ(e["bound_parity"], 3);
  EXPECT_EQ(e["episodes"], 10);
  EXPECT_EQ(e["completed_fraction"], 1.0);
  EXPECT_EQ(e["steps_mean"], 3.0);
  EXPECT_EQ(e["steps_std"], 0.0);
  EXPECT_EQ(e["ratio_parity"], 1.0);
  EXPECT_EQ(e["failed_primitives"], 0);
  EXPECT_EQ(testing::lines(slurp(dir / "e/episodes.csv")).size(), 11u);
}

TEST(ShapesCli, BrokenMapNamesFileAndLine) {
  const TestDir dir;
  spit(dir / "bad.map", "type octile\nheight 3\nwidth 4\nmap\n@@@@\n@..@@\n@@@@\n");
  expect_bad_input(run(dir, "validate " + quote(dir / "bad.map")), {"bad.map:6"});
  spit(dir / "hdr.map", "type hex\nheight 1\nwidth 1\nmap\n.\n");
  expect_bad_input(run(dir, "train " + quote(dir / "hdr.map")), {"hdr.map:1", "octile"});
}

TEST(ShapesCli, ValidateReportsUnreachableFreeCells) {
  const TestDir dir;
  spit(dir / "pocket.toml",
       "name = \"pocket\"\n[field]\nmap = \"\"\"\n######\n#1.#.#\n#..#.#\n######\n\"\"\"\n");
  const Result r = run(dir, "validate " + quote(dir / "pocket.toml"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("2 unreachable"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[4,1] [4,2]"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace fieldcov::app
