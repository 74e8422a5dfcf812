// One set of TOML diagnostics: the same mistake (a typo'd key, a wrong type, a bad value, broken
// TOML) made in a scenario and in a sweep file is answered in the same words, with file, line,
// column and key. And the sweep's `learner` axis ("paper" | "tuned"), parsed like `policy`.
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/scenario.h"
#include "study/sweep_file.h"

namespace fieldcov::study {
namespace {

// Sweep texts are parsed as if they were this file: its folder holds no file, but the scenario
// path below resolves from it to the repository's paper scenario, so nothing need be written.
const std::string kSweepPath = std::string(FIELDCOV_SOURCE_DIR) + "/tests/study/sweep.toml";
const std::string kScenarioLine = "scenario = \"../../scenarios/paper-12x12.toml\"\n";

// Lines 1-6: a 4 x 3 map with one start; scenario tests append sections from line 7 on.
const std::string kMiniMap = "[field]\nmap = \"\"\"\n####\n#1.#\n####\n\"\"\"\n";

// An error message cut into its parts: "FILE:LINE:COLUMN: KEY: BODY".
struct Message {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key;
  std::string body;
};

Message split(const std::string& what) {
  static const std::regex kForm(R"(^(.*):([0-9]+):([0-9]+): ([^ :]+): (.*)$)");
  std::smatch m;
  if (!std::regex_match(what, m, kForm)) {
    ADD_FAILURE() << "not FILE:LINE:COLUMN: KEY: BODY: " << what;
    return {};
  }
  return {m[1], std::stoi(m[2]), std::stoi(m[3]), m[4], m[5]};
}

template <class F>
Message error_of(F&& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return split(e.what());
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

Message scenario_error(const std::string& text) {
  return error_of([&] { (void)core::load_scenario_string(text, "test.toml"); });
}

Message sweep_error(const std::string& text) {
  return error_of([&] { (void)parse_sweep_string(kScenarioLine + text, kSweepPath); });
}

// --- the same mistake, the same answer -----------------------------------------------------

TEST(SweepDiagnostics, TypoedKeyGetsTheSameDidYouMean) {
  const Message s = scenario_error(kMiniMap + "[learner]\nepisode = 10\n");
  const Message w = sweep_error("[eval]\nepisode = 2\n");
  EXPECT_EQ(s.file, "test.toml");
  EXPECT_EQ(w.file, kSweepPath);
  EXPECT_EQ(std::pair(s.line, s.column), std::pair(8, 1));
  EXPECT_EQ(std::pair(w.line, w.column), std::pair(3, 1));
  EXPECT_EQ(s.key, "learner.episode");
  EXPECT_EQ(w.key, "eval.episode");
  // The whole answer is one template: the key's table, then the name it is close to.
  EXPECT_EQ(s.body, "unknown key; did you mean 'learner.episodes'?");
  EXPECT_EQ(w.body, "unknown key; did you mean 'eval.episodes'?");

  // At the top level too.
  const Message top_s = scenario_error("sede = 3\n" + kMiniMap);
  const Message top_w = sweep_error("sedes = 3\n");
  EXPECT_EQ(top_s.key, "sede");
  EXPECT_EQ(top_s.body, "unknown key; did you mean 'seed'?");
  EXPECT_EQ(top_w.key, "sedes");
  EXPECT_EQ(top_w.body, "unknown key; did you mean 'seeds'?");
}

TEST(SweepDiagnostics, WrongTypeNamesTheTypeAndTheValue) {
  // `name` is a string in both formats: the very same words.
  const Message s = scenario_error("name = 5\n" + kMiniMap);
  const Message w = sweep_error("name = 5\n");
  EXPECT_EQ(std::pair(s.line, s.column), std::pair(1, 8));
  EXPECT_EQ(std::pair(w.line, w.column), std::pair(2, 8));
  EXPECT_EQ(s.key, "name");
  EXPECT_EQ(w.key, "name");
  EXPECT_EQ(s.body, "expected a string, got integer 5");
  EXPECT_EQ(w.body, s.body);

  // An integer given as a string: "expected an integer..., got string "ten"" in both.
  const Message si = scenario_error(kMiniMap + "[learner]\nepisodes = \"ten\"\n");
  const Message wi = sweep_error("[eval]\nepisodes = \"ten\"\n");
  EXPECT_EQ(si.key, "learner.episodes");
  EXPECT_EQ(wi.key, "eval.episodes");
  const std::regex form(R"(^expected an integer.*, got string "ten"$)");
  EXPECT_TRUE(std::regex_match(si.body, form)) << si.body;
  EXPECT_TRUE(std::regex_match(wi.body, form)) << wi.body;

  // A table where a value belongs: the type alone.
  const Message st = scenario_error(kMiniMap + "[robots]\ncount = {a = 1}\n");
  const Message wt = sweep_error("seeds = {a = 1}\n");
  EXPECT_TRUE(st.body.ends_with(", got table")) << st.body;
  EXPECT_TRUE(wt.body.ends_with(", got table")) << wt.body;
}

TEST(SweepDiagnostics, BadChoiceGetsTheChoicesAndADidYouMean) {
  const Message s = scenario_error(kMiniMap + "[sensing]\nshape = \"squre\"\n");
  const Message w = sweep_error("[set]\npolicy = \"randm\"\n");
  EXPECT_EQ(std::pair(s.line, s.column), std::pair(8, 9));
  EXPECT_EQ(std::pair(w.line, w.column), std::pair(3, 10));
  EXPECT_EQ(s.key, "sensing.shape");
  EXPECT_EQ(w.key, "policy");
  EXPECT_EQ(s.body, "expected \"square\" or \"disc\", got \"squre\"; did you mean 'square'?");
  EXPECT_EQ(w.body,
            "expected \"qlearning\", \"random\", \"frontier\" or \"planner\", got \"randm\"; did "
            "you mean 'random'?");

  // Not a string at all: the choices, then the type and value.
  const Message st = scenario_error(kMiniMap + "[learner]\nstate = 2\n");
  const Message wt = sweep_error("[vary]\nworld = [2]\n");
  const std::regex form(R"(^expected "[^"]+"(, "[^"]+")* or "[^"]+", got integer 2$)");
  EXPECT_TRUE(std::regex_match(st.body, form)) << st.body;
  EXPECT_TRUE(std::regex_match(wt.body, form)) << wt.body;
}

TEST(SweepDiagnostics, OutOfRangeShowsTheValueAlone) {
  const Message s = scenario_error(kMiniMap + "[learner]\nepisodes = 0\n");
  const Message w = sweep_error("[eval]\nepisodes = 0\n");
  EXPECT_EQ(s.body, "expected >= 1, got 0");
  EXPECT_EQ(w.body, "expected an integer from 1 to 100000, got 0");

  const Message ss = scenario_error("seed = -1\n" + kMiniMap);
  const Message ws = sweep_error("seeds = [1, -2]\n");
  EXPECT_EQ(ss.key, "seed");
  EXPECT_EQ(ws.key, "seeds");
  EXPECT_TRUE(ss.body.ends_with(", got -1")) << ss.body;
  EXPECT_TRUE(ws.body.ends_with(", got -2")) << ws.body;
}

TEST(SweepDiagnostics, BrokenTomlIsAnsweredAlike) {
  auto what = [](auto&& f) -> std::string {
    try {
      f();
    } catch (const core::InputError& e) {
      return e.what();
    }
    return "";
  };
  const std::string s = what([] { (void)core::load_scenario_string("a = [1,\n", "test.toml"); });
  const std::string w = what([] { (void)parse_sweep_string("a = [1,\n", kSweepPath); });
  ASSERT_TRUE(s.starts_with("test.toml:")) << s;
  ASSERT_TRUE(w.starts_with(kSweepPath + ":")) << w;
  // The same position and words after the file name.
  EXPECT_EQ(s.substr(s.find(':')), w.substr(kSweepPath.size()));
  EXPECT_NE(s.find(": invalid TOML: "), std::string::npos) << s;
}

// --- the learner axis ----------------------------------------------------------------------

TEST(SweepLearnerAxis, Names) {
  EXPECT_STREQ(learner_name(LearnerKind::Paper), "paper");
  EXPECT_STREQ(learner_name(LearnerKind::Tuned), "tuned");
}

TEST(SweepLearnerAxis, VariedGivesOneConfigurationPerLearner) {
  const SweepSpec spec = parse_sweep_string(kScenarioLine +
                                                "[vary]\n"
                                                "learner = [\"paper\", \"tuned\"]\n"
                                                "\"learner.alpha\" = [0.1, 0.2]\n",
                                            kSweepPath);
  ASSERT_EQ(spec.vary.size(), 2u);
  EXPECT_EQ(spec.vary[0].key, "learner");
  EXPECT_EQ(spec.vary[1].key, "learner.alpha");
  const std::vector<Configuration> configs = configurations(spec);
  ASSERT_EQ(configs.size(), 4u);
  EXPECT_EQ(configs[0].learner, LearnerKind::Paper);
  EXPECT_EQ(configs[1].learner, LearnerKind::Paper);
  EXPECT_EQ(configs[2].learner, LearnerKind::Tuned);
  EXPECT_EQ(configs[3].learner, LearnerKind::Tuned);
  EXPECT_EQ(configs[2].values[0].display, "tuned");
  EXPECT_EQ(configs[2].values[0].text, "\"tuned\"");
  // The axis is the sweep's own: not a scenario override. learner.alpha still is one.
  for (const Configuration& c : configs) {
    ASSERT_EQ(c.overrides.size(), 1u);
    EXPECT_EQ(c.overrides[0].key, "learner.alpha");
    EXPECT_EQ(c.world, WorldKind::Grid);
    EXPECT_EQ(c.policy, PolicyKind::QLearning);
  }
  EXPECT_EQ(configs[3].overrides[0].value, "0.2");
}

TEST(SweepLearnerAxis, SetFixesItBesideTheLearnerSection) {
  const SweepSpec spec = parse_sweep_string(kScenarioLine +
                                                "[set]\n"
                                                "learner = \"tuned\"\n"
                                                "\"learner.episodes\" = 30\n",
                                            kSweepPath);
  const std::vector<Configuration> configs = configurations(spec);
  ASSERT_EQ(configs.size(), 1u);
  EXPECT_EQ(configs[0].learner, LearnerKind::Tuned);
  ASSERT_EQ(configs[0].overrides.size(), 1u);
  EXPECT_EQ(configs[0].overrides[0].key, "learner.episodes");

  // [set.learner] (a table) is the scenario's learner section, not the axis.
  const SweepSpec section =
      parse_sweep_string(kScenarioLine + "[set.learner]\nalpha = 0.2\n", kSweepPath);
  const std::vector<Configuration> c2 = configurations(section);
  ASSERT_EQ(c2.size(), 1u);
  EXPECT_EQ(c2[0].learner, LearnerKind::Paper);
  ASSERT_EQ(c2[0].overrides.size(), 1u);
  EXPECT_EQ(c2[0].overrides[0].key, "learner.alpha");
}

TEST(SweepLearnerAxis, AbsentMeansThePaperLearnerAndNothingElseChanges) {
  const SweepSpec spec = parse_sweep_string(kScenarioLine +
                                                "seeds = 2\n"
                                                "[vary]\n"
                                                "policy = [\"qlearning\", \"random\"]\n"
                                                "[set]\n"
                                                "\"learner.episodes\" = 20\n",
                                            kSweepPath);
  const std::vector<Configuration> configs = configurations(spec);
  ASSERT_EQ(configs.size(), 2u);
  for (const Configuration& c : configs) {
    EXPECT_EQ(c.learner, LearnerKind::Paper);
    ASSERT_EQ(c.values.size(), 1u);
    EXPECT_EQ(c.values[0].key, "policy");
    ASSERT_EQ(c.overrides.size(), 1u);
    EXPECT_EQ(c.overrides[0].key, "learner.episodes");
  }
  EXPECT_EQ(Configuration{}.learner, LearnerKind::Paper);
}

TEST(SweepLearnerAxis, MisspeltValueIsRefusedWithASuggestion) {
  const Message v = sweep_error("[vary]\nlearner = [\"paper\", \"tunned\"]\n");
  EXPECT_EQ(v.file, kSweepPath);
  EXPECT_EQ(std::pair(v.line, v.column), std::pair(3, 21));
  EXPECT_EQ(v.key, "learner");
  EXPECT_EQ(v.body, "expected \"paper\" or \"tuned\", got \"tunned\"; did you mean 'tuned'?");

  const Message s = sweep_error("[set]\nlearner = \"tunned\"\n");
  EXPECT_EQ(std::pair(s.line, s.column), std::pair(3, 11));
  EXPECT_EQ(s.key, "learner");
  EXPECT_EQ(s.body, v.body);

  const Message t = sweep_error("[set]\nlearner = true\n");
  EXPECT_EQ(t.body, "expected \"paper\" or \"tuned\", got boolean true");

  const Message d = sweep_error("[vary]\nlearner = [\"tuned\", \"tuned\"]\n");
  EXPECT_EQ(d.key, "vary.learner");
  EXPECT_EQ(d.body, "duplicate value \"tuned\"");

  const Message both = sweep_error("[vary]\nlearner = [\"paper\"]\n[set]\nlearner = \"tuned\"\n");
  EXPECT_EQ(both.key, "set.learner");
  EXPECT_EQ(both.body.rfind("also varied at", 0), 0u) << both.body;
}

}  // namespace
}  // namespace fieldcov::study
