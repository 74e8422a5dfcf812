// [noise] and drive models in the physics coverage world (issue 15): levels of zero are today's
// world bit for bit; the same seed gives the same noisy run; each kind draws from its own stream;
// sensing misreads cells as documented; with localisation noise the robot's cell is its estimate's
// while coverage counts the truth; differential robots and mixed fleets run whole episodes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/rng.h"
#include "env/physics_world.h"
#include "support/paper_field.h"

namespace fieldcov::env {
namespace {

using discretizer::CellType;

std::uint64_t fnv(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}
template <class T>
std::uint64_t fnv_of(std::uint64_t h, const T& v) {
  return fnv(h, &v, sizeof(v));
}

// The paper field's scenario with `sets` applied (as --set KEY=VALUE).
core::Scenario paper_with(const std::vector<std::string>& sets) {
  std::vector<core::Override> overrides;
  for (const std::string& text : sets) overrides.push_back(core::parse_override(text));
  return core::load_scenario(testing::paper_scenario().source, overrides);
}
using Sets = std::vector<std::string>;

// Rewards, true poses, cells, windows, the visit counts and the metrics of `steps` random joint
// steps (actions from their own stream, so they do not depend on the world), hashed.
std::uint64_t run_hash(const PhysicsCoverageWorld& w, PhysicsCoverageState& st, int steps,
                       std::vector<std::vector<double>>* misreads = nullptr) {
  w.reset(st);
  core::Rng rng(42, "exploration");
  std::vector<Action> a(static_cast<std::size_t>(w.robots()));
  std::vector<double> r(a.size());
  std::vector<CellType> win(
      static_cast<std::size_t>((2 * w.delta() + 1) * (2 * w.delta() + 1) - 1));
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (int k = 0; k < steps && !w.is_done(st); ++k) {
    for (auto& x : a) x = static_cast<Action>(rng.below(4));
    w.step(st, a, r);
    if (misreads != nullptr) misreads->push_back(st.misread);
    for (double x : r) h = fnv_of(h, x);
    for (int i = 0; i < w.robots(); ++i) {
      h = fnv_of(h, st.physics->position(i).x());
      h = fnv_of(h, st.physics->position(i).y());
      h = fnv_of(h, w.cell_of(st, i));
      w.window(st, i, win);
      h = fnv(h, win.data(), win.size());
    }
  }
  h = fnv(h, st.visits.data(), st.visits.size() * sizeof(st.visits[0]));
  h = fnv_of(h, st.metrics.sim_time_s);
  h = fnv_of(h, st.metrics.energy_j);
  h = fnv_of(h, st.metrics.failed_primitives);
  return h;
}

std::uint64_t run_hash(const core::Scenario& s, int steps) {
  const PhysicsCoverageWorld w(s);
  PhysicsCoverageState st;
  return run_hash(w, st, steps);
}

const Sets kAllNoise = {
    "noise.actuation.velocity=0.2",          "noise.actuation.slip=0.05",
    "noise.sensing.missed_obstacle=0.1",     "noise.sensing.phantom_obstacle=0.1",
    "noise.sensing.stale_coverage=0.2",      "noise.localisation.drift=0.1",
    "noise.localisation.correction_rate=0.2"};

TEST(PhysicsNoiseWorld, ZeroLevelsAreTheNoiseFreeWorldBitForBit) {
  const std::uint64_t ideal = run_hash(testing::paper_scenario(), 40);
  EXPECT_EQ(
      run_hash(paper_with({"noise.actuation.velocity=0", "noise.actuation.slip=0",
                           "noise.sensing.missed_obstacle=0", "noise.sensing.phantom_obstacle=0",
                           "noise.sensing.stale_coverage=0", "noise.localisation.drift=0",
                           "noise.localisation.correction_rate=5", "robots.drive=holonomic"}),
               40),
      ideal);
  // And noise is not a no-op.
  EXPECT_NE(run_hash(paper_with(kAllNoise), 40), ideal);
}

TEST(PhysicsNoiseWorld, SameSeedSameNoisyRunEveryEpisodeItsOwn) {
  const core::Scenario s = paper_with(kAllNoise);
  const PhysicsCoverageWorld w(s);
  PhysicsCoverageState a, b;
  const std::uint64_t first = run_hash(w, a, 40);
  EXPECT_EQ(run_hash(w, b, 40), first);
  // The second episode of a state draws other noise, the same in every run.
  const std::uint64_t second = run_hash(w, a, 40);
  EXPECT_NE(second, first);
  EXPECT_EQ(run_hash(w, b, 40), second);
  // Another scenario seed: another noisy run.
  core::Scenario other = s;
  other.seed = s.seed + 1;
  EXPECT_NE(run_hash(other, 40), first);
}

// Changing one kind's level (or turning it off) leaves the others' draws as they were.
TEST(PhysicsNoiseWorld, EachKindDrawsFromItsOwnStream) {
  auto misreads = [](const Sets& extra) {
    const PhysicsCoverageWorld w(paper_with(extra));
    PhysicsCoverageState st;
    std::vector<std::vector<double>> out;
    run_hash(w, st, 30, &out);
    return out;
  };
  const std::string sensing = "noise.sensing.phantom_obstacle=0.05";
  const auto alone = misreads({sensing});
  ASSERT_FALSE(alone.empty());
  ASSERT_FALSE(alone.front().empty());
  EXPECT_EQ(misreads({sensing, "noise.actuation.velocity=0.3", "noise.actuation.slip=0.1"}), alone);
  EXPECT_EQ(misreads({sensing, "noise.localisation.drift=0.2"}), alone);

  // The actuation draws (hence the true poses under the same actions) do not move with the
  // sensing level.
  auto poses = [](const Sets& extra) {
    const PhysicsCoverageWorld w(paper_with(extra));
    PhysicsCoverageState st;
    w.reset(st);
    core::Rng rng(42, "exploration");
    std::vector<Action> a(static_cast<std::size_t>(w.robots()));
    std::vector<double> r(a.size());
    std::vector<core::Point> out;
    for (int k = 0; k < 30; ++k) {
      for (auto& x : a) x = static_cast<Action>(rng.below(4));
      w.step(st, a, r);
      for (int i = 0; i < w.robots(); ++i) out.push_back(st.physics->position(i));
    }
    return out;
  };
  const Sets act = {"noise.actuation.velocity=0.3", "noise.actuation.slip=0.1"};
  const auto base = poses(act);
  Sets both = act;
  both.push_back("noise.sensing.missed_obstacle=0.4");
  both.push_back("noise.sensing.stale_coverage=0.5");
  EXPECT_EQ(poses(both), base);
  EXPECT_NE(poses({}), base);
}

TEST(PhysicsNoiseWorld, SensingMisreadsByTrueType) {
  auto window_types = [](const Sets& extra) {
    const PhysicsCoverageWorld w(paper_with(extra));
    PhysicsCoverageState st;
    w.reset(st);
    std::vector<CellType> win(24);
    w.window(st, 0, win);
    return std::pair(win, w.robots());
  };
  const auto [truth, robots] = window_types({});
  ASSERT_EQ(truth.size(), 24u);
  const auto [phantom, r1] = window_types({"noise.sensing.phantom_obstacle=1"});
  const auto [missed, r2] = window_types({"noise.sensing.missed_obstacle=1"});
  int free = 0, blocked = 0;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const CellType t = truth[k];
    if (t == CellType::Uncovered || t == CellType::Covered) {
      ++free;
      EXPECT_EQ(phantom[k], CellType::Obstacle) << k;
      EXPECT_EQ(missed[k], t) << k;
    } else if (t == CellType::Obstacle || t == CellType::OutOfBounds) {
      ++blocked;
      EXPECT_EQ(missed[k], CellType::Uncovered) << k;
      EXPECT_EQ(phantom[k], t) << k;
    } else {
      EXPECT_EQ(phantom[k], t) << k;  // robots are never misread
      EXPECT_EQ(missed[k], t) << k;
    }
  }
  EXPECT_GT(free, 0);
  EXPECT_GT(blocked, 0);

  // Stale coverage: after some steps, covered cells read uncovered.
  const PhysicsCoverageWorld w(paper_with({"noise.sensing.stale_coverage=1"}));
  const PhysicsCoverageWorld ideal(testing::paper_scenario());
  PhysicsCoverageState st, st_ideal;
  w.reset(st);
  ideal.reset(st_ideal);
  std::vector<Action> a(static_cast<std::size_t>(w.robots()), static_cast<Action>(2));
  std::vector<double> r(a.size());
  w.step(st, a, r);
  ideal.step(st_ideal, a, r);
  int covered = 0;
  std::vector<CellType> win(24), win_ideal(24);
  for (int i = 0; i < w.robots(); ++i) {
    w.window(st, i, win);
    ideal.window(st_ideal, i, win_ideal);
    for (std::size_t k = 0; k < win.size(); ++k) {
      if (win_ideal[k] == CellType::Covered) {
        ++covered;
        EXPECT_EQ(win[k], CellType::Uncovered);
      } else {
        EXPECT_EQ(win[k], win_ideal[k]);
      }
    }
  }
  EXPECT_GT(covered, 0);
}

// Localisation: cell_of (the discretizer's cell, the window's centre) is the estimate's cell;
// coverage marks only cells the true centre passed through.
TEST(PhysicsNoiseWorld, CoverageCountsTheTruthWhileTheRobotMapsItsEstimate) {
  const PhysicsCoverageWorld w(paper_with({"noise.localisation.drift=0.4"}));
  PhysicsCoverageState st;
  w.reset(st);
  core::Rng rng(3, "exploration");
  std::vector<Action> a(static_cast<std::size_t>(w.robots()));
  std::vector<double> r(a.size());
  std::set<std::pair<int, int>> truth;
  for (const core::Cell& c : w.starts()) truth.insert({c.col, c.row});
  int apart = 0;
  for (int k = 0; k < 80 && !w.is_done(st); ++k) {
    for (auto& x : a) x = static_cast<Action>(rng.below(4));
    w.step(st, a, r);
    for (int i = 0; i < w.robots(); ++i) {
      const physics::PrimitiveOutcome& out = st.last.robots[i];
      for (const core::Cell& c : out.swept) truth.insert({c.col, c.row});
      truth.insert({out.end.col, out.end.row});
      EXPECT_EQ(w.cell_of(st, i), st.physics->believed_cell(i));
      EXPECT_EQ(st.true_cells[i], st.physics->cell_of(i));
      EXPECT_GT(st.visits[w.to_padded(st.true_cells[i])], 0);
      apart += !(w.cell_of(st, i) == st.true_cells[i]);
    }
  }
  EXPECT_GT(apart, 0);
  const discretizer::GridMap& map = w.map();
  for (int row = 0; row < map.rows; ++row) {
    for (int col = 0; col < map.cols; ++col) {
      if (st.visits[w.to_padded({col, row})] > 0) {
        EXPECT_EQ(truth.count({col, row}), 1u) << col << ", " << row;
      }
    }
  }
}

// Differential robots and a mixed fleet run random joint steps, cover cells, and their turning
// time and energy reach the metrics.
TEST(PhysicsNoiseWorld, DifferentialAndMixedFleetsRunAndCountTurning) {
  for (const char* robots :
       {"robots.drive=differential",
        "robots.group=[{count=1,radius=0.2},{count=2,drive=\"differential\",radius=0.25}]"}) {
    const core::Scenario s = paper_with({robots});
    const PhysicsCoverageWorld w(s);
    PhysicsCoverageState st;
    w.reset(st);
    core::Rng rng(8, "exploration");
    std::vector<Action> a(static_cast<std::size_t>(w.robots()));
    std::vector<double> r(a.size());
    for (int k = 0; k < 60; ++k) {
      for (auto& x : a) x = static_cast<Action>(rng.below(4));
      w.step(st, a, r);
    }
    EXPECT_GT(st.metrics.turn_time_s, 0.0) << robots;
    EXPECT_GT(st.metrics.turn_energy_j, 0.0) << robots;
    EXPECT_LT(st.metrics.turn_energy_j, st.metrics.energy_j) << robots;
    EXPECT_GT(w.covered(st), static_cast<int>(w.starts().size())) << robots;
  }
  // Holonomic robots never turn.
  const PhysicsCoverageWorld h(testing::paper_scenario());
  PhysicsCoverageState st;
  run_hash(h, st, 20);
  EXPECT_EQ(st.metrics.turn_time_s, 0.0);
  EXPECT_EQ(st.metrics.turn_energy_j, 0.0);
}

}  // namespace
}  // namespace fieldcov::env
