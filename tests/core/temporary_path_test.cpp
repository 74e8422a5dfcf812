// core::temporary_path_for: names no two writers share, in the target's folder, recognised as
// temporary (so a run folder's next writer removes those a killed writer left).
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "core/io.h"

namespace fieldcov::core {
namespace {

TEST(TemporaryPath, UniqueInTheTargetsFolderAndRecognisedAsTemporary) {
  std::set<std::string> seen;
  for (int i = 0; i < 100; ++i) {
    const std::string p = temporary_path_for("out/videos/run.mp4");
    EXPECT_TRUE(seen.insert(p).second) << p << " given twice";
    const std::filesystem::path path(p);
    EXPECT_EQ(path.parent_path(), std::filesystem::path("out/videos"));
    EXPECT_TRUE(is_atomic_temporary(path.filename().string())) << p;
    EXPECT_TRUE(path.filename().string().starts_with(".run.mp4.")) << p;
  }
  EXPECT_FALSE(is_atomic_temporary("run.mp4.tmp.mp4")) << "the old fixed name is not ours";
}

}  // namespace
}  // namespace fieldcov::core
