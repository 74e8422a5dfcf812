// learner.max_states (issue 13): once the Q-table holds that many states, training inserts no
// more: a state not in the table is read as its first row and its updates are discarded. The cap
// holds (states and slots), a cap of 0 or one never reached gives the uncapped run bit for bit,
// the capped loop is a plain reference loop's, and a capped run resumed from a checkpoint ends as
// the uninterrupted one.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "core/rng.h"
#include "core/scenario.h"
#include "discretizer/observation.h"
#include "env/actions.h"
#include "env/grid_world.h"
#include "learner/qlearning.h"
#include "learner/qtable.h"
#include "learner/runner.h"
#include "support/paper_field.h"
#include "support/resume.h"

namespace fieldcov::learner {
namespace {

TrainOptions options_of(const core::Scenario& s, LearnerName name, std::uint64_t seed) {
  const std::string keys[] = {"learner.episodes"};  // the test's episode count wins
  return make_train_options(s.learner, name, keys, seed, 2000);
}

core::Scenario capped_scenario(int episodes, std::int64_t max_states) {
  core::Scenario s = testing::paper_scenario();
  s.learner.episodes = episodes;
  s.learner.max_states = max_states;
  return s;
}

void expect_same_episodes(const TrainResult& x, const TrainResult& y, std::size_t count) {
  ASSERT_GE(x.episodes.size(), count);
  ASSERT_GE(y.episodes.size(), count);
  for (std::size_t e = 0; e < count; ++e) {
    SCOPED_TRACE("episode " + std::to_string(e + 1));
    EXPECT_EQ(x.episodes[e].steps, y.episodes[e].steps);
    EXPECT_EQ(x.episodes[e].reward, y.episodes[e].reward);
    EXPECT_EQ(x.episodes[e].covered, y.episodes[e].covered);
    EXPECT_EQ(x.episodes[e].q_states, y.episodes[e].q_states);
  }
}

// The designs the cap is checked with: the paper's loop (zero rows) and the tuned learner's
// (initial rows with the claims' prior), exact and incremental claims.
struct CapCase {
  LearnerName name;
  std::optional<StateDesign> state;
};
constexpr std::array<CapCase, 3> kCases{
    {{LearnerName::Paper, std::nullopt},
     {LearnerName::Tuned, StateDesign::ObservationClaimed},
     {LearnerName::Tuned, StateDesign::ObservationClaimedIncremental}}};

TrainOptions case_options(const core::Scenario& s, const CapCase& c, std::uint64_t seed) {
  TrainOptions o = options_of(s, c.name, seed);
  if (c.state) o.variant.state = *c.state;
  return o;
}

TEST(QTableCap, TheTableNeverHoldsMoreStatesOrSlotsThanTheCapNeeds) {
  constexpr std::int64_t kCap = 50;
  for (const CapCase& c : kCases) {
    SCOPED_TRACE(learner_name(c.name));
    const core::Scenario s = capped_scenario(30, kCap);
    const env::GridWorld world(s);
    AnyQTable table = make_qtable(world.delta(), world.actions());
    std::size_t most = 0;
    const TrainResult r =
        train_grid(world, case_options(s, c, 3), table,
                   [&](const EpisodeStats& e) { most = std::max(most, e.q_states); });
    EXPECT_EQ(most, static_cast<std::size_t>(kCap));
    EXPECT_EQ(table_states(table), static_cast<std::size_t>(kCap));
    EXPECT_EQ(r.episodes.back().q_states, static_cast<std::size_t>(kCap));
    // The uncapped run of the same seed holds far more: the cap was what stopped it.
    const core::Scenario free_s = capped_scenario(30, 0);
    AnyQTable free_table = make_qtable(world.delta(), world.actions());
    train_grid(world, case_options(free_s, c, 3), free_table);
    EXPECT_GT(table_states(free_table), 4u * kCap);
    // Abseil grew its slot array no further than a table made for kCap states.
    std::visit(
        [&](const auto& q) {
          std::remove_cvref_t<decltype(q)> sized(q.delta(), q.design());
          sized.reserve(static_cast<std::size_t>(kCap));
          EXPECT_LE(q.capacity(), sized.capacity());
        },
        table);
  }
}

TEST(QTableCap, ZeroOrAnUnreachedCapIsTheUncappedRunBitForBit) {
  for (const CapCase& c : kCases) {
    SCOPED_TRACE(learner_name(c.name));
    const core::Scenario plain = capped_scenario(40, 0);
    const env::GridWorld world(plain);
    AnyQTable want_table = make_qtable(world.delta(), world.actions());
    const TrainResult want = train_grid(world, case_options(plain, c, 9), want_table);
    // `--set learner.max_states=0` and a cap far above the run's states.
    const std::string path = std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/paper-12x12.toml";
    for (const std::string set : {"learner.max_states=0", "learner.max_states=1000000000"}) {
      SCOPED_TRACE(set);
      core::Scenario s = core::load_scenario(path, {core::parse_override(set)});
      s.learner.episodes = 40;
      AnyQTable table = make_qtable(world.delta(), world.actions());
      const TrainResult got = train_grid(world, case_options(s, c, 9), table);
      expect_same_episodes(got, want, want.episodes.size());
      EXPECT_EQ(got.greedy.steps, want.greedy.steps);
      EXPECT_EQ(got.moves, want.moves);
      EXPECT_EQ(serialize_qtable(table), serialize_qtable(want_table));
    }
  }
}

TEST(QTableCap, UntilTheCapIsReachedTheRunIsTheUncappedOne) {
  constexpr std::int64_t kCap = 2000;
  for (const CapCase& c : kCases) {
    SCOPED_TRACE(learner_name(c.name));
    const core::Scenario capped = capped_scenario(40, kCap);
    const core::Scenario free_s = capped_scenario(40, 0);
    const env::GridWorld world(capped);
    AnyQTable a = make_qtable(world.delta(), world.actions());
    AnyQTable b = make_qtable(world.delta(), world.actions());
    const TrainResult got = train_grid(world, case_options(capped, c, 4), a);
    const TrainResult want = train_grid(world, case_options(free_s, c, 4), b);
    std::size_t before = 0;  // episodes that ended below the cap
    while (before < want.episodes.size() &&
           want.episodes[before].q_states < static_cast<std::size_t>(kCap)) {
      ++before;
    }
    ASSERT_GT(before, 0u);
    ASSERT_LT(before, want.episodes.size()) << "the uncapped run never reaches the cap";
    expect_same_episodes(got, want, before);
    // From the episode that reached it on, the runs part.
    EXPECT_EQ(got.episodes[before].q_states, static_cast<std::size_t>(kCap));
    EXPECT_LE(table_states(a), static_cast<std::size_t>(kCap));
  }
}

// The paper's loop written plainly over a std::map, with the cap's rule spelt out: a key is
// inserted (a zero row) only while the map holds fewer than `cap` keys; any other key not in the
// map reads as a zero row, and an update to it is dropped.
using Key1 = discretizer::ObsKey<1>;
using Row4 = std::array<double, 4>;
std::map<Key1, Row4> reference_training(const env::GridWorld& world, const core::LearnerSpec& spec,
                                        std::uint64_t seed, std::size_t cap,
                                        std::vector<std::int64_t>& steps) {
  constexpr int kCells = discretizer::key_cells(2);
  std::map<Key1, Row4> table;
  auto lookup = [&](const Key1& k) {
    if (!table.contains(k) && table.size() < cap) table.emplace(k, Row4{});
  };
  auto row = [&](const Key1& k) {
    const auto it = table.find(k);
    return it == table.end() ? Row4{} : it->second;
  };
  core::Rng rng(seed, "exploration");
  const int n = world.robots();
  double epsilon = spec.epsilon;
  env::GridState state;
  for (int e = 1; e <= spec.episodes; ++e) {
    epsilon *= spec.decay;
    world.reset(state);
    std::vector<Key1> cur(n), next(n);
    for (int i = 0; i < n; ++i) cur[i] = world.observe<1, kCells>(state, i);
    for (int i = 0; i < n; ++i) lookup(cur[i]);
    bool done = world.is_done(state);
    std::vector<env::Action> act(n);
    std::vector<double> reward(n);
    while (!done && state.steps < spec.max_steps) {
      if (epsilon > 0.0 && rng.uniform() < epsilon) {
        for (int i = 0; i < n; ++i) act[i] = static_cast<env::Action>(rng.below(4));
      } else {
        for (int i = 0; i < n; ++i) {
          const Row4 q = row(cur[i]);
          act[i] = static_cast<env::Action>(greedy_action(q.data(), 4));
        }
      }
      done = world.step(state, act, reward);
      for (int i = 0; i < n; ++i) next[i] = world.observe<1, kCells>(state, i);
      for (int i = 0; i < n; ++i) lookup(next[i]);
      for (int i = 0; i < n; ++i) {
        const Row4 nq = row(next[i]);
        double next_max = nq[0];
        for (int a = 1; a < 4; ++a) next_max = nq[a] > next_max ? nq[a] : next_max;
        const auto it = table.find(cur[i]);
        if (it == table.end()) continue;  // beyond the cap: the update is dropped
        double& q = it->second[static_cast<int>(act[i])];
        q = (1.0 - spec.alpha) * q + spec.alpha * (reward[i] + spec.gamma * next_max);
      }
      std::swap(cur, next);
    }
    steps.push_back(state.steps);
  }
  return table;
}

TEST(QTableCap, StatesBeyondTheCapAreUnseenAndTheirUpdatesDiscarded) {
  for (const std::size_t cap : {1u, 40u, 300u}) {
    SCOPED_TRACE("cap " + std::to_string(cap));
    core::Scenario s = capped_scenario(12, static_cast<std::int64_t>(cap));
    s.learner.max_steps = 3000;
    const env::GridWorld world(s);
    ASSERT_EQ(world.delta(), 2);
    AnyQTable table = make_qtable(world.delta(), world.actions());
    const TrainResult r = train_grid(world, options_of(s, LearnerName::Paper, 6), table);
    std::vector<std::int64_t> steps;
    const std::map<Key1, Row4> want = reference_training(world, s.learner, 6, cap, steps);
    ASSERT_EQ(want.size(), cap);
    ASSERT_EQ(r.episodes.size(), steps.size());
    for (std::size_t e = 0; e < steps.size(); ++e) EXPECT_EQ(r.episodes[e].steps, steps[e]) << e;
    const auto& q = std::get<QTable<1, 4>>(table);
    ASSERT_EQ(q.states(), cap);
    for (const auto& [key, values] : want) {
      ASSERT_TRUE(q.contains(key));
      const Row4& got = *q.find(key);
      for (int a = 0; a < 4; ++a) EXPECT_EQ(got[a], values[a]);
    }
  }
}

TEST(QTableCap, AStateBeyondTheCapIsChosenByItsFirstRow) {
  // One robot and a cap of one state: only the start state is learned. Every other state reads
  // as the tuned learner's first row (its prior on the move the claims point along, and the
  // heuristic bonus), so with no exploration the robot follows its claims, as an untrained
  // table's greedy episode does, and the table keeps its one state.
  core::Scenario s = testing::paper_scenario();
  s.robots.count = 1;
  s.learner.episodes = 3;
  s.learner.epsilon = 0.0;
  s.learner.max_states = 1;
  const env::GridWorld world(s);
  TrainOptions o = options_of(s, LearnerName::Tuned, 2);
  AnyQTable capped = make_qtable(world.delta(), world.actions());
  const TrainResult r = train_grid(world, o, capped);
  EXPECT_EQ(table_states(capped), 1u);
  AnyQTable untrained = make_qtable(world.delta(), world.actions(), o.variant.state);
  core::Rng unused(1, "greedy");  // epsilon 0 draws nothing
  const EpisodeStats follow =
      evaluate_grid(world, untrained, unused, 0.0, s.learner.max_steps, o.variant);
  ASSERT_TRUE(follow.completed);
  // The start state's row is the only one that learns; the first move from it may change after
  // episode 1, every later choice is the first row's.
  EXPECT_EQ(r.episodes[0].steps, follow.steps);
  EXPECT_EQ(r.episodes[0].covered, follow.covered);
}

TEST(QTableCap, ResumedCappedTrainingMatchesTheUninterruptedRun) {
  for (const CapCase& c : kCases) {
    SCOPED_TRACE(learner_name(c.name));
    const core::Scenario s = capped_scenario(30, 120);
    const env::GridWorld world(s);
    const TrainOptions options = case_options(s, c, 5);
    AnyQTable straight = make_qtable(world.delta(), world.actions());
    train_grid(world, options, straight);
    ASSERT_EQ(table_states(straight), 120u);
    // Stops before the cap is reached, at it and after it.
    testing::expect_resume_matches(world, options, {1, 6, 19});
  }
}

}  // namespace
}  // namespace fieldcov::learner
