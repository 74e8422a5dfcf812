// `fieldcov paper` interrupted and resumed through the built binary (app/paper_trial.h,
// docs/cli.md "paper: interruption and --resume"): SIGINT and SIGTERM stop it with exit 130 /
// 143, an interrupted run.json and the finished training runs kept; SIGKILL leaves them too;
// `--resume DIR` ends with the files of the run never stopped (tables, runs.csv, every figure);
// a damaged trial file is computed again with a warning; a complete run has nothing to resume.
#include <signal.h>

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.h"
#include "support/expect.h"
#include "support/spawn.h"

namespace fieldcov::app {
namespace {

namespace fs = std::filesystem;
using testing::Child;
using testing::expect_bad_input;
using testing::joined;
using testing::read_json;
using testing::run;
using testing::slurp;
using testing::spit;
using testing::with;
using testing::TestDir;

// The paper's field with `episodes` training episodes per run, as dir/field.toml.
std::string short_paper(const TestDir& dir, int episodes) {
  std::string text = slurp(testing::kPaper);
  const std::string key = "episodes = 1000";
  text.replace(text.find(key), key.size(), "episodes = " + std::to_string(episodes));
  spit(dir / "field.toml", text);
  return "field.toml";
}

std::vector<std::string> paper_args(const std::string& field) {
  return {"paper", "--seeds", "2", "--quiet", "--scenario", field};
}

// Every file of a paper folder but run.json and the lock, by name.
std::vector<std::string> outputs(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n != "run.json" && n != ".fieldcov.lock") names.push_back(n);
  }
  std::sort(names.begin(), names.end());
  return names;
}

void expect_same_paper(const fs::path& got, const fs::path& want) {
  ASSERT_EQ(outputs(got), outputs(want));
  for (const std::string& n : outputs(want)) {
    EXPECT_TRUE(slurp(got / n) == slurp(want / n)) << n << " differs";
  }
}

int trial_files(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.starts_with("checkpoint-paper-") && name.ends_with(".json")) ++n;
  }
  return n;
}

// A paper run into dir/run stopped by `sig` once its first training run is kept, then resumed.
void expect_stopped_and_resumed(int sig, int status) {
  const TestDir dir;
  const std::string field = short_paper(dir, 3000);
  const std::vector<std::string> args = paper_args(field);
  ASSERT_EQ(run(dir, joined(with(args, {"--out", "ref"})), dir).status, 0);
  {
    Child child(dir, with(args, {"--out", "run"}));
    ASSERT_TRUE(testing::wait_for_file(child, dir / "run" / "checkpoint-paper-N1-d2-s1.json", 20.0))
        << child.err();
    child.signal(sig);
    EXPECT_EQ(child.wait(), status) << child.err();
    EXPECT_HAS(child.err(), sig == SIGINT ? "stopped by SIGINT" : "stopped by SIGTERM");
    EXPECT_HAS(child.err(), "--resume run");
  }
  const nlohmann::json m = read_json(dir / "run" / "run.json");
  EXPECT_EQ(m["status"], "interrupted");
  EXPECT_TRUE(m["files"].contains("checkpoint-paper-N1-d2-s1.json")) << m.dump(2);
  EXPECT_TRUE(m["files"].contains("checkpoint-paper-N1-d2-s1.qtable")) << "seed 1 keeps its table";
  EXPECT_FALSE(fs::exists(dir / "run" / "tables.md"));
  const int kept = trial_files(dir / "run");
  EXPECT_GE(kept, 1);

  // Without --resume the interrupted folder is refused, and left as it is.
  expect_bad_input(run(dir, joined(with(args, {"--out", "run"})), dir), {"run", "--resume"});
  EXPECT_EQ(trial_files(dir / "run"), kept);

  const testing::Result r = run(dir, joined(with(args, {"--resume", "run"})), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_HAS(r.out, std::to_string(kept) + " training runs were taken from the interrupted run");
  expect_same_paper(dir / "run", dir / "ref");
  EXPECT_EQ(trial_files(dir / "run"), 0) << "a complete run keeps no trial files";
  EXPECT_EQ(read_json(dir / "run" / "run.json")["status"], "complete");
}

TEST(PaperResumeCliSlow, SigintStopsWithExit130AndResumesToTheSameFiles) {
  expect_stopped_and_resumed(SIGINT, 130);
}
TEST(PaperResumeCliSlow, SigtermStopsWithExit143AndResumesToTheSameFiles) {
  expect_stopped_and_resumed(SIGTERM, 143);
}

TEST(PaperResumeCliSlow, KilledRunResumesAndADamagedTrialIsComputedAgain) {
  const TestDir dir;
  const std::string field = short_paper(dir, 3000);
  const std::vector<std::string> args = paper_args(field);
  ASSERT_EQ(run(dir, joined(with(args, {"--out", "ref", "--jobs", "2"})), dir).status, 0);
  {
    Child child(dir, with(args, {"--out", "run"}));
    ASSERT_TRUE(testing::wait_for_file(child, dir / "run" / "checkpoint-paper-N2-d2-s1.json", 20.0))
        << child.err();
    child.signal(SIGKILL);
    child.wait();
  }
  ASSERT_TRUE(fs::exists(dir / "run" / "checkpoint-paper-N1-d2-s2.json"));
  // A hand-edited result: the checksum no longer matches, so it is not reused.
  std::string t = slurp(dir / "run" / "checkpoint-paper-N1-d2-s2.json");
  t.replace(t.find("\"steps_max\":"), 12, "\"steps_max\":1");
  spit(dir / "run" / "checkpoint-paper-N1-d2-s2.json", t);
  const testing::Result r = run(dir, joined(with(args, {"--resume", "run"})), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_HAS(r.err, "checkpoint-paper-N1-d2-s2.json");
  EXPECT_HAS(r.err, "checksum");
  EXPECT_HAS(r.err, "computed again");
  expect_same_paper(dir / "run", dir / "ref");

  // A complete run has nothing to resume.
  expect_bad_input(run(dir, joined(with(args, {"--resume", "run"})), dir), {"run", "complete"});
}

}  // namespace
}  // namespace fieldcov::app
