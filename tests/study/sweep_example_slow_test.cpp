// The documented example sweep, study/examples/robots-delta.toml, run in full (label "slow"):
// 6 configurations of robots and radius x 4 policies x 5 seeds = 120 trials, and what its table
// shows: the baselines complete every trial, the planner never takes more steps than the
// frontier and no policy beats the parity bound.
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "study/sweep.h"
#include "support/cli.h"

namespace fieldcov::study {
namespace {

using testing::fields;
using testing::lines;
using testing::slurp;

// results.csv's rows as maps from column name to text.
std::vector<std::map<std::string, std::string>> rows_of(const std::string& csv) {
  const std::vector<std::string> text = lines(csv);
  std::vector<std::map<std::string, std::string>> rows;
  if (text.empty()) return rows;
  const std::vector<std::string> header = fields(text[0]);
  for (std::size_t i = 1; i < text.size(); ++i) {
    const std::vector<std::string> f = fields(text[i]);
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < header.size() && k < f.size(); ++k) row[header[k]] = f[k];
    rows.push_back(row);
  }
  return rows;
}

TEST(SweepExample, RobotsDeltaRunsInFullAndItsTableHolds) {
  const testing::TestDir dir;
  SweepOptions o;
  o.path = std::string(FIELDCOV_SOURCE_DIR) + "/study/examples/robots-delta.toml";
  o.out = (dir / "out").string();
  o.jobs = 2;
  o.quiet = true;
  const SweepReport r = sweep(o);
  ASSERT_TRUE(r.complete);
  EXPECT_EQ(r.trials, 120);
  EXPECT_EQ(r.computed, 120);

  const auto rows = rows_of(slurp(dir / "out" / "results.csv"));
  ASSERT_EQ(rows.size(), 120u);
  // Steps of the deterministic baselines per (robots, radius).
  std::map<std::string, double> frontier, planner;
  for (const auto& row : rows) {
    const std::string config = row.at("robots.count") + "," + row.at("sensing.radius");
    const std::string& policy = row.at("policy");
    if (row.at("completed") == "1") {
      EXPECT_GE(std::stod(row.at("steps")), std::stod(row.at("bound_parity"))) << config;
    }
    if (policy == "frontier" || policy == "planner") {
      EXPECT_EQ(row.at("completed"), "1") << policy << " " << config;
      (policy == "frontier" ? frontier : planner)[config] = std::stod(row.at("steps"));
    }
  }
  ASSERT_EQ(frontier.size(), 6u);
  for (const auto& [config, steps] : frontier) EXPECT_LE(planner.at(config), steps) << config;
}

}  // namespace
}  // namespace fieldcov::study
