// Sweeps: the sweep file (format and every class of bad input), results independent of --jobs,
// an interrupted sweep resumed without recomputing finished trials, a changed sweep file, and
// the table statistics on a hand-checked case.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "study/sweep.h"
#include "study/sweep_file.h"
#include "study/table.h"
#include "study/trial.h"
#include "support/expect.h"
#include "support/input_error.h"
#include "support/tmpdir.h"

namespace fieldcov::study {
namespace {

namespace fs = std::filesystem;

using testing::input_error;
using testing::slurp;
using testing::spit;

// A fresh folder for one test (removed at its end), holding a copy of the paper scenario as
// paper.toml.
// Parses `text` as sweep.toml in a test folder and returns the InputError's message.
std::string parse_error(const std::string& text) {
  const testing::TestDir dir = testing::paper_test_dir();
  const std::string path = spit(dir / "sweep.toml", text);
  return input_error([&] { parse_sweep(path); });
}

// Runs `text` as sweep.toml in a test folder (validation only: no trial is computed) and
// returns the InputError's message.
std::string sweep_error(const std::string& text) {
  const testing::TestDir dir = testing::paper_test_dir();
  SweepOptions o;
  o.path = spit(dir / "sweep.toml", text);
  o.out = (dir / "out").string();
  o.max_trials = 0;
  return input_error([&] { sweep(o); });
}

// The small sweep of the determinism and resume tests: 2 robot counts x {random, frontier,
// qlearning (20 episodes)} x 2 seeds = 12 trials.
const char* const kSmall =
    "scenario = \"paper.toml\"\n"
    "seeds = 2\n"
    "[vary]\n"
    "\"robots.count\" = [1, 3]\n"
    "policy = [\"random\", \"frontier\", \"qlearning\"]\n"
    "[set]\n"
    "\"learner.episodes\" = 20\n"
    "[eval]\n"
    "max_steps = 3000\n";

SweepReport run(const std::string& sweep_file, const fs::path& out, int jobs,
                std::optional<std::int64_t> max_trials = std::nullopt) {
  SweepOptions o;
  o.path = sweep_file;
  o.out = out.string();
  o.jobs = jobs;
  o.quiet = true;
  o.max_trials = max_trials;
  return sweep(o);
}

std::map<std::string, std::string> trial_files(const fs::path& out) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(out / "trials")) {
    files[e.path().filename().string()] = slurp(e.path());
  }
  return files;
}

// --- the sweep file ------------------------------------------------------------------------

TEST(SweepFile, ReadsKeysInFileOrderAndBuildsTheCrossProduct) {
  const testing::TestDir dir = testing::paper_test_dir();
  const std::string path = spit(dir / "s.toml",
                                "scenario = \"paper.toml\"\n"
                                "seeds = [3, 1, 7]\n"
                                "[vary]\n"
                                "\"sensing.radius\" = [1, 2]\n"
                                "world = [\"grid\"]\n"
                                "robots.count = [1, 2, 3]\n"  // nested form of the dotted key
                                "policy = [\"random\", \"planner\"]\n"
                                "[set]\n"
                                "\"learner.alpha\" = 0.1\n"
                                "\"reward.new_cell\" = 10.0\n"
                                "[eval]\n"
                                "episodes = 2\n");
  const SweepSpec spec = parse_sweep(path);
  EXPECT_EQ(spec.name, "s");
  EXPECT_EQ(spec.scenario_path, (dir / "paper.toml").lexically_normal().string());
  EXPECT_EQ(spec.seeds, (std::vector<std::uint64_t>{3, 1, 7}));
  ASSERT_EQ(spec.vary.size(), 4u);
  EXPECT_EQ(spec.vary[0].key, "sensing.radius");
  EXPECT_EQ(spec.vary[1].key, "world");
  EXPECT_EQ(spec.vary[2].key, "robots.count");
  EXPECT_EQ(spec.vary[3].key, "policy");
  EXPECT_EQ(spec.eval_episodes, 2);
  EXPECT_FALSE(spec.eval_max_steps.has_value());

  const std::vector<Configuration> configs = configurations(spec);
  ASSERT_EQ(configs.size(), 12u);
  // The first varied key changes slowest, the last fastest.
  EXPECT_EQ(configs[0].values[0].display, "1");
  EXPECT_EQ(configs[0].values[2].display, "1");
  EXPECT_EQ(configs[0].policy, PolicyKind::Random);
  EXPECT_EQ(configs[1].policy, PolicyKind::Planner);
  EXPECT_EQ(configs[2].values[2].display, "2");
  EXPECT_EQ(configs[6].values[0].display, "2");
  EXPECT_EQ(configs[11].values[2].display, "3");
  // Overrides sorted by key, floats kept floats, origins naming the sweep file's line.
  ASSERT_EQ(configs[5].overrides.size(), 4u);
  EXPECT_EQ(configs[5].overrides[0].key, "learner.alpha");
  EXPECT_EQ(configs[5].overrides[0].value, "0.1");
  EXPECT_EQ(configs[5].overrides[1].key, "reward.new_cell");
  EXPECT_EQ(configs[5].overrides[1].value, "10.0");
  EXPECT_EQ(configs[5].overrides[2].key, "robots.count");
  EXPECT_EQ(configs[5].overrides[2].value, "3");
  EXPECT_EQ(configs[5].overrides[2].origin.rfind(path + ":6:", 0), 0u)
      << configs[5].overrides[2].origin;
  EXPECT_EQ(configs[5].overrides[3].key, "sensing.radius");
}

TEST(SweepFile, SeedsCountMeansOneToN) {
  const testing::TestDir dir = testing::paper_test_dir();
  const SweepSpec spec =
      parse_sweep(spit(dir / "s.toml", "scenario = \"paper.toml\"\nseeds = 4\n"));
  EXPECT_EQ(spec.seeds, (std::vector<std::uint64_t>{1, 2, 3, 4}));
  EXPECT_EQ(configurations(spec).size(), 1u);
  EXPECT_EQ(configurations(spec)[0].policy, PolicyKind::QLearning);
  EXPECT_EQ(configurations(spec)[0].world, WorldKind::Grid);

  // world and policy may be fixed in [set].
  const SweepSpec fixed = parse_sweep(
      spit(dir / "f.toml",
           "scenario = \"paper.toml\"\n[set]\nworld = \"physics\"\npolicy = \"planner\"\n"));
  EXPECT_EQ(configurations(fixed)[0].world, WorldKind::Physics);
  EXPECT_EQ(configurations(fixed)[0].policy, PolicyKind::Planner);
  EXPECT_TRUE(configurations(fixed)[0].overrides.empty());
}

TEST(SweepFile, TheExampleLoadsEveryConfiguration) {
  const testing::TestDir dir;
  SweepOptions o;
  o.path = std::string(FIELDCOV_SOURCE_DIR) + "/study/examples/robots-delta.toml";
  o.out = (dir / "out").string();
  o.quiet = true;
  o.max_trials = 0;  // load and check everything, compute nothing
  const SweepReport r = sweep(o);
  EXPECT_EQ(r.trials, 120);
  EXPECT_EQ(r.computed, 0);
  EXPECT_FALSE(r.complete);
}

// --- bad input, one test per class ---------------------------------------------------------

TEST(SweepErrors, MissingScenarioKey) {
  const std::string m = parse_error("seeds = 2\n");
  EXPECT_HAS(m, "sweep.toml: scenario: expected the scenario file");
}

TEST(SweepErrors, ScenarioFileMissing) {
  const std::string m = parse_error("scenario = \"nowhere.toml\"\n");
  EXPECT_HAS(m, "sweep.toml:1:12: scenario:");
  EXPECT_HAS(m, "nowhere.toml");
  EXPECT_HAS(m, "no such file");
}

TEST(SweepErrors, UnknownTopLevelKeyWithSuggestion) {
  const std::string m = parse_error("scenario = \"paper.toml\"\nsedes = 3\n");
  EXPECT_HAS(m, "sweep.toml:2:1: sedes: unknown key; did you mean 'seeds'?");
}

TEST(SweepErrors, VaryValueNotAList) {
  const std::string m = parse_error("scenario = \"paper.toml\"\n[vary]\n\"robots.count\" = 3\n");
  EXPECT_HAS(m, "sweep.toml:3:18: vary.robots.count: expected a list of values");
  EXPECT_HAS(m, "got integer 3");
}

TEST(SweepErrors, EmptyList) {
  const std::string m = parse_error("scenario = \"paper.toml\"\n[vary]\n\"robots.count\" = []\n");
  EXPECT_HAS(m, "sweep.toml:3:18: vary.robots.count: expected a non-empty list");
}

TEST(SweepErrors, DuplicateValue) {
  const std::string m =
      parse_error("scenario = \"paper.toml\"\n[vary]\n\"robots.count\" = [1, 2, 1]\n");
  EXPECT_HAS(m, "sweep.toml:3:25: vary.robots.count: duplicate value 1");
}

TEST(SweepErrors, UnknownWorld) {
  const std::string m =
      parse_error("scenario = \"paper.toml\"\n[vary]\nworld = [\"grid\", \"grids\"]\n");
  EXPECT_HAS(m, "sweep.toml:3:18: world: expected \"grid\" or \"physics\", got \"grids\"");
  EXPECT_HAS(m, "did you mean 'grid'?");
}

TEST(SweepErrors, UnknownPolicy) {
  const std::string m =
      parse_error("scenario = \"paper.toml\"\n[vary]\npolicy = [\"frontiers\"]\n");
  EXPECT_HAS(m,
             "sweep.toml:3:11: policy: expected \"qlearning\", \"random\", \"frontier\" or "
             "\"planner\", got \"frontiers\"; did you mean 'frontier'?");
  const std::string m2 = parse_error("scenario = \"paper.toml\"\n[set]\npolicy = 3\n");
  EXPECT_HAS(m2, "sweep.toml:3:10: policy: expected");
}

TEST(SweepErrors, UnknownScenarioKeyInVaryNamesTheSweepFileLine) {
  const std::string m =
      sweep_error("scenario = \"paper.toml\"\n[vary]\n\"robots.cont\" = [1, 2]\n");
  EXPECT_HAS(m, "sweep.toml:3:18: robots.cont: unknown key; did you mean 'robots.count'?");
}

TEST(SweepErrors, UnknownScenarioKeyInSetNamesTheSweepFileLine) {
  const std::string m =
      sweep_error("scenario = \"paper.toml\"\n[set]\n\n\"learner.alpah\" = 0.1\n");
  EXPECT_HAS(m, "sweep.toml:4:19: learner.alpah: unknown key; did you mean 'learner.alpha'?");
}

TEST(SweepErrors, BadScenarioValueNamesTheSweepFileLine) {
  const std::string m =
      sweep_error("scenario = \"paper.toml\"\n[vary]\n\"robots.count\" = [2, 0]\n");
  EXPECT_HAS(m, "sweep.toml:3:22: robots.count:");
}

TEST(SweepErrors, KeyBothVariedAndSet) {
  const std::string m = parse_error(
      "scenario = \"paper.toml\"\n[vary]\n\"robots.count\" = [1]\n[set]\n\"robots.count\" = 2\n");
  EXPECT_HAS(m, "sweep.toml:5:18: set.robots.count: also varied at");
}

TEST(SweepErrors, SeedsBelowOne) {
  EXPECT_HAS(parse_error("scenario = \"paper.toml\"\nseeds = 0\n"),
             "sweep.toml:2:9: seeds: expected a number of seeds from 1");
  EXPECT_HAS(parse_error("scenario = \"paper.toml\"\nseeds = []\n"),
             "sweep.toml:2:9: seeds: expected at least one seed");
  EXPECT_HAS(parse_error("scenario = \"paper.toml\"\nseeds = [1, -2]\n"),
             "sweep.toml:2:13: seeds: expected a seed (an integer >= 0), got -2");
  EXPECT_HAS(parse_error("scenario = \"paper.toml\"\nseeds = [1, 1]\n"), "seeds: duplicate seed 1");
  EXPECT_HAS(parse_error("scenario = \"paper.toml\"\nseeds = \"five\"\n"),
             "seeds: expected a number of seeds or a list of seeds, got string \"five\"");
}

TEST(SweepErrors, JobsBelowOne) {
  const testing::TestDir dir = testing::paper_test_dir();
  SweepOptions o;
  o.path = spit(dir / "sweep.toml", "scenario = \"paper.toml\"\n");
  o.jobs = 0;
  EXPECT_HAS(input_error([&] { sweep(o); }),
             "--jobs: jobs: expected at least 1 worker thread, got 0");
}

TEST(SweepErrors, EvalSection) {
  EXPECT_HAS(parse_error("scenario = \"paper.toml\"\n[eval]\nepisode = 2\n"),
             "sweep.toml:3:1: eval.episode: unknown key; did you mean 'eval.episodes'?");
  EXPECT_HAS(parse_error("scenario = \"paper.toml\"\n[eval]\nmax_steps = 0\n"),
             "sweep.toml:3:13: eval.max_steps: expected an integer from 1");
}

TEST(SweepErrors, InvalidTomlAndMissingFile) {
  EXPECT_HAS(parse_error("scenario = \"paper.toml\"\n[vary\n"), "sweep.toml:2:");
  EXPECT_HAS(input_error([] { parse_sweep("no-such-sweep.toml"); }),
             "no-such-sweep.toml: cannot read the sweep file: no such file");
}

// --- running -------------------------------------------------------------------------------

TEST(Sweep, ResultsDoNotDependOnJobs) {
  const testing::TestDir dir = testing::paper_test_dir();
  const std::string path = spit(dir / "small.toml", kSmall);
  const SweepReport one = run(path, dir / "j1", 1);
  const SweepReport two = run(path, dir / "j2", 2);
  ASSERT_TRUE(one.complete);
  ASSERT_TRUE(two.complete);
  EXPECT_EQ(one.trials, 12);
  EXPECT_EQ(one.computed, 12);
  const std::string csv = slurp(dir / "j1" / "results.csv");
  EXPECT_EQ(csv, slurp(dir / "j2" / "results.csv"));
  // Same trial files apart from the timing (and the checksum, which covers it).
  const auto j1 = trial_files(dir / "j1"), j2 = trial_files(dir / "j2");
  EXPECT_EQ(j1.size(), 12u);
  ASSERT_EQ(j1.size(), j2.size());
  for (const auto& [name, text] : j1) {
    ASSERT_EQ(j2.count(name), 1u) << name;
    nlohmann::json a = nlohmann::json::parse(text), b = nlohmann::json::parse(j2.at(name));
    for (const char* key : {"timing", "checksum"}) {
      a.erase(key);
      b.erase(key);
    }
    EXPECT_EQ(a, b) << name;
  }

  // Header and a look at the rows.
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line,
            "trial,config,robots.count,world,policy,seed,free_cells,bound_counting,bound_parity,"
            "steps,completed,coverage,train_steps_max,train_steps_min,train_steps_avg_after_500,"
            "q_states,sim_time_s");
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 12u);
  // Trial 2: config 1 (robots 1, frontier), seed 1: completes, no training columns.
  EXPECT_EQ(rows[2].rfind("2,1,1,grid,frontier,1,85,", 0), 0u) << rows[2];
  EXPECT_NE(rows[2].find(",1,1,,,,,"), std::string::npos) << rows[2];
  // Trial 5: config 2 (robots 1, qlearning), seed 2: training figures and table states.
  EXPECT_EQ(rows[5].rfind("5,2,1,grid,qlearning,2,85,", 0), 0u) << rows[5];
  EXPECT_EQ(rows[5].back(), ',') << rows[5];  // no sim_time_s in the grid world
  EXPECT_EQ(rows[11].rfind("11,5,3,grid,qlearning,2,85,", 0), 0u) << rows[11];

  const std::string table = slurp(dir / "j1" / "table.md");
  EXPECT_HAS(table, "| # | robots.count | world | policy | trials | completed |");
  EXPECT_HAS(table, "| 1 | 1 | grid | frontier | 2 | 2/2 (100%) |");
  EXPECT_EQ(slurp(dir / "j1" / "timings.csv").rfind("trial,config,seed,seconds,train_seconds\n", 0),
            0u);
}

TEST(Sweep, InterruptedSweepResumesWithoutRecomputing) {
  const testing::TestDir dir = testing::paper_test_dir();
  const std::string path = spit(dir / "small.toml", kSmall);
  const SweepReport full = run(path, dir / "full", 2);
  ASSERT_TRUE(full.complete);

  // "Killed" after 5 trials: no results.csv yet, five trial files.
  const SweepReport part = run(path, dir / "resumed", 2, 5);
  EXPECT_FALSE(part.complete);
  EXPECT_EQ(part.computed, 5);
  EXPECT_FALSE(fs::exists(dir / "resumed" / "results.csv"));
  const auto before = trial_files(dir / "resumed");
  ASSERT_EQ(before.size(), 5u);
  std::map<std::string, fs::file_time_type> mtimes;
  for (const auto& [name, text] : before)
    mtimes[name] = fs::last_write_time(dir / "resumed" / "trials" / name);
  // A leftover temporary file of a killed write is ignored.
  spit(dir / "resumed" / "trials" / "0123456789abcdef.json.tmp", "{\"trunc");

  const SweepReport rest = run(path, dir / "resumed", 1);
  EXPECT_TRUE(rest.complete);
  EXPECT_EQ(rest.reused, 5);
  EXPECT_EQ(rest.computed, 7);
  EXPECT_EQ(slurp(dir / "resumed" / "results.csv"), slurp(dir / "full" / "results.csv"));
  // The five finished trials were not recomputed: same bytes (timing included), same mtimes.
  const auto after = trial_files(dir / "resumed");
  for (const auto& [name, text] : before) {
    ASSERT_EQ(after.count(name), 1u);
    EXPECT_EQ(after.at(name), text);
    EXPECT_EQ(fs::last_write_time(dir / "resumed" / "trials" / name), mtimes[name]);
  }

  // A rerun of a finished sweep computes nothing; deleted trial files are recomputed.
  const SweepReport again = run(path, dir / "resumed", 2);
  EXPECT_EQ(again.computed, 0);
  EXPECT_EQ(again.reused, 12);
  auto it = before.begin();
  fs::remove(dir / "resumed" / "trials" / it->first);
  fs::remove(dir / "resumed" / "trials" / (++it)->first);
  const SweepReport redo = run(path, dir / "resumed", 2);
  EXPECT_EQ(redo.computed, 2);
  EXPECT_EQ(slurp(dir / "resumed" / "results.csv"), slurp(dir / "full" / "results.csv"));
}

TEST(Sweep, ChangedSweepFileNeverMixesResults) {
  const testing::TestDir dir = testing::paper_test_dir();
  const std::string path = spit(dir / "small.toml", kSmall);
  ASSERT_TRUE(run(path, dir / "out", 2).complete);

  // One more seed: the old trials are the same trials, only the new seed is computed.
  std::string three = kSmall;
  three.replace(three.find("seeds = 2"), 9, "seeds = 3");
  spit(dir / "small.toml", three);
  const SweepReport more = run(path, dir / "out", 2);
  EXPECT_EQ(more.trials, 18);
  EXPECT_EQ(more.reused, 12);
  EXPECT_EQ(more.computed, 6);
  EXPECT_EQ(more.stale, 0);

  // Another learner.episodes changes every trial: all computed again, the old files counted
  // as stale and not read.
  std::string other = three;
  other.replace(other.find("= 20"), 4, "= 21");
  spit(dir / "small.toml", other);
  const SweepReport changed = run(path, dir / "out", 2);
  EXPECT_EQ(changed.reused, 0);
  EXPECT_EQ(changed.computed, 18);
  EXPECT_EQ(changed.stale, 18);
  std::istringstream in(slurp(dir / "out" / "results.csv"));
  std::string line;
  int rows = -1;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 18);

  // An edited scenario changes every trial's description too.
  std::string scenario = slurp(dir / "paper.toml");
  scenario.replace(scenario.find("alpha = 0.01"), 12, "alpha = 0.02");
  spit(dir / "paper.toml", scenario);
  EXPECT_EQ(run(path, dir / "out", 2).computed, 18);

  // A trial file whose description does not match (tampered, or a hash collision) is recomputed.
  ASSERT_TRUE(run(path, dir / "fresh", 2).complete);
  const fs::path victim = fs::directory_iterator(dir / "fresh" / "trials")->path();
  std::string text = slurp(victim);
  const auto at = text.find("\"seed\": ");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 8, "9");
  spit(victim, text);
  EXPECT_EQ(run(path, dir / "fresh", 2).computed, 1);
  EXPECT_NE(slurp(victim), text);
}

TEST(Sweep, EditedTruncatedOrForeignTrialFilesAreRecomputedWithAWarning) {
  const testing::TestDir dir = testing::paper_test_dir();
  const std::string path = spit(dir / "tiny.toml",
                                "scenario = \"paper.toml\"\nseeds = 4\n[vary]\n"
                                "policy = [\"frontier\"]\n[eval]\nmax_steps = 3000\n");
  ASSERT_TRUE(run(path, dir / "out", 1).complete);
  const std::string results = slurp(dir / "out" / "results.csv");
  const auto files = trial_files(dir / "out");
  ASSERT_EQ(files.size(), 4u);
  auto it = files.begin();
  const fs::path trials = dir / "out" / "trials";
  // Hand-edited: steps below any bound, still valid JSON.
  const auto [edited, edited_text] = *it++;
  std::string text = edited_text;
  const auto at = text.find("\"steps\": ");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find(',', at) - at, "\"steps\": 1");
  spit(trials / edited, text);
  // Truncated.
  const auto [cut, cut_text] = *it++;
  spit(trials / cut, cut_text.substr(0, cut_text.size() / 2));
  // Another trial's file under this trial's name.
  const auto [foreign, foreign_text] = *it++;
  spit(trials / foreign, it->second);

  ::testing::internal::CaptureStderr();
  const SweepReport again = run(path, dir / "out", 1);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(again.computed, 3);
  EXPECT_EQ(again.reused, 1);
  EXPECT_EQ(slurp(dir / "out" / "results.csv"), results);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 3) << err;
  EXPECT_HAS(err, edited + ": its checksum does not match its contents (edited or truncated); "
                  "the trial is computed again");
  EXPECT_HAS(err, cut + ": it is not JSON (truncated?)");
  EXPECT_HAS(err, foreign + ": it holds another trial's description");
  EXPECT_NE(slurp(trials / edited), text);  // recomputed
}

TEST(Sweep, PhysicsWorldTrialRecordsSimulatedTime) {
  const testing::TestDir dir = testing::paper_test_dir();
  const std::string path = spit(dir / "phys.toml",
                                "scenario = \"paper.toml\"\n"
                                "[vary]\n"
                                "world = [\"physics\"]\n"
                                "policy = [\"planner\"]\n"
                                "[set]\n"
                                "\"robots.count\" = 3\n");
  const SweepReport r = run(path, dir / "out", 1);
  ASSERT_TRUE(r.complete);
  std::istringstream in(slurp(dir / "out" / "results.csv"));
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(row.rfind("0,0,physics,planner,1,85,", 0), 0u) << row;
  EXPECT_NE(row.back(), ',') << row;  // sim_time_s filled
}

TEST(Sweep, RunSweepReturnsTheExitStatus) {
  const testing::TestDir dir = testing::paper_test_dir();
  SweepOptions o;
  o.path = spit(dir / "s.toml",
                "scenario = \"paper.toml\"\n[vary]\npolicy = [\"frontier\", \"planner\"]\n");
  o.out = (dir / "out").string();
  o.quiet = true;
  o.max_trials = 1;
  EXPECT_EQ(run_sweep(o), 1);
  o.max_trials.reset();
  EXPECT_EQ(run_sweep(o), 0);
  EXPECT_TRUE(fs::exists(dir / "out" / "table.md"));
}

// --- the table -----------------------------------------------------------------------------

TEST(Table, StatisticsOnAHandCheckedCase) {
  SweepSpec spec;
  spec.name = "hand";
  spec.scenario_written = "paper.toml";
  spec.seeds = {1, 2, 3, 4};
  VariedKey robots{"robots.count", {{"robots.count", "2", "2", {}}}, {}};
  spec.vary.push_back(robots);
  Configuration c;
  c.values = robots.values;
  c.policy = PolicyKind::Random;
  const std::vector<Configuration> configs = {c};

  // Steps 10, 12, 14 and one trial that did not finish; parity bound 10; 1, 2, 3, 2 seconds.
  std::vector<TrialRecord> trials;
  const std::int64_t steps[] = {10, 12, 14, 3000};
  const double seconds[] = {1.0, 2.0, 3.0, 2.0};
  for (int i = 0; i < 4; ++i) {
    TrialRecord t;
    t.index = i;
    t.seed = static_cast<std::uint64_t>(i + 1);
    t.result.free_cells = 85;
    t.result.bound_counting = 42;
    t.result.bound_parity = 10;
    t.result.episodes.push_back({steps[i], i < 3, i < 3 ? 85 : 68, 85, 0.0});
    t.result.seconds = seconds[i];
    trials.push_back(t);
  }
  std::vector<const TrialRecord*> ptrs;
  for (const auto& t : trials) ptrs.push_back(&t);
  const ConfigStats s = config_stats(ptrs);
  EXPECT_EQ(s.trials, 4);
  EXPECT_EQ(s.episodes, 4);
  EXPECT_EQ(s.completed, 3);
  EXPECT_DOUBLE_EQ(*s.mean, 12.0);
  EXPECT_DOUBLE_EQ(*s.sd, std::sqrt(8.0 / 3.0));  // population: (4 + 0 + 4) / 3
  EXPECT_DOUBLE_EQ(*s.min, 10.0);
  EXPECT_DOUBLE_EQ(*s.max, 14.0);
  EXPECT_DOUBLE_EQ(s.parity, 10.0);
  EXPECT_DOUBLE_EQ(*s.ratio, 1.2);
  EXPECT_DOUBLE_EQ(s.seconds_per_trial, 2.0);

  const std::string table = table_markdown(spec, configs, trials);
  EXPECT_HAS(
      table,
      "| 0 | 2 | grid | random | 4 | 3/4 (75%) | 12.0 ± 1.6 | 10 | 14 | 10 | 1.20 | 2.00 s |");

  const std::string csv = results_csv(spec, configs, trials);
  EXPECT_HAS(csv, "\n0,0,2,grid,random,1,85,42,10,10,1,1,,,,,\n");
  EXPECT_HAS(csv, "\n3,0,2,grid,random,4,85,42,10,,0,0.8,,,,,\n");
  EXPECT_EQ(timings_csv(trials),
            "trial,config,seed,seconds,train_seconds\n0,0,1,1,0\n1,0,2,2,0\n"
            "2,0,3,3,0\n3,0,4,2,0\n");

  // No completed episode at all: dashes, not numbers.
  const std::vector<TrialRecord> none = {trials[3]};
  EXPECT_HAS(table_markdown(spec, configs, none), "| 0/1 (0%) | - | - | - | 10 | - |");
}

TEST(Table, NumbersAreShortestRoundTrip) {
  EXPECT_EQ(fmt_number(53.0), "53");
  EXPECT_EQ(fmt_number(0.1), "0.1");
  EXPECT_EQ(fmt_number(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(fmt_number(0.8), "0.8");
}

TEST(Trial, FileRoundTripsExactly) {
  TrialSpec t;
  t.index = 3;
  t.seed = 9;
  t.description = {{"format", kTrialFormat}, {"seed", 9}};
  t.hash = digest(t.description.dump());
  EXPECT_EQ(t.hash.size(), 16u);
  TrialResult r;
  r.free_cells = 85;
  r.bound_parity = 43;
  r.eval_max_steps = 100;
  r.physics = true;
  r.episodes = {{57, true, 85, 85, 1.0 / 3.0}, {100, false, 80, 85, 0.1 + 0.2}};
  r.q_states = 1234;
  r.train = TrainFigures{20, 900, 60, 133.1 + 1e-13, 12345};
  r.seconds = 0.123456789;
  const auto back = read_trial_json(nlohmann::json::parse(trial_json(t, r).dump(2)), t);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->episodes, r.episodes);
  EXPECT_EQ(*back->train, *r.train);
  EXPECT_EQ(back->q_states, r.q_states);
  EXPECT_EQ(back->seconds, r.seconds);
  EXPECT_EQ(*back->sim_time_s(), *r.sim_time_s());
  EXPECT_DOUBLE_EQ(back->completed(), 0.5);
  // Another trial's description is not this trial's file.
  TrialSpec other = t;
  other.description["seed"] = 10;
  EXPECT_FALSE(read_trial_json(nlohmann::json::parse(trial_json(t, r).dump()), other).has_value());
}

}  // namespace
}  // namespace fieldcov::study
