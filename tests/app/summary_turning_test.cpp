// Turning figures in the summaries (app/summary.h, app/run_files.h): with a differential robot in
// the team, train's summary.json has turn_time_s and turn_energy_j after failed_primitives and
// their final_greedy_ keys, eval's turn_*_mean, and episodes.csv two more columns; a holonomic
// team's files have none of them.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/run_files.h"
#include "app/summary.h"
#include "core/scenario.h"

namespace fieldcov::app {
namespace {

using nlohmann::ordered_json;

core::Scenario paper(const std::vector<core::Override>& overrides = {}) {
  return core::load_scenario(std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/paper-12x12.toml",
                             overrides);
}

std::vector<env::EpisodeStats> episodes() {
  std::vector<env::EpisodeStats> out(2);
  for (int k = 0; k < 2; ++k) {
    env::EpisodeStats& e = out[static_cast<std::size_t>(k)];
    e.episode = k + 1;
    e.steps = 30;
    e.completed = true;
    e.covered = e.target = 10;
    e.physics = true;
    e.sim_time_s = 50.0;
    e.energy_j = 12.0;
    e.turn_time_s = 2.0 + k;
    e.turn_energy_j = 0.5;
  }
  return out;
}

ordered_json train_json(const core::Scenario& s, const std::vector<env::EpisodeStats>& eps) {
  TrainOutcome run;
  run.learner_name = "paper";
  run.state_design = "observation";
  run.spec.episodes = static_cast<int>(eps.size());
  run.episodes = eps;
  run.greedy = eps.back();
  run.train_seconds = 1.0;
  const WorldFacts facts{3, 2, 4, 10, discretizer::LowerBounds{28, 29}, true};
  return make_train_summary(s, "paper.toml", "physics", facts, run);
}

ordered_json eval_json(const core::Scenario& s, const std::vector<env::EpisodeStats>& eps) {
  EvalRun run;
  run.policy = "frontier";
  run.builtin = true;
  run.episodes = eps;
  run.parity = {29, 29};
  const WorldFacts facts{3, 2, 4, 10, discretizer::LowerBounds{28, 29}, true};
  return make_eval_summary(s, "physics", facts, run);
}

// The key after `key` in `j`'s order ("" at the end).
std::string key_after(const ordered_json& j, const std::string& key) {
  bool next = false;
  for (const auto& [k, v] : j.items()) {
    if (next) return k;
    next = k == key;
  }
  return "";
}

TEST(SummaryTurning, ADifferentialTeamGetsTheTurningKeys) {
  const core::Scenario s = paper({{"robots.drive", "differential", ""}});
  ASSERT_TRUE(reports_turning(s));
  const ordered_json t = train_json(s, episodes());
  EXPECT_EQ(t.at("turn_time_s").get<double>(), 5.0);  // 2 + 3 over the training episodes
  EXPECT_EQ(t.at("turn_energy_j").get<double>(), 1.0);
  EXPECT_EQ(t.at("final_greedy_turn_time_s").get<double>(), 3.0);
  EXPECT_EQ(t.at("final_greedy_turn_energy_j").get<double>(), 0.5);
  EXPECT_EQ(key_after(t, "failed_primitives"), "turn_time_s");
  EXPECT_EQ(key_after(t, "final_greedy_failed_primitives"), "final_greedy_turn_time_s");
  const ordered_json e = eval_json(s, episodes());
  EXPECT_EQ(e.at("turn_time_s_mean").get<double>(), 2.5);
  EXPECT_EQ(e.at("turn_energy_j_mean").get<double>(), 0.5);
  const std::string csv = episodes_csv(episodes(), true);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "episode,steps,reward,epsilon,covered,free,q_states,sim_time_s,collisions,energy_j,"
            "turn_time_s,turn_energy_j");
  EXPECT_NE(csv.find(",12,3,0.5\n"), std::string::npos) << csv;
}

TEST(SummaryTurning, AMixedFleetWithOneDifferentialGroupCounts) {
  EXPECT_TRUE(reports_turning(
      paper({{"robots.group", "[{count=2},{count=1,drive=\"differential\"}]", ""}})));
  EXPECT_FALSE(reports_turning(paper({{"robots.group", "[{count=2},{count=1,radius=0.2}]", ""}})));
}

TEST(SummaryTurning, AHolonomicTeamHasNoTurningKeys) {
  const core::Scenario s = paper();
  ASSERT_FALSE(reports_turning(s));
  const ordered_json t = train_json(s, episodes());
  for (const char* k :
       {"turn_time_s", "turn_energy_j", "final_greedy_turn_time_s", "final_greedy_turn_energy_j"}) {
    EXPECT_FALSE(t.contains(k)) << k;
  }
  EXPECT_FALSE(eval_json(s, episodes()).contains("turn_time_s_mean"));
  const std::string csv = episodes_csv(episodes(), false);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "episode,steps,reward,epsilon,covered,free,q_states,sim_time_s,collisions,energy_j");
}

}  // namespace
}  // namespace fieldcov::app
