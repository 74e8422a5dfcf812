// The learner's physics-world entry points (train_physics,
// greedy_episode_physics, random_episode_physics): determinism, a golden
// training hash and policy transfer.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "env/grid_world.h"
#include "env/physics_world.h"
#include "learner/qtable.h"
#include "learner/runner.h"
#include "support/paper_field.h"

namespace fieldcov::learner {
namespace {

std::uint64_t fnv(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}
template <typename T>
std::uint64_t fnv_of(std::uint64_t h, const T& v) {
  return fnv(h, &v, sizeof(v));
}

core::Scenario short_training() {
  core::Scenario s = testing::paper_scenario();
  s.learner.episodes = 3;
  s.learner.max_steps = 60;
  return s;
}

TEST(PhysicsRunner, TrainingIsDeterministic) {
  const core::Scenario s = short_training();
  const env::PhysicsCoverageWorld w(s);
  TrainOptions o;
  o.learner = s.learner;
  o.seed = 7;
  AnyQTable a = make_qtable(2, 4), b = make_qtable(2, 4);
  const TrainResult r1 = train_physics(w, o, a);
  const TrainResult r2 = train_physics(w, o, b);
  ASSERT_EQ(r1.episodes.size(), 3u);
  for (std::size_t e = 0; e < 3; ++e) {
    const EpisodeStats& x = r1.episodes[e];
    const EpisodeStats& y = r2.episodes[e];
    EXPECT_EQ(x.steps, y.steps);
    EXPECT_EQ(x.reward, y.reward);
    EXPECT_EQ(x.covered, y.covered);
    EXPECT_TRUE(x.physics);
    EXPECT_GT(x.sim_time_s, 0.0);
    EXPECT_EQ(x.sim_time_s, y.sim_time_s);
    EXPECT_EQ(x.energy_j, y.energy_j);
    EXPECT_EQ(x.collisions, y.collisions);
    EXPECT_EQ(x.failed_primitives, y.failed_primitives);
  }
  EXPECT_GT(table_states(a), 0u);
  EXPECT_EQ(serialize_qtable(a), serialize_qtable(b));
  EXPECT_EQ(r1.greedy.steps, r2.greedy.steps);
}

// Golden hash of a reference training run in the physics world (3 episodes of
// at most 60 joint steps, 3 robots, paper field, seed 2020): Q-table bytes and
// every episode's stats. Pinned from a Release build (-ffp-contract=off); after
// a deliberate change of the physics, the rules or the learner, run the test
// and copy the value it prints.
constexpr std::uint64_t kGoldenPhysicsTraining = 125836165815822475ull;

TEST(PhysicsRunner, GoldenReferenceRun) {
  const core::Scenario s = short_training();
  const env::PhysicsCoverageWorld w(s);
  TrainOptions o;
  o.learner = s.learner;
  o.seed = 2020;
  AnyQTable t = make_qtable(2, 4);
  const TrainResult r = train_physics(w, o, t);
  const std::string bytes = serialize_qtable(t);
  std::uint64_t h = fnv(0xcbf29ce484222325ull, bytes.data(), bytes.size());
  for (const EpisodeStats& e : r.episodes) {
    h = fnv_of(h, e.steps);
    h = fnv_of(h, e.reward);
    h = fnv_of(h, e.sim_time_s);
    h = fnv_of(h, e.energy_j);
    h = fnv_of(h, e.collisions);
    h = fnv_of(h, e.failed_primitives);
  }
  EXPECT_EQ(h, kGoldenPhysicsTraining) << "golden hash now " << h;
}

TEST(PhysicsRunner, GridTrainedTableRunsGreedilyInThePhysicsWorld) {
  core::Scenario s = testing::paper_scenario();
  s.learner.episodes = 5;
  const env::GridWorld g(s);
  TrainOptions o;
  o.learner = s.learner;
  AnyQTable t = make_qtable(2, 4);
  train_grid(g, o, t);
  const std::string before = serialize_qtable(t);
  const env::PhysicsCoverageWorld p(s);
  const EpisodeStats e = greedy_episode_physics(p, t, 40);
  EXPECT_GT(e.steps, 0);
  EXPECT_LE(e.steps, 40);
  EXPECT_GE(e.covered, 3);
  EXPECT_TRUE(e.physics);
  EXPECT_EQ(serialize_qtable(t), before);  // evaluation leaves the table alone
  // And back: the grid world runs the same table.
  EXPECT_GT(greedy_episode_grid(g, t, 40).steps, 0);
}

TEST(PhysicsRunner, RandomEpisode) {
  const env::PhysicsCoverageWorld p(testing::paper_scenario());
  core::Rng rng(3, "exploration");
  const EpisodeStats e = random_episode_physics(p, rng, 30);
  EXPECT_EQ(e.steps, 30);
  EXPECT_TRUE(e.physics);
  EXPECT_GT(e.failed_primitives, 0);
}

TEST(PhysicsRunner, GridStatsCarryNoPhysics) {
  const env::GridWorld g(testing::paper_scenario());
  core::Rng rng(3, "exploration");
  const EpisodeStats e = random_episode_grid(g, rng, 30);
  EXPECT_FALSE(e.physics);
  EXPECT_EQ(e.sim_time_s, 0.0);
}

}  // namespace
}  // namespace fieldcov::learner
