// `fieldcov train --no-figures`: no learning-curve.png/.svg or coverage.png, summary.md still
// written, and the run's results byte for byte those of a run with figures.
#include <gtest/gtest.h>

#include <string>

#include "support/cli.h"

namespace fieldcov::testing {
namespace {

// summary.json without its two timing fields.
nlohmann::json untimed_summary(const fs::path& dir) {
  nlohmann::json j = read_json(dir / "summary.json");
  j.erase("train_seconds");
  j.erase("moves_per_second");
  return j;
}

TEST(NoFigures, SkipsTheFiguresOnlyAndChangesNoResult) {
  TestDir dir;
  const std::string common = "train " + quote(kPaper) + " --episodes 60 --seed 3 --quiet --out ";
  const Result with = run(dir, common + "with");
  const Result without = run(dir, common + "without --no-figures");
  ASSERT_EQ(with.status, 0) << with.err;
  ASSERT_EQ(without.status, 0) << without.err;
  for (const char* f : {"learning-curve.png", "learning-curve.svg", "coverage.png"}) {
    EXPECT_TRUE(fs::exists(dir / "with" / f)) << f;
    EXPECT_FALSE(fs::exists(dir / "without" / f)) << f;
  }
  EXPECT_TRUE(fs::exists(dir / "without" / "summary.md"));
  for (const char* f : {"episodes.csv", "qtable.bin"})
    EXPECT_EQ(slurp(dir / "with" / f), slurp(dir / "without" / f)) << f;
  EXPECT_EQ(untimed_summary(dir / "with"), untimed_summary(dir / "without"));
  // The report is the same up to the last line, which says that no figures were drawn.
  const std::vector<std::string> a = lines(with.out), b = lines(without.out);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_NE(a.back().find("learning-curve.png"), std::string::npos) << a.back();
  EXPECT_NE(b.back().find("--no-figures"), std::string::npos) << b.back();
}

}  // namespace
}  // namespace fieldcov::testing
