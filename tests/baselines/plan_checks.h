#pragma once
// Helpers of the plan tests (tests/baselines/plan_*_test.cpp): generated fields and the checks
// of everything the planner's execution relies on in a plan.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include "baselines/plan.h"
#include "core/scenario.h"
#include "env/grid_world.h"

namespace fieldcov::baselines::plan_testing {

/// A walled field of side x side cells (wall ring included) with 10 % of the interior as random
/// single-cell obstacles, `robots` robots at random starts, from `seed`.
inline core::Scenario generated(int side, int robots, std::uint64_t seed, int actions = 4) {
  const int interior = (side - 2) * (side - 2);
  const std::string text =
      "name = \"generated\"\ndescription = \"plan test\"\nseed = " + std::to_string(seed) +
      "\n[field]\ncell_size = 1.0\n[field.random]\n" + "cols = " + std::to_string(side) +
      "\nrows = " + std::to_string(side) + "\nobstacles = " + std::to_string(interior / 10) +
      "\nmargin = 1\nconnected = true\n[robots]\ncount = " + std::to_string(robots) +
      "\nplacement = \"random\"\nactions = " + std::to_string(actions) +
      "\n[sensing]\nradius = 2\n";
  return core::load_scenario_string(text, "generated.toml");
}

inline Field field_of(const core::Scenario& s) { return make_field(env::GridWorld(s)); }

/// BFS distance from `from` to `to` over `mask` with the field's moves.
inline int distance(const Field& f, const std::vector<std::uint8_t>& mask, int from, int to) {
  std::vector<int> dist;
  const int source[1] = {from};
  bfs(f, mask, source, dist);
  return dist[to];
}

/// Everything the execution relies on, checked cell by cell.
inline void check_plan(const Field& f, const Plan& plan, const std::string& what) {
  ASSERT_EQ(plan.owner.size(), f.free.size()) << what;
  ASSERT_EQ(plan.route.size(), static_cast<std::size_t>(f.robots)) << what;
  ASSERT_EQ(plan.leg.size(), static_cast<std::size_t>(f.robots)) << what;
  ASSERT_EQ(plan.route_steps.size(), static_cast<std::size_t>(f.robots)) << what;
  ASSERT_EQ(plan.region_size.size(), static_cast<std::size_t>(f.robots)) << what;
  // Disjoint (one owner per cell) and covering exactly the targets.
  for (std::size_t k = 0; k < f.target.size(); ++k) {
    ASSERT_EQ(plan.owner[k] >= 0, f.target[k] != 0) << what << " cell " << k;
    ASSERT_LT(plan.owner[k], f.robots) << what;
  }
  Field f4 = f;
  f4.actions = 4;
  for (int r = 0; r < f.robots; ++r) {
    std::vector<std::uint8_t> mask(f.free.size(), 0);
    std::vector<int> cells;
    for (int k = 0; k < static_cast<int>(plan.owner.size()); ++k) {
      if (plan.owner[k] == r) {
        mask[k] = 1;
        cells.push_back(k);
      }
    }
    ASSERT_EQ(plan.owner[f.starts[r]], r) << what << " region " << r << " lost its start";
    EXPECT_EQ(plan.region_size[r], static_cast<int>(cells.size())) << what;
    // 4-connected: a cardinal BFS inside the region from the start reaches all of it.
    std::vector<int> dist, order;
    const int source[1] = {f.starts[r]};
    bfs(f4, mask, source, dist, &order);
    EXPECT_EQ(order.size(), cells.size()) << what << " region " << r << " is not connected";
    // The route: every region cell once, start first.
    const std::vector<int>& route = plan.route[r];
    ASSERT_FALSE(route.empty()) << what;
    EXPECT_EQ(route.front(), f.starts[r]) << what;
    std::vector<int> sorted = route;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, cells) << what << " region " << r;
    // Legs: 0 first, then the shortest path inside the region; they sum to route_steps.
    ASSERT_EQ(plan.leg[r].size(), route.size()) << what;
    EXPECT_EQ(plan.leg[r][0], 0) << what;
    for (std::size_t k = 1; k < route.size(); ++k) {
      ASSERT_EQ(plan.leg[r][k], distance(f, mask, route[k - 1], route[k]))
          << what << " region " << r << " leg " << k;
    }
    EXPECT_EQ(std::accumulate(plan.leg[r].begin(), plan.leg[r].end(), std::int64_t{0}),
              plan.route_steps[r])
        << what;
    // A route cannot be shorter than a Hamiltonian path.
    EXPECT_GE(plan.route_steps[r], static_cast<std::int64_t>(cells.size()) - 1) << what;
  }
}

}  // namespace fieldcov::baselines::plan_testing
