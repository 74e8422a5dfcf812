// `fieldcov sweep` of scenarios with study metrics (issue 15): results.csv's study and turning
// columns hold what `fieldcov eval` of the same configuration writes to summary.json (the
// frontier is deterministic, so one evaluation episode of each is the same episode).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/cli.h"

namespace fieldcov::app {
namespace {

namespace t = testing;

// results.csv's rows as maps from column name to field.
std::vector<std::map<std::string, std::string>> rows_of(const std::string& csv) {
  const std::vector<std::string> ls = t::lines(csv);
  const std::vector<std::string> names = t::fields(ls.at(0));
  std::vector<std::map<std::string, std::string>> out;
  for (std::size_t i = 1; i < ls.size(); ++i) {
    const std::vector<std::string> f = t::fields(ls[i]);
    std::map<std::string, std::string>& row = out.emplace_back();
    for (std::size_t k = 0; k < names.size() && k < f.size(); ++k) row[names[k]] = f[k];
  }
  return out;
}

double number(const std::map<std::string, std::string>& row, const std::string& key) {
  return std::stod(row.at(key));
}

TEST(SweepMetricsCli, StudyColumnsEqualEvalSummaries) {
  const t::TestDir dir;
  const std::string sets =
      "\"failures.robots\" = [2]\n\"failures.at\" = [10]\n"
      "\"communication.range\" = 4.0\n\"metrics.detail\" = true\n";
  t::spit(dir / "s.toml",
          "scenario = \"" + t::kPaper +
              "\"\nseeds = 1\n[vary]\nworld = [\"grid\", \"physics\"]\n"
              "policy = [\"frontier\"]\n[set]\n\"robots.drive\" = \"differential\"\n" +
              sets);
  t::Result r =
      t::run(dir, "sweep " + t::quote(dir / "s.toml") + " --quiet --out " + t::quote(dir / "out"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = rows_of(t::slurp(dir / "out/results.csv"));
  ASSERT_EQ(rows.size(), 2u);
  const std::string set_args =
      " --set failures.robots=[2] --set failures.at=[10] --set communication.range=4"
      " --set metrics.detail=true --set robots.drive=differential";
  const char* worlds[] = {"grid", "physics"};
  for (int w = 0; w < 2; ++w) {
    SCOPED_TRACE(worlds[w]);
    const std::string out = std::string("eval-") + worlds[w];
    r = t::run(dir, std::string("eval ") + t::quote(t::kPaper) +
                        " --policy frontier --episodes 1 --world " + worlds[w] + set_args +
                        " --quiet --out " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto summary = t::read_json(dir / out / "summary.json");
    const auto& study = summary.at("study");
    const auto& row = rows[static_cast<std::size_t>(w)];
    EXPECT_EQ(number(row, "steps"), summary.at("steps_mean").get<double>());
    EXPECT_EQ(number(row, "redundant_cells"), study.at("redundant_cells_mean").get<double>());
    EXPECT_EQ(number(row, "path_length"), study.at("path_length_mean").get<double>());
    EXPECT_EQ(number(row, "idle_steps"), study.at("idle_steps_mean").get<double>());
    EXPECT_EQ(number(row, "messages"), study.at("messages_mean").get<double>());
    EXPECT_EQ(number(row, "bytes"), study.at("bytes_mean").get<double>());
    EXPECT_EQ(number(row, "failed_robots"), study.at("failed_robots_mean").get<double>());
    EXPECT_EQ(number(row, "lost_cells"), study.at("lost_cells_mean").get<double>());
    EXPECT_EQ(number(row, "failed_blocked"), study.at("move_failures").at("blocked").get<double>());
    EXPECT_EQ(number(row, "failed_stalled"), study.at("move_failures").at("stalled").get<double>());
    EXPECT_EQ(number(row, "failed_robots"), 1.0);  // robot 2 failed
    EXPECT_GT(number(row, "messages"), 0.0);
    if (w == 1) {
      EXPECT_EQ(number(row, "turn_time_s"), summary.at("turn_time_s_mean").get<double>());
      EXPECT_EQ(number(row, "turn_energy_j"), summary.at("turn_energy_j_mean").get<double>());
      EXPECT_GT(number(row, "turn_time_s"), 0.0);
    } else {
      EXPECT_EQ(row.at("turn_time_s"), "");  // the grid world has no turning
      EXPECT_FALSE(summary.contains("turn_time_s_mean"));
    }
  }
}

}  // namespace
}  // namespace fieldcov::app
