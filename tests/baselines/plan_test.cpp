// The planner's offline plan (baselines/plan.h): regions that are disjoint, 4-connected, hold
// their robot's start and cover every target cell; routes that visit every cell of their region
// once, start first, with legs equal to the shortest path inside the region; spanning-tree
// coverage giving Hamiltonian paths on block-shaped regions. Plans on generated fields and
// determinism take longer: plan_slow_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include "baselines/plan.h"
#include "baselines/plan_checks.h"
#include "baselines/routes.h"
#include "baselines/stc.h"
#include "core/scenario.h"
#include "env/grid_world.h"
#include "support/paper_field.h"

namespace fieldcov::baselines {
namespace {

using plan_testing::check_plan;
using plan_testing::field_of;
using plan_testing::generated;

TEST(Plan, PaperFieldPlansAreValid) {
  const core::Scenario s = testing::paper_scenario();
  for (int n = 1; n <= 5; ++n) {
    env::GridWorldConfig c;
    c.robots = n;
    const Field f = make_field(env::GridWorld(s, c));
    check_plan(f, make_plan(f), "paper N=" + std::to_string(n));
  }
}

TEST(Plan, WithoutRouteBalancingPlansAreValidAndSpendNothing) {
  const Field f = field_of(generated(24, 5, 3));
  PlannerOptions o;
  o.balance_routes = false;
  const Plan plan = make_plan(f, o);
  check_plan(f, plan, "cells only");
  EXPECT_EQ(plan.evaluations, 0);
  EXPECT_EQ(plan.route_cells, 0);
  // Step 2 alone: adjacent regions differ by at most one cell, so here all sizes are close.
  const auto [lo, hi] = std::minmax_element(plan.region_size.begin(), plan.region_size.end());
  EXPECT_LE(*hi - *lo, 5);
}

TEST(Plan, RouteBalancingShortensTheLongestRoute) {
  const Field f = field_of(generated(24, 4, 11));
  PlannerOptions off;
  off.balance_routes = false;
  const Plan a = make_plan(f, off);
  const Plan b = make_plan(f);
  EXPECT_GT(b.evaluations, 0);
  EXPECT_LE(*std::max_element(b.route_steps.begin(), b.route_steps.end()),
            *std::max_element(a.route_steps.begin(), a.route_steps.end()));
}

TEST(Plan, BudgetBoundsTheSearch) {
  const Field f = field_of(generated(24, 4, 11));
  PlannerOptions o;
  o.max_evaluations = 30;
  const Plan plan = make_plan(f, o);
  check_plan(f, plan, "budget");
  // Three starting partitions, each searched from two partitions: per search at most the budget
  // plus one move's evaluations (1 + up to 4 takers) beyond it; step 3 routes at most every
  // region per round.
  const std::int64_t step3 = 3 * o.estimate_rounds * f.robots;
  EXPECT_LE(plan.evaluations, step3 + 6 * (o.max_evaluations + 5));
}

/// All target cells of a map scenario's field.
std::vector<int> all_targets(const Field& f) {
  std::vector<int> cells;
  for (int k = 0; k < static_cast<int>(f.target.size()); ++k) {
    if (f.target[k]) cells.push_back(k);
  }
  return cells;
}

TEST(Plan, RoutesVisitEveryCellOfARoom) {
  // A plain 4 x 3 room: a Hamiltonian path exists, so 11 moves.
  const Field f = field_of(testing::map_scenario("######\n#1...#\n#....#\n#....#\n######\n"));
  std::vector<int> order, legs;
  EXPECT_EQ(route_cells(f, all_targets(f), f.starts[0], order, &legs), 11);
  EXPECT_EQ(order.size(), 12u);
  EXPECT_EQ(order.front(), f.starts[0]);
  ASSERT_EQ(legs.size(), 12u);
  EXPECT_EQ(legs[0], 0);
  EXPECT_EQ(std::count(legs.begin() + 1, legs.end(), 1), 11);
}

TEST(Plan, SpanningTreeCoverageIsHamiltonianOnFullBlocks) {
  // An 8 x 6 room with a 2 x 2 pillar: every cell in a full 2 x 2 block, so the STC order alone
  // is a Hamiltonian path (n - 1 moves), from a start in the middle of a side.
  const Field f =
      field_of(testing::map_scenario("##########\n"
                                     "#........#\n"
                                     "#........#\n"
                                     "#....##..#\n"
                                     "#....##..#\n"
                                     "#........#\n"
                                     "#...1....#\n"
                                     "##########\n"));
  const std::vector<int> cells = all_targets(f);
  ASSERT_EQ(cells.size(), 44u);
  routes::RegionGraph g(f, cells);
  const routes::Route r = routes::stc_route(g, g.local(f.starts[0]));
  EXPECT_EQ(r.order.front(), g.local(f.starts[0]));
  EXPECT_EQ(r.length(), 43);
  std::vector<int> sorted = r.order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> all(cells.size());
  std::iota(all.begin(), all.end(), 0);
  EXPECT_EQ(sorted, all);
  for (std::size_t k = 1; k < r.order.size(); ++k) EXPECT_EQ(r.leg[k], 1) << k;
}

TEST(Plan, SpanningTreeCoverageInsertsPartialBlocks) {
  // A 5 x 5 room: the cells outside full blocks are inserted; still every cell once, start
  // first, each leg the distance between its cells; the best route is the Hamiltonian path a
  // 5 x 5 room has from a corner.
  const Field f = field_of(
      testing::map_scenario("#######\n#1....#\n#.....#\n#.....#\n#.....#\n#.....#\n#######\n"));
  const std::vector<int> cells = all_targets(f);
  routes::RegionGraph g(f, cells);
  routes::Route r = routes::stc_route(g, g.local(f.starts[0]));
  EXPECT_EQ(r.order.front(), g.local(f.starts[0]));
  std::vector<int> sorted = r.order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> all(cells.size());
  std::iota(all.begin(), all.end(), 0);
  EXPECT_EQ(sorted, all);
  for (std::size_t k = 1; k < r.order.size(); ++k) {
    EXPECT_EQ(r.leg[k], g.dist(r.order[k - 1], r.order[k], routes::kFarRoute)) << k;
  }
  routes::improve(g, r);
  EXPECT_LE(r.length(), 26);
  std::vector<int> order;
  EXPECT_EQ(route_cells(f, cells, f.starts[0], order), 24);
}

TEST(Plan, ImprovementRemovesDetours) {
  // A deliberately bad order through a 6 x 1 corridor (0 5 1 4 2 3 from one end): 2-opt and
  // or-opt bring it to the straight walk, 5 moves.
  const Field f = field_of(testing::map_scenario("########\n#1.....#\n########\n"));
  const std::vector<int> cells = all_targets(f);
  routes::RegionGraph g(f, cells);
  routes::Route r;
  r.order = {0, 5, 1, 4, 2, 3};
  r.leg = {0};
  for (std::size_t k = 1; k < r.order.size(); ++k) {
    r.leg.push_back(g.dist(r.order[k - 1], r.order[k], routes::kFarRoute));
  }
  EXPECT_EQ(r.length(), 5 + 4 + 3 + 2 + 1);
  routes::improve(g, r);
  EXPECT_EQ(r.length(), 5);
  EXPECT_EQ(r.order, (std::vector<int>{0, 1, 2, 3, 4, 5}));
}

TEST(Plan, DistancesInsideTheRegion) {
  // A U-shaped region: the two arms' ends are 2 apart on the grid but 8 apart inside it.
  const Field f =
      field_of(testing::map_scenario("######\n"
                                     "#1#..#\n"
                                     "#.#..#\n"
                                     "#.#..#\n"
                                     "#....#\n"
                                     "######\n"));
  std::vector<int> cells;
  for (int k : all_targets(f)) {
    if (f.cell(k).col <= 3) cells.push_back(k);  // the left arm, the bottom and the middle arm
  }
  routes::RegionGraph g(f, cells);
  const int a = g.local(f.index({1, 1})), b = g.local(f.index({3, 1}));
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  EXPECT_EQ(g.dist(a, b, routes::kFarRoute), 8);
  EXPECT_EQ(g.dist(a, b, 5), 5);  // capped at the limit
}

}  // namespace
}  // namespace fieldcov::baselines
