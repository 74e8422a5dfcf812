#pragma once
// The benchmark scenes, defined once: `fieldcov bench` (app/bench.cpp) and the Google Benchmark
// programs in bench/ measure the same runs on the same fields.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "app/grid_scene.h"
#include "core/scenario.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "learner/qlearning.h"
#include "learner/qtable.h"
#include "render/scene.h"

namespace fieldcov::app::bench {

/// `paper` (the paper's field) with `robots` robots, radius `delta` and `episodes` training
/// episodes.
core::Scenario paper_training(const core::Scenario& paper, int robots, int delta, int episodes);

/// Training options of a benchmark run: the scenario's learner, `seed`, the greedy episode after
/// training capped at `greedy_max_steps` (0: learner.max_steps).
learner::TrainOptions train_options(const core::Scenario& s, std::uint64_t seed,
                                    std::int64_t greedy_max_steps = 0);

/// A 64 x 64 m square, nothing inside, 1 m cells.
core::Scenario open_field();
/// Robots on the open field: 32 start cells on an 8 x 4 lattice, 8 cells apart across, 16 down.
env::PhysicsCoverageConfig open_field_robots();
/// Uniformly random joint steps per episode on the open field.
inline constexpr int kOpenFieldSteps = 20;

/// The scale scenes (`fieldcov bench --scale`, bench/bench_scale.cpp): a walled field of
/// `side` x `side` cells of 1 m (the wall ring included) with 10 % of its interior cells as
/// single-cell obstacles of the paper's generator ([field.random], connected, margin 1, from
/// `seed`), and `robots` robots placed at random on distinct free cells (from the same seed);
/// delta 2, the paper's learner settings. As TOML text, and loaded (sides 3 .. 4096).
std::string scale_scene_toml(int side, int robots, std::uint64_t seed = 1111);
core::Scenario scale_scene(int side, int robots, std::uint64_t seed = 1111);
/// The scale scene's obstacles: 10 % of its (side - 2)^2 interior cells, rounded down.
int scale_obstacles(int side);
/// The scale scene's free cells: interior cells less obstacles.
int scale_free_cells(int side);
/// Why `robots` robots do not fit on the scale scene of `side`, or "" when they do.
std::string scale_misfit(int side, int robots);

/// The render scenes: the paper field with 5 robots in the states of one uniformly random
/// episode (at most 1000 joint steps), drawn as in eval videos (windows outlined, not filled).
class RenderScenes {
 public:
  explicit RenderScenes(const core::Scenario& paper);
  /// Frame i's scene (the states repeat when i passes the episode's end).
  render::Scene scene(std::size_t i) const;
  std::size_t states() const { return m_states.size(); }
  const core::Scenario& scenario() const { return m_scenario; }

 private:
  core::Scenario m_scenario;
  env::GridWorld m_world;
  std::vector<env::GridState> m_states;
};
/// Frame size of the render scenes.
inline constexpr int kRenderSide = 640;

/// A finished training run to draw a train run's figures of: the paper field, N = 3, delta 2,
/// 1000 episodes, seed 1, as `fieldcov train scenarios/paper-12x12.toml` trains it.
struct TrainedPaperRun {
  explicit TrainedPaperRun(const core::Scenario& paper);
  core::Scenario scenario;
  env::GridWorld world;
  learner::AnyQTable table;
  learner::TrainResult result;
  std::int64_t greedy_max_steps = 0;
};

/// Writes the figures of `run` into `dir` as `fieldcov train` does (train_figures.h): drawn on
/// the CPU, with a fresh font.
void write_figures_of(TrainedPaperRun& run, const std::string& dir);
/// The same two PNGs (and the SVG) drawn with a fresh GL renderer instead, as `train` drew them
/// before the CPU canvas: kept to compare the two.
void write_gl_figures_of(TrainedPaperRun& run, const std::string& dir);

}  // namespace fieldcov::app::bench
