// baselines::Mover's livelock breaking (issue 13): two robots side by side in a row that have to
// pass each other, each heading for a goal beyond the other along a way that goes round the other
// robot (as the planner's ways do: other robots block them), step aside to the same side together
// and back, a 2-step cycle, unless one of them waits (the higher index, once both have gone back
// to the cell they came from Mover::kCycle steps in a row: here the whole team).
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "baselines/field.h"
#include "baselines/mover.h"
#include "env/grid_world.h"
#include "support/paper_field.h"

namespace fieldcov::baselines {
namespace {

// A strip three rows high; robot 1 must get to the right end, robot 2 to the left end.
const char* const kStrip =
    "##########\n"
    "#........#\n"
    "#..12....#\n"
    "#........#\n"
    "##########\n";

struct PassResult {
  int steps = -1;          // joint steps until both robots had reached their goals, or -1
  int back_and_forth = 0;  // steps at which both robots went back to where they were before
};

// Drives the two robots of kStrip with the mover, each robot's distances from its goal over the
// free cells with the other robot's cell blocked (idle once there), for at most `cap` joint
// steps.
PassResult pass_each_other(int cap) {
  env::GridWorldConfig config;
  config.robots = 2;
  const env::GridWorld world(testing::map_scenario(kStrip), config);
  const Field field = make_field(world);
  const int goals[2] = {field.index({8, 2}), field.index({1, 2})};
  env::GridState state;
  world.reset(state);
  View view;
  Mover mover;
  mover.reset(field);
  std::vector<Intent> intents(2);
  std::vector<std::vector<int>> dist(2);
  std::vector<env::Action> out(2);
  std::vector<double> rewards(2);
  std::vector<int> before[2];
  bool reached[2] = {false, false};
  PassResult result;
  for (int step = 0; step < cap; ++step) {
    read_view(world, state, field, view);
    for (int i = 0; i < 2; ++i) reached[i] = reached[i] || view.robots[i] == goals[i];
    if (reached[0] && reached[1]) {
      result.steps = step;
      return result;
    }
    for (int i = 0; i < 2; ++i) {
      before[i].push_back(view.robots[i]);
      intents[i].idle = reached[i];
      if (reached[i]) continue;
      std::vector<std::uint8_t> pass = field.free;
      pass[view.robots[1 - i]] = 0;
      const int source = goals[i];
      bfs(field, pass, std::span<const int>(&source, 1), dist[i]);
      Intent& intent = intents[i];
      intent.center = view.robots[i];
      intent.near.fill(kNotSettled);
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          const int cell = view.robots[i] + dr * field.cols + dc;
          intent.near[(dr + 1) * 3 + (dc + 1)] = field.free[cell] ? dist[i][cell] : kUnreached;
        }
      }
    }
    const std::size_t t = before[0].size();
    if (t >= 3 && before[0][t - 1] == before[0][t - 3] && before[1][t - 1] == before[1][t - 3] &&
        before[0][t - 1] != before[0][t - 2]) {
      ++result.back_and_forth;
    }
    mover.resolve(
        field, view, intents, [&](int robot, int cell) { return dist[robot][cell]; }, out);
    world.step(state, out, rewards);
  }
  return result;
}

TEST(Livelock, RobotsSideBySidePassEachOther) {
  const PassResult r = pass_each_other(200);
  // Both get there: 7 cells apart each, the cycle found after kCycle steps of it, then the pass.
  ASSERT_GE(r.steps, 0) << "the two robots never passed each other (livelock)";
  EXPECT_LE(r.steps, 40);
  // They did step aside together and back first: the case the cycle rule is there for.
  EXPECT_GE(r.back_and_forth, Mover::kCycle - 2);
}

}  // namespace
}  // namespace fieldcov::baselines
