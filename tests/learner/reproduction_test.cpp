// Reproduction of the paper's Table I row for N = 3, delta = 2 over several seeds.
#include <gtest/gtest.h>

#include "env/grid_world.h"
#include "learner/runner.h"
#include "support/paper_field.h"

namespace fieldcov::learner {
namespace {

double steps_avg_after_500(const TrainResult& r) {
  double sum = 0.0;
  int n = 0;
  for (const auto& e : r.episodes) {
    if (e.episode > 500) {
      sum += static_cast<double>(e.steps);
      ++n;
    }
  }
  return sum / n;
}

TEST(Reproduction, PaperTableIThreeRobotsDelta2) {
  const core::Scenario s = testing::paper_scenario();
  ASSERT_EQ(s.learner.episodes, 1000);
  const env::GridWorld world(s, {.robots = 3, .delta = 2});
  double mean = 0.0;
  std::int64_t best_min = 1 << 30;
  for (std::uint64_t seed : {1, 2, 3}) {
    TrainOptions o;
    o.learner = s.learner;
    o.seed = seed;
    AnyQTable t = make_qtable(2, 4);
    const TrainResult r = train_grid(world, o, t);
    const double avg = steps_avg_after_500(r);
    mean += avg / 3.0;
    for (const auto& e : r.episodes) best_min = std::min(best_min, e.steps);
    std::printf("seed %llu: avg after ep. 500 %.1f\n", static_cast<unsigned long long>(seed), avg);
  }
  // The paper: 46.2; independent reruns of the authors' rules land around 40-55.
  EXPECT_GE(mean, 30.0);
  EXPECT_LE(mean, 80.0);
  // No episode can beat the parity bound; the paper's best is 37.
  EXPECT_GE(best_min, world.bounds().parity);
  EXPECT_LE(best_min, 45);
}

}  // namespace
}  // namespace fieldcov::learner
