// Limited communication's merge of what changed (env/knowledge.h) against today's merge of every
// cell (merge_knowledge, GridWorldConfig::full_merge), joint step by joint step: the same
// knowledge bitmaps, messages, bytes, observations and coverage, on several fields, ranges, with
// and without line of sight and with failures.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/scenario.h"
#include "env/grid_world.h"
#include "env/knowledge.h"
#include "env/realism.h"
#include "support/paper_field.h"

namespace fieldcov::env {
namespace {

core::Scenario library(const std::string& file, std::vector<core::Override> set) {
  return core::load_scenario(std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/" + file, set);
}

// Runs both worlds `steps` joint steps with the same actions: random ones from a fixed stream,
// except that a robot whose observation (which reads its knowledge) shows an uncovered cell
// right of it moves right, so the knowledge steers the run. Asserts equality after every step.
void expect_same_merges(const core::Scenario& s, int steps) {
  GridWorldConfig full_config;
  full_config.full_merge = true;
  const GridWorld logged(s), full(s, full_config);
  GridState a, b;
  logged.reset(a);
  full.reset(b);
  ASSERT_FALSE(a.know.empty());
  const int n = logged.robots();
  std::vector<Action> act(static_cast<std::size_t>(n));
  std::vector<double> ra(act.size()), rb(act.size());
  core::Rng rng(7, "test");
  for (int t = 0; t < steps && !a.done; ++t) {
    for (int i = 0; i < n; ++i) {
      const auto key = logged.observe<1>(a, i);
      ASSERT_EQ(key, full.observe<1>(b, i)) << "step " << t << " robot " << i;
      const std::vector<discretizer::CellType> window = discretizer::decode(key, logged.delta());
      // The full window, row-major: the cell right of the centre.
      const std::size_t right =
          static_cast<std::size_t>(logged.delta()) * (2 * logged.delta() + 1) +
          static_cast<std::size_t>(logged.delta()) + 1;
      act[static_cast<std::size_t>(i)] = window[right] == discretizer::CellType::Uncovered
                                             ? Action::Right
                                             : static_cast<Action>(rng.below(4));
    }
    logged.step(a, act, ra);
    full.step(b, act, rb);
    ASSERT_EQ(a.know, b.know) << "step " << t;
    ASSERT_EQ(a.study, b.study) << "step " << t;
    ASSERT_EQ(a.visits, b.visits) << "step " << t;
    ASSERT_EQ(ra, rb) << "step " << t;
  }
  // The runs exchanged something: the comparison is not of two silent teams.
  EXPECT_GT(a.study.messages, 0);
  EXPECT_GT(a.study.bytes, 16 * a.study.messages / 2);
}

TEST(KnowledgeMerge, PaperFieldEveryRange) {
  for (const char* range : {"1.5", "3", "6", "100"}) {
    for (const char* los : {"false", "true"}) {
      SCOPED_TRACE(std::string("range ") + range + " line_of_sight " + los);
      expect_same_merges(library("paper-12x12.toml", {{"communication.range", range, ""},
                                                      {"communication.line_of_sight", los, ""},
                                                      {"sensing.radius", "2", ""}}),
                         400);
    }
  }
}

TEST(KnowledgeMerge, LargeFieldsManyRobotsWithFailures) {
  // field, robots, range, line of sight, failure rate, radius
  struct Case {
    const char* file;
    const char* robots;
    const char* range;
    const char* los;
    const char* rate;
    const char* radius;
  };
  for (const Case& c : {Case{"large/office-128.toml", "64", "8", "false", "0", "2"},
                        Case{"large/office-128.toml", "32", "8", "true", "0.01", "1"},
                        Case{"large/maze-64.toml", "16", "5", "true", "0", "2"}}) {
    SCOPED_TRACE(std::string(c.file) + " robots " + c.robots + " range " + c.range);
    expect_same_merges(library(c.file, {{"robots.count", c.robots, ""},
                                        {"communication.range", c.range, ""},
                                        {"communication.line_of_sight", c.los, ""},
                                        {"failures.rate", c.rate, ""},
                                        {"sensing.radius", c.radius, ""}}),
                       300);
  }
}

TEST(KnowledgeMerge, DirectlyAgainstTheFullMergeWhenGroupsChange) {
  // Four robots, knowledge built by hand; groups {0, 1}, then {1, 2}, then {0, 1, 2, 3}: each
  // merge must give the union of the members' bitmaps and count the bytes as merge_knowledge.
  constexpr int kRobots = 4;
  constexpr std::size_t kCells = 16;
  std::vector<std::uint8_t> know(kRobots * kCells, 0), ref;
  KnowledgeLog log;
  log.reset(kRobots);
  std::int64_t bytes = 0, ref_bytes = 0;
  std::vector<std::uint8_t> scratch;
  std::vector<std::uint32_t> top;
  const std::vector<std::vector<int>> groups = {{0, 0, 2, 3}, {0, 1, 1, 3}, {0, 0, 0, 0}};
  for (std::size_t round = 0; round < groups.size(); ++round) {
    for (int i = 0; i < kRobots; ++i) {
      learn_own(know, kCells, log, i, static_cast<std::int32_t>((3 * i + 5 * round) % kCells));
      learn_own(know, kCells, log, i, static_cast<std::int32_t>((7 * i + round) % kCells));
    }
    ref = know;
    ref_bytes = bytes;
    merge_knowledge(kRobots, kCells, groups[round], ref, scratch, ref_bytes);
    merge_knowledge_logged(kRobots, kCells, groups[round], know, log, top, bytes);
    ASSERT_EQ(know, ref) << "round " << round;
    ASSERT_EQ(bytes, ref_bytes) << "round " << round;
  }
  // After the last round everyone knows everything anyone learned.
  for (int i = 1; i < kRobots; ++i) {
    EXPECT_TRUE(std::equal(know.begin(), know.begin() + kCells, know.begin() + i * kCells));
  }
  EXPECT_GT(bytes, 0);
}

}  // namespace
}  // namespace fieldcov::env
