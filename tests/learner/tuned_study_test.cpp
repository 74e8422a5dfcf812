// Studies behind docs/tuned-learner.md. DISABLED_: they take minutes; run them with
//   test_learner --gtest_also_run_disabled_tests --gtest_filter='*Study*'
// FIELDCOV_STUDY (a comma-separated list of configuration names) limits the tuned study.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "core/layout.h"
#include "env/grid_world.h"
#include "learner/runner.h"
#include "support/paper_field.h"

namespace fieldcov::learner {
namespace {

struct Named {
  std::string name;
  LearnerOptions options;
};

// FIELDCOV_CUSTOM="state=2,beyond=1,qinit=5,alpha=0.1,gamma=0.9,epsilon=0.8,decay=0.99,
// episodes=1000,epsmin=0,evaleps=0": one more configuration, named "custom", for exploring.
LearnerOptions parse_custom(const std::string& text) {
  LearnerOptions o;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find(',', at), text.size());
    const std::string item = text.substr(at, end - at);
    const std::size_t eq = item.find('=');
    const std::string k = item.substr(0, eq);
    const double v = std::atof(item.substr(eq + 1).c_str());
    if (k == "state") o.state = static_cast<StateDesign>(static_cast<int>(v));
    if (k == "beyond") o.direction_beyond_window = v != 0.0;
    if (k == "qinit") o.q_init = v;
    if (k == "alpha") o.alpha = v;
    if (k == "gamma") o.gamma = v;
    if (k == "epsilon") o.epsilon = v;
    if (k == "decay") o.decay = v;
    if (k == "episodes") o.episodes = static_cast<int>(v);
    if (k == "epsmin") o.epsilon_min = v;
    if (k == "evaleps") o.eval_epsilon = v;
    at = end + 1;
  }
  return o;
}

// The ablation: each configuration adds or removes one change against `tuned`.
std::vector<Named> configurations() {
  std::vector<Named> c;
  c.push_back({"paper", paper_options()});
  c.push_back({"tuned", tuned_options()});
  if (const char* custom = std::getenv("FIELDCOV_CUSTOM")) c.push_back({"custom", parse_custom(custom)});
  return c;
}

bool selected(const std::string& name) {
  const char* env = std::getenv("FIELDCOV_STUDY");
  if (!env) return true;
  const std::string list = std::string(",") + env + ",";
  return list.find("," + name + ",") != std::string::npos;
}

TEST(TunedStudy, DISABLED_PaperFieldGreedyStepsPerRobotCount) {
  const core::Scenario s = testing::paper_scenario();
  const int seeds = std::getenv("FIELDCOV_SEEDS") ? std::atoi(std::getenv("FIELDCOV_SEEDS")) : 5;
  // FIELDCOV_FIRST_SEED: seeds first..first+seeds-1 (held-out seeds for a configuration chosen
  // on seeds 1..5).
  const int first =
      std::getenv("FIELDCOV_FIRST_SEED") ? std::atoi(std::getenv("FIELDCOV_FIRST_SEED")) : 1;
  for (const Named& cfg : configurations()) {
    if (!selected(cfg.name)) continue;
    std::printf("| %s |", cfg.name.c_str());
    for (int n = 1; n <= 5; ++n) {
      const env::GridWorld world(s, {.robots = n, .delta = 2});
      double sum = 0.0;
      int done = 0;
      double secs = 0.0;
      double states = 0.0;
      double moves = 0.0;
      for (int seed = first; seed < first + seeds; ++seed) {
        TrainOptions o;
        o.learner = s.learner;
        o.seed = static_cast<std::uint64_t>(seed);
        o.greedy_max_steps = 1000;
        o.variant = cfg.options;
        AnyQTable t = make_qtable(2, 4);
        const TrainResult r = train_grid(world, o, t);
        secs += r.train_seconds;
        moves += static_cast<double>(r.moves);
        states += static_cast<double>(table_states(t)) / seeds;
        if (r.greedy.completed) {
          ++done;
          sum += static_cast<double>(r.greedy.steps);
        }
      }
      const double mean = done ? sum / done : NAN;
      std::printf(" %.1f (%d/%d, %.2fx, %.0f st) |", mean, done, seeds,
                  mean / world.bounds().parity, states);
      if (std::getenv("FIELDCOV_RATE")) std::printf(" %.1f M moves/s |", moves / secs / 1e6);
      std::fflush(stdout);
    }
    std::printf("\n");
  }
}

// The claimed-direction state followed blindly (an untrained claimed table: every state is new,
// so its greedy move is the pointed one): paper field N = 2..5 and 50 random layouts (the
// generalisation check's seeds) with N = 3 and 5. docs/tuned-learner.md, "follower" rows.
TEST(TunedStudy, DISABLED_ClaimedFollowerOnPaperFieldAndRandomLayouts) {
  std::printf("| follower | paper field N = 2..5:");
  for (int n = 2; n <= 5; ++n) {
    const env::GridWorld world(testing::paper_scenario(), {.robots = n, .delta = 2});
    AnyQTable t = make_qtable(2, 4, StateDesign::ObservationClaimed);
    const EpisodeStats g = greedy_episode_grid(world, t, 2000);
    std::printf(" %lld%s", static_cast<long long>(g.steps), g.completed ? "" : " (cap)");
  }
  const core::Scenario base =
      core::load_scenario(FIELDCOV_SOURCE_DIR "/scenarios/random-12x12.toml");
  for (const int n : {3, 5}) {
    double sum = 0.0, ratio = 0.0;
    int done = 0;
    for (int l = 0; l < 50; ++l) {
      const core::Scenario s = core::with_layout_seed(base, 100000 + static_cast<unsigned>(l));
      const env::GridWorld world(s, {.robots = n, .delta = 2});
      AnyQTable t = make_qtable(2, 4, StateDesign::ObservationClaimed);
      const EpisodeStats g = greedy_episode_grid(world, t, 2000);
      if (!g.completed) continue;
      ++done;
      sum += static_cast<double>(g.steps);
      ratio += static_cast<double>(g.steps) / static_cast<double>(world.bounds().parity);
    }
    std::printf(" | random layouts N = %d: %d/50, %.2f steps, %.3fx parity", n, done, sum / done,
                ratio / done);
  }
  std::printf(" |\n");
}

// An empty walled field of side m with robots 1..3 in the top row.
core::Scenario empty_field(int m) {
  std::string map;
  for (int r = 0; r < m; ++r) {
    for (int c = 0; c < m; ++c) {
      const bool wall = r == 0 || c == 0 || r == m - 1 || c == m - 1;
      map += wall ? '#' : (r == 1 && c >= 1 && c <= 3) ? static_cast<char>('0' + c) : '.';
    }
    map += '\n';
  }
  return testing::map_scenario(map, "[robots]\ncount = 3\n[sensing]\nradius = 2\n");
}

// First episode whose trailing 50-episode mean of steps is within 10 % of the mean of the last
// 100 episodes (the plateau).
int episodes_to_convergence(const TrainResult& r) {
  const auto& e = r.episodes;
  const std::size_t n = e.size();
  double plateau = 0.0;
  for (std::size_t i = n - 100; i < n; ++i) plateau += static_cast<double>(e[i].steps) / 100.0;
  double window = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    window += static_cast<double>(e[i].steps);
    if (i >= 50) window -= static_cast<double>(e[i - 50].steps);
    if (i >= 49 && window / 50.0 <= 1.1 * plateau) return static_cast<int>(i + 1);
  }
  return static_cast<int>(n);
}

TEST(LocationStudy, DISABLED_TableStatesAndConvergenceAgainstFieldSize) {
  const int seeds = std::getenv("FIELDCOV_SEEDS") ? std::atoi(std::getenv("FIELDCOV_SEEDS")) : 3;
  std::printf("| field | free cells | state | Q states | episodes to convergence | plateau steps |"
              " greedy steps (completed) |\n");
  for (const int m : {12, 24, 48, 64}) {
    const core::Scenario s = empty_field(m);
    const env::GridWorld world(s);
    for (const StateDesign d : {StateDesign::Location, StateDesign::Observation}) {
      double states = 0.0, conv = 0.0, plateau = 0.0, greedy = 0.0;
      int done = 0;
      for (int seed = 1; seed <= seeds; ++seed) {
        TrainOptions o;
        o.learner = s.learner;
        o.seed = static_cast<std::uint64_t>(seed);
        o.greedy_max_steps = 20 * world.target_cells();
        o.variant.state = d;
        AnyQTable t = make_qtable(2, 4);
        const TrainResult r = train_grid(world, o, t);
        states += static_cast<double>(table_states(t)) / seeds;
        conv += episodes_to_convergence(r) / static_cast<double>(seeds);
        for (std::size_t i = r.episodes.size() - 100; i < r.episodes.size(); ++i)
          plateau += static_cast<double>(r.episodes[i].steps) / (100.0 * seeds);
        if (r.greedy.completed) {
          ++done;
          greedy += static_cast<double>(r.greedy.steps);
        }
      }
      std::printf("| %dx%d | %d | %s | %.0f | %.0f | %.0f | %s (%d/%d) |\n", m, m,
                  world.target_cells(), d == StateDesign::Location ? "location" : "observation",
                  states, conv, plateau,
                  done ? std::to_string(static_cast<int>(greedy / done)).c_str() : "-", done,
                  seeds);
      std::fflush(stdout);
    }
  }
}

}  // namespace
}  // namespace fieldcov::learner
