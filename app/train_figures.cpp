#include "app/train_figures.h"

#include <algorithm>

#include "app/format.h"
#include "app/grid_scene.h"
#include "app/observed_episode.h"
#include "app/physics_scene.h"
#include "app/recording.h"
#include "app/world_text.h"
#include "core/io.h"
#include "render/raster_canvas.h"
#include "render/svg.h"

namespace fieldcov::app {

namespace {

template <class World>
render::Figure curve_any(const core::Scenario& scenario, const World& world,
                         const learner::TrainResult& result, std::uint64_t seed) {
  render::Figure f;
  f.title = scenario.name + ": " + team_text(world) + ", " + world_name<World>() + ", seed " +
            std::to_string(seed);
  f.x_label = "Episode";
  f.y_label = "Joint steps to full coverage";
  f.log_y = true;
  render::Series raw, avg, bound;
  raw.label = "per episode";
  raw.color = {140, 170, 214, 255};
  raw.width = 1.0;
  const std::size_t n = result.episodes.size();
  const std::size_t window = std::clamp<std::size_t>(n / 20, 1, 50);
  avg.label = "moving average (" + std::to_string(window) + " episodes)";
  avg.color = {16, 64, 140, 255};
  avg.width = 2.4;
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double steps = static_cast<double>(result.episodes[i].steps);
    raw.x.push_back(result.episodes[i].episode);
    raw.y.push_back(steps);
    sum += steps;
    if (i >= window) sum -= static_cast<double>(result.episodes[i - window].steps);
    if (i + 1 >= window) {
      avg.x.push_back(result.episodes[i].episode);
      avg.y.push_back(sum / static_cast<double>(window));
    }
  }
  const double parity = static_cast<double>(world.bounds().parity);
  bound.label = "parity lower bound (" + std::to_string(world.bounds().parity) + ")";
  bound.color = {200, 40, 40, 255};
  bound.width = 1.8;
  bound.dash = 9;
  bound.x = {n > 0 ? raw.x.front() : 0.0, n > 0 ? raw.x.back() : 1.0};
  bound.y = {parity, parity};
  f.series = {raw, avg, bound};
  return f;
}

}  // namespace

template <class World>
render::Figure learning_curve(const core::Scenario& scenario, const World& world,
                              const learner::TrainResult& result, std::uint64_t seed) {
  return curve_any(scenario, world, result, seed);
}

namespace {

// The last state of a greedy episode, drawn with `so`; `steps` gets the episode's length.
template <class World>
render::Scene coverage_scene_any(const World& world, double cell_size, learner::AnyQTable& table,
                                 std::int64_t max_steps, const GridSceneOptions& so,
                                 std::int64_t* steps) {
  using State = typename World::State;
  render::Scene scene;
  core::Rng unused(0, "greedy");
  const learner::EpisodeStats e =
      observed_episode(world, table, unused, 0.0, max_steps, [&](const State& s) {
        if (s.done || s.steps >= max_steps) scene = scene_of(world, s, cell_size, so);
      });
  if (steps) *steps = e.steps;
  return scene;
}

// summary.md's table: this run's Table I style row, and the paper's row when there is one.
template <class World>
std::string summary_md_table(const World& world, const learner::TrainResult& result,
                             const TrainFigures& tf) {
  const learner::EpisodeStats& g = result.greedy;
  const double coverage = static_cast<double>(g.covered) / g.target;
  std::string md = "| | N | δ | episodes | max steps | min steps | " +
                   std::string(tf.long_run ? "avg after ep. 500" : "avg (all episodes)") +
                   " | final greedy | parity bound | counting bound |\n";
  md += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  md += "| this run | " + std::to_string(world.robots()) + " | " + std::to_string(world.delta()) +
        " | " + std::to_string(result.episodes.size()) + " | " + std::to_string(tf.steps_max) +
        " | " + std::to_string(tf.steps_min) + " | " + fmt_fixed(tf.steps_avg, 1) + " | " +
        (g.completed ? std::to_string(g.steps) : "not completed (" + fmt_pct(coverage) + ")") +
        " | " + std::to_string(world.bounds().parity) + " | " +
        std::to_string(world.bounds().counting) + " |\n";
  if (tf.paper) {
    md += "| paper (Table " + std::string(world.delta() == 2 ? "I" : "II") + ") | " +
          std::to_string(world.robots()) + " | " + std::to_string(world.delta()) + " | 1000 | " +
          fmt_fixed((*tf.paper)[0], 0) + " | " + fmt_fixed((*tf.paper)[1], 0) + " | " +
          fmt_fixed((*tf.paper)[2], 1) + " | | | |\n";
  }
  return md;
}

// The two lines over the coverage map: what ran, and how the greedy episode ended.
template <class World>
std::vector<std::string> coverage_overlay(const core::Scenario& scenario, const World& world,
                                          const learner::TrainResult& result) {
  const learner::EpisodeStats& g = result.greedy;
  const double coverage = static_cast<double>(g.covered) / g.target;
  std::vector<std::string> overlay = {
      scenario.name + " · " + team_text(world) + " · greedy episode after " +
          std::to_string(result.episodes.size()) + " training ep.",
      g.completed ? "covered all " + std::to_string(g.target) + " free cells in " +
                        std::to_string(g.steps) + " joint steps (parity bound " +
                        std::to_string(world.bounds().parity) + ")"
                  : "did NOT complete: " + fmt_pct(coverage) + " covered when the cap of " +
                        std::to_string(g.steps) + " joint steps was hit"};
  if (std::is_same_v<World, env::PhysicsCoverageWorld>)
    overlay.back() += " · " + fmt_fixed(g.sim_time_s, 1) + " s simulated";
  return overlay;
}

}  // namespace

template <class World>
std::string summary_md(const core::Scenario& scenario, const World& world,
                       const learner::TrainResult& result, const TrainFigures& tf) {
  const learner::EpisodeStats& g = result.greedy;
  std::string md = "# " + scenario.name + ", " + world_name<World>() +
                   ", N = " + std::to_string(world.robots()) +
                   ", δ = " + std::to_string(world.delta()) + ", seed " + std::to_string(tf.seed) +
                   "\n\n";
  md += summary_md_table(world, result, tf);
  md += "\nFree cells to cover: " + std::to_string(world.target_cells()) +
        ". Training: " + fmt_fixed(result.train_seconds, 2) + " s for " +
        std::to_string(result.moves) + " robot-moves.\n\n";
  if (std::is_same_v<World, env::PhysicsCoverageWorld> && g.physics) {
    md += "Final greedy episode in the physics world: " + fmt_fixed(g.sim_time_s, 1) +
          " simulated seconds, " + std::to_string(g.collisions) + " contact begins, " +
          fmt_fixed(g.energy_j, 1) + " J of actuator work, " + std::to_string(g.failed_primitives) +
          " failed primitives.\n\n";
  }
  md +=
      "![learning curve](learning-curve.png)\n\n![coverage of the final greedy episode]"
      "(coverage.png)\n";
  return md;
}

template <class World>
render::Scene greedy_coverage_scene(const World& world, double cell_size, learner::AnyQTable& table,
                                    std::int64_t max_steps,
                                    const std::vector<std::string>& overlay) {
  GridSceneOptions so;
  so.sensing = false;
  so.legend = true;
  so.overlay = overlay;
  return coverage_scene_any(world, cell_size, table, max_steps, so, nullptr);
}

// Figures are written once per run: fast compression (render/image.h) keeps a train run's cost
// beyond its training loop low; no test pins their bytes.
constexpr render::PngCompression kFigurePng = render::PngCompression::Fast;

template <class World>
void write_train_figures(const std::string& dir, const core::Scenario& scenario, const World& world,
                         const learner::TrainResult& result, learner::AnyQTable& table,
                         const TrainFigures& tf) {
  const render::Figure curve = learning_curve(scenario, world, result, tf.seed);
  // Drawn on the CPU: a GL context (OSMesa's start-up and shader compiles) would cost more than
  // the two pictures themselves. Throws RenderError without the font.
  render::Font font;
  core::write_file_atomic(dir + "/learning-curve.svg", render::figure_svg(curve, &font));
  render::write_png(dir + "/learning-curve.png", render::raster_figure(curve, font), kFigurePng);

  // The final greedy episode again (deterministic), drawn in its last state.
  GridSceneOptions so;
  so.sensing = false;
  so.legend = true;
  so.overlay = coverage_overlay(scenario, world, result);
  std::int64_t steps = -1;
  const render::Scene scene =
      coverage_scene_any(world, scenario.field.cell_size, table, tf.greedy_max_steps, so, &steps);
  FIELDCOV_ASSERT(steps == result.greedy.steps);
  const PixelSize size = default_picture_size(world.map(), scene, {800, 880});
  render::write_png(dir + "/coverage.png",
                    render::raster_scene(scene, size.width, size.height, font), kFigurePng);
}

#define FIELDCOV_TRAIN_FIGURES(World)                                                          \
  template render::Figure learning_curve(const core::Scenario&, const World&,                  \
                                         const learner::TrainResult&, std::uint64_t);          \
  template std::string summary_md(const core::Scenario&, const World&,                         \
                                  const learner::TrainResult&, const TrainFigures&);           \
  template render::Scene greedy_coverage_scene(const World&, double, learner::AnyQTable&,      \
                                               std::int64_t, const std::vector<std::string>&); \
  template void write_train_figures(const std::string&, const core::Scenario&, const World&,   \
                                    const learner::TrainResult&, learner::AnyQTable&,          \
                                    const TrainFigures&);
FIELDCOV_TRAIN_FIGURES(env::GridWorld)
FIELDCOV_TRAIN_FIGURES(env::PhysicsCoverageWorld)
#undef FIELDCOV_TRAIN_FIGURES

}  // namespace fieldcov::app
