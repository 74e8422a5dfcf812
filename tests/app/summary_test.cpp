// The summary.json schemas (app/summary.h): key order and value types as summary.json has always
// had them, nulls for what did not happen, eval's aggregate worked out by hand, the report lines
// built from a summary, and the figures' fast PNG encoding read back.
#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/report.h"
#include "app/summary.h"
#include "core/scenario.h"
#include "render/image.h"

namespace fieldcov::app {
namespace {

using nlohmann::ordered_json;

// train's keys, in the order the code before app/summary.h wrote them (app/commands.cpp).
const std::vector<std::string> kTrainGridKeys = {"scenario",
                                                 "scenario_file",
                                                 "world",
                                                 "robots",
                                                 "delta",
                                                 "actions",
                                                 "episodes",
                                                 "seed",
                                                 "layout_seed",
                                                 "layouts",
                                                 "final_greedy_layout_seed",
                                                 "free_cells",
                                                 "bound_counting",
                                                 "bound_parity",
                                                 "steps_max",
                                                 "steps_min",
                                                 "steps_avg_after_500",
                                                 "final_greedy_steps",
                                                 "final_greedy_coverage",
                                                 "moves",
                                                 "train_seconds",
                                                 "moves_per_second",
                                                 "q_states",
                                                 "greedy_max_steps",
                                                 "learner",
                                                 "version"};
const std::vector<std::string> kTrainPhysicsKeys = {"sim_time_s",
                                                    "collisions",
                                                    "energy_j",
                                                    "failed_primitives",
                                                    "real_time_factor",
                                                    "joint_steps_per_second",
                                                    "final_greedy_sim_time_s",
                                                    "final_greedy_collisions",
                                                    "final_greedy_energy_j",
                                                    "final_greedy_failed_primitives",
                                                    "physics"};
const std::vector<std::string> kPhysicsSettingsKeys = {
    "dt",        "velocity_iterations", "position_iterations", "robot_radius", "max_speed",
    "max_accel", "sensing_shape",       "occlusion",           "memory"};
const std::vector<std::string> kLearnerKeys = {"name",    "state", "alpha",    "gamma",
                                               "epsilon", "decay", "max_steps"};
const std::vector<std::string> kEvalGridKeys = {"policy",
                                                "policy_file",
                                                "epsilon",
                                                "scenario",
                                                "world",
                                                "robots",
                                                "delta",
                                                "episodes",
                                                "seed",
                                                "max_steps",
                                                "free_cells",
                                                "steps_mean",
                                                "steps_std",
                                                "steps_min",
                                                "steps_max",
                                                "ratio_parity",
                                                "completed_fraction",
                                                "coverage_mean",
                                                "bound_counting",
                                                "bound_parity",
                                                "version"};

std::vector<std::string> keys(const ordered_json& j) {
  std::vector<std::string> out;
  for (const auto& [k, v] : j.items()) out.push_back(k);
  return out;
}

core::Scenario paper() {
  return core::load_scenario(std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/paper-12x12.toml");
}

env::EpisodeStats episode(int k, std::int64_t steps, bool completed, int covered = 10) {
  env::EpisodeStats e;
  e.episode = k;
  e.steps = steps;
  e.completed = completed;
  e.covered = completed ? 10 : covered;
  e.target = 10;
  return e;
}

WorldFacts facts(bool physics) { return {3, 2, 4, 10, discretizer::LowerBounds{28, 29}, physics}; }

TrainOutcome outcome(const std::vector<env::EpisodeStats>& eps, bool greedy_done) {
  TrainOutcome run;
  run.learner_name = "paper";
  run.state_design = "observation";
  run.spec.episodes = static_cast<int>(eps.size());
  run.episodes = eps;
  run.greedy = episode(0, 40, greedy_done, 7);
  run.moves = 3000;
  run.train_seconds = 0.5;
  run.q_states = 123;
  run.greedy_max_steps = 500;
  return run;
}

TEST(TrainSummary, GridKeysInTodaysOrder) {
  const std::vector<env::EpisodeStats> eps = {episode(1, 50, true), episode(2, 30, true)};
  const ordered_json j =
      make_train_summary(paper(), "paper.toml", "grid", facts(false), outcome(eps, true));
  EXPECT_EQ(keys(j), kTrainGridKeys);
  EXPECT_EQ(keys(j["learner"]), kLearnerKeys);
  EXPECT_EQ(j["final_greedy_steps"], 40);
  EXPECT_EQ(j["steps_max"], 50);
  EXPECT_EQ(j["steps_min"], 30);
  EXPECT_DOUBLE_EQ(j["moves_per_second"].get<double>(), 6000.0);
  // Integers stay integers in the text ("3", not "3.0"); doubles stay doubles.
  const std::string text = summary_json_text(
      make_train_summary(paper(), "paper.toml", "grid", facts(false), outcome(eps, true)));
  EXPECT_NE(text.find("\"robots\": 3,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"final_greedy_coverage\": 1.0,"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
}

TEST(TrainSummary, PhysicsKeysInTodaysOrder) {
  std::vector<env::EpisodeStats> eps = {episode(1, 50, true)};
  eps[0].sim_time_s = 12.5;
  eps[0].collisions = 4;
  const ordered_json j =
      make_train_summary(paper(), "paper.toml", "physics", facts(true), outcome(eps, false));
  std::vector<std::string> want(kTrainGridKeys.begin(), kTrainGridKeys.end() - 2);
  want.insert(want.end(), kTrainPhysicsKeys.begin(), kTrainPhysicsKeys.end());
  want.insert(want.end(), {"learner", "version"});
  EXPECT_EQ(keys(j), want);
  EXPECT_EQ(keys(j["physics"]), kPhysicsSettingsKeys);
  EXPECT_TRUE(j["final_greedy_steps"].is_null());
  EXPECT_DOUBLE_EQ(j["final_greedy_coverage"].get<double>(), 0.7);
  EXPECT_EQ(j["collisions"], 4);
  EXPECT_DOUBLE_EQ(j["real_time_factor"].get<double>(), 25.0);
  EXPECT_DOUBLE_EQ(j["joint_steps_per_second"].get<double>(), 2000.0);
  EXPECT_EQ(j["physics"]["sensing_shape"], "square");
}

EvalRun eval_run(const std::vector<env::EpisodeStats>& eps, std::vector<std::int64_t> parity) {
  EvalRun run;
  run.policy = "frontier";
  run.builtin = true;
  run.max_steps = 1000;
  run.episodes = eps;
  run.parity = std::move(parity);
  return run;
}

TEST(EvalSummary, GridKeysInTodaysOrder) {
  const std::vector<env::EpisodeStats> eps = {episode(1, 30, true)};
  const ordered_json j = make_eval_summary(paper(), "grid", facts(false), eval_run(eps, {29}));
  EXPECT_EQ(keys(j), kEvalGridKeys);
  EXPECT_TRUE(j["policy_file"].is_null());
  EXPECT_EQ(j["steps_min"], 30);
}

TEST(EvalSummary, PhysicsOnLayoutsKeysInTodaysOrder) {
  std::vector<env::EpisodeStats> eps = {episode(1, 30, false, 5), episode(2, 40, false, 6)};
  eps[0].energy_j = 3.0;
  eps[1].energy_j = 5.0;
  eps[1].failed_primitives = 7;
  EvalRun run = eval_run(eps, {29, 29});
  run.builtin = false;
  run.policy = "runs/x/qtable.bin";
  run.layouts = 2;
  run.layout_seed = 100;
  const ordered_json j = make_eval_summary(paper(), "physics", facts(true), run);
  std::vector<std::string> want(kEvalGridKeys.begin(), kEvalGridKeys.end() - 1);
  want.insert(want.end(), {"layouts", "layout_seed", "sim_time_s_mean", "collisions_mean",
                           "energy_j_mean", "failed_primitives", "version"});
  EXPECT_EQ(keys(j), want);
  EXPECT_EQ(j["policy"], "qtable");
  EXPECT_EQ(j["policy_file"], "runs/x/qtable.bin");
  // No episode completed: the steps figures are null.
  for (const char* k : {"steps_mean", "steps_std", "steps_min", "steps_max", "ratio_parity"})
    EXPECT_TRUE(j[k].is_null()) << k;
  EXPECT_DOUBLE_EQ(j["energy_j_mean"].get<double>(), 4.0);
  EXPECT_EQ(j["failed_primitives"], 7);
  EXPECT_EQ(j["layout_seed"], 100);
}

// A generated floor plan names its kind ("layout_kind", after the layout keys); the paper's
// scattered obstacles and fixed fields write no such key (the key lists above).
TEST(Summaries, GeneratedFloorPlansNameTheirKind) {
  const core::Scenario rooms = core::load_scenario_string(
      "[field.random]\ncols = 24\nrows = 24\nkind = \"rooms\"\n[robots]\ncount = 2\n", "r.toml");
  const std::vector<env::EpisodeStats> eps = {episode(1, 30, true)};
  const ordered_json train =
      make_train_summary(rooms, "r.toml", "grid", facts(false), outcome(eps, true));
  EXPECT_EQ(train["layout_kind"], "rooms");
  std::vector<std::string> want = kTrainGridKeys;
  want.insert(want.begin() + 11, "layout_kind");  // after final_greedy_layout_seed
  EXPECT_EQ(keys(train), want);
  const ordered_json eval = make_eval_summary(rooms, "grid", facts(false), eval_run(eps, {29}));
  EXPECT_EQ(eval["layout_kind"], "rooms");
  const core::Scenario scatter = core::load_scenario_string(
      "[field.random]\ncols = 12\nrows = 12\nobstacles = 5\n", "s.toml");
  EXPECT_FALSE(generated_layout_kind(scatter).has_value());
  EXPECT_FALSE(generated_layout_kind(paper()).has_value());
}

TEST(EvalAggregate, WorkedByHand) {
  // Completed: 20 and 40 steps on layouts with parity bounds 10 and 20; one not completed.
  const std::vector<env::EpisodeStats> eps = {episode(1, 20, true), episode(2, 99, false, 5),
                                              episode(3, 40, true)};
  const std::vector<std::int64_t> parity = {10, 30, 20};
  const EvalAggregate a = eval_aggregate(eps, parity);
  EXPECT_EQ(a.episodes, 3);
  EXPECT_EQ(a.completed, 2);
  EXPECT_DOUBLE_EQ(*a.steps_mean, 30.0);
  EXPECT_DOUBLE_EQ(*a.steps_std, 10.0);
  EXPECT_EQ(*a.steps_min, 20);
  EXPECT_EQ(*a.steps_max, 40);
  EXPECT_DOUBLE_EQ(*a.ratio_parity, 2.0);  // (20/10 + 40/20) / 2
  EXPECT_DOUBLE_EQ(a.completed_fraction, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(a.coverage_mean, (1.0 + 0.5 + 1.0) / 3.0);
}

TEST(EvalAggregate, NoneCompleted) {
  const std::vector<env::EpisodeStats> eps = {episode(1, 20, false, 2)};
  const std::vector<std::int64_t> parity = {10};
  const EvalAggregate a = eval_aggregate(eps, parity);
  EXPECT_EQ(a.completed, 0);
  EXPECT_FALSE(a.steps_mean || a.steps_std || a.steps_min || a.steps_max || a.ratio_parity);
  EXPECT_DOUBLE_EQ(a.coverage_mean, 0.2);
}

TEST(Report, TrainAndEvalLines) {
  const std::vector<env::EpisodeStats> eps = {episode(1, 50, true), episode(2, 30, true)};
  const TrainSummary t =
      make_train_summary(paper(), "paper.toml", "grid", facts(false), outcome(eps, true));
  const std::string train = train_report(t, paper(), "runs/x");
  EXPECT_EQ(train.substr(0, train.find('\n')),
            "paper-12x12  grid  N=3 delta=2 seed=1  episodes 2: max 50  min 30  avg 40.0  greedy "
            "40  (bounds 28 counting, 29 parity)");
  EXPECT_NE(train.find("paper (Table I, grid):  max 1172"), std::string::npos) << train;
  EXPECT_NE(train.find("0.01 M robot-moves/s, 123 Q-table states; results in runs/x/\n"),
            std::string::npos)
      << train;
  EXPECT_EQ(train_figures_line("runs/x", false),
            "figures: none (--no-figures); runs/x/summary.md\n");

  const std::vector<env::EpisodeStats> ev = {episode(1, 30, true)};
  const EvalSummary e = make_eval_summary(paper(), "grid", facts(false), eval_run(ev, {29}));
  EXPECT_EQ(eval_report(e, ""),
            "frontier on paper-12x12 (grid)  N=3 delta=2: 1/1 episodes completed, steps mean 30.0 "
            "(min 30, max 30), 1.03x the parity bound 29, mean coverage 100.0%\n");
}

TEST(FastPng, ReadsBackToTheSamePixels) {
  render::Image img;
  img.width = 37;
  img.height = 19;
  for (int i = 0; i < img.width * img.height; ++i) {
    img.rgba.push_back(static_cast<std::uint8_t>(i * 7));
    img.rgba.push_back(static_cast<std::uint8_t>(i / 3));
    img.rgba.push_back(static_cast<std::uint8_t>(255 - i));
    img.rgba.push_back(static_cast<std::uint8_t>(i % 2 ? 255 : 128));
  }
  const std::string png = render::encode_png(img, render::PngCompression::Fast);
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()),
                                            static_cast<int>(png.size()), &w, &h, &n, 4);
  ASSERT_NE(px, nullptr) << stbi_failure_reason();
  EXPECT_EQ(w, img.width);
  EXPECT_EQ(h, img.height);
  EXPECT_EQ(std::vector<std::uint8_t>(px, px + img.rgba.size()), img.rgba);
  stbi_image_free(px);
}

}  // namespace
}  // namespace fieldcov::app
