// The study metrics' columns of a sweep (issue 15): results.csv gets the [metrics] detail
// columns and the turning columns only when a trial records them (a sweep without keeps its
// header byte for byte), each the mean over the trial's evaluation episodes; table.md gets a
// table of them (mean ± sd over the trials); trial files round-trip them; and only trials that
// record them get a new description key (every other trial keeps its hash).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

#include "core/scenario.h"
#include "study/sweep_file.h"
#include "study/table.h"
#include "study/trial.h"

namespace fieldcov::study {
namespace {

const char* const kOldHeader =
    "trial,config,world,policy,seed,free_cells,bound_counting,bound_parity,steps,completed,"
    "coverage,train_steps_max,train_steps_min,train_steps_avg_after_500,q_states,sim_time_s";

// The old header followed by `tail` (appended, not concatenated: GCC 12's -Wrestrict misreads
// a literal joined to a string).
std::string old_header_and(const char* tail) {
  std::string out = kOldHeader;
  out += tail;
  return out;
}

std::string header(const std::string& csv) { return csv.substr(0, csv.find('\n')); }
std::string row(const std::string& csv, int k) {
  std::size_t at = 0;
  for (int i = 0; i <= k; ++i) at = csv.find('\n', at) + 1;
  return csv.substr(at, csv.find('\n', at) - at);
}

EpisodeDetail detail(std::int64_t redundant, double path, int failed) {
  EpisodeDetail d;
  d.redundant_cells = redundant;
  d.path_length = path;
  d.idle_steps = 3;
  d.move_failures.blocked = 2;
  d.messages = 10;
  d.bytes = 400;
  d.failed_robots = failed;
  d.lost_cells = 1;
  return d;
}

std::vector<TrialRecord> records(bool with_detail, bool turning) {
  std::vector<TrialRecord> out;
  for (int i = 0; i < 2; ++i) {
    TrialRecord t;
    t.index = i;
    t.seed = static_cast<std::uint64_t>(i + 1);
    t.result.free_cells = 85;
    t.result.bound_parity = 10;
    t.result.physics = turning;
    t.result.detail = with_detail;
    t.result.turning = turning;
    for (int e = 0; e < 2; ++e) {
      EvalEpisode ep{20 + e, true, 85, 85, turning ? 4.0 : 0.0};
      if (with_detail) ep.detail = detail(4 + 2 * e + i, 30.5 + e, e);
      if (turning) {
        ep.turn_time_s = 1.0 + e;
        ep.turn_energy_j = 0.25;
      }
      t.result.episodes.push_back(ep);
    }
    out.push_back(t);
  }
  return out;
}

SweepSpec spec_of() {
  SweepSpec spec;
  // Moved in, not assigned from literals: GCC 12's -Wrestrict misreads the inlined assignment.
  std::string name = "metrics", scenario = "paper.toml";
  spec.name = std::move(name);
  spec.scenario_written = std::move(scenario);
  spec.seeds = {1, 2};
  return spec;
}

TEST(SweepMetrics, WithoutStudyMetricsTheHeaderIsUnchanged) {
  const std::vector<Configuration> configs(1);
  const std::string csv = results_csv(spec_of(), configs, records(false, false));
  EXPECT_EQ(header(csv), kOldHeader);
  EXPECT_EQ(table_markdown(spec_of(), configs, records(false, false)).find("Study metrics"),
            std::string::npos);
}

TEST(SweepMetrics, DetailColumnsHoldTheMeanOverEvaluationEpisodes) {
  const std::vector<Configuration> configs(1);
  const std::string csv = results_csv(spec_of(), configs, records(true, false));
  EXPECT_EQ(header(csv),
            old_header_and(",redundant_cells,path_length,idle_steps,failed_blocked,failed_robot,"
                           "failed_corner,failed_stalled,failed_timed_out,messages,bytes,"
                           "failed_robots,lost_cells"));
  // Trial 1: redundant (5 + 7) / 2 = 6, path (30.5 + 31.5) / 2 = 31, failed robots 0.5.
  const std::string r1 = row(csv, 1);
  EXPECT_NE(r1.find(",6,31,3,2,0,0,0,0,10,400,0.5,1"), std::string::npos) << r1;
  const std::string md = table_markdown(spec_of(), configs, records(true, false));
  // Over the two trials: redundant 5 and 6 -> 5.5 ± 0.5.
  EXPECT_NE(md.find("| 0 | 5.5 ± 0.5 | 31.0 ± 0.0 |"), std::string::npos) << md;
}

TEST(SweepMetrics, TurningColumnsFollowTheStudyColumns) {
  const std::vector<Configuration> configs(1);
  const std::string csv = results_csv(spec_of(), configs, records(true, true));
  EXPECT_EQ(header(csv).substr(header(csv).size() - 25), "turn_time_s,turn_energy_j");
  EXPECT_EQ(row(csv, 0).substr(row(csv, 0).size() - 9), ",1.5,0.25");
  // Turning alone: its two columns right after sim_time_s.
  const std::string alone = results_csv(spec_of(), configs, records(false, true));
  EXPECT_EQ(header(alone), old_header_and(",turn_time_s,turn_energy_j"));
}

TEST(SweepMetrics, TrialFilesRoundTripTheMetrics) {
  TrialSpec t;
  t.description = {{"format", kTrialFormat}, {"seed", 1}};
  t.hash = digest(t.description.dump());
  const TrialResult r = records(true, true)[1].result;
  const auto back = read_trial_json(nlohmann::json::parse(trial_json(t, r).dump(2)), t);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->episodes, r.episodes);
  EXPECT_TRUE(back->detail);
  EXPECT_TRUE(back->turning);
  // A trial without them stores none, and reads back without them.
  const TrialResult plain = records(false, false)[0].result;
  const nlohmann::ordered_json j = trial_json(t, plain);
  EXPECT_FALSE(j["result"]["episodes"][0].contains("detail"));
  EXPECT_FALSE(j["result"]["episodes"][0].contains("turn_time_s"));
  const auto plain_back = read_trial_json(nlohmann::json::parse(j.dump()), t);
  ASSERT_TRUE(plain_back.has_value());
  EXPECT_FALSE(plain_back->detail);
  EXPECT_FALSE(plain_back->turning);
}

TEST(SweepMetrics, OnlyTrialsRecordingMetricsGetANewDescriptionKey) {
  SweepSpec spec = spec_of();
  Configuration c;
  c.policy = PolicyKind::Frontier;
  core::Scenario s =
      core::load_scenario(std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/paper-12x12.toml");
  EXPECT_FALSE(trial_description(spec, c, 1, "d", s).contains("records"));
  s.metrics.detail = true;
  const auto detail_on = trial_description(spec, c, 1, "d", s);
  ASSERT_TRUE(detail_on.contains("records"));
  EXPECT_EQ(detail_on["records"]["detail"], true);
  EXPECT_EQ(detail_on["records"]["turning"], false);
  s.metrics.detail = false;
  s.robots.drive = core::Drive::Differential;
  EXPECT_FALSE(trial_description(spec, c, 1, "d", s).contains("records"));  // grid world
  c.world = WorldKind::Physics;
  EXPECT_EQ(trial_description(spec, c, 1, "d", s)["records"]["turning"], true);
}

}  // namespace
}  // namespace fieldcov::study
