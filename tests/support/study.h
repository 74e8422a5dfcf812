#pragma once
// Rows of the study tables of docs/tuned-learner.md, recomputed: mean greedy steps over the
// completed episodes and how many completed, checked against the figures the document prints.
#include <cstdint>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "env/grid_world.h"
#include "learner/runner.h"
#include "support/paper_field.h"

namespace fieldcov::testing {

/// One cell of a table: mean joint steps of the completed greedy episodes, and their number.
struct Row {
  double mean = 0.0;
  int completed = 0;
};

/// Greedy episodes added one by one.
class Tally {
 public:
  template <class Stats>
  void add(const Stats& episode) {
    ++m_runs;
    if (!episode.completed) return;
    ++m_completed;
    m_steps += static_cast<double>(episode.steps);
  }
  int runs() const { return m_runs; }
  Row row() const { return {m_completed ? m_steps / m_completed : 0.0, m_completed}; }

 private:
  int m_runs = 0, m_completed = 0;
  double m_steps = 0.0;
};

/// The document's protocol on the paper field: N robots, delta = 2, trained with `variant` for
/// seeds first .. first + seeds - 1, then one greedy episode each (cap 1000 joint steps).
inline Row greedy_row(int robots, const learner::LearnerOptions& variant, std::uint64_t first,
                      int seeds) {
  const core::Scenario s = paper_scenario();
  const env::GridWorld world(s, {.robots = robots, .delta = 2});
  Tally tally;
  for (std::uint64_t seed = first; seed < first + static_cast<std::uint64_t>(seeds); ++seed) {
    learner::TrainOptions o;
    o.learner = s.learner;
    o.seed = seed;
    o.greedy_max_steps = 1000;
    o.variant = variant;
    learner::AnyQTable t = learner::make_qtable(2, 4);
    tally.add(learner::train_grid(world, o, t).greedy);
  }
  return tally.row();
}

/// `got` is the document's row `doc`: the same completion count, and the mean to the document's
/// rounding (one decimal).
inline void expect_row(const Row& got, const Row& doc, const std::string& what) {
  std::printf("%s: %.2f (%d completed); the document: %.1f (%d)\n", what.c_str(), got.mean,
              got.completed, doc.mean, doc.completed);
  EXPECT_EQ(got.completed, doc.completed) << what;
  EXPECT_NEAR(got.mean, doc.mean, 0.05 + 1e-9) << what;
}

}  // namespace fieldcov::testing
