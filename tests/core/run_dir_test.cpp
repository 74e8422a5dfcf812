// Run folders as transactions (core/run_dir.h): the lock, the refusal of a folder holding
// another run, --overwrite, resume, stale temporary files, and run.json's checksums; and the
// unique temporary names of write_file_atomic under concurrent writers.
#include "core/run_dir.h"

#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "core/error.h"
#include "core/io.h"
#include "support/expect.h"
#include "support/input_error.h"
#include "support/tmpdir.h"

namespace fieldcov::core {
namespace {

namespace fs = std::filesystem;
using testing::files_of;
using testing::input_error;
using testing::slurp;
using testing::spit;

CommandLine command(const std::string& name) {
  return CommandLine{name, {"fieldcov", name, "--out", "x"}};
}


TEST(RunDir, FinishWritesAManifestWithEveryFilesDigest) {
  const testing::TestDir dir;
  const fs::path out = dir / "run";
  {
    RunDir run(out.string(), command("train"), {});
    run.write("episodes.csv", "episode\n1\n");
    write_file_atomic((out / "trials" / "0123456789abcdef.json").string(), "{}");  // any writer
    spit(dir / "elsewhere.txt", "not in the folder");
    run.finish(RunStatus::Complete);
  }
  const std::optional<RunManifest> m = read_run_manifest(out.string());
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->status, "complete");
  EXPECT_EQ(m->command, "train");
  EXPECT_EQ(m->args, command("train").args);
  EXPECT_EQ(m->started.size(), 20u) << m->started;  // 2026-01-02T03:04:05Z
  EXPECT_EQ(m->ended.back(), 'Z');
  ASSERT_EQ(m->files.size(), 2u);
  for (const auto& [name, f] : m->files) {
    const std::string bytes = slurp(out / name);
    EXPECT_EQ(f.bytes, bytes.size()) << name;
    EXPECT_EQ(f.digest, digest_hex(bytes)) << name;
  }
  EXPECT_TRUE(m->files.count("trials/0123456789abcdef.json"));
}

TEST(RunDir, ASecondWriterIsRefusedNamingTheFirst) {
  const testing::TestDir dir;
  RunDir first((dir / "run").string(), command("eval"), {});
  const std::string error =
      input_error([&] { RunDir second((dir / "run").string(), command("eval"), {}); });
  EXPECT_HAS(error, "another fieldcov run is writing into this folder");
  EXPECT_HAS(error, "pid " + std::to_string(::getpid()));
  EXPECT_HAS(error, "fieldcov eval --out x");
}

TEST(RunDir, AFolderHoldingAnotherRunIsRefusedAndLeftAlone) {
  const testing::TestDir dir;
  const fs::path out = dir / "run";
  {
    RunDir run(out.string(), command("train"), {});
    run.write("episodes.csv", "old\n");
    run.write("qtable.bin", "old table");
    run.finish(RunStatus::Complete);
  }
  spit(out / "notes.txt", "the user's");
  const auto before = files_of(out);
  const std::string error = input_error([&] { RunDir again(out.string(), command("eval"), {}); });
  EXPECT_HAS(error, "holds a complete `train` run");
  EXPECT_HAS(error, "--overwrite");
  EXPECT_EQ(files_of(out), before);

  // --overwrite: the old run's files go, the user's stay.
  {
    RunDir run(out.string(), command("eval"), {.overwrite = true});
    run.write("episodes.csv", "new\n");
    run.finish(RunStatus::Complete);
  }
  EXPECT_FALSE(fs::exists(out / "qtable.bin"));
  EXPECT_EQ(slurp(out / "episodes.csv"), "new\n");
  EXPECT_EQ(slurp(out / "notes.txt"), "the user's");
  const auto m = read_run_manifest(out.string());
  EXPECT_EQ(m->command, "eval");
  EXPECT_EQ(m->files.size(), 1u);
}

TEST(RunDir, FieldcovFilesWithoutAManifestAreAnotherRun) {
  const testing::TestDir dir;
  spit(dir / "run" / "summary.json", "{}");
  spit(dir / "run" / "notes.txt", "");
  const std::string error =
      input_error([&] { RunDir run((dir / "run").string(), command("train"), {}); });
  EXPECT_HAS(error, "files of another fieldcov run (summary.json) and no run.json");
  // Only files fieldcov does not write: a fresh folder.
  spit(dir / "user" / "notes.txt", "");
  EXPECT_EQ(input_error([&] { RunDir run((dir / "user").string(), command("train"), {}); }), "");
}

TEST(RunDir, StaleTemporaryFilesOfAKilledWriterAreRemoved) {
  const testing::TestDir dir;
  const fs::path out = dir / "run";
  spit(out / ".episodes.csv.fieldcov-4242-0.tmp", "half");
  spit(out / "trials" / ".0123456789abcdef.json.fieldcov-4242-7.tmp", "half");
  spit(out / "summary.json.tmp", "half");  // the name earlier versions used
  spit(out / "mine.tmp", "the user's");
  RunDir run(out.string(), command("train"), {});
  EXPECT_FALSE(fs::exists(out / ".episodes.csv.fieldcov-4242-0.tmp"));
  EXPECT_FALSE(fs::exists(out / "trials" / ".0123456789abcdef.json.fieldcov-4242-7.tmp"));
  EXPECT_FALSE(fs::exists(out / "summary.json.tmp"));
  EXPECT_TRUE(fs::exists(out / "mine.tmp"));
}

TEST(RunDir, ResumeKeepsAnInterruptedRunOfTheSameCommand) {
  const testing::TestDir dir;
  const std::string out = (dir / "run").string();
  {
    RunDir run(out, command("train"), {});
    run.write("checkpoint.bin", "state");
    run.finish(RunStatus::Interrupted);
  }
  EXPECT_HAS(input_error([&] { RunDir r(out, command("train"), {}); }),
             "holds an interrupted `train` run");
  EXPECT_HAS(input_error([&] { RunDir r(out, command("eval"), {.resume = true}); }),
             "not a `eval` run to resume");
  {
    RunDir run(out, command("train"), {.resume = true});
    ASSERT_TRUE(run.resumed().has_value());
    EXPECT_EQ(run.resumed()->status, "interrupted");
    EXPECT_EQ(slurp(dir / "run" / "checkpoint.bin"), "state");
    run.write("qtable.bin", "table");
    run.finish(RunStatus::Complete);
  }
  const auto m = read_run_manifest(out);
  EXPECT_EQ(m->status, "complete");
  EXPECT_EQ(m->files.size(), 2u);  // the kept file and the new one
  // A complete run is not resumed unless asked (a sweep's rerun).
  EXPECT_HAS(input_error([&] { RunDir r(out, command("train"), {.resume = true}); }),
             "nothing to resume");
  EXPECT_EQ(input_error([&] {
              RunDir r(out, command("train"), {.resume = true, .resume_complete = true});
            }),
            "");
}

TEST(RunDir, ARunThatEndsWithoutFinishing) {
  const testing::TestDir dir;
  const std::string out = (dir / "run").string();
  { RunDir run(out, command("eval"), {}); }  // e.g. bad input found after the lock
  EXPECT_FALSE(fs::exists(dir / "run" / "run.json"));
  EXPECT_EQ(input_error([&] { RunDir r(out, command("eval"), {}); }), "");
  {
    RunDir run(out, command("eval"), {});
    run.write("episodes.csv", "1\n");
    // While running, run.json says so (a killed run is recognised by it).
    EXPECT_EQ(read_run_manifest(out)->status, "running");
  }  // an exception after the first file
  EXPECT_EQ(read_run_manifest(out)->status, "interrupted");
  EXPECT_EQ(read_run_manifest(out)->files.size(), 1u);
}

TEST(RunDir, AFileIsNotAFolder) {
  const testing::TestDir dir;
  spit(dir / "file", "");
  EXPECT_HAS(input_error([&] { RunDir r((dir / "file").string(), command("eval"), {}); }),
             "the run folder is not a directory");
}

TEST(WriteFileAtomic, ConcurrentWritersOfOneFileNeverFail) {
  const testing::TestDir dir;
  const std::string path = (dir / "summary.json").string();
  std::vector<std::jthread> writers;
  std::atomic<int> failures{0};
  for (int t = 0; t < 8; ++t) {
    writers.emplace_back([&, t] {
      for (int k = 0; k < 50; ++k) {
        try {
          write_file_atomic(path, std::string(1000, static_cast<char>('a' + t)));
        } catch (const std::exception&) {
          ++failures;
        }
      }
    });
  }
  writers.clear();
  EXPECT_EQ(failures.load(), 0);
  const std::string text = slurp(path);
  ASSERT_EQ(text.size(), 1000u);
  EXPECT_EQ(text, std::string(1000, text[0]));  // one writer's bytes, never a mix
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename(), "summary.json");  // no temporary file left
}

TEST(WriteFileAtomic, TemporaryNames) {
  EXPECT_TRUE(is_atomic_temporary(".episodes.csv.fieldcov-123-0.tmp"));
  EXPECT_FALSE(is_atomic_temporary("episodes.csv.tmp"));
  EXPECT_FALSE(is_atomic_temporary(".x.fieldcov-12a-0.tmp"));
  EXPECT_FALSE(is_atomic_temporary(".x.fieldcov--0.tmp"));
  EXPECT_FALSE(is_atomic_temporary("mine.tmp"));
}

}  // namespace
}  // namespace fieldcov::core
