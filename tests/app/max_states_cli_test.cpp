// learner.max_states through the built binary: train, eval and sweep take it (in the scenario,
// with --set, in a sweep's [set]); train's summary.json and console line say how many states the
// table holds and when the cap was reached; bad values are bad input with one line naming the
// file, line, column and key.
#include <algorithm>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.h"

namespace fieldcov::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::expect_bad_input;
using testing::kPaper;
using testing::quote;
using testing::read_json;
using testing::Result;
using testing::run;
using testing::slurp;
using testing::spit;
using testing::TestDir;

TEST(MaxStatesCli, TrainReportsTheCapAndWhenItWasReached) {
  const TestDir dir;
  Result r = run(dir, "train " + quote(kPaper) +
                          " --episodes 20 --quiet --set learner.max_states=40 --out " +
                          quote(dir / "capped"));
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = read_json(dir / "capped/summary.json");
  EXPECT_EQ(j["q_states"], 40);
  EXPECT_EQ(j["q_states_cap"], 40);
  ASSERT_TRUE(j["q_states_cap_episode"].is_number_integer()) << j.dump();
  const int reached = j["q_states_cap_episode"].get<int>();
  EXPECT_GE(reached, 1);
  EXPECT_NE(r.out.find("40 Q-table states (learner.max_states 40 reached in episode " +
                       std::to_string(reached) + ":"),
            std::string::npos)
      << r.out;
  // episodes.csv: the states column (7th) reaches the cap in that episode and never exceeds it.
  const auto rows = testing::lines(slurp(dir / "capped/episodes.csv"));
  ASSERT_EQ(rows.size(), 21u);
  int first = 0;
  for (std::size_t e = 1; e < rows.size(); ++e) {
    const int states = std::stoi(testing::fields(rows[e])[6]);
    EXPECT_LE(states, 40) << rows[e];
    if (states == 40 && first == 0) first = static_cast<int>(e);
  }
  EXPECT_EQ(first, reached);

  // A cap the run never reaches: said so, and the run is the uncapped one's.
  r = run(dir, "train " + quote(kPaper) +
                   " --episodes 20 --quiet --set learner.max_states=1000000 --out " +
                   quote(dir / "high"));
  ASSERT_EQ(r.status, 0) << r.err;
  const json high = read_json(dir / "high/summary.json");
  EXPECT_TRUE(high["q_states_cap_episode"].is_null());
  EXPECT_NE(r.out.find("(learner.max_states 1000000 not reached)"), std::string::npos) << r.out;
  r = run(dir, "train " + quote(kPaper) + " --episodes 20 --quiet --out " + quote(dir / "plain"));
  ASSERT_EQ(r.status, 0) << r.err;
  const json plain = read_json(dir / "plain/summary.json");
  EXPECT_FALSE(plain.contains("q_states_cap")) << "no cap, no key";
  EXPECT_EQ(r.out.find("max_states"), std::string::npos) << r.out;
  EXPECT_EQ(high["q_states"], plain["q_states"]);
  EXPECT_EQ(slurp(dir / "high/qtable.bin"), slurp(dir / "plain/qtable.bin"));
  EXPECT_EQ(slurp(dir / "high/episodes.csv"), slurp(dir / "plain/episodes.csv"));
}

TEST(MaxStatesCli, EvalAndSweepTakeTheKey) {
  const TestDir dir;
  Result r = run(dir, "eval " + quote(kPaper) +
                          " --policy frontier --episodes 1 --set learner.max_states=10 --out " +
                          quote(dir / "e"));
  ASSERT_EQ(r.status, 0) << r.err;
  spit(dir / "s.toml", "scenario = \"" + kPaper +
                           "\"\nseeds = 1\n[vary]\n\"robots.count\" = [2, 3]\n[set]\n"
                           "\"learner.episodes\" = 20\n\"learner.max_states\" = 30\n");
  r = run(dir, "sweep " + quote(dir / "s.toml") + " --jobs 1 --quiet --out " + quote(dir / "s"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = testing::lines(slurp(dir / "s/results.csv"));
  ASSERT_EQ(rows.size(), 3u);
  const auto header = testing::fields(rows[0]);
  const auto column = std::find(header.begin(), header.end(), "q_states") - header.begin();
  ASSERT_LT(column, static_cast<long>(header.size()));
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(testing::fields(rows[i])[column], "30") << rows[i];
  }
}

TEST(MaxStatesCli, BadValuesAreBadInputNamingFileLineColumnAndKey) {
  const TestDir dir;
  const std::string head =
      "name = \"t\"\n[field]\nmap = \"\"\"\n####\n#1.#\n####\n\"\"\"\n[learner]\n";
  struct Case {
    std::string value, expected;
  };
  for (const Case& c : {Case{"-1", "an integer in [0, 1099511627776], got -1"},
                        Case{"1099511627777", "an integer in [0, 1099511627776]"},
                        Case{"2.5", "an integer, got float 2.5"},
                        Case{"\"all\"", "an integer, got string \"all\""}}) {
    SCOPED_TRACE(c.value);
    spit(dir / "bad.toml", head + "max_states = " + c.value + "\n");
    expect_bad_input(
        run(dir, "train " + quote(dir / "bad.toml") + " --quiet --out " + quote(dir / "never")),
        {"bad.toml:9:14: learner.max_states: expected " + c.expected});
    EXPECT_FALSE(fs::exists(dir / "never" / "summary.json"));
  }
  expect_bad_input(run(dir, "train " + quote(kPaper) + " --quiet --set learner.max_states=-5"),
                   {"--set learner.max_states=-5",
                    "learner.max_states: expected an integer in "
                    "[0, 1099511627776], got -5"});
}

}  // namespace
}  // namespace fieldcov::app
