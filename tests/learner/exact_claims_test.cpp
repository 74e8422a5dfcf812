// The incremental claims' exact keys (learner/claims.h, "Exact keys"): integer weights, so that
// the split is the least (level · kUnit + w_j, j) owner of every cell, and balancing rounds that
// repair the split of the round before instead of searching the whole field.
//   - a repaired split equals a whole search, every joint step of whole episodes (owners of the
//     uncovered cells, weights bit for bit, digits), on every library scenario, generated fields
//     with many robots, with failures, and in the physics world;
//   - an episode from the last episode's start reuses its balanced weights, with the same claims;
//   - the split is the least-key owner computed by one BFS per robot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/scenario.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "learner/claims.h"
#include "learner/state_keys.h"
#include "support/library.h"

namespace fieldcov::learner {
namespace {

namespace fs = std::filesystem;

// A world's target cells on its padded grid, and a split of them with exact keys.
template <class World>
ClaimSplit exact_split(const World& world, bool repair) {
  std::vector<std::uint8_t> target;
  std::vector<std::int32_t> cells;
  mark_target_cells(world, world.delta(), target, cells);
  ClaimSplit split;
  split.build(std::move(target), std::move(cells), world.stride(), world.robots(), true);
  split.set_repair(repair);
  return split;
}

template <class World>
std::vector<std::int32_t> robot_cells(const World& world, const typename World::State& state) {
  std::vector<std::int32_t> out(static_cast<std::size_t>(world.robots()));
  for (int i = 0; i < world.robots(); ++i) {
    out[static_cast<std::size_t>(i)] = world.to_padded(world.cell_of(state, i));
  }
  return out;
}

// The robots' actions: each follows `split`'s digit, but one in five (and a robot with digit 0)
// moves at random, so that episodes also leave the kept paths.
void follow_digits(const ClaimSplit& split, core::Rng& rng, std::vector<env::Action>& actions) {
  for (std::size_t i = 0; i < actions.size(); ++i) {
    const int digit = split.digits()[i];
    const bool random = digit == 0 || rng.below(5) == 0;
    actions[i] = static_cast<env::Action>(random ? rng.below(4) : digit - 1);
  }
}

// The differences between two splits of `state` (reported): digits, weights, owners of the
// uncovered target cells.
template <class World>
int differences(const World& world, const typename World::State& state, const ClaimSplit& a,
                const ClaimSplit& b) {
  int out = 0;
  for (int i = 0; i < world.robots(); ++i) {
    const auto iu = static_cast<std::size_t>(i);
    if (a.digits()[iu] != b.digits()[iu] || a.weights()[iu] != b.weights()[iu]) {
      ADD_FAILURE() << "step " << state.steps << " robot " << i << ": digit " << a.digits()[iu]
                    << " vs " << b.digits()[iu] << ", weight " << a.weights()[iu] << " vs "
                    << b.weights()[iu];
      ++out;
    }
  }
  const auto& map = world.map();
  for (int r = 0; r < map.rows; ++r) {
    for (int c = 0; c < map.cols; ++c) {
      if (!world.target_mask()[static_cast<std::size_t>(map.index({c, r}))]) continue;
      const auto p = static_cast<std::size_t>(world.to_padded({c, r}));
      if (state.visits[p] != 0 || a.owner(p) == b.owner(p)) continue;
      if (out++ < 5) {
        ADD_FAILURE() << "step " << state.steps << " cell (" << c << ", " << r << "): owner "
                      << a.owner(p) << " vs " << b.owner(p);
      }
    }
  }
  return out;
}

// An episode (at most `max_steps` joint steps) where each robot follows the repaired split's
// digit, with a random move one time in five; both splits are updated every step, and robot
// `fail` (if any) fails at joint step `fail_at`. Returns the steps compared.
template <class World>
std::int64_t compare_episode(const World& world, std::uint64_t seed, std::int64_t max_steps,
                             int fail = -1, std::int64_t fail_at = 0) {
  ClaimSplit repaired = exact_split(world, true);
  ClaimSplit searched = exact_split(world, false);
  typename World::State state;
  world.reset(state);
  core::Rng rng(seed, "exact-claims-test");
  const int n = world.robots();
  std::vector<env::Action> actions(static_cast<std::size_t>(n));
  std::vector<double> rewards(static_cast<std::size_t>(n));
  std::vector<std::uint8_t> failed;
  std::int64_t steps = 0;
  for (; steps < max_steps; ++steps) {
    const std::vector<std::int32_t> cells = robot_cells(world, state);
    if (fail >= 0 && state.steps == fail_at) {
      failed.assign(static_cast<std::size_t>(n), 0);
      failed[static_cast<std::size_t>(fail)] = 1;
      repaired.set_failed(failed, cells);
      searched.set_failed(failed, cells);
    }
    repaired.update(cells, state.visits, state.steps);
    searched.update(cells, state.visits, state.steps);
    if (differences(world, state, repaired, searched) != 0) break;
    if (world.is_done(state)) break;
    follow_digits(repaired, rng, actions);
    world.step(state, actions, rewards);
  }
  EXPECT_GT(repaired.repairs(), 0) << "the rounds after a split's first were repaired";
  EXPECT_EQ(searched.repairs(), 0);
  return steps;
}

core::Scenario generated(int side, int robots, const char* kind = "scatter") {
  return core::load_scenario_string(
      "name = \"g\"\nseed = 5\n[field.random]\ncols = " + std::to_string(side) +
          "\nrows = " + std::to_string(side) + "\nobstacles = " +
          std::to_string(std::string(kind) == "scatter" ? side * side / 10 : 0) +
          "\nkind = \"" + kind +
          "\"\n[robots]\ncount = " + std::to_string(robots) +
          "\nplacement = \"random\"\n[sensing]\nradius = 2\n",
      "g.toml");
}

TEST(ExactClaims, RepairedRoundsGiveTheSplitOfAWholeSearchOnEveryLibraryScenario) {
  const std::vector<fs::path> files = testing::library_scenarios();
  ASSERT_GE(files.size(), 10u);
  for (const fs::path& file : files) {
    for (const int robots : {0, 2, 8}) {
      core::Scenario s = core::load_scenario(file.string());
      if (robots > 0) {
        s.robots.count = robots;
        s.robots.placement = core::Placement::Random;
        s.robots.min_separation = 1;
      }
      SCOPED_TRACE(file.stem().string() + " N=" + std::to_string(s.robots.count));
      const env::GridWorld world(s);
      EXPECT_GT(compare_episode(world, 7 + robots, 3000), 10);
    }
  }
}

TEST(ExactClaims, RepairedRoundsGiveTheSplitOfAWholeSearchOnGeneratedFields) {
  for (const char* kind : {"scatter", "rooms", "maze", "warehouse", "cave"}) {
    SCOPED_TRACE(kind);
    const env::GridWorld world(generated(64, 16, kind));
    EXPECT_GT(compare_episode(world, 3, 600), 100);
  }
  const env::GridWorld many(generated(48, 40));
  EXPECT_GT(compare_episode(many, 4, 300), 50);
}

TEST(ExactClaims, RepairedRoundsGiveTheSplitOfAWholeSearchWhenARobotFails) {
  const env::GridWorld world(generated(40, 8));
  EXPECT_GT(compare_episode(world, 6, 400, 3, 37), 40);
  EXPECT_GT(compare_episode(world, 6, 400, 0, 0), 40);
}

TEST(ExactClaims, RepairedRoundsGiveTheSplitOfAWholeSearchInThePhysicsWorld) {
  for (const char* name : {"paper-12x12", "office"}) {
    SCOPED_TRACE(name);
    const core::Scenario s =
        core::load_scenario(std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/" + name + ".toml");
    const env::PhysicsCoverageWorld world(s);
    EXPECT_GT(compare_episode(world, 3, 40), 5);
  }
}

TEST(ExactClaims, AnEpisodeFromTheLastStartReusesItsWeightsAndGivesTheSameClaims) {
  // Every training episode starts from the same cells: the second episode's first split takes
  // the weights the first episode's balancing rounds found (no rounds: no repairs at step 0)
  // and gives, step by step, the claims of a split that never saw the first episode.
  const env::GridWorld world(generated(48, 12, "rooms"));
  ClaimSplit reused = exact_split(world, true);
  const int n = world.robots();
  std::vector<env::Action> actions(static_cast<std::size_t>(n));
  std::vector<double> rewards(static_cast<std::size_t>(n));
  core::Rng rng(8, "exact-claims-test");
  for (int episode = 0; episode < 3; ++episode) {
    SCOPED_TRACE(episode);
    ClaimSplit fresh = exact_split(world, true);
    env::GridState state;
    world.reset(state);
    for (int t = 0; t < 300 && !world.is_done(state); ++t) {
      const std::vector<std::int32_t> cells = robot_cells(world, state);
      const std::int64_t before = reused.repairs();
      reused.update(cells, state.visits, state.steps);
      fresh.update(cells, state.visits, state.steps);
      if (t == 0) {
        EXPECT_EQ(fresh.repairs(), ClaimSplit::kBalanceRounds);
        EXPECT_EQ(reused.repairs() - before, episode == 0 ? ClaimSplit::kBalanceRounds : 0);
      }
      ASSERT_EQ(differences(world, state, reused, fresh), 0);
      follow_digits(reused, rng, actions);
      world.step(state, actions, rewards);
    }
  }
}

// BFS distances over target cells from padded cell `from` (-1: not reached); a robot off the
// target cells searches from its cell all the same.
std::vector<int> distances_from(std::int32_t from, std::int32_t stride,
                                const std::vector<std::uint8_t>& target) {
  std::vector<int> dist(target.size(), -1);
  std::vector<std::int32_t> queue{from};
  dist[static_cast<std::size_t>(from)] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::int32_t p = queue[head];
    for (int a = 0; a < 4; ++a) {
      const std::int32_t q = p + env::kActionDRow[a] * stride + env::kActionDCol[a];
      const auto qi = static_cast<std::size_t>(q);
      if (target[qi] && dist[qi] < 0) {
        dist[qi] = dist[static_cast<std::size_t>(p)] + 1;
        queue.push_back(q);
      }
    }
  }
  return dist;
}

TEST(ExactClaims, TheSplitIsTheLeastKeyOwnerOfEveryUncoveredCell) {
  // compute() ends on a split (repaired after its first round) of the weights it reports; the
  // owner of every uncovered cell is the least (d_j(c) kUnit + w_j kUnit, j) over the robots.
  for (const auto& [side, robots] : {std::pair{24, 3}, std::pair{40, 12}, std::pair{64, 16}}) {
    SCOPED_TRACE(std::to_string(side) + " N=" + std::to_string(robots));
    const env::GridWorld world(generated(side, robots, "rooms"));
    std::vector<std::uint8_t> target;
    std::vector<std::int32_t> cells;
    mark_target_cells(world, world.delta(), target, cells);
    env::GridState state;
    world.reset(state);
    core::Rng rng(9, "exact-claims-test");
    for (int trial = 0; trial < 4; ++trial) {
      // Cover a random share of the field (0, 1/4, 1/2, 3/4).
      for (const std::int32_t p : cells) {
        if (rng.below(4) < static_cast<std::uint64_t>(trial)) {
          state.visits[static_cast<std::size_t>(p)] = 1;
        }
      }
      ClaimSplit split = exact_split(world, true);
      const std::vector<std::int32_t> at = robot_cells(world, state);
      split.compute(at, state.visits);
      std::vector<std::vector<int>> dist;
      for (const std::int32_t p : at) dist.push_back(distances_from(p, world.stride(), target));
      int checked = 0;
      bool balanced = false;
      for (int j = 0; j < robots; ++j) {
        const double units = split.weights()[static_cast<std::size_t>(j)] *
                             static_cast<double>(ClaimSplit::kUnit);
        EXPECT_EQ(units, std::round(units)) << "an integer weight";
        balanced = balanced || units != 0.0;
      }
      EXPECT_TRUE(balanced) << "the rounds moved the weights";
      for (const std::int32_t p : cells) {
        const auto pi = static_cast<std::size_t>(p);
        if (state.visits[pi] != 0) continue;
        int best = -1;
        std::int64_t best_key = 0;
        for (int j = 0; j < robots; ++j) {
          const int d = dist[static_cast<std::size_t>(j)][pi];
          if (d < 0) continue;
          const auto w = static_cast<std::int64_t>(split.weights()[static_cast<std::size_t>(j)] *
                                                   static_cast<double>(ClaimSplit::kUnit));
          const std::int64_t key = d * ClaimSplit::kUnit + w;
          if (best < 0 || key < best_key) {
            best = j;
            best_key = key;
          }
        }
        if (best < 0) continue;
        ++checked;
        EXPECT_EQ(split.owner(pi), best) << "cell " << p << " trial " << trial;
      }
      EXPECT_GT(checked, 0);
    }
  }
}

}  // namespace
}  // namespace fieldcov::learner
