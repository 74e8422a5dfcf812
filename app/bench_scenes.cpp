#include "app/bench_scenes.h"

#include "app/observed_episode.h"
#include "app/paper.h"
#include "app/train_figures.h"
#include "core/io.h"
#include "learner/runner.h"
#include "render/renderer.h"
#include "render/svg.h"

namespace fieldcov::app::bench {

core::Scenario paper_training(const core::Scenario& paper, int robots, int delta, int episodes) {
  core::Scenario s = paper;
  s.robots.count = robots;
  s.sensing.radius = delta;
  s.learner.episodes = episodes;
  return s;
}

learner::TrainOptions train_options(const core::Scenario& s, std::uint64_t seed,
                                    std::int64_t greedy_max_steps) {
  learner::TrainOptions options;
  options.learner = s.learner;
  options.seed = seed;
  options.greedy_max_steps = greedy_max_steps;
  return options;
}

core::Scenario open_field() {
  return core::load_scenario_string(
      "name = \"open-64x64\"\n[field]\ncell_size = 1.0\n"
      "boundary = [[0, 0], [64, 0], [64, 64], [0, 64]]\n[robots]\ncount = 1\n",
      "open-64x64.toml");
}

env::PhysicsCoverageConfig open_field_robots() {
  env::PhysicsCoverageConfig config;
  config.robots = 32;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 8; ++c) config.starts.push_back({4 + 8 * c, 8 + 16 * r});
  }
  return config;
}

int scale_obstacles(int side) {
  const std::int64_t inner = static_cast<std::int64_t>(side - 2) * (side - 2);
  return static_cast<int>(inner / 10);
}

int scale_free_cells(int side) { return (side - 2) * (side - 2) - scale_obstacles(side); }

std::string scale_misfit(int side, int robots) {
  if (side < 3 || side > 4096) return "a side of 3 .. 4096 cells";
  if (robots > core::limits::kMaxRobots) {
    return std::to_string(robots) + " robots: at most " + std::to_string(core::limits::kMaxRobots);
  }
  if (robots > scale_free_cells(side)) {
    return std::to_string(robots) + " robots do not fit in " +
           std::to_string(scale_free_cells(side)) + " free cells";
  }
  return "";
}

std::string scale_scene_toml(int side, int robots, std::uint64_t seed) {
  const std::string s = std::to_string(side);
  return "name = \"scale-" + s + "x" + s + "-n" + std::to_string(robots) + "\"\n" +
         "seed = " + std::to_string(seed) + "\n" +
         "[field]\ncell_size = 1.0\n[field.random]\ncols = " + s + "\nrows = " + s +
         "\nobstacles = " + std::to_string(scale_obstacles(side)) +
         "\nmargin = 1\nconnected = true\n" + "[robots]\ncount = " + std::to_string(robots) +
         "\nplacement = \"random\"\n[sensing]\nradius = 2\n";
}

core::Scenario scale_scene(int side, int robots, std::uint64_t seed) {
  return core::load_scenario_string(scale_scene_toml(side, robots, seed),
                                    "scale-" + std::to_string(side) + ".toml");
}

namespace {

core::Scenario with_robots(core::Scenario s, int robots) {
  s.robots.count = robots;
  return s;
}

}  // namespace

RenderScenes::RenderScenes(const core::Scenario& paper)
    : m_scenario(with_robots(paper, 5)), m_world(m_scenario) {
  // A random episode's states, so the frames change as in a real video.
  learner::AnyQTable empty = learner::make_qtable(m_world.delta(), m_world.actions());
  core::Rng rng(7, "bench");
  observed_episode(m_world, empty, rng, 1.0, 1000,
                   [&](const env::GridState& st) { m_states.push_back(st); });
}

render::Scene RenderScenes::scene(std::size_t i) const {
  const env::GridState& st = m_states[i % m_states.size()];
  GridSceneOptions so;
  so.sensing_fill = false;  // as in eval videos
  so.overlay = {m_scenario.name + " · N = 5", "step " + std::to_string(st.steps)};
  return grid_scene(m_world, st, m_scenario.field.cell_size, so);
}

TrainedPaperRun::TrainedPaperRun(const core::Scenario& paper)
    : scenario(paper_training(paper, 3, 2, 1000)),
      world(scenario),
      table(learner::make_qtable(world.delta(), world.actions())) {
  const learner::TrainOptions options =
      learner::make_train_options(scenario.learner, learner::LearnerName::Paper, {}, 1,
                                  learner::default_eval_cap(world, scenario.learner));
  greedy_max_steps = options.greedy_max_steps;
  result = learner::train_on(world, options, table);
}

void write_figures_of(TrainedPaperRun& run, const std::string& dir) {
  TrainFigures tf;
  const learner::TableOneFigures t1 = learner::table_one_figures(run.result.episodes);
  tf.steps_max = t1.steps_max;
  tf.steps_min = t1.steps_min;
  tf.steps_avg = t1.steps_avg_after_500;
  tf.long_run = t1.long_run;
  tf.greedy_max_steps = run.greedy_max_steps;
  if (const PaperRow* p = paper_row(run.scenario, run.world.robots(), run.world.delta()))
    tf.paper = std::array<double, 3>{p->max, p->min, p->avg};
  write_train_figures(dir, run.scenario, run.world, run.result, run.table, tf);
}

void write_gl_figures_of(TrainedPaperRun& run, const std::string& dir) {
  const render::Figure curve = learning_curve(run.scenario, run.world, run.result, 1);
  render::Renderer renderer;
  core::write_file_atomic(dir + "/learning-curve.svg", render::figure_svg(curve, &renderer.font()));
  render::write_png(dir + "/learning-curve.png", renderer.render(curve),
                    render::PngCompression::Fast);
  // Two overlay lines as long as train's (their text does not change the cost).
  const std::vector<std::string> overlay = {
      run.scenario.name + " · N = 3, δ = 2 · greedy episode after 1000 training ep.",
      "covered all 85 free cells in 36 joint steps (parity bound 29)"};
  const render::Scene scene = greedy_coverage_scene(run.world, run.scenario.field.cell_size,
                                                    run.table, run.greedy_max_steps, overlay);
  render::write_png(dir + "/coverage.png", renderer.render(scene, 800, 880),
                    render::PngCompression::Fast);
}

}  // namespace fieldcov::app::bench
