// The built `fieldcov` binary against the contract of docs/cli.md: run directory
// files, determinism, default paths, exit statuses and one-line errors.
#include <sys/wait.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/version.h"
#include "support/cli.h"

namespace fieldcov::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::expect_bad_input;
using testing::kBinary;
using testing::kPaper;
using testing::lines;
using testing::quote;
using testing::read_json;
using testing::Result;
using testing::run;
using testing::slurp;
using testing::spit;
using testing::TestDir;

// Trains on the paper field into `out`; returns the run.
Result train(const fs::path& dir, const fs::path& out, const std::string& extra = "") {
  return run(dir, "train " + quote(kPaper) + " --out " + quote(out) + " --quiet " + extra);
}

constexpr const char* kEpisodesHeader =
    "episode,steps,reward,epsilon,covered,free,q_states,sim_time_s,collisions,energy_j";

// --- train ---

TEST(CliTrain, WritesTheRunDirectory) {
  const TestDir dir;
  const fs::path out = dir / "run";
  const Result r = run(
      dir, "train " + quote(kPaper) + " --episodes 30 --seed 5 --out " + quote(out) + " --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");  // --quiet: no progress bar (and stderr is not a terminal anyway)
  ASSERT_TRUE(fs::exists(out / "qtable.bin"));
  EXPECT_GT(fs::file_size(out / "qtable.bin"), 48u);

  const std::vector<std::string> rows = lines(slurp(out / "episodes.csv"));
  ASSERT_EQ(rows.size(), 31u);
  EXPECT_EQ(rows[0], kEpisodesHeader);
  std::vector<std::int64_t> steps;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    std::vector<std::string> f;
    std::istringstream in(rows[k]);
    for (std::string c; std::getline(in, c, ',');) f.push_back(c);
    while (f.size() < 10) f.emplace_back();  // getline drops the empty physics columns at the end
    ASSERT_EQ(f.size(), 10u) << rows[k];
    EXPECT_EQ(f[0], std::to_string(k));
    steps.push_back(std::stoll(f[1]));
    EXPECT_EQ(f[4], "85") << "a training episode runs to full coverage";
    EXPECT_EQ(f[5], "85");
    EXPECT_EQ(f[7] + f[8] + f[9], "") << "physics-only columns are empty in the grid world";
  }
  EXPECT_NE(rows[1].find(",0.792,"), std::string::npos) << "epsilon decays before episode 1";

  const json j = read_json(out / "summary.json");
  for (const char* key :
       {"scenario", "world", "robots", "delta", "episodes", "seed", "free_cells", "bound_counting",
        "bound_parity", "steps_max", "steps_min", "steps_avg_after_500", "final_greedy_steps",
        "moves", "train_seconds", "moves_per_second", "q_states", "version"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["scenario"], "paper-12x12");
  EXPECT_EQ(j["world"], "grid");
  EXPECT_EQ(j["robots"], 3);
  EXPECT_EQ(j["delta"], 2);
  EXPECT_EQ(j["episodes"], 30);
  EXPECT_EQ(j["seed"], 5);
  EXPECT_EQ(j["free_cells"], 85);
  EXPECT_EQ(j["bound_counting"], 28);
  EXPECT_EQ(j["bound_parity"], 29);
  EXPECT_EQ(j["version"], kVersion);

  const std::int64_t smax = j["steps_max"], smin = j["steps_min"];
  const double avg = j["steps_avg_after_500"];
  EXPECT_EQ(smax, *std::max_element(steps.begin(), steps.end()));
  EXPECT_EQ(smin, *std::min_element(steps.begin(), steps.end()));
  EXPECT_LE(static_cast<double>(smin), avg);
  EXPECT_LE(avg, static_cast<double>(smax));
  // Fewer than 500 episodes: the mean over all of them.
  const std::int64_t total = std::accumulate(steps.begin(), steps.end(), std::int64_t{0});
  EXPECT_DOUBLE_EQ(avg, static_cast<double>(total) / 30.0);
  EXPECT_GE(smin, 29) << "no episode beats the parity bound";
  EXPECT_EQ(j["moves"], 3 * total) << "one move per robot per joint step";

  const double seconds = j["train_seconds"];
  EXPECT_GT(seconds, 0.0);
  EXPECT_NEAR(j["moves_per_second"].get<double>(), static_cast<double>(3 * total) / seconds,
              1e-6 * j["moves_per_second"].get<double>());
  // The table's size after the last training episode (the episodes.csv column): the greedy
  // episode after training looks states up without adding any.
  EXPECT_EQ(j["q_states"], std::stoll(testing::fields(rows.back())[6])) << rows.back();
  // 30 episodes are far too few for the paper's learner (its Table I runs 1000): with seed 5 the
  // greedy episode after training falls into a cycle once it has covered 22 of the 85 cells and
  // stops there (final_greedy_cycle), so the summary has no greedy steps (null, docs/cli.md) and
  // that coverage. Same binary, scenario and seed, same episode: this is the one outcome.
  EXPECT_TRUE(j["final_greedy_steps"].is_null()) << j["final_greedy_steps"];
  EXPECT_EQ(j["greedy_max_steps"], 100000);
  EXPECT_DOUBLE_EQ(j["final_greedy_coverage"].get<double>(), 22.0 / 85.0);
  ASSERT_TRUE(j.contains("final_greedy_cycle")) << j.dump(2);
  EXPECT_LT(j["final_greedy_cycle"]["after"].get<std::int64_t>(), 100000);
}

json without_timing(json j) {
  j.erase("train_seconds");
  j.erase("moves_per_second");
  return j;
}

TEST(CliTrain, SameSeedSameFiles) {
  const TestDir dir;
  ASSERT_EQ(train(dir, dir / "a", "--episodes 20 --seed 5").status, 0);
  ASSERT_EQ(train(dir, dir / "b", "--episodes 20 --seed 5").status, 0);
  ASSERT_EQ(train(dir, dir / "c", "--episodes 20 --seed 6").status, 0);
  EXPECT_EQ(slurp(dir / "a/episodes.csv"), slurp(dir / "b/episodes.csv"));
  EXPECT_TRUE(slurp(dir / "a/qtable.bin") == slurp(dir / "b/qtable.bin"));
  EXPECT_EQ(without_timing(read_json(dir / "a/summary.json")),
            without_timing(read_json(dir / "b/summary.json")));
  EXPECT_NE(slurp(dir / "a/episodes.csv"), slurp(dir / "c/episodes.csv"));
}

TEST(CliTrain, DefaultRunDirectory) {
  const TestDir dir;
  const Result r =
      run(dir, "train " + quote(kPaper) + " --episodes 2 --seed 9 --quiet", /*cwd=*/dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path run_dir = dir / "runs/paper-12x12-grid-N3-d2-s9";
  EXPECT_TRUE(fs::is_directory(run_dir));
  for (const char* f : {"episodes.csv", "summary.json", "qtable.bin"}) {
    EXPECT_TRUE(fs::exists(run_dir / f)) << f;
  }
  EXPECT_NE(r.out.find("runs/paper-12x12-grid-N3-d2-s9"), std::string::npos) << r.out;
  // The folder name follows the flags.
  ASSERT_EQ(
      run(dir, "train " + quote(kPaper) + " --episodes 1 --robots 2 --delta 3 --quiet", dir).status,
      0);
  EXPECT_TRUE(fs::is_directory(dir / "runs/paper-12x12-grid-N2-d3-s1"));
}

// --- eval ---

TEST(CliEval, QTablePolicyWritesItsSummary) {
  const TestDir dir;
  ASSERT_EQ(train(dir, dir / "run", "--episodes 30 --seed 5").status, 0);
  const Result r = run(dir, "eval " + quote(kPaper) + " --policy " + quote(dir / "run/qtable.bin") +
                                " --episodes 3 --max-steps 3000 --out " + quote(dir / "eval"));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> rows = lines(slurp(dir / "eval/episodes.csv"));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], kEpisodesHeader);

  const json j = read_json(dir / "eval/summary.json");
  for (const char* key : {"policy", "world", "robots", "delta", "episodes", "steps_mean",
                          "steps_std", "steps_min", "steps_max", "completed_fraction",
                          "coverage_mean", "bound_counting", "bound_parity", "ratio_parity"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["policy"], "qtable");
  EXPECT_EQ(j["world"], "grid");
  EXPECT_EQ(j["robots"], 3);
  EXPECT_EQ(j["delta"], 2);
  EXPECT_EQ(j["episodes"], 3);
  EXPECT_EQ(j["bound_counting"], 28);
  EXPECT_EQ(j["bound_parity"], 29);
  // Trained as in CliTrain.WritesTheRunDirectory (30 episodes, seed 5): the greedy episode
  // cycles after covering 22 of the 85 cells. Evaluation is greedy too, from the same starts, so
  // each of the 3 episodes is that episode, stopped where its state repeats (the "cycle" key)
  // well before --max-steps: none completes, no step figures (null), and the coverage is the
  // training's final greedy coverage.
  EXPECT_EQ(j["completed_fraction"], 0.0);
  EXPECT_DOUBLE_EQ(j["coverage_mean"].get<double>(), 22.0 / 85.0);
  EXPECT_DOUBLE_EQ(j["coverage_mean"].get<double>(),
                   read_json(dir / "run/summary.json")["final_greedy_coverage"].get<double>());
  for (const char* key : {"steps_mean", "steps_std", "steps_min", "steps_max", "ratio_parity"})
    EXPECT_TRUE(j[key].is_null()) << key << ": " << j[key];
  ASSERT_TRUE(j.contains("cycle")) << j.dump(2);
  EXPECT_EQ(j["cycle"]["episodes"], 3);
  EXPECT_GE(j["cycle"]["period"].get<int>(), 1);
  const std::int64_t after = j["cycle"]["after"];
  EXPECT_LT(after, 3000);
  EXPECT_EQ(read_json(dir / "run/summary.json")["final_greedy_cycle"]["after"], after);
  EXPECT_NE(r.out.find("3 of 3 episodes stopped in a cycle"), std::string::npos) << r.out;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const std::vector<std::string> f = testing::fields(rows[k]);
    EXPECT_EQ(f[1], std::to_string(after)) << "stops at the cycle: " << rows[k];
    EXPECT_EQ(f[4], "22") << rows[k];
    EXPECT_EQ(rows[k].substr(1), rows[1].substr(1)) << "greedy episodes are all alike";
  }
}

TEST(CliEval, CompletingQTablePolicyReportsItsSteps) {
  // 500 episodes with seed 5 are enough: the final greedy episode of training covers the field in
  // 36 joint steps, and the greedy evaluation from the same starts is that episode, 3 times: all
  // complete, 36 steps each (sd 0), 36 / 29 of the parity bound.
  const TestDir dir;
  ASSERT_EQ(train(dir, dir / "run", "--episodes 500 --seed 5").status, 0);
  EXPECT_EQ(read_json(dir / "run/summary.json")["final_greedy_steps"], 36);
  const Result r = run(dir, "eval " + quote(kPaper) + " --policy " + quote(dir / "run/qtable.bin") +
                                " --episodes 3 --max-steps 3000 --out " + quote(dir / "eval"));
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = read_json(dir / "eval/summary.json");
  EXPECT_EQ(j["completed_fraction"], 1.0);
  EXPECT_EQ(j["coverage_mean"], 1.0);
  EXPECT_EQ(j["steps_mean"], 36.0);
  EXPECT_EQ(j["steps_std"], 0.0);
  EXPECT_EQ(j["steps_min"], 36);
  EXPECT_EQ(j["steps_max"], 36);
  EXPECT_DOUBLE_EQ(j["ratio_parity"].get<double>(), 36.0 / 29.0);
  const std::vector<std::string> rows = lines(slurp(dir / "eval/episodes.csv"));
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const std::vector<std::string> f = testing::fields(rows[k]);
    EXPECT_EQ(f[1], "36") << rows[k];
    EXPECT_EQ(f[4], "85") << rows[k];
  }
}

TEST(CliEval, RandomPolicyCompletes) {
  const TestDir dir;
  const Result r =
      run(dir, "eval " + quote(kPaper) + " --policy random --episodes 5 --out " + quote(dir / "e"));
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = read_json(dir / "e/summary.json");
  EXPECT_EQ(j["policy"], "random");
  EXPECT_EQ(j["episodes"], 5);
  EXPECT_EQ(j["completed_fraction"], 1.0);
  EXPECT_EQ(j["coverage_mean"], 1.0);
  const double mean = j["steps_mean"];
  EXPECT_LE(j["steps_min"].get<double>(), mean);
  EXPECT_LE(mean, j["steps_max"].get<double>());
  EXPECT_GE(j["steps_min"].get<double>(), 29.0);
  EXPECT_GE(j["steps_std"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["ratio_parity"].get<double>(), mean / 29.0);
  EXPECT_EQ(lines(slurp(dir / "e/episodes.csv")).size(), 6u);
}

// --- bad input: exit status 2, one line naming the problem ---

TEST(CliErrors, ScenarioSyntaxError) {
  const TestDir dir;
  spit(dir / "syntax.toml", "name = \"broken\"\n[field\nmap = \"#\"\n");
  const Result r = run(dir, "validate " + quote(dir / "syntax.toml"));
  expect_bad_input(r, {"syntax.toml:2:"});
  EXPECT_TRUE(std::regex_search(r.err, std::regex(R"(syntax\.toml:2:[0-9]+: )"))) << r.err;
}

TEST(CliErrors, UnknownScenarioKey) {
  const TestDir dir;
  spit(dir / "typo.toml",
       "name = \"typo\"\n"
       "[field]\n"
       "map = \"\"\"\n"
       "#####\n"
       "#1..#\n"
       "#####\n"
       "\"\"\"\n"
       "[learner]\n"
       "alpah = 0.1\n");
  expect_bad_input(run(dir, "train " + quote(dir / "typo.toml") + " --out " + quote(dir / "r")),
                   {"typo.toml:9:1: learner.alpah", "did you mean 'learner.alpha'"});
  EXPECT_FALSE(fs::exists(dir / "r")) << "nothing is written on bad input";
}

TEST(CliErrors, TooManyRobotsForTheStarts) {
  const TestDir dir;
  expect_bad_input(run(dir, "train " + quote(kPaper) + " --robots 9"),
                   {"--robots 9", "robots.count"});
}

TEST(CliErrors, UnknownSetKey) {
  const TestDir dir;
  expect_bad_input(run(dir, "train " + quote(kPaper) + " --set learner.alpah=0.1"),
                   {"learner.alpah", "did you mean 'learner.alpha'"});
  expect_bad_input(run(dir, "train " + quote(kPaper) + " --set learner.alpha"),
                   {"--set", "KEY=VALUE"});
}

TEST(CliErrors, MissingScenarioFile) {
  const TestDir dir;
  expect_bad_input(run(dir, "validate " + quote(dir / "nowhere.toml")), {"nowhere.toml"});
}

TEST(CliErrors, UnknownFlag) {
  const TestDir dir;
  expect_bad_input(run(dir, "train " + quote(kPaper) + " --bogus"), {"--bogus"});
}

TEST(CliErrors, UnknownWorld) {
  const TestDir dir;
  expect_bad_input(run(dir, "train " + quote(kPaper) + " --world bogus"), {"--world", "bogus"});
}

TEST(CliErrors, NegativeSeed) {
  // Would otherwise wrap to 2^64 - 1 without a word.
  const TestDir dir;
  expect_bad_input(run(dir, "train " + quote(kPaper) + " --seed -1"), {"--seed", "'-1'"});
  expect_bad_input(run(dir, "train " + quote(kPaper) + " --seed 18446744073709551616"), {"--seed"});
}

// A small real policy to damage.
fs::path trained_policy(const fs::path& dir, const std::string& extra = "") {
  const Result r = train(dir, dir / "run", "--episodes 3 " + extra);
  EXPECT_EQ(r.status, 0) << r.err;
  return dir / "run/qtable.bin";
}

TEST(CliErrors, CorruptPolicyFile) {
  const TestDir dir;
  std::string bytes = slurp(trained_policy(dir));
  ASSERT_GT(bytes.size(), 100u);
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x10);
  spit(dir / "corrupt.bin", bytes);
  expect_bad_input(run(dir, "eval " + quote(kPaper) + " --policy " + quote(dir / "corrupt.bin")),
                   {"corrupt.bin", "checksum"});
}

TEST(CliErrors, TruncatedPolicyFile) {
  const TestDir dir;
  const std::string bytes = slurp(trained_policy(dir));
  for (std::size_t keep : {std::size_t{0}, std::size_t{20}, bytes.size() / 2, bytes.size() - 1}) {
    spit(dir / "short.bin", bytes.substr(0, keep));
    expect_bad_input(run(dir, "eval " + quote(kPaper) + " --policy " + quote(dir / "short.bin")),
                     {"short.bin", "truncated"});
  }
}

TEST(CliErrors, PolicyRadiusMismatch) {
  const TestDir dir;
  const fs::path policy = trained_policy(dir, "--delta 3");
  expect_bad_input(run(dir, "eval " + quote(kPaper) + " --policy " + quote(policy) + " --delta 2"),
                   {"qtable.bin", "delta", "got 3"});
  // Without --delta the policy's own radius is used.
  const Result ok = run(dir, "eval " + quote(kPaper) + " --policy " + quote(policy) +
                                 " --episodes 1 --max-steps 100 --out " + quote(dir / "e"));
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(read_json(dir / "e/summary.json")["delta"], 3);
}

TEST(CliErrors, MissingPolicyFile) {
  const TestDir dir;
  expect_bad_input(run(dir, "eval " + quote(kPaper) + " --policy " + quote(dir / "none.bin")),
                   {"none.bin"});
}

TEST(CliErrors, ReplayUnknownAction) {
  const TestDir dir;
  spit(dir / "acts.csv", "step,robot,action\n1,1,left\n1,2,jump\n1,3,up\n");
  expect_bad_input(run(dir, "replay " + quote(kPaper) + " --actions " + quote(dir / "acts.csv") +
                                " --out " + quote(dir / "trace.csv")),
                   {"acts.csv:3:5: action", "'jump'"});
  EXPECT_FALSE(fs::exists(dir / "trace.csv"));
}

// --- validate, help, replay ---

TEST(CliValidate, PaperField) {
  const TestDir dir;
  const Result r = run(dir, "validate " + quote(kPaper));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(free cells +85\b)"))) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(bounds +28 .*counting.*\b29\b.*parity)")))
      << r.out;
}

TEST(CliHelp, EverySubcommand) {
  const TestDir dir;
  for (const char* cmd :
       {"", "train", "eval", "render", "validate", "replay", "sweep", "paper", "bench"}) {
    const Result r = run(dir, std::string(cmd) + " --help");
    EXPECT_EQ(r.status, 0) << cmd << ": " << r.err;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << cmd;
  }
  const Result v = run(dir, "--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.out.find(kVersion), std::string::npos) << v.out;
  expect_bad_input(run(dir, ""), {"subcommand"});
}

TEST(CliReplay, WritesTheTrace) {
  const TestDir dir;
  spit(dir / "acts.csv",
       "step,robot,action\n1,1,left\n1,2,up\n1,3,right\n2,1,left\n2,2,up\n2,3,right\n");
  const Result r = run(dir, "replay " + quote(kPaper) + " --actions " + quote(dir / "acts.csv") +
                                " --out " + quote(dir / "trace.csv"));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> rows = lines(slurp(dir / "trace.csv"));
  ASSERT_EQ(rows.size(), 1u + 3u + 6u);
  EXPECT_EQ(rows[0], "step,robot,action,col,row,reward,done");
  // Start cells of robots 1..3 on the paper field: (5,6), (8,8), (3,5).
  EXPECT_EQ(rows[1], "0,1,,5,6,,0");
  EXPECT_EQ(rows[2], "0,2,,8,8,,0");
  EXPECT_EQ(rows[3], "0,3,,3,5,,0");
  // All three moves of step 1 are into free, uncovered cells.
  EXPECT_EQ(rows[4], "1,1,left,4,6,10,0");
  EXPECT_EQ(rows[5], "1,2,up,8,7,10,0");
  EXPECT_EQ(rows[6], "1,3,right,4,5,10,0");
}

}  // namespace
}  // namespace fieldcov::app
