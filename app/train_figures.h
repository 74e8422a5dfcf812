#pragma once
// The figures and summary.md of a training run: the learning curve (PNG and SVG), the coverage
// map of the final greedy episode, and the Table I style summary. The PNGs are drawn on the CPU
// (render::RasterCanvas, no GL context); a missing font throws render::RenderError.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/scenario.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "learner/qlearning.h"
#include "learner/qtable.h"
#include "render/figure.h"
#include "render/scene.h"

namespace fieldcov::app {

/// Table I figures of a training run.
struct TrainFigures {
  std::int64_t steps_max = 0, steps_min = 0;
  double steps_avg = 0.0;                      ///< mean after episode 500 (all episodes if fewer)
  bool long_run = false;                       ///< more than 500 episodes
  std::optional<std::array<double, 3>> paper;  ///< the paper's max, min, avg for this N, delta
  std::uint64_t seed = 1;
  std::int64_t greedy_max_steps = 100000;  ///< the cap the final greedy episode ran with
};

// Each function below exists for World = env::GridWorld and env::PhysicsCoverageWorld.

/// The learning-curve figure of a run: steps per episode, moving average, parity bound.
template <class World>
render::Figure learning_curve(const core::Scenario& scenario, const World& world,
                              const learner::TrainResult& result, std::uint64_t seed);

/// summary.md: a Table I style row (and the paper's, when there is one), the run's size and
/// time, the final greedy episode's physics figures, and links to the figures.
template <class World>
std::string summary_md(const core::Scenario& scenario, const World& world,
                       const learner::TrainResult& result, const TrainFigures& figures);

/// The last state of one greedy episode of `table` (at most `max_steps` joint steps) as a
/// coverage map: cells coloured by the robot that covered them first, a robot legend, `overlay`.
template <class World>
render::Scene greedy_coverage_scene(const World& world, double cell_size, learner::AnyQTable& table,
                                    std::int64_t max_steps,
                                    const std::vector<std::string>& overlay);

/// Writes learning-curve.svg, learning-curve.png and coverage.png into `dir` (the final greedy
/// episode run again, deterministically, for its last state).
template <class World>
void write_train_figures(const std::string& dir, const core::Scenario& scenario, const World& world,
                         const learner::TrainResult& result, learner::AnyQTable& table,
                         const TrainFigures& figures);

}  // namespace fieldcov::app
