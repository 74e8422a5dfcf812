// The planner's offline plan on generated fields larger than the library's (valid plans with 4
// and 8 actions) and its determinism (label "slow": over 5 s in Release, about a minute under the
// sanitizers); the quick plan tests are plan_test.cpp.
#include <gtest/gtest.h>

#include <string>
#include <tuple>

#include "baselines/plan.h"
#include "baselines/plan_checks.h"

namespace fieldcov::baselines {
namespace {

using plan_testing::check_plan;
using plan_testing::field_of;
using plan_testing::generated;

TEST(Plan, GeneratedFieldPlansAreValid) {
  for (const auto& [side, robots, actions] :
       {std::tuple{20, 3, 4}, std::tuple{22, 4, 8}, std::tuple{26, 5, 4}}) {
    const Field f = field_of(generated(side, robots, 7, actions));
    check_plan(f, make_plan(f),
               std::to_string(side) + "x" + std::to_string(side) + " N=" + std::to_string(robots) +
                   " actions " + std::to_string(actions));
  }
}

TEST(Plan, Deterministic) {
  const Field f = field_of(generated(22, 4, 5));
  const Plan a = make_plan(f);
  const Plan b = make_plan(f);
  EXPECT_EQ(a.owner, b.owner);
  EXPECT_EQ(a.route, b.route);
  EXPECT_EQ(a.leg, b.leg);
  EXPECT_EQ(a.route_steps, b.route_steps);
  EXPECT_EQ(a.evaluations, b.evaluations);
}

}  // namespace
}  // namespace fieldcov::baselines
