// Sweeps honour the learner: `learner.state` varied as any scenario key, and the sweep axis
// `learner = ["paper", "tuned"]`, each trial equal to `fieldcov train` with the same settings.
#include <algorithm>
#include <filesystem>
#include <ostream>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.h"
#include "support/tmpdir.h"

namespace fieldcov::testing {
namespace {

// The training figures both `fieldcov train` (summary.json) and a sweep (results.csv) report.
struct Figures {
  std::string steps_max, steps_min, q_states, greedy_steps;
  double avg_after_500 = 0.0;
  auto tie() const { return std::tie(steps_max, steps_min, q_states, greedy_steps, avg_after_500); }
  bool operator==(const Figures& o) const { return tie() == o.tie(); }
  bool operator<(const Figures& o) const { return tie() < o.tie(); }
};

std::ostream& operator<<(std::ostream& out, const Figures& f) {
  return out << "max " << f.steps_max << " min " << f.steps_min << " avg " << f.avg_after_500
             << " states " << f.q_states << " greedy " << f.greedy_steps;
}

// results.csv rows by the value of column `by`.
std::map<std::string, Figures> sweep_figures(const fs::path& csv, const std::string& by) {
  const std::vector<std::string> rows = lines(slurp(csv));
  EXPECT_GE(rows.size(), 2u);
  if (rows.empty()) return {};
  const std::vector<std::string> head = fields(rows[0]);
  auto column = [&](const std::string& name) {
    const auto it = std::find(head.begin(), head.end(), name);
    EXPECT_NE(it, head.end()) << name << " in " << rows[0];
    return static_cast<std::size_t>(it - head.begin());
  };
  std::map<std::string, Figures> out;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::vector<std::string> f = fields(rows[i]);
    Figures g;
    g.steps_max = f[column("train_steps_max")];
    g.steps_min = f[column("train_steps_min")];
    g.avg_after_500 = std::stod(f[column("train_steps_avg_after_500")]);
    g.q_states = f[column("q_states")];
    g.greedy_steps = f[column("steps")];  // empty when the greedy episode did not complete
    out[f[column(by)]] = g;
  }
  return out;
}

// summary.json of a `fieldcov train` run.
Figures train_figures(const fs::path& summary) {
  const nlohmann::json j = nlohmann::json::parse(slurp(summary));
  Figures g;
  g.steps_max = std::to_string(j.at("steps_max").get<long long>());
  g.steps_min = std::to_string(j.at("steps_min").get<long long>());
  g.avg_after_500 = j.at("steps_avg_after_500").get<double>();
  g.q_states = std::to_string(j.at("q_states").get<long long>());
  g.greedy_steps = j.at("final_greedy_steps").is_null()
                       ? std::string()
                       : std::to_string(j.at("final_greedy_steps").get<long long>());
  return g;
}

// A sweep file on the paper's field, 2 robots, seed 3, 150 episodes, with `vary`.
std::string sweep_text(const std::string& vary) {
  return "name = \"learner-axis\"\nscenario = \"" + kPaper +
         "\"\nseeds = [3]\n[vary]\n" + vary +
         "\n[set]\n\"robots.count\" = 2\n\"learner.episodes\" = 150\n[eval]\nepisodes = 1\n";
}

const std::vector<std::string> kDesigns = {"observation", "location", "observation+direction",
                                           "observation+claimed"};

TEST(SweepLearner, StateDesignsGiveFourResultSetsEachEqualToTrain) {
  const TestDir dir;
  spit(dir / "designs.toml",
       sweep_text("\"learner.state\" = [\"observation\", \"location\", \"observation+direction\", "
                  "\"observation+claimed\"]"));
  const Result sweep = run(dir.path(), "sweep designs.toml --jobs 2 --quiet --out sweep");
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  const auto by_design = sweep_figures(dir.path() / "sweep/results.csv", "learner.state");
  ASSERT_EQ(by_design.size(), 4u);

  std::set<Figures> distinct;
  for (std::size_t i = 0; i < kDesigns.size(); ++i) {
    const std::string& design = kDesigns[i];
    ASSERT_TRUE(by_design.count(design)) << design;
    distinct.insert(by_design.at(design));
    const std::string out = "t-" + std::to_string(i);
    const Result train = run(dir.path(), "train " + quote(kPaper) +
                                             " --robots 2 --episodes 150 --seed 3 --quiet --set " +
                                             quote("learner.state=" + design) + " --out " + out);
    ASSERT_EQ(train.status, 0) << train.err;
    const fs::path summary = dir.path() / out / "summary.json";
    EXPECT_EQ(by_design.at(design), train_figures(summary)) << design;
    EXPECT_EQ(nlohmann::json::parse(slurp(summary)).at("learner").at("state"), design);
  }
  // Four designs, four different trainings (the bug: every one trained the paper's window).
  EXPECT_EQ(distinct.size(), 4u);
}

TEST(SweepLearner, LearnerAxisEqualsTrainWithLearnerFlag) {
  const TestDir dir;
  spit(dir / "learners.toml", sweep_text("learner = [\"paper\", \"tuned\"]"));
  const Result sweep = run(dir.path(), "sweep learners.toml --jobs 2 --quiet --out sweep");
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  const auto by_learner = sweep_figures(dir.path() / "sweep/results.csv", "learner");
  ASSERT_EQ(by_learner.size(), 2u);
  for (const std::string name : {"paper", "tuned"}) {
    ASSERT_TRUE(by_learner.count(name)) << name;
    // --episodes 150 is explicit, as the sweep's [set] "learner.episodes": it wins over the
    // tuned learner's 3000 in both.
    const Result train = run(dir.path(), "train " + quote(kPaper) +
                                           " --robots 2 --episodes 150 --seed 3 --quiet --learner " +
                                           name + " --out t-" + name);
    ASSERT_EQ(train.status, 0) << train.err;
    EXPECT_EQ(by_learner.at(name), train_figures(dir.path() / ("t-" + name) / "summary.json"))
        << name;
  }
  EXPECT_NE(by_learner.at("paper"), by_learner.at("tuned"));
}

TEST(SweepLearner, PaperTrialsKeepTheirDescriptionOthersNameTheirLearner) {
  const TestDir dir;
  spit(dir / "mixed.toml",
       sweep_text("learner = [\"paper\", \"tuned\"]\n\"learner.state\" = [\"observation\", "
                  "\"location\"]"));
  const Result sweep = run(dir.path(), "sweep mixed.toml --jobs 2 --quiet --out sweep");
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  int with_learner = 0, without = 0;
  for (const auto& entry : fs::directory_iterator(dir.path() / "sweep/trials")) {
    const nlohmann::json j = nlohmann::json::parse(slurp(entry.path()));
    const nlohmann::json& d = j.at("description");
    if (d.contains("learner")) {
      ++with_learner;
      // The tuned learner trains its own state whatever learner.state says.
      if (d["learner"]["name"] == "tuned") {
        EXPECT_EQ(d["learner"]["state"], "observation+claimed");
      } else {
        EXPECT_EQ(d["learner"]["name"], "paper");
        EXPECT_EQ(d["learner"]["state"], "location");
      }
    } else {
      ++without;  // the paper's learner on the paper's state: the description sweeps always had
    }
  }
  EXPECT_EQ(without, 1);
  EXPECT_EQ(with_learner, 3);
}

}  // namespace
}  // namespace fieldcov::testing
