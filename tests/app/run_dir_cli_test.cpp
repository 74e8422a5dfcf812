// Run folders through the built binary (core/run_dir.h, docs/cli.md "Run folders"): a rerun
// never leaves a mixed folder (concurrent writers: run_dir_cli_slow_test.cpp), --overwrite, stale temporary
// files, bad file arguments (a folder, a FIFO, /dev/zero) refused at once, and location tables
// refused on another field.
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io.h"
#include "support/cli.h"
#include "support/expect.h"
#include "support/run_dir.h"

namespace fieldcov::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::eval_args;
using testing::expect_bad_input;
using testing::expect_manifest_matches;
using testing::files_of;
using testing::kPaper;
using testing::quote;
using testing::read_json;
using testing::Result;
using testing::run;
using testing::slurp;
using testing::spit;
using testing::TestDir;

TEST(RunDirCli, ARerunWithoutOverwriteLeavesTheFolderUntouched) {
  const TestDir dir;
  const fs::path out = dir / "run";
  ASSERT_EQ(run(dir, "train " + quote(kPaper) + " --episodes 3 --no-figures --quiet --out " +
                         quote(out)).status, 0);
  expect_manifest_matches(out);
  spit(out / "notes.txt", "kept");
  const auto before = files_of(out);
  expect_bad_input(run(dir, eval_args(out, 1)), {"holds a complete `train` run", "--overwrite"});
  expect_bad_input(run(dir, "train " + quote(kPaper) + " --episodes 3 --quiet --out " + quote(out)),
                   {"run.json"});
  EXPECT_EQ(files_of(out), before);

  // --overwrite: only the new run (and the user's file) is left.
  ASSERT_EQ(run(dir, eval_args(out, 1, "--overwrite")).status, 0);
  EXPECT_FALSE(fs::exists(out / "qtable.bin"));
  EXPECT_FALSE(fs::exists(out / "summary.md"));
  EXPECT_EQ(slurp(out / "notes.txt"), "kept");
  EXPECT_EQ(read_json(out / "run.json")["command"], "eval");
  std::map<std::string, std::string> files = files_of(out);
  files.erase("notes.txt");
  EXPECT_EQ(files.size(), 4u);  // episodes.csv, summary.json, run.json, .fieldcov.lock
}

TEST(RunDirCli, TheNextWriterRemovesStaleTemporaryFiles) {
  const TestDir dir;
  const fs::path out = dir / "run";
  // What a writer killed during its renames leaves: its temporary files, and no run.json.
  spit(out / ".summary.json.fieldcov-99999-3.tmp", "{\"half");
  spit(out / "episodes.csv.tmp", "episode,st");  // the name earlier versions used
  ASSERT_EQ(run(dir, eval_args(out, 1)).status, 0);
  EXPECT_FALSE(fs::exists(out / ".summary.json.fieldcov-99999-3.tmp"));
  EXPECT_FALSE(fs::exists(out / "episodes.csv.tmp"));
  expect_manifest_matches(out);
}

TEST(RunDirCli, SameSeedSameFilesInFreshFolders) {
  const TestDir dir;
  for (const char* name : {"one", "two"})
    ASSERT_EQ(run(dir, eval_args(dir / name, 7)).status, 0);
  // Only run.json carries times.
  EXPECT_EQ(slurp(dir / "one" / "episodes.csv"), slurp(dir / "two" / "episodes.csv"));
  EXPECT_EQ(read_json(dir / "one" / "run.json")["files"], read_json(dir / "two" / "run.json")["files"]);
}

// --- every file argument: a folder, a FIFO and /dev/zero exit 2 at once ---

TEST(RunDirCli, NonRegularFileArgumentsExitTwoAtOnce) {
  const TestDir dir;
  const std::string fifo = (dir / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directories(dir / "folder.toml");
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"/dev/zero", "it is not a regular file"},
      {fifo, "it is not a regular file"},
      {(dir / "folder.toml").string(), "it is a directory"}};
  const std::string p = quote(kPaper);
  const std::vector<std::string> commands = {
      "train X --quiet --out " + quote(dir / "t"),
      "validate X",
      "render X --out " + quote(dir / "r.png"),
      "eval " + p + " --policy X --episodes 1 --out " + quote(dir / "e"),
      "replay " + p + " --actions X --out " + quote(dir / "trace.csv"),
      "sweep X --out " + quote(dir / "s") + " --quiet",
      "paper --scenario X --seeds 1 --out " + quote(dir / "p") + " --quiet",
  };
  auto timed = [&](const std::string& args, Result* r) {
    const auto t0 = std::chrono::steady_clock::now();
    *r = run(dir, args);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  // Starting the process alone (shared libraries) can take a good part of a second on a loaded
  // machine: each refusal must come within a second of that.
  Result version;
  const double startup = timed("--version", &version);
  for (const auto& [file, why] : bad) {
    for (std::string args : commands) {
      const std::string quoted = quote(file);
      args.replace(args.find(" X") + 1, 1, quoted);
      Result r;
      const double seconds = timed(args, &r);
      SCOPED_TRACE(args);
      expect_bad_input(r, {file, why});
      EXPECT_LT(seconds, startup + 1.0);
    }
  }
}

// --- location tables know their field ---

TEST(RunDirCli, ALocationTableIsRefusedOnAnotherField) {
  const TestDir dir;
  ASSERT_EQ(run(dir, "train " + quote(kPaper) +
                         " --set learner.state=location --episodes 3 --no-figures --quiet --out " +
                         quote(dir / "loc"))
                .status,
            0);
  const std::string table = quote(dir / "loc" / "qtable.bin");
  EXPECT_EQ(run(dir, "eval " + quote(kPaper) + " --policy " + table +
                         " --episodes 1 --max-steps 50")
                .status,
            0);
  const std::string empty = quote(std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/empty-12x12.toml");
  expect_bad_input(run(dir, "eval " + empty + " --policy " + table + " --episodes 1"),
                   {"qtable.field", "a location-state table trained on a 12 x 12 field",
                    "does not fit this 12 x 12 field"});
  // Observation tables stay portable.
  ASSERT_EQ(run(dir, "train " + quote(kPaper) + " --episodes 3 --no-figures --quiet --out " +
                         quote(dir / "obs"))
                .status,
            0);
  EXPECT_EQ(run(dir, "eval " + empty + " --policy " + quote(dir / "obs" / "qtable.bin") +
                         " --episodes 1 --max-steps 50")
                .status,
            0);
}

}  // namespace
}  // namespace fieldcov::app
