// Issue 15's failures, communication and study metrics (env/realism.h) in both worlds, and the
// baselines and tuned claims handing a failed robot's share to the others.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "baselines/baseline.h"
#include "core/error.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "env/realism.h"
#include "learner/claims.h"
#include "support/paper_field.h"

namespace fieldcov::env {
namespace {

using discretizer::CellType;

// A 6 x 1 corridor with two robots, and a room whose right part is reached only through a door.
constexpr const char* kCorridor =
    "########\n"
    "#1....2#\n"
    "########\n";
constexpr const char* kDoor =
    "#######\n"
    "#1.#..#\n"
    "#2....#\n"
    "#..#..#\n"
    "#######\n";

core::Scenario scenario(const char* map, const std::string& extra) {
  return testing::map_scenario(map, extra);
}

TEST(Failures, OffByDefaultTheWorldsStayOnTheirFastPath) {
  const core::Scenario s = testing::paper_scenario();
  EXPECT_FALSE(s.failures.enabled());
  EXPECT_FALSE(s.communication.limited());
  EXPECT_FALSE(s.metrics.detail);
  EXPECT_FALSE(GridWorld(s).detailed());
  GridWorld w(s);
  GridState st;
  w.reset(st);
  EXPECT_TRUE(st.failed.empty());
  EXPECT_TRUE(st.know.empty());
  EXPECT_TRUE(st.study.trace.empty());
}

TEST(Failures, AFailedGridRobotNeverMovesAgainAndIsAnObstacle) {
  GridWorld w(scenario(kCorridor, "[failures]\nrobots = [2]\nat = [1]\n"));
  GridState s;
  w.reset(s);
  std::vector<double> r(2);
  const std::vector<Action> left = {Action::Right, Action::Left};
  w.step(s, left, r);  // joint step 1: both move, then robot 2 fails
  ASSERT_EQ(s.failed, (std::vector<std::uint8_t>{0, 1}));
  const core::Cell stuck = w.cell_of(s, 1);
  EXPECT_EQ(stuck, (core::Cell{5, 1}));
  EXPECT_EQ(s.codes[w.to_padded(stuck)], CellType::Obstacle);
  for (int k = 0; k < 10; ++k) {
    w.step(s, left, r);
    EXPECT_EQ(w.cell_of(s, 1), stuck);
    EXPECT_EQ(r[1], 0.0);
  }
  // Robot 1 is stopped by the failed robot's cell (an obstacle), never enters it.
  EXPECT_EQ(w.cell_of(s, 0), (core::Cell{4, 1}));
  // Everything is covered (the cell behind the failed robot was its start): done.
  EXPECT_TRUE(s.done);
  EXPECT_EQ(s.lost, 0);
  EXPECT_EQ(w.covered(s), w.target_cells());
  // The observation shows the failed robot as an obstacle.
  const auto window = discretizer::decode(w.observe<1>(s, 0), w.delta());
  EXPECT_EQ(window[static_cast<std::size_t>(w.delta() * (2 * w.delta() + 1) + w.delta() + 1)],
            CellType::Obstacle);
}

TEST(Failures, CellsCutOffByAFailedRobotAreLostAndTheEpisodeEndsWithout) {
  // Robot 2 fails at once in the corridor: the two cells behind it are cut off from robot 1.
  GridWorld w(
      scenario("#########\n#1...2..#\n#########\n", "[failures]\nrobots = [2]\nat = [0]\n"));
  GridState s;
  w.reset(s);
  EXPECT_EQ(s.lost, 2);
  EXPECT_EQ(s.uncovered, 3);
  std::vector<double> r(2);
  const std::vector<Action> right = {Action::Right, Action::Up};
  EXPECT_FALSE(w.step(s, right, r));
  EXPECT_FALSE(w.step(s, right, r));
  EXPECT_TRUE(w.step(s, right, r));  // cols 2..4 covered: all the survivor can reach
  EXPECT_EQ(w.covered(s), w.target_cells() - 2);
  EpisodeStats e;
  finish_episode_stats(w, s, s.done, e);
  EXPECT_EQ(e.lost_cells, 2);
  EXPECT_EQ(e.failed_robots, 1);
  // Without the failure the same moves do not finish.
  GridWorld ideal(scenario("#########\n#1...2..#\n#########\n", ""));
  GridState t;
  ideal.reset(t);
  for (int k = 0; k < 3; ++k) ideal.step(t, right, r);
  EXPECT_FALSE(t.done);
}

TEST(Failures, TheEndConditionCountsOnlyWhatTheSurvivorsCanReach) {
  // Robot 1 fails at once in the doorway's row; robot 2 must still cover everything it reaches.
  GridWorld w(scenario(kDoor, "[failures]\nrobots = [1]\nat = [0]\n"));
  GridState s;
  w.reset(s);
  EXPECT_EQ(s.failures, 1);
  EXPECT_EQ(s.lost, 0);  // robot 1's cell is covered, nothing is cut off
  EXPECT_FALSE(s.done);
  baselines::Baseline frontier(baselines::BaselineKind::Frontier);
  const EpisodeStats e = baselines::run_episode(w, frontier, s, 200);
  EXPECT_TRUE(e.completed);
  EXPECT_EQ(e.covered, e.target);
  EXPECT_EQ(e.failed_robots, 1);
  EXPECT_EQ(w.cell_of(s, 0), (core::Cell{1, 1}));
  EXPECT_EQ(e.idle[0], 0);  // a failed robot is not idle, it is gone
}

TEST(Failures, BaselinesCoverAFailedRobotsShareInBothWorlds) {
  core::Scenario s = testing::paper_scenario();
  s.failures.robots = {1};
  s.failures.at = {3};
  for (const auto kind : {baselines::BaselineKind::Frontier, baselines::BaselineKind::Planner}) {
    const GridWorld w(s);
    GridState st;
    baselines::Baseline policy(kind);
    const EpisodeStats e = baselines::run_episode(w, policy, st, 2000);
    EXPECT_TRUE(e.completed) << baselines::baseline_name(kind);
    EXPECT_EQ(e.covered + e.lost_cells, e.target);
    EXPECT_EQ(e.failed_robots, 1);
    // The failed robot covered only its first cells; the others did the rest.
    int by_failed = 0;
    for (const std::uint16_t f : st.first_robot) by_failed += f == 1;
    EXPECT_LE(by_failed, 4) << baselines::baseline_name(kind);
  }
  const PhysicsCoverageWorld pw(s);
  PhysicsCoverageState ps;
  baselines::Baseline frontier(baselines::BaselineKind::Frontier);
  const EpisodeStats pe = baselines::run_episode(pw, frontier, ps, 2000);
  EXPECT_TRUE(pe.completed);
  EXPECT_EQ(pe.failed_robots, 1);
  EXPECT_EQ(pe.covered + pe.lost_cells, pe.target);
  ASSERT_EQ(ps.failed.size(), 3u);
  EXPECT_TRUE(ps.failed[0]);
}

TEST(Failures, ThePlannerReplansAmongTheSurvivors) {
  core::Scenario s = testing::paper_scenario();
  s.failures.robots = {2};
  s.failures.at = {4};
  const GridWorld w(s);
  GridState st;
  baselines::PlannerPolicy planner;
  w.reset(st);
  planner.reset(w, st);
  std::vector<Action> a(static_cast<std::size_t>(w.robots()));
  std::vector<double> r(a.size());
  EXPECT_EQ(planner.survivors_plan(), nullptr);
  while (!st.done && st.steps < 2000) {
    planner.act(w, st, a);
    w.step(st, a, r);
  }
  EXPECT_TRUE(st.done);
  EXPECT_EQ(planner.replans(), 1);
  ASSERT_NE(planner.survivors_plan(), nullptr);
  EXPECT_EQ(planner.survivors_plan()->route.size(), static_cast<std::size_t>(w.robots() - 1));
}

TEST(Failures, RateDrawsAreSeededPerEpisodeAndSpareTheLastSurvivor) {
  core::Scenario s = testing::paper_scenario();
  s.failures.rate = 0.05;
  s.failures.seed = 7;
  const FailureModel m(s, 3);
  std::vector<std::int64_t> a, b, c;
  m.schedule(0, a);
  m.schedule(0, b);
  m.schedule(1, c);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (std::uint64_t e = 0; e < 50; ++e) {
    m.schedule(e, a);
    EXPECT_GE(std::count(a.begin(), a.end(), kNeverFails), 1) << e;
    for (const std::int64_t t : a) EXPECT_GE(t, 1);
  }
  s.failures.seed = 8;
  const FailureModel other(s, 3);
  other.schedule(0, c);
  m.schedule(0, a);
  EXPECT_NE(a, c);
}

TEST(Failures, BadKeysAreInputErrors) {
  const std::string map = "name = \"t\"\n[field]\nmap = \"\"\"\n#####\n#1.2#\n#####\n\"\"\"\n";
  EXPECT_NE(
      testing::load_error(map + "[failures]\nrobots = [3]\nat = [1]\n").find("failures.robots[0]"),
      std::string::npos);
  EXPECT_NE(testing::load_error(map + "[failures]\nrobots = [1]\n").find("failures.robots"),
            std::string::npos);
  EXPECT_NE(testing::load_error(map + "[failures]\nrobots = [1, 1]\nat = [1, 2]\n")
                .find("each robot at most once"),
            std::string::npos);
  EXPECT_NE(
      testing::load_error(map + "[failures]\nrobots = [1]\nat = [-1]\n").find("failures.at[0]"),
      std::string::npos);
  EXPECT_NE(testing::load_error(map + "[failures]\nrate = 1.0\n").find("failures.rate"),
            std::string::npos);
  EXPECT_NE(testing::load_error(map + "[failures]\nrobots = \"1\"\n").find("failures.robots"),
            std::string::npos);
  EXPECT_NE(testing::load_error(map + "[communication]\nrange = -1\n").find("communication.range"),
            std::string::npos);
  EXPECT_NE(testing::load_error(map + "[communication]\nline_of_sight = 1\n")
                .find("communication.line_of_sight"),
            std::string::npos);
  EXPECT_NE(testing::load_error(map + "[metrics]\ndetail = \"yes\"\n").find("metrics.detail"),
            std::string::npos);
  // range = inf is the default (the shared map); a finite one is read as given.
  const core::Scenario inf =
      core::load_scenario_string(map + "[communication]\nrange = inf\n", "t.toml");
  EXPECT_FALSE(inf.communication.limited());
  const core::Scenario four = core::load_scenario_string(
      map + "[communication]\nrange = 4\nline_of_sight = true\n[failures]\nrate = 0.5\nseed = 9\n",
      "t.toml");
  EXPECT_EQ(four.communication.range, 4.0);
  EXPECT_TRUE(four.communication.line_of_sight);
  EXPECT_EQ(four.failures.rate, 0.5);
  EXPECT_EQ(four.failures.seed, 9u);
  EXPECT_EQ(inf.failures.seed, inf.seed);
  // --robots below a failing robot's number: the world says so.
  core::Scenario s =
      testing::map_scenario("#####\n#1.2#\n#####\n", "[failures]\nrobots = [2]\nat = [1]\n");
  EXPECT_THROW(GridWorld(s, GridWorldConfig{1, 0}), core::InputError);
}

TEST(Metrics, GridPathIdleRefusalsAndTrace) {
  GridWorld w(scenario(kCorridor, "[metrics]\ndetail = true\n"));
  GridState s;
  baselines::Baseline frontier(baselines::BaselineKind::Frontier);
  w.reset(s);
  std::vector<double> r(2);
  // Robot 1 bumps into the wall (refused: blocked), robot 2 moves left.
  w.step(s, std::vector<Action>{Action::Up, Action::Left}, r);
  // Robot 1 moves right; robot 2 tries to enter... its left neighbour is free: moves.
  w.step(s, std::vector<Action>{Action::Right, Action::Left}, r);
  // Now robots at cols 2 and 4; robot 1 right to 3, robot 2 left into 3: refused (robot).
  w.step(s, std::vector<Action>{Action::Right, Action::Left}, r);
  EXPECT_EQ(s.study.path, (std::vector<double>{2.0, 2.0}));
  EXPECT_EQ(s.study.idle, (std::vector<std::int64_t>{1, 1}));
  EXPECT_EQ(s.study.failures.blocked, 1);
  EXPECT_EQ(s.study.failures.robot, 1);
  ASSERT_EQ(s.study.trace.size(), 4u);
  EXPECT_EQ(s.study.trace[0].covered, 2);
  EXPECT_EQ(s.study.trace[1].covered, 3);
  EXPECT_EQ(s.study.trace[2].covered, 5);
  EXPECT_EQ(s.study.trace[3].covered, 6);
  EpisodeStats e;
  finish_episode_stats(w, s, s.done, e);
  EXPECT_TRUE(e.detail);
  // A refused move scores the robot on its own cell again (docs/rules.md): cols 1 and 4.
  EXPECT_EQ(e.redundant_cells, 2);
  EXPECT_EQ(total_path(e), 4.0);
}

TEST(Metrics, DetailChangesNoOutcomeInEitherWorld) {
  core::Scenario s = testing::paper_scenario();
  core::Scenario d = s;
  d.metrics.detail = true;
  for (const auto kind : {baselines::BaselineKind::Frontier, baselines::BaselineKind::Planner}) {
    const EpisodeStats a = baselines::baseline_episode_grid(GridWorld(s), kind, 1000);
    const EpisodeStats b = baselines::baseline_episode_grid(GridWorld(d), kind, 1000);
    EXPECT_EQ(a.steps, b.steps);
    EXPECT_EQ(a.reward, b.reward);
    EXPECT_FALSE(a.detail);
    EXPECT_TRUE(b.detail);
    EXPECT_EQ(static_cast<std::int64_t>(b.trace.size()), b.steps + 1);
    EXPECT_EQ(b.trace.back().covered, b.covered);
  }
  const EpisodeStats pa = baselines::baseline_episode_physics(
      PhysicsCoverageWorld(s), baselines::BaselineKind::Frontier, 500);
  const EpisodeStats pb = baselines::baseline_episode_physics(
      PhysicsCoverageWorld(d), baselines::BaselineKind::Frontier, 500);
  EXPECT_EQ(pa.steps, pb.steps);
  EXPECT_EQ(pa.sim_time_s, pb.sim_time_s);
  EXPECT_EQ(pa.energy_j, pb.energy_j);
  EXPECT_TRUE(pb.detail);
  EXPECT_GT(total_path(pb), 0.0);
  EXPECT_EQ(pb.trace.back().sim_time_s, pb.sim_time_s);
}

TEST(Communication, OutOfRangeRobotsDoNotLearnEachOthersCoverage) {
  // Range 2 cells: the corridor's two robots are 5 cells apart.
  GridWorld w(scenario(kCorridor, "[communication]\nrange = 2\n[sensing]\nradius = 1\n"));
  GridState s;
  w.reset(s);
  std::vector<double> r(2);
  w.step(s, std::vector<Action>{Action::Up, Action::Left}, r);  // robot 2 covers col 5
  // Robot 1 at col 1 does not know col 5 is covered; robot 2 does.
  const std::size_t cells = s.visits.size();
  const std::int32_t p5 = w.to_padded({5, 1});
  EXPECT_EQ(s.know[p5], 0);
  EXPECT_EQ(s.know[cells + p5], 1);
  EXPECT_EQ(s.study.messages, 0);
  // Robot 2 moves to col 4, then 3: within 2 cells of robot 1 (col 1): they merge.
  w.step(s, std::vector<Action>{Action::Up, Action::Left}, r);
  w.step(s, std::vector<Action>{Action::Up, Action::Left}, r);
  EXPECT_EQ(s.know[p5], 1);
  EXPECT_EQ(s.study.messages, 2);
  EXPECT_GT(s.study.bytes, 16);
  // Robot 1's window shows what it knows: col 2 is Uncovered for it until someone covers it.
}

TEST(Communication, ARobotsWindowReadsItsOwnKnowledge) {
  // Robot 2 covers col 4, then leaves it; robot 1 beside it at col 3 sees col 4 as covered only
  // when they share a map.
  const std::vector<std::vector<Action>> moves = {
      {Action::Right, Action::Left}, {Action::Right, Action::Left}, {Action::Up, Action::Right}};
  auto right_of_robot_1 = [&](const std::string& extra) {
    GridWorld w(scenario(kCorridor, "[sensing]\nradius = 1\n" + extra));
    GridState s;
    w.reset(s);
    std::vector<double> r(2);
    for (const auto& m : moves) w.step(s, m, r);
    EXPECT_EQ(w.cell_of(s, 0), (core::Cell{3, 1}));
    EXPECT_EQ(w.cell_of(s, 1), (core::Cell{5, 1}));
    return discretizer::decode(w.observe<1>(s, 0), 1)[5];
  };
  EXPECT_EQ(right_of_robot_1(""), CellType::Covered);
  EXPECT_EQ(right_of_robot_1("[communication]\nrange = 100\n"), CellType::Covered);
  EXPECT_EQ(right_of_robot_1("[communication]\nrange = 0\n"), CellType::Uncovered);
  // Within range 1 after the last step? Robots at cols 3 and 5 are 2 apart: range 2 links them.
  EXPECT_EQ(right_of_robot_1("[communication]\nrange = 2\n"), CellType::Covered);
}

TEST(Communication, ARangeCoveringTheFieldEqualsTheSharedMap) {
  core::Scenario s = testing::paper_scenario();
  core::Scenario far = s;
  far.communication.range = 100.0;  // beyond the field's diagonal: everyone always linked
  for (const auto kind : {baselines::BaselineKind::Frontier, baselines::BaselineKind::Planner}) {
    const GridWorld a(s), b(far);
    GridState sa, sb;
    baselines::Baseline pa(kind), pb(kind);
    const EpisodeStats ea = baselines::run_episode(a, pa, sa, 1000);
    const EpisodeStats eb = baselines::run_episode(b, pb, sb, 1000);
    EXPECT_EQ(ea.steps, eb.steps);
    EXPECT_EQ(ea.reward, eb.reward);
    EXPECT_EQ(sa.visits, sb.visits);
    EXPECT_GT(eb.messages, 0);
    // Every robot knows exactly the covered cells.
    for (int i = 0; i < b.robots(); ++i) {
      for (std::size_t p = 0; p < sb.visits.size(); ++p) {
        ASSERT_EQ(sb.know[static_cast<std::size_t>(i) * sb.visits.size() + p] != 0,
                  sb.visits[p] > 0);
      }
    }
  }
  // The learner's observations too: the same keys along the same episode.
  const GridWorld a(s), b(far);
  GridState sa, sb;
  a.reset(sa);
  b.reset(sb);
  baselines::Baseline pol(baselines::BaselineKind::Frontier);
  pol.reset(a, sa);
  std::vector<Action> act(3);
  std::vector<double> r(3);
  while (!sa.done && sa.steps < 200) {
    for (int i = 0; i < 3; ++i) ASSERT_EQ(a.observe<1>(sa, i), b.observe<1>(sb, i));
    pol.act(a, sa, act);
    a.step(sa, act, r);
    b.step(sb, act, r);
  }
  const PhysicsCoverageWorld pa(s), pb(far);
  const EpisodeStats qa =
      baselines::baseline_episode_physics(pa, baselines::BaselineKind::Frontier, 300);
  const EpisodeStats qb =
      baselines::baseline_episode_physics(pb, baselines::BaselineKind::Frontier, 300);
  EXPECT_EQ(qa.steps, qb.steps);
  EXPECT_EQ(qa.sim_time_s, qb.sim_time_s);
}

TEST(Claims, AFailedRobotClaimsNothingAndItsShareGoesToTheOthers) {
  // A 1 x 8 strip of target cells in a padded grid of stride 10, robots at both ends and middle.
  const int stride = 10;
  std::vector<std::uint8_t> target(30, 0);
  std::vector<std::int32_t> cells;
  for (int c = 1; c <= 8; ++c) {
    target[static_cast<std::size_t>(stride + c)] = 1;
    cells.push_back(stride + c);
  }
  learner::ClaimSplit split;
  split.build(target, cells, stride, 3);
  const std::vector<std::int32_t> robots = {stride + 1, stride + 4, stride + 8};
  std::vector<std::int32_t> visits(30, 0);
  for (const auto p : robots) visits[static_cast<std::size_t>(p)] = 1;
  split.compute(robots, visits);
  int owned_by_1 = 0;
  for (const auto p : cells) owned_by_1 += split.owner(static_cast<std::size_t>(p)) == 1;
  EXPECT_GT(owned_by_1, 0);
  const std::vector<std::uint8_t> failed = {0, 1, 0};
  split.set_failed(failed, robots);
  split.compute(robots, visits);
  for (const auto p : cells) {
    if (visits[static_cast<std::size_t>(p)] == 0) {
      EXPECT_NE(split.owner(static_cast<std::size_t>(p)), 1) << p;
    }
  }
  EXPECT_EQ(split.digits()[1], 0);
  EXPECT_NE(split.digits()[0], 0);
  EXPECT_NE(split.digits()[2], 0);
  // Robot 0 reaches only cells 2..3 (the failed robot's cell blocks the strip): it claims them,
  // robot 2 claims 5..7.
  EXPECT_EQ(split.owner(static_cast<std::size_t>(stride + 3)), 0);
  EXPECT_EQ(split.owner(static_cast<std::size_t>(stride + 5)), 2);
}

}  // namespace
}  // namespace fieldcov::env
