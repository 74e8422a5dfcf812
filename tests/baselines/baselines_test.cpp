// The frontier and planner baselines on both worlds: completion on the paper field, the
// authors' 13 x 13 field and a field with an unreachable pocket; never worse than random;
// the planner's regions connected and balanced; determinism; moves the world carries out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

#include "baselines/baseline.h"
#include "core/rng.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "learner/runner.h"
#include "support/paper_field.h"

namespace fieldcov::baselines {
namespace {

constexpr std::int64_t kCap = 5000;
constexpr BaselineKind kKinds[] = {BaselineKind::Frontier, BaselineKind::Planner};

// The authors' second field (docs/rules.md): 13 x 13, 21 obstacles, 100 free cells.
const char* const kAuthors13 =
    "#############\n"
    "##.....#..#.#\n"
    "#5.....#.#..#\n"
    "#.#.2.......#\n"
    "#.......#..##\n"
    "##.......4.3#\n"
    "#..###......#\n"
    "#.##..#.....#\n"
    "##......#...#\n"
    "#...........#\n"
    "##..........#\n"
    "#..#...#1.#.#\n"
    "#############\n";

// A field with a free pocket no robot can reach (the three cells at the right).
const char* const kPocket =
    "##########\n"
    "#1......##\n"
    "#.####..#.\n"
    "#.#..#..##\n"
    "#.#..#2.#.\n"
    "#......3#.\n"
    "##########\n";

core::Scenario authors13() { return testing::map_scenario(kAuthors13); }
core::Scenario pocket() { return testing::map_scenario(kPocket); }

env::GridWorld grid(const core::Scenario& s, int robots) {
  env::GridWorldConfig c;
  c.robots = robots;
  return env::GridWorld(s, c);
}

env::PhysicsCoverageWorld physics(const core::Scenario& s, int robots) {
  env::PhysicsCoverageConfig c;
  c.robots = robots;
  return env::PhysicsCoverageWorld(s, c);
}

void expect_complete(const learner::EpisodeStats& e, const std::string& what) {
  EXPECT_TRUE(e.completed) << what;
  EXPECT_EQ(e.covered, e.target) << what;
  EXPECT_GT(e.target, 0) << what;
}

// 4-connected cells of `owner` == r reached from `start`.
int reached(const Field& f, const std::vector<int>& owner, int r, int start) {
  std::vector<std::uint8_t> seen(owner.size(), 0);
  std::vector<int> queue = {start};
  seen[start] = 1;
  for (std::size_t h = 0; h < queue.size(); ++h) {
    const int c = queue[h];
    const int col = c % f.cols, row = c / f.cols;
    const int nb[4][2] = {{col - 1, row}, {col, row - 1}, {col + 1, row}, {col, row + 1}};
    for (const auto& p : nb) {
      if (p[0] < 0 || p[1] < 0 || p[0] >= f.cols || p[1] >= f.rows) continue;
      const int k = p[1] * f.cols + p[0];
      if (seen[k] || owner[k] != r) continue;
      seen[k] = 1;
      queue.push_back(k);
    }
  }
  return static_cast<int>(queue.size());
}

// Regions partition the targets, hold their start and are 4-connected; returns max/min size.
double check_regions(const Field& f, const Plan& plan, const std::string& what) {
  int lo = 1 << 30, hi = 0;
  for (std::size_t k = 0; k < f.target.size(); ++k) {
    EXPECT_EQ(plan.owner[k] >= 0, f.target[k] != 0) << what << " cell " << k;
  }
  for (int r = 0; r < f.robots; ++r) {
    const int size = static_cast<int>(std::count(plan.owner.begin(), plan.owner.end(), r));
    EXPECT_EQ(plan.owner[f.starts[r]], r) << what;
    EXPECT_EQ(reached(f, plan.owner, r, f.starts[r]), size) << what << " region " << r;
    EXPECT_EQ(plan.region_size[r], size) << what;
    // The route visits every region cell once, start first.
    std::vector<int> route = plan.route[r];
    EXPECT_EQ(route.front(), f.starts[r]) << what;
    std::sort(route.begin(), route.end());
    std::vector<int> cells;
    for (int k = 0; k < static_cast<int>(plan.owner.size()); ++k) {
      if (plan.owner[k] == r) cells.push_back(k);
    }
    EXPECT_EQ(route, cells) << what;
    lo = std::min(lo, size);
    hi = std::max(hi, size);
  }
  return static_cast<double>(hi) / lo;
}

TEST(Baselines, Names) {
  EXPECT_EQ(parse_baseline("frontier"), BaselineKind::Frontier);
  EXPECT_EQ(parse_baseline("planner"), BaselineKind::Planner);
  EXPECT_EQ(parse_baseline("random"), std::nullopt);
  EXPECT_EQ(baseline_name(BaselineKind::Planner), "planner");
  EXPECT_EQ(baseline_name(BaselineKind::Frontier), "frontier");
}

TEST(Baselines, CompletePaperFieldGrid) {
  const core::Scenario s = testing::paper_scenario();
  const std::int64_t parity[] = {89, 44, 29, 22, 17};
  for (int n = 1; n <= 5; ++n) {
    const env::GridWorld w = grid(s, n);
    EXPECT_EQ(w.bounds().parity, parity[n - 1]);
    for (BaselineKind k : kKinds) {
      const learner::EpisodeStats e = baseline_episode_grid(w, k, kCap);
      expect_complete(e, std::string(baseline_name(k)) + " N=" + std::to_string(n));
      EXPECT_GE(e.steps, w.bounds().parity);
      EXPECT_FALSE(e.physics);
      std::cout << "[paper grid] " << baseline_name(k) << " N=" << n << ": " << e.steps
                << " steps (parity bound " << w.bounds().parity << ")\n";
    }
  }
}

TEST(Baselines, PlannerNearTheBoundOnThePaperField) {
  // Regression guard on the planner's quality: within 15 % of the parity bound for N = 1..5.
  const core::Scenario s = testing::paper_scenario();
  for (int n = 1; n <= 5; ++n) {
    const env::GridWorld w = grid(s, n);
    const learner::EpisodeStats e = baseline_episode_grid(w, BaselineKind::Planner, kCap);
    EXPECT_LE(static_cast<double>(e.steps), 1.15 * static_cast<double>(w.bounds().parity))
        << "N=" << n;
  }
}

TEST(Baselines, CompleteAuthors13Grid) {
  const core::Scenario s = authors13();
  for (int n = 1; n <= 5; ++n) {
    const env::GridWorld w = grid(s, n);
    EXPECT_EQ(w.target_cells(), 100);
    for (BaselineKind k : kKinds) {
      const learner::EpisodeStats e = baseline_episode_grid(w, k, kCap);
      expect_complete(e, std::string(baseline_name(k)) + " 13x13 N=" + std::to_string(n));
      std::cout << "[13x13 grid] " << baseline_name(k) << " N=" << n << ": " << e.steps
                << " steps (parity bound " << w.bounds().parity << ")\n";
    }
  }
}

TEST(Baselines, CompleteWithUnreachablePocketGrid) {
  const core::Scenario s = pocket();
  for (int n = 1; n <= 3; ++n) {
    const env::GridWorld w = grid(s, n);
    ASSERT_LT(w.target_cells(), w.free_cells());
    for (BaselineKind k : kKinds) {
      const learner::EpisodeStats e = baseline_episode_grid(w, k, kCap);
      expect_complete(e, std::string(baseline_name(k)) + " pocket N=" + std::to_string(n));
    }
  }
}

TEST(Baselines, NeverWorseThanRandomOnAverage) {
  const core::Scenario s = testing::paper_scenario();
  for (int n = 1; n <= 5; ++n) {
    const env::GridWorld w = grid(s, n);
    double random_mean = 0.0;
    constexpr int kSeeds = 4;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      core::Rng rng(static_cast<std::uint64_t>(seed), "random-baseline");
      const learner::EpisodeStats e = learner::random_episode_grid(w, rng, 100000);
      random_mean += static_cast<double>(e.steps) / kSeeds;
    }
    for (BaselineKind k : kKinds) {
      const learner::EpisodeStats e = baseline_episode_grid(w, k, kCap);
      EXPECT_LT(static_cast<double>(e.steps), random_mean) << baseline_name(k) << " N=" << n;
    }
  }
}

TEST(Baselines, PlannerRegionsConnectedAndBalanced) {
  struct Case {
    core::Scenario scenario;
    int robots;
    double max_ratio;
    std::string name;
  };
  const std::vector<Case> cases = {
      {testing::paper_scenario(), 1, 1.0, "paper N=1"},
      {testing::paper_scenario(), 2, 1.2, "paper N=2"},
      {testing::paper_scenario(), 3, 1.3, "paper N=3"},
      {testing::paper_scenario(), 4, 1.4, "paper N=4"},
      {testing::paper_scenario(), 5, 1.5, "paper N=5"},
      {authors13(), 3, 1.3, "13x13 N=3"},
      {authors13(), 5, 1.5, "13x13 N=5"},
      {pocket(), 3, 2.0, "pocket N=3"},
  };
  for (const Case& c : cases) {
    const env::GridWorld w = grid(c.scenario, c.robots);
    const Field f = make_field(w);
    const Plan plan = make_plan(f);
    const double ratio = check_regions(f, plan, c.name);
    EXPECT_LE(ratio, c.max_ratio) << c.name;
    std::int64_t longest = 0;
    for (std::int64_t r : plan.route_steps) longest = std::max(longest, r);
    std::cout << "[regions] " << c.name << ": sizes";
    for (int size : plan.region_size) std::cout << ' ' << size;
    std::cout << " (max/min " << ratio << "), route steps";
    for (std::int64_t r : plan.route_steps) std::cout << ' ' << r;
    std::cout << " (parity bound " << w.bounds().parity << ")\n";
  }
}

TEST(Baselines, PlannerCellBalanceWithoutRouteBalancing) {
  // Steps 1-2 alone balance cell counts: adjacent regions differ by at most one cell here.
  const env::GridWorld w = grid(testing::paper_scenario(), 5);
  PlannerOptions o;
  o.balance_routes = false;
  const Plan plan = make_plan(make_field(w), o);
  const double ratio = check_regions(make_field(w), plan, "cells only");
  EXPECT_LE(ratio, 1.2);
  EXPECT_EQ(plan.evaluations, 0);
}

TEST(Baselines, RoutesVisitEveryCell) {
  // route_cells on a plain 4 x 3 room: a Hamiltonian path exists, so 11 moves.
  const env::GridWorld w =
      grid(testing::map_scenario("######\n#1...#\n#....#\n#....#\n######\n"), 1);
  const Field f = make_field(w);
  std::vector<int> cells;
  for (int k = 0; k < static_cast<int>(f.target.size()); ++k) {
    if (f.target[k]) cells.push_back(k);
  }
  std::vector<int> order;
  EXPECT_EQ(route_cells(f, cells, f.starts[0], order), 11);
  EXPECT_EQ(order.size(), 12u);
  EXPECT_EQ(order.front(), f.starts[0]);
}

TEST(Baselines, Deterministic) {
  const core::Scenario s = testing::paper_scenario();
  for (int n : {2, 5}) {
    const env::GridWorld w = grid(s, n);
    for (BaselineKind k : kKinds) {
      Baseline a(k), b(k);
      env::GridState sa, sb;
      const learner::EpisodeStats x = run_episode(w, a, sa, kCap);
      const learner::EpisodeStats y = run_episode(w, b, sb, kCap);
      EXPECT_EQ(x.steps, y.steps);
      EXPECT_EQ(x.reward, y.reward);
      EXPECT_TRUE(sa == sb);
      // The same policy object again (the planner keeps its plan).
      const learner::EpisodeStats z = run_episode(w, a, sa, kCap);
      EXPECT_EQ(x.steps, z.steps);
      EXPECT_TRUE(sa == sb);
    }
  }
}

TEST(Baselines, GridWorldCarriesOutEveryMove) {
  // The mover only emits moves the grid world carries out, or waits against a blocked cell:
  // a robot that does not move must have aimed at an obstacle, a wall or a robot.
  const core::Scenario s = testing::paper_scenario();
  for (int n : {3, 5}) {
    const env::GridWorld w = grid(s, n);
    for (BaselineKind k : kKinds) {
      Baseline p(k);
      env::GridState st;
      w.reset(st);
      p.reset(w, st);
      std::vector<env::Action> act(static_cast<std::size_t>(n));
      std::vector<double> reward(static_cast<std::size_t>(n));
      while (!w.is_done(st) && st.steps < kCap) {
        p.act(w, st, act);
        const env::GridState before = st;
        w.step(st, act, reward);
        for (int i = 0; i < n; ++i) {
          if (st.pos[i] != before.pos[i]) continue;
          const int a = static_cast<int>(act[i]);
          const std::int32_t to =
              before.pos[i] + env::kActionDRow[a] * w.stride() + env::kActionDCol[a];
          EXPECT_GT(before.codes[to], discretizer::CellType::Covered)
              << baseline_name(k) << " N=" << n << " robot " << i << " step " << before.steps;
        }
      }
      EXPECT_TRUE(w.is_done(st));
    }
  }
}

TEST(Baselines, StepByStepMatchesRunEpisode) {
  const env::GridWorld w = grid(testing::paper_scenario(), 3);
  for (BaselineKind k : kKinds) {
    Baseline p(k);
    env::GridState st;
    std::int64_t callbacks = 0;
    const learner::EpisodeStats e =
        run_episode(w, p, st, kCap, [&](const env::GridState&) { ++callbacks; });
    EXPECT_EQ(callbacks, e.steps);
    EXPECT_EQ(baseline_episode_grid(w, k, kCap).steps, e.steps);
  }
}

TEST(Baselines, FrontierGoalsAreKnownAndDistinct) {
  const env::GridWorld w = grid(testing::paper_scenario(), 5);
  FrontierPolicy p;
  env::GridState st;
  w.reset(st);
  p.reset(w, st);
  std::vector<env::Action> act(5);
  std::vector<double> reward(5);
  while (!w.is_done(st) && st.steps < kCap) {
    p.act(w, st, act);
    std::vector<int> goals;
    for (int g : p.goals()) {
      if (g < 0) continue;
      EXPECT_TRUE(p.known()[g]) << "step " << st.steps;
      goals.push_back(g);
    }
    // Two robots share a goal only when fewer known uncovered cells are left than robots.
    std::sort(goals.begin(), goals.end());
    if (std::adjacent_find(goals.begin(), goals.end()) != goals.end()) {
      int open = 0;
      for (int r = 0; r < w.map().rows; ++r) {
        for (int c = 0; c < w.map().cols; ++c) {
          const int k = r * w.map().cols + c;
          open += p.known()[k] && w.target_mask()[k] && st.visits[w.to_padded({c, r})] == 0;
        }
      }
      EXPECT_LT(open, 5) << "step " << st.steps;
    }
    w.step(st, act, reward);
  }
  EXPECT_TRUE(w.is_done(st));
  // At the start only the five windows (and start cells) are known.
  w.reset(st);
  p.reset(w, st);
  int known = 0;
  for (std::uint8_t k : p.known()) known += k;
  EXPECT_GT(known, 25);
  EXPECT_LT(known, 144);
}

TEST(Baselines, OtherRadiiAndDiagonalMoves) {
  const std::string path = std::string(FIELDCOV_SOURCE_DIR) + "/scenarios/paper-12x12.toml";
  for (int delta : {1, 3}) {
    const core::Scenario s =
        core::load_scenario(path, {core::Override{"sensing.radius", std::to_string(delta), ""}});
    for (int n : {1, 3}) {
      const env::GridWorld w = grid(s, n);
      for (BaselineKind k : kKinds) {
        expect_complete(baseline_episode_grid(w, k, kCap),
                        std::string(baseline_name(k)) + " delta=" + std::to_string(delta));
      }
    }
  }
  const core::Scenario diag =
      core::load_scenario(path, {core::Override{"robots.actions", "8", ""}});
  for (int n : {1, 3, 5}) {
    const env::GridWorld w = grid(diag, n);
    ASSERT_EQ(w.actions(), 8);
    for (BaselineKind k : kKinds) {
      const learner::EpisodeStats e = baseline_episode_grid(w, k, kCap);
      expect_complete(e, std::string(baseline_name(k)) + " diagonals N=" + std::to_string(n));
      EXPECT_GE(e.steps, w.bounds().counting);
    }
  }
  const env::PhysicsCoverageWorld pw = physics(diag, 3);
  for (BaselineKind k : kKinds) {
    expect_complete(baseline_episode_physics(pw, k, 2000),
                    std::string(baseline_name(k)) + " physics diagonals");
  }
}

TEST(Baselines, CompletePhysicsWorld) {
  struct Case {
    core::Scenario scenario;
    std::string name;
  };
  const std::vector<Case> cases = {
      {testing::paper_scenario(), "paper"}, {authors13(), "13x13"}, {pocket(), "pocket"}};
  for (const Case& c : cases) {
    const env::PhysicsCoverageWorld w = physics(c.scenario, 3);
    for (BaselineKind k : kKinds) {
      const learner::EpisodeStats e = baseline_episode_physics(w, k, 2000);
      expect_complete(e, std::string(baseline_name(k)) + " physics " + c.name);
      EXPECT_TRUE(e.physics);
      EXPECT_GT(e.sim_time_s, 0.0);
      std::cout << "[" << c.name << " physics] " << baseline_name(k) << " N=3: " << e.steps
                << " steps (parity bound " << w.bounds().parity << "), sim " << e.sim_time_s
                << " s, collisions " << e.collisions << ", failed primitives "
                << e.failed_primitives << "\n";
    }
  }
}

TEST(Baselines, PhysicsDeterministic) {
  const env::PhysicsCoverageWorld w = physics(testing::paper_scenario(), 3);
  for (BaselineKind k : kKinds) {
    const learner::EpisodeStats x = baseline_episode_physics(w, k, 2000);
    const learner::EpisodeStats y = baseline_episode_physics(w, k, 2000);
    EXPECT_EQ(x.steps, y.steps);
    EXPECT_EQ(x.reward, y.reward);
    EXPECT_EQ(x.sim_time_s, y.sim_time_s);
    EXPECT_EQ(x.energy_j, y.energy_j);
    EXPECT_EQ(x.collisions, y.collisions);
  }
}

}  // namespace
}  // namespace fieldcov::baselines
