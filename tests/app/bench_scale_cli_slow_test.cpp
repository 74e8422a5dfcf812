// `fieldcov bench --scale --quick --out DIR` (docs/cli.md): the whole default grid, one
// scale.csv row per algorithm x side x robots, the same rows printed, exponents for every
// algorithm, and the figures. Slow: it measures every point (well under a minute).
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "support/cli.h"

namespace fieldcov::testing {
namespace {

TEST(BenchScaleCli, QuickRunWritesTheWholeGrid) {
  TestDir dir;
  const Result r = run(dir, "bench --scale --quick --out out");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> csv = lines(slurp(dir / "out" / "scale.csv"));
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv[0],
            "algorithm,world,side,cells,robots,joint_steps,seconds_per_joint_step,"
            "robot_moves_per_s,seconds_per_episode,plan_seconds,peak_rss_bytes,target_cells,"
            "episodes,note");
  const std::vector<std::string> algorithms{"paper",           "tuned",   "tuned-incremental",
                                            "frontier",        "planner", "physics-random",
                                            "physics-frontier"};
  std::set<std::tuple<std::string, int, int>> got;
  for (std::size_t i = 1; i < csv.size(); ++i) {
    const std::vector<std::string> c = fields(csv[i]);
    ASSERT_GE(c.size(), 14u) << csv[i];
    EXPECT_TRUE(got.insert({c[0], std::stoi(c[2]), std::stoi(c[4])}).second) << csv[i];
    EXPECT_EQ(c[1], c[0].rfind("physics", 0) == 0 ? "physics" : "grid") << csv[i];
    // Every printed row is in the table on stdout.
    EXPECT_NE(
        r.out.find("| " + c[0] + " | " + c[1] + " | " + c[2] + " | " + c[3] + " | " + c[4] + " |"),
        std::string::npos)
        << csv[i];
  }
  // The two series of every algorithm, and the targets' points.
  for (const std::string& a : algorithms) {
    for (int side : {12, 32, 64, 128, 256}) EXPECT_TRUE(got.count({a, side, 16})) << a << side;
    for (int robots : {1, 4, 16, 64}) EXPECT_TRUE(got.count({a, 64, robots})) << a << robots;
  }
  for (const auto& p :
       std::vector<std::tuple<std::string, int, int>>{{"tuned", 256, 32},
                                                      {"tuned", 256, 64},
                                                      {"tuned-incremental", 256, 32},
                                                      {"tuned-incremental", 256, 64},
                                                      {"frontier", 256, 32},
                                                      {"planner", 256, 32},
                                                      {"physics-random", 128, 128}})
    EXPECT_TRUE(got.count(p)) << std::get<0>(p);
  EXPECT_EQ(got.size(), 7u * 8u + 7u);
  // Every algorithm with two or more measured points in a series has its exponent. (Under
  // --quick's small budgets a loaded machine can leave the planner's plans unmeasured; the other
  // algorithms' small fields are measured whatever the machine.)
  std::map<std::string, int> measured_at_64;
  for (std::size_t i = 1; i < csv.size(); ++i) {
    const std::vector<std::string> c = fields(csv[i]);
    if (std::stoi(c[2]) == 64 && !c[6].empty()) ++measured_at_64[c[0]];
  }
  const std::string ex = slurp(dir / "out" / "exponents.csv");
  for (const std::string& a : algorithms) {
    if (a == "planner" && measured_at_64[a] < 2) continue;
    EXPECT_GE(measured_at_64[a], 2) << a;
    EXPECT_NE(ex.find("\n" + a + ",", 0), std::string::npos) << a;
  }
  for (const char* f : {"scale.png", "scale.svg", "scale-robots.png", "scale-robots.svg"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
}

}  // namespace
}  // namespace fieldcov::testing
