// The learner's variations beyond the paper (LearnerOptions): each changes behaviour in the
// expected direction on a small case, and the paper's loop is untouched.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

#include "env/grid_world.h"
#include "learner/runner.h"
#include "learner/state_keys.h"
#include "support/paper_field.h"

namespace fieldcov::learner {
namespace {

TEST(LocationKeys, DifferPerCellAndIgnoreTheWindow) {
  const core::Scenario s = testing::map_scenario("######\n#1..2#\n#....#\n######\n",
                                                 "[robots]\ncount = 2\n[sensing]\nradius = 1\n");
  const env::GridWorld world(s);
  env::GridState state;
  world.reset(state);
  LocationKeys keys;
  const auto k0 = keys.key<1>(world, state, 0);
  const auto k1 = keys.key<1>(world, state, 1);
  EXPECT_EQ(k0.w[0], static_cast<std::uint64_t>(world.map().index({1, 1})));
  EXPECT_EQ(k1.w[0], static_cast<std::uint64_t>(world.map().index({4, 1})));
  // Every free cell gets its own key.
  std::set<std::uint64_t> seen;
  for (int r = 1; r <= 2; ++r) {
    for (int c = 1; c <= 4; ++c) {
      state.pos[0] = world.to_padded({c, r});
      seen.insert(keys.key<1>(world, state, 0).w[0]);
    }
  }
  EXPECT_EQ(seen.size(), 8u);
}

TEST(DirectionKeys, PointAlongAShortestPathToTheNearestUncoveredCell) {
  // A corridor longer than the window: the robot at the left end, everything but the far end
  // covered.
  const core::Scenario s =
      testing::map_scenario("##########\n#1.......#\n##########\n", "[sensing]\nradius = 1\n");
  const env::GridWorld world(s);
  env::GridState state;
  world.reset(state);
  for (int c = 1; c <= 6; ++c) state.visits[world.to_padded({c, 1})] = 1;
  DirectionKeys<8> beyond(world, true), always(world, false);
  beyond.prepare(world, state);
  always.prepare(world, state);
  // Nearest uncovered cell (7, 1) is 6 moves to the right: digit 1 + Right (2) = 3.
  EXPECT_EQ(beyond.key<2>(world, state, 0).w[1], 3u);
  EXPECT_EQ(always.key<2>(world, state, 0).w[1], 3u);
  // The window word is the plain observation.
  EXPECT_EQ(beyond.key<2>(world, state, 0).w[0], (world.observe<2, 8>(state, 0).w[0]));
  // Next to an uncovered cell: the window shows it, so "beyond" gives 0, "always" still points.
  state.pos[0] = world.to_padded({6, 1});
  EXPECT_EQ(beyond.key<2>(world, state, 0).w[1], 0u);
  EXPECT_EQ(always.key<2>(world, state, 0).w[1], 3u);
  // Uncovered cell to the left only: Left (0) -> 1.
  for (int c = 1; c <= 8; ++c) state.visits[world.to_padded({c, 1})] = c == 1 ? 0 : 1;
  state.pos[0] = world.to_padded({8, 1});
  always.prepare(world, state);
  EXPECT_EQ(always.key<2>(world, state, 0).w[1], 1u);
  // Nothing uncovered: 0.
  state.visits[world.to_padded({1, 1})] = 1;
  always.prepare(world, state);
  EXPECT_EQ(always.key<2>(world, state, 0).w[1], 0u);
}

TEST(DirectionKeys, DigitDecodesToTheActionOfTheSmallestNeighbourDistance) {
  // dist on a 3 x 3 padded patch around centre 4 (stride 3): left 5, up 2, right 2, down 7.
  std::vector<std::int32_t> dist = {kFar, 2, kFar, 5, 3, 2, kFar, 7, kFar};
  EXPECT_EQ(direction_digit(dist, 4, 3, 1, false), 2);  // up (1) wins the tie with right
  EXPECT_EQ(direction_digit(dist, 4, 3, 2, true), 2);   // 3 moves: beyond a delta-2 window
  EXPECT_EQ(direction_digit(dist, 4, 3, 3, true), 0);   // within a delta-3 window
  std::vector<std::int32_t> none(9, kFar);
  EXPECT_EQ(direction_digit(none, 4, 3, 1, false), 0);
}

TEST(ClaimedDirectionKeys, EachRobotPointsAtTheUncoveredCellsItIsNearest) {
  // A corridor with a robot at each end and four uncovered cells, (3..6, 1), in between. (The
  // claims here are balanced already, or cannot be balanced, so they are the plain Voronoi split.)
  const core::Scenario s = testing::map_scenario("##########\n#1......2#\n##########\n",
                                                 "[robots]\ncount = 2\n[sensing]\nradius = 1\n");
  const env::GridWorld world(s);
  env::GridState state;
  world.reset(state);
  for (int c = 1; c <= 8; ++c) state.visits[world.to_padded({c, 1})] = c >= 3 && c <= 6 ? 0 : 1;
  ClaimedDirectionKeys<8> keys(world);
  keys.prepare(world, state);
  // Robot 0 at (1, 1) claims (3, 1) and (4, 1): Right (2) -> 3. Robot 1 at (8, 1) claims
  // (5, 1) and (6, 1): Left (0) -> 1. The nearest-cell DirectionKeys agree here.
  EXPECT_EQ(keys.key<2>(world, state, 0).w[1], 3u);
  EXPECT_EQ(keys.key<2>(world, state, 1).w[1], 1u);
  EXPECT_EQ(keys.key<2>(world, state, 0).w[0], (world.observe<2, 8>(state, 0).w[0]));
  // Both robots left of every uncovered cell: robot 1 (nearer) claims them all, robot 0 claims
  // none and falls back to the nearest uncovered cell, to the right as well.
  state.pos[1] = world.to_padded({2, 1});
  keys.prepare(world, state);
  EXPECT_EQ(keys.digits()[1], 3);
  EXPECT_EQ(keys.digits()[0], 3);
  // (Who claims what here oscillates with the balancing rounds: every cell has the same cost
  // difference between the robots. The ten rounds end on the plain split, robot 1 all four.)
  for (int c = 3; c <= 6; ++c) EXPECT_EQ(keys.claimant(world.to_padded({c, 1}), 2), 1) << c;
  // Robot 1 at (7, 1) and robot 0 at (1, 1): (5, 1) is 2 from robot 1 and 4 from robot 0.
  // Robot 0 claims (3, 1) and (4, 1) only; a cell at equal distance goes to the lower index.
  state.pos[1] = world.to_padded({7, 1});
  for (int c = 1; c <= 8; ++c) state.visits[world.to_padded({c, 1})] = c == 4 ? 0 : 1;
  keys.prepare(world, state);  // (4, 1): 3 moves from each robot, claimed by robot 0
  EXPECT_EQ(keys.claimant(world.to_padded({4, 1}), 2), 0);
  EXPECT_EQ(keys.digits()[0], 3);
  EXPECT_EQ(keys.digits()[1], 1) << "claims nothing: falls back to the nearest, (4, 1)";
  // Nothing uncovered: 0 for both.
  state.visits[world.to_padded({4, 1})] = 1;
  keys.prepare(world, state);
  EXPECT_EQ(keys.digits()[0], 0);
  EXPECT_EQ(keys.digits()[1], 0);
}

TEST(ClaimedDirectionKeys, BalancedClaimsGiveTheLessBusyRobotMoreCells) {
  // An empty 6 x 6 room, robot 0 in the top-left corner, robot 1 at (3, 4). The plain Voronoi
  // split (path length = Manhattan distance here, ties to robot 0) gives robot 0 only 8 of the 34
  // uncovered cells; the weights move cells from robot 1 to robot 0.
  const core::Scenario s = testing::map_scenario(
      "########\n#1.....#\n#......#\n#......#\n#..2...#\n#......#\n#......#\n########\n",
      "[robots]\ncount = 2\n[sensing]\nradius = 1\n");
  const env::GridWorld world(s);
  env::GridState state;
  world.reset(state);
  ClaimedDirectionKeys<8> keys(world);
  keys.prepare(world, state);
  int plain[2] = {0, 0}, balanced[2] = {0, 0};
  for (int r = 1; r <= 6; ++r) {
    for (int c = 1; c <= 6; ++c) {
      const std::int32_t p = world.to_padded({c, r});
      if (state.visits[p] != 0) continue;
      const int d0 = (c - 1) + (r - 1), d1 = std::abs(c - 3) + std::abs(r - 4);
      ++plain[d1 < d0 ? 1 : 0];
      ++balanced[keys.claimant(p, 2)];
    }
  }
  EXPECT_EQ(plain[0], 8);
  EXPECT_EQ(plain[1], 26);
  EXPECT_EQ(balanced[0] + balanced[1], 34);
  EXPECT_LE(std::abs(balanced[1] - balanced[0]), 4) << balanced[0] << " / " << balanced[1];
  EXPECT_LT(keys.weights()[0], 0.0) << "the robot with fewer cells near it gets a lower cost";
  EXPECT_GT(keys.weights()[1], 0.0);
  EXPECT_DOUBLE_EQ(keys.weights()[0], -keys.weights()[1]);
}

TEST(ClaimedDirectionKeys, AmongTheNearestItTakesTheCellWithFewestUncoveredNeighbours) {
  // A 3 x 3 room, the robot in the middle of the top row:
  //   a R b      a = (1, 1), b = (3, 1)
  //   c . d      c = (1, 2), d = (3, 2)
  //   . . .
  const core::Scenario s =
      testing::map_scenario("#####\n#.1.#\n#...#\n#...#\n#####\n", "[sensing]\nradius = 1\n");
  const env::GridWorld world(s);
  env::GridState state;
  world.reset(state);
  const core::Cell a{1, 1}, b{3, 1}, c{1, 2}, d{3, 2};
  auto uncover_only = [&](std::initializer_list<core::Cell> cells) {
    for (int r = 1; r <= 3; ++r)
      for (int col = 1; col <= 3; ++col) state.visits[world.to_padded({col, r})] = 1;
    for (const core::Cell& x : cells) state.visits[world.to_padded(x)] = 0;
  };
  ClaimedDirectionKeys<8> keys(world);
  // a and b one move away, neither with an uncovered neighbour: the first in BFS order, a (Left).
  uncover_only({a, b});
  keys.prepare(world, state);
  EXPECT_EQ(keys.digits()[0], 1);
  // c below a is uncovered too: a has one uncovered neighbour, b none -> b (Right), against
  // BFS order. (Leaving b would strand it; a is covered on the way to c later.)
  uncover_only({a, b, c});
  keys.prepare(world, state);
  EXPECT_EQ(keys.digits()[0], 3);
  // The rule only breaks ties in distance: b one move away beats c two moves away, although b
  // has an uncovered neighbour (d) and c none.
  uncover_only({b, c, d});
  keys.prepare(world, state);
  EXPECT_EQ(keys.digits()[0], 3);
}

TEST(ClaimedDirectionKeys, AnUntrainedTableFollowsTheClaimsAndCoversTheField) {
  // New states start with kPrior on the pointed-to move, so an empty claimed table covers the
  // paper field greedily; an empty observation table ties every state to "left" and sticks.
  const core::Scenario s = testing::paper_scenario();
  const env::GridWorld world(s, {.robots = 3, .delta = 2});
  AnyQTable claimed = make_qtable(2, 4, StateDesign::ObservationClaimed);
  const EpisodeStats g = greedy_episode_grid(world, claimed, 1000);
  EXPECT_TRUE(g.completed);
  EXPECT_LE(g.steps, 40);
  EXPECT_EQ(table_states(claimed), 0u) << "evaluation does not insert";
  AnyQTable plain = make_qtable(2, 4);
  EXPECT_FALSE(greedy_episode_grid(world, plain, 1000).completed);
}

TEST(ClaimedDirectionKeys, LearnedValuesOverrideThePointedMoveOnlyByMoreThanTheBonus) {
  // A 3 x 2 room, the robot top-left. Its claim points Down, at (1, 2): one uncovered neighbour,
  // against two for (2, 1) to its right.
  const core::Scenario s =
      testing::map_scenario("#####\n#1..#\n#...#\n#####\n", "[sensing]\nradius = 1\n");
  const env::GridWorld world(s);
  env::GridState state;
  world.reset(state);
  ClaimedDirectionKeys<8> keys(world);
  keys.prepare(world, state);
  ASSERT_EQ(keys.digits()[0], 1 + static_cast<int>(env::Action::Down));
  const auto key = keys.key<2>(world, state, 0);
  // One greedy step (no learning) with the reset state's row set to `row`: where does it go?
  auto first_move = [&](const std::array<double, 4>& row) {
    QTable<2, 4> table(1, StateDesign::ObservationClaimed);
    *table.find_or_insert(key) = row;
    EpisodeParams p;
    p.learn = false;
    p.max_steps = 1;
    core::Rng rng(1, "unused");
    env::GridState st;
    run_episode_with<ClaimedDirectionKeys<8>, false>(world, table, st, rng, p, keys);
    return world.cell_of(st, 0);
  };
  const core::Cell right{2, 1}, down{1, 2};
  const double bonus = ClaimedDirectionKeys<8>::kHeuristic;
  EXPECT_EQ(first_move({0, 0, 0, 0}), down);
  EXPECT_EQ(first_move({0, 0, 0.5 * bonus, 0}), down)
      << "Right learned better, by less than the bonus";
  EXPECT_EQ(first_move({0, 0, 1.5 * bonus, 0}), right) << "by more than the bonus";
  // An unseen state: kPrior on the pointed move.
  QTable<2, 4> empty(1, StateDesign::ObservationClaimed);
  EpisodeParams p;
  p.learn = true;
  p.max_steps = 1;
  core::Rng rng(1, "unused");
  env::GridState st;
  run_episode_with<ClaimedDirectionKeys<8>, true>(world, empty, st, rng, p, keys);
  const auto& row = *empty.find(key);
  EXPECT_EQ(row[static_cast<int>(env::Action::Left)], 0.0);
  EXPECT_GT(row[static_cast<int>(env::Action::Down)], 0.0) << "kPrior, then one update";
}

TEST(OptimisticInit, NewRowsStartAtTheInitialValueAndUntriedActionsArePreferred) {
  const core::Scenario s =
      testing::map_scenario("#####\n#1..#\n#####\n", "[sensing]\nradius = 1\n");
  const env::GridWorld world(s);
  env::GridState start;
  world.reset(start);
  const auto key = world.observe<1, 8>(start, 0);
  QTable<1, 4> zero(1), optimistic(1);
  env::GridState state;
  core::Rng rng(1, "exploration");
  EpisodeParams p;
  p.max_steps = 2;
  p.q_init = 5.0;
  ObservationKeys<8> keys;
  run_episode_with<ObservationKeys<8>, false>(world, zero, state, rng, p, keys);
  run_episode_with<ObservationKeys<8>, true>(world, optimistic, state, rng, p, keys);
  // Both bump the walls left, then up. Zero rows: the tried actions fall below 0, the untried
  // stay at 0; optimistic rows: every new row starts at 5 and the tried actions fall below it.
  const auto& z = *zero.find(key);
  const auto& o = *optimistic.find(key);
  EXPECT_LT(z[0], 0.0);
  EXPECT_EQ(z[2], 0.0);
  EXPECT_LT(o[0], 5.0);
  EXPECT_LT(o[1], 5.0);
  EXPECT_EQ(o[2], 5.0);
  EXPECT_EQ(o[3], 5.0);
  // The greedy choice of the start state is now an untried action (Right), not a tried one.
  EXPECT_EQ(greedy_action(o.data(), 4), 2);
  EXPECT_EQ(optimistic.states(), 1u);  // a wall bump returns to the same window
}

TEST(Variants, PaperOptionsTakeThePaperLoop) {
  EXPECT_TRUE(paper_options().paper_loop());
  EXPECT_FALSE(tuned_options().paper_loop());
  core::Scenario s = testing::paper_scenario();
  s.learner.episodes = 20;
  const env::GridWorld world(s);
  TrainOptions o;
  o.learner = s.learner;
  o.seed = 3;
  AnyQTable a = make_qtable(2, 4), b = make_qtable(2, 4);
  const TrainResult ra = train_grid(world, o, a);
  // The variant loop with nothing changed but a zero initial value gives the same run.
  QTable<1, 4>& qb = std::get<QTable<1, 4>>(b);
  ObservationKeys<24> keys;
  const TrainResult rb = train_with<ObservationKeys<24>, true>(world, qb, o, keys);
  ASSERT_EQ(ra.episodes.size(), rb.episodes.size());
  for (std::size_t i = 0; i < ra.episodes.size(); ++i)
    EXPECT_EQ(ra.episodes[i].steps, rb.episodes[i].steps);
  EXPECT_EQ(serialize_qtable(a), serialize_qtable(b));
}

TEST(Variants, DesignsRoundTripThroughQtableBin) {
  for (const StateDesign d : {StateDesign::Location, StateDesign::ObservationDirection,
                              StateDesign::ObservationClaimed}) {
    core::Scenario s = testing::paper_scenario();
    s.learner.episodes = 5;
    const env::GridWorld world(s);
    TrainOptions o;
    o.learner = s.learner;
    o.variant.state = d;
    AnyQTable t = make_qtable(2, 4);
    train_grid(world, o, t);
    EXPECT_EQ(table_design(t), d);
    EXPECT_GT(table_states(t), 0u);
    QTableInfo info;
    const AnyQTable back = load_qtable_bytes(serialize_qtable(t), "mem", &info);
    EXPECT_EQ(info.design, d);
    EXPECT_EQ(info.format_version, 1u);
    EXPECT_EQ(serialize_qtable(back), serialize_qtable(t));
    AnyQTable copy = back;
    const EpisodeStats g = greedy_episode_grid(world, copy, 200);
    EXPECT_EQ(g.target, 85);
  }
}

TEST(Variants, DirectionKeysOnThePaperFieldAtReset) {
  const core::Scenario s = testing::paper_scenario();
  const env::GridWorld world(s, {.robots = 3, .delta = 2});
  env::GridState st;
  world.reset(st);
  DirectionKeys<24> always(world, false), beyond(world, true);
  always.prepare(world, st);
  beyond.prepare(world, st);
  for (int i = 0; i < 3; ++i) {
    // Everything around is uncovered: the nearest is a neighbour, to the left (ties: first).
    EXPECT_EQ(always.key<2>(world, st, i).w[1], 1u);
    EXPECT_EQ(beyond.key<2>(world, st, i).w[1], 0u);
  }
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

// The paper's Section V argument, measured (docs/tuned-learner.md): the location table is one
// state per visited cell, so it grows with the field; the observation table grows far slower
// than the field (on these sizes it is still larger in absolute terms).
TEST(LocationState, TableGrowsWithTheFieldObservationTableSublinearly) {
  std::size_t loc[2], obs[2];
  int cells[2];
  const int sides[2] = {12, 24};
  for (int i = 0; i < 2; ++i) {
    core::Scenario s = empty_field(sides[i]);
    s.learner.episodes = 20;
    s.learner.max_steps = 20000;
    const env::GridWorld world(s);
    cells[i] = world.target_cells();
    for (const StateDesign d : {StateDesign::Location, StateDesign::Observation}) {
      TrainOptions o;
      o.learner = s.learner;
      o.greedy_max_steps = 10;
      o.variant.state = d;
      AnyQTable t = make_qtable(2, 4);
      train_grid(world, o, t);
      (d == StateDesign::Location ? loc : obs)[i] = table_states(t);
    }
  }
  for (int i = 0; i < 2; ++i) EXPECT_EQ(loc[i], static_cast<std::size_t>(cells[i]));
  const double cell_growth = static_cast<double>(cells[1]) / cells[0];
  const double obs_growth = static_cast<double>(obs[1]) / static_cast<double>(obs[0]);
  std::printf("location %zu -> %zu, observation %zu -> %zu (cells x%.2f)\n", loc[0], loc[1], obs[0],
              obs[1], cell_growth);
  EXPECT_LT(obs_growth, 0.75 * cell_growth);
}

}  // namespace
}  // namespace fieldcov::learner
