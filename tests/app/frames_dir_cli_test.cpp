// `eval --frames DIR` writes a run folder (core/run_dir.h): a second recording into it is
// refused, and with --overwrite the earlier frames are removed first, so frames of two episodes
// never mix; the frames are listed in DIR/run.json.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.h"
#include "support/expect.h"

namespace fieldcov::app {
namespace {

namespace fs = std::filesystem;
using testing::expect_bad_input;
using testing::kPaper;
using testing::quote;
using testing::read_json;
using testing::Result;
using testing::run;
using testing::TestDir;

int pngs_in(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".png";
  return n;
}

std::string record(const TestDir& dir, int max_steps) {
  return "eval " + quote(kPaper) + " --policy random --episodes 1 --size 64x64 --max-steps " +
         std::to_string(max_steps) + " --frames " + quote(dir / "frames");
}

TEST(FramesDirCli, ASecondRecordingIsRefusedAndOverwriteNeverLeavesOldFrames) {
  const TestDir dir;
  ASSERT_EQ(run(dir, record(dir, 30)).status, 0);
  EXPECT_EQ(pngs_in(dir / "frames"), 31);
  const nlohmann::json m = read_json(dir / "frames" / "run.json");
  EXPECT_EQ(m["status"], "complete");
  EXPECT_EQ(m["files"].size(), 31u) << m.dump(2);
  EXPECT_TRUE(m["files"].contains("frame_00030.png"));

  expect_bad_input(run(dir, record(dir, 10)), {"frames", "--overwrite"});
  EXPECT_EQ(pngs_in(dir / "frames"), 31) << "the refused run left the folder as it was";

  const Result r = run(dir, record(dir, 10) + " --overwrite");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(pngs_in(dir / "frames"), 11) << "frames 11..30 of the first recording are gone";
  EXPECT_FALSE(fs::exists(dir / "frames" / "frame_00030.png"));
  EXPECT_EQ(read_json(dir / "frames" / "run.json")["files"].size(), 11u);
}

TEST(FramesDirCli, FramesIntoTheOutFolderAreOneRun) {
  const TestDir dir;
  const Result r = run(dir, "eval " + quote(kPaper) +
                                " --policy random --episodes 1 --size 64x64 --max-steps 5 --frames " +
                                quote(dir / "run") + " --out " + quote(dir / "run"));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json m = read_json(dir / "run" / "run.json");
  EXPECT_TRUE(m["files"].contains("episodes.csv")) << m.dump(2);
  EXPECT_TRUE(m["files"].contains("frame_00005.png")) << m.dump(2);
}

}  // namespace
}  // namespace fieldcov::app
