#include "app/visuals.h"

#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "app/format.h"
#include "app/grid_scene.h"
#include "app/physics_scene.h"
#include "core/io.h"
#include "learner/designs.h"
#include "learner/runner.h"
#include "render/renderer.h"
#include "render/video.h"

namespace fieldcov::app {

namespace fs = std::filesystem;

namespace {

// A world with a hook after reset and after every joint step (and, in the physics world, after
// every physics step inside one), so that the learner's own episode loop (learner::run_episode)
// drives the recording: the recorded episode is exactly the episode eval would have run.
template <class World, class F, class G>
struct RecordingWorld {
  using State = typename World::State;
  const World& world;
  F& on_state;
  G* on_physics_step;  // physics world only; nullptr: none

  int robots() const { return world.robots(); }
  int actions() const { return world.actions(); }
  int target_cells() const { return world.target_cells(); }
  int covered(const State& s) const { return world.covered(s); }
  bool is_done(const State& s) const { return world.is_done(s); }
  auto metrics(const State& s) const requires requires { world.metrics(s); }
  { return world.metrics(s); }
  void reset(State& s) const {
    world.reset(s);
    on_state(s);
  }
  bool step(State& s, std::span<const env::Action> a, std::span<double> r) const {
    bool done = false;
    if constexpr (std::is_same_v<World, env::PhysicsCoverageWorld>) {
      if (on_physics_step) {
        done = world.step(s, a, r, [this](const State& st) { (*on_physics_step)(st); });
      } else {
        done = world.step(s, a, r);
      }
    } else {
      done = world.step(s, a, r);
    }
    on_state(s);
    return done;
  }
  template <int W, int Cells>
  discretizer::ObsKey<W> observe(const State& s, int robot) const {
    return world.template observe<W, Cells>(s, robot);
  }
  // What the key makers of the other state designs read (learner/state_keys.h).
  int delta() const { return world.delta(); }
  const discretizer::GridMap& map() const { return world.map(); }
  const std::vector<std::uint8_t>& target_mask() const { return world.target_mask(); }
  std::int32_t to_padded(core::Cell c) const { return world.to_padded(c); }
  int stride() const { return world.stride(); }
  core::Cell cell_of(const State& s, int robot) const { return world.cell_of(s, robot); }
};

struct NoHook {
  template <class S>
  void operator()(const S&) const {}
};

// The recorder's world is a coverage world like any other (env/world.h).
template <class World>
using StateHook = void (*)(const typename World::State&);
static_assert(env::CoverageWorld<RecordingWorld<env::GridWorld, StateHook<env::GridWorld>, NoHook>>);
static_assert(env::MetricWorld<RecordingWorld<env::PhysicsCoverageWorld,
                                              StateHook<env::PhysicsCoverageWorld>, NoHook>>);

// One episode of `table` at `epsilon` without learning, calling on_state(state) after reset and
// after each joint step, and on_physics_step(state) after each physics step (physics world).
template <class World, class F, class G = NoHook>
learner::EpisodeStats observed_episode(const World& world, learner::AnyQTable& table,
                                       core::Rng& rng, double epsilon, std::int64_t max_steps,
                                       F&& on_state, G* on_physics_step = nullptr) {
  RecordingWorld<World, std::remove_reference_t<F>, G> rw{world, on_state, on_physics_step};
  return learner::evaluate_table(rw, table, rng, epsilon, max_steps);
}

template <class World>
constexpr const char* world_name() {
  return std::is_same_v<World, env::GridWorld> ? "grid world" : "physics world";
}

void add_trail(TrailRecorder& t, const env::GridWorld& world, const env::GridState& s,
               double cell_size) {
  t.add(world, s, cell_size);
}
void add_trail(TrailRecorder& t, const env::PhysicsCoverageWorld& world,
               const env::PhysicsCoverageState& s, double) {
  t.add(robot_points(world, s));
}

double sim_time(const env::GridState&) { return 0.0; }
// Simulated seconds since reset (also inside a joint step: each episode has a fresh Box2D world).
double sim_time(const env::PhysicsCoverageState& s) { return s.physics ? s.physics->time() : 0.0; }

std::string fmt_pct(double fraction) { return fmt_fixed(100.0 * fraction, 1) + " %"; }

template <class World>
std::string team_text(const World& world) {
  return "N = " + std::to_string(world.robots()) + ", δ = " + std::to_string(world.delta());
}

}  // namespace

PixelSize parse_size(const std::string& text, const std::string& flag, bool even) {
  PixelSize s;
  char tail = 0;
  const bool parsed = std::sscanf(text.c_str(), "%dx%d%c", &s.width, &s.height, &tail) == 2;
  const std::string want = even ? "WIDTHxHEIGHT, even numbers in 16..8192 (H.264 video)"
                                : "WIDTHxHEIGHT, each in 16..8192 pixels";
  if (!parsed || s.width < 16 || s.height < 16 || s.width > 8192 || s.height > 8192 ||
      (even && (s.width % 2 || s.height % 2))) {
    throw core::InputError({flag, 0, 0}, "size", want, "'" + text + "'");
  }
  return s;
}

void check_writable_file(const std::string& path, const std::string& flag) {
  if (path.empty()) throw core::InputError({flag, 0, 0}, "path", "a file path", "''");
  const fs::path p(path);
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    throw core::InputError({flag, 0, 0}, "path", "a file path", "the folder '" + path + "'");
  }
  if (p.has_parent_path()) {
    fs::create_directories(p.parent_path(), ec);
    if (ec) {
      throw core::InputError({flag, 0, 0}, "path", "a writable file path",
                             "'" + path + "' (" + ec.message() + ")");
    }
  }
  const std::string probe = path + ".probe";
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (!f) {
    throw core::InputError({flag, 0, 0}, "path", "a writable file path",
                           "'" + path + "' (" + std::strerror(errno) + ")");
  }
  std::fclose(f);
  fs::remove(probe, ec);
}

void check_writable_dir(const std::string& dir, const std::string& flag) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw core::InputError({flag, 0, 0}, "path", "a writable folder",
                           "'" + dir + "' (" + (ec ? ec.message() : "not a folder") + ")");
  }
  check_writable_file((fs::path(dir) / "frame_00000.png").string(), flag);
}

double playback_speed(const RecordOptions& r) {
  if (r.speed > 0) return r.speed;
  return std::max(1.0, r.episode_sim_seconds / kMaxAutoVideoSeconds);
}

PixelSize check_record_options(const RecordOptions& r) {
  const PixelSize size = parse_size(r.size, "--size", !r.video.empty());
  if (!(r.speed >= 0 && r.speed <= 1e6)) {
    throw core::InputError({"--speed", 0, 0}, "speed",
                           "simulated seconds per video second in (0, 1e6], or 0 for automatic",
                           fmt_double(r.speed));
  }
  if (!(r.fps > 0 && r.fps <= 240)) {
    throw core::InputError({"--fps", 0, 0}, "fps", "a number in (0, 240]", fmt_double(r.fps));
  }
  if (!r.video.empty()) {
    check_writable_file(r.video, "--video");
    if (!render::have_command("ffmpeg")) {
      throw render::RenderError(
          "video: the 'ffmpeg' command was not found (install Debian's ffmpeg: "
          "scripts/setup.sh)");
    }
  }
  if (!r.frames.empty()) check_writable_dir(r.frames, "--frames");
  return size;
}

namespace {

template <class World>
learner::EpisodeStats record_any(const core::Scenario& scenario, const World& world,
                                 const PolicyRef& policy, core::Rng& rng, std::int64_t max_steps,
                                 const std::string& policy_name, const RecordOptions& options,
                                 PixelSize size, int* frames_out) {
  constexpr bool kPhysics = std::is_same_v<World, env::PhysicsCoverageWorld>;
  using State = typename World::State;
  render::Renderer renderer;
  std::optional<render::VideoWriter> video;
  if (!options.video.empty()) {
    render::VideoConfig vc;
    vc.width = size.width;
    vc.height = size.height;
    vc.fps = options.fps;
    video.emplace(options.video, vc);
  }
  TrailRecorder trails;
  render::Image frame;
  GridSceneOptions so;
  so.sensing_fill = false;
  int index = 0;
  const std::string title =
      scenario.name + " · " + policy_name + " · " + team_text(world) + " · " + world_name<World>();
  const double cs = scenario.field.cell_size;
  auto draw = [&](const State& s, bool done) {
    std::string line = "episode 1   step " + std::to_string(s.steps);
    if (kPhysics) {
      line += "   t " + fmt_fixed(sim_time(s), 1) + " s";
      if (playback_speed(options) > 1.0)
        line += " (" + fmt_fixed(playback_speed(options), 0) + "x)";
    }
    line += "   coverage " + fmt_pct(static_cast<double>(world.covered(s)) / world.target_cells()) +
            (done ? "   done" : "");
    so.overlay = {title, line};
    render::Scene scene = scene_of(world, s, cs, so);
    scene.trails = trails.trails();
    renderer.render(scene, size.width, size.height, frame);
    if (video) video->write(frame);
    if (!options.frames.empty()) {
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%05d.png", index);
      render::write_png((fs::path(options.frames) / name).string(), frame);
    }
    ++index;
  };
  // Grid world: one frame per joint step. Physics world: one frame per 1/fps simulated seconds
  // (the video plays in real time), taken between physics steps, plus the first and last state.
  std::int64_t every = 1, physics_steps = 0;
  if constexpr (kPhysics) {
    trails.limit(600);
    every = std::max<std::int64_t>(
        1, std::llround(playback_speed(options) / (options.fps * scenario.physics.dt)));
  } else {
    trails.limit(12);
  }
  auto on_state = [&](const State& s) {
    add_trail(trails, world, s, cs);
    if (!kPhysics || s.steps == 0 || s.done || s.steps >= max_steps) draw(s, s.done);
  };
  auto on_physics = [&](const State& s) {
    add_trail(trails, world, s, cs);
    if (++physics_steps % every == 0) draw(s, false);
  };
  learner::EpisodeStats stats;
  if (policy.baseline) {
    // The baseline's own loop, with the physics steps observed for the frames.
    baselines::Baseline b(*policy.baseline);
    State state;
    auto step = [&](State& s, std::span<const env::Action> a, std::span<double> r) {
      if (s.steps == 0) on_state(s);  // the reset state, before the first joint step
      if constexpr (kPhysics) {
        return world.step(s, a, r, [&](const State& st) { on_physics(st); });
      } else {
        return world.step(s, a, r);
      }
    };
    stats = baselines::run_episode(world, b, state, max_steps,
                                   std::function<void(const State&)>(on_state), step);
    if (stats.steps == 0) on_state(state);
  } else {
    // Random: epsilon 1 on an empty table, the same draws as learner::random_episode_*.
    std::optional<learner::AnyQTable> empty;
    if (!policy.table) empty.emplace(learner::make_qtable(world.delta(), world.actions()));
    learner::AnyQTable* table = policy.table ? policy.table : &*empty;
    const double epsilon = policy.table ? policy.epsilon : 1.0;
    core::Rng unused(0, "greedy");
    core::Rng* draws = policy.table && policy.epsilon == 0.0 ? &unused : &rng;
    if constexpr (kPhysics) {
      stats = observed_episode(world, *table, *draws, epsilon, max_steps, on_state, &on_physics);
    } else {
      stats = observed_episode(world, *table, *draws, epsilon, max_steps, on_state);
    }
  }
  if (video) video->close();
  if (frames_out) *frames_out = index;
  return stats;
}

}  // namespace

learner::EpisodeStats record_episode(const core::Scenario& scenario, const env::GridWorld& world,
                                     const PolicyRef& policy, core::Rng& rng,
                                     std::int64_t max_steps, const std::string& policy_name,
                                     const RecordOptions& options, PixelSize size, int* frames) {
  return record_any(scenario, world, policy, rng, max_steps, policy_name, options, size, frames);
}

learner::EpisodeStats record_episode(const core::Scenario& scenario,
                                     const env::PhysicsCoverageWorld& world,
                                     const PolicyRef& policy, core::Rng& rng,
                                     std::int64_t max_steps, const std::string& policy_name,
                                     const RecordOptions& options, PixelSize size, int* frames) {
  return record_any(scenario, world, policy, rng, max_steps, policy_name, options, size, frames);
}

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

render::Figure learning_curve(const core::Scenario& scenario, const env::GridWorld& world,
                              const learner::TrainResult& result, std::uint64_t seed) {
  return curve_any(scenario, world, result, seed);
}
render::Figure learning_curve(const core::Scenario& scenario,
                              const env::PhysicsCoverageWorld& world,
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

template <class World>
render::Scene coverage_scene_public(const World& world, double cell_size, learner::AnyQTable& table,
                                    std::int64_t max_steps,
                                    const std::vector<std::string>& overlay) {
  GridSceneOptions so;
  so.sensing = false;
  so.legend = true;
  so.overlay = overlay;
  return coverage_scene_any(world, cell_size, table, max_steps, so, nullptr);
}

template <class World>
void figures_any(const std::string& dir, const core::Scenario& scenario, const World& world,
                 const learner::TrainResult& result, learner::AnyQTable& table,
                 const TrainFigures& tf) {
  constexpr bool kPhysics = std::is_same_v<World, env::PhysicsCoverageWorld>;
  const learner::EpisodeStats& g = result.greedy;
  const double coverage = static_cast<double>(g.covered) / g.target;
  // summary.md: a Table-I style row, and the paper's row when there is one.
  std::string md = "# " + scenario.name + ", " + world_name<World>() +
                   ", N = " + std::to_string(world.robots()) +
                   ", δ = " + std::to_string(world.delta()) + ", seed " + std::to_string(tf.seed) +
                   "\n\n";
  md += "| | N | δ | episodes | max steps | min steps | " +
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
  md += "\nFree cells to cover: " + std::to_string(world.target_cells()) +
        ". Training: " + fmt_fixed(result.train_seconds, 2) + " s for " +
        std::to_string(result.moves) + " robot-moves.\n\n";
  if (kPhysics && g.physics) {
    md += "Final greedy episode in the physics world: " + fmt_fixed(g.sim_time_s, 1) +
          " simulated seconds, " + std::to_string(g.collisions) + " contact begins, " +
          fmt_fixed(g.energy_j, 1) + " J of actuator work, " + std::to_string(g.failed_primitives) +
          " failed primitives.\n\n";
  }
  md +=
      "![learning curve](learning-curve.png)\n\n![coverage of the final greedy episode]"
      "(coverage.png)\n";
  core::write_file_atomic(dir + "/summary.md", md);

  const render::Figure curve = curve_any(scenario, world, result, tf.seed);
  render::Renderer renderer;  // throws RenderError without GL or font
  core::write_file_atomic(dir + "/learning-curve.svg", render::figure_svg(curve, &renderer.font()));
  render::write_png(dir + "/learning-curve.png", renderer.render(curve));

  // The final greedy episode again (deterministic), drawn in its last state.
  GridSceneOptions so;
  so.sensing = false;
  so.legend = true;
  so.overlay = {scenario.name + " · " + team_text(world) + " · greedy episode after " +
                    std::to_string(result.episodes.size()) + " training ep.",
                g.completed
                    ? "covered all " + std::to_string(g.target) + " free cells in " +
                          std::to_string(g.steps) + " joint steps (parity bound " +
                          std::to_string(world.bounds().parity) + ")"
                    : "did NOT complete: " + fmt_pct(coverage) + " covered when the cap of " +
                          std::to_string(g.steps) + " joint steps was hit"};
  if (kPhysics) so.overlay.back() += " · " + fmt_fixed(g.sim_time_s, 1) + " s simulated";
  std::int64_t steps = -1;
  const render::Scene scene =
      coverage_scene_any(world, scenario.field.cell_size, table, tf.greedy_max_steps, so, &steps);
  FIELDCOV_ASSERT(steps == g.steps);
  render::write_png(dir + "/coverage.png", renderer.render(scene, 800, 880));
}

}  // namespace

render::Scene greedy_coverage_scene(const env::GridWorld& world, double cell_size,
                                    learner::AnyQTable& table, std::int64_t max_steps,
                                    const std::vector<std::string>& overlay) {
  return coverage_scene_public(world, cell_size, table, max_steps, overlay);
}
render::Scene greedy_coverage_scene(const env::PhysicsCoverageWorld& world, double cell_size,
                                    learner::AnyQTable& table, std::int64_t max_steps,
                                    const std::vector<std::string>& overlay) {
  return coverage_scene_public(world, cell_size, table, max_steps, overlay);
}

void write_train_figures(const std::string& dir, const core::Scenario& scenario,
                         const env::GridWorld& world, const learner::TrainResult& result,
                         learner::AnyQTable& table, const TrainFigures& figures) {
  figures_any(dir, scenario, world, result, table, figures);
}
void write_train_figures(const std::string& dir, const core::Scenario& scenario,
                         const env::PhysicsCoverageWorld& world, const learner::TrainResult& result,
                         learner::AnyQTable& table, const TrainFigures& figures) {
  figures_any(dir, scenario, world, result, table, figures);
}

namespace {

template <class World>
int render_any(const core::Scenario& scenario, const World& world, const std::string& out,
               const std::optional<std::string>& size_text) {
  const discretizer::GridMap& map = world.map();
  PixelSize size{800, 800};
  if (size_text) {
    size = parse_size(*size_text, "--size", false);
  } else {
    const double aspect = static_cast<double>(map.rows) / std::max(1, map.cols);
    size.height = static_cast<int>(std::lround(std::clamp(800 * aspect, 200.0, 1600.0))) + 100;
  }
  check_writable_file(out, "--out");
  typename World::State state;
  world.reset(state);
  GridSceneOptions so;
  so.coverage = false;
  const int unreachable = world.free_cells() - world.target_cells();
  so.overlay = {scenario.name + ": " + std::to_string(map.cols) + " x " + std::to_string(map.rows) +
                    " cells of " + fmt_double(scenario.field.cell_size) + " m",
                std::to_string(world.free_cells()) + " free cells (" + std::to_string(unreachable) +
                    " unreachable), " + std::to_string(world.robots()) +
                    " robots at their starts, δ = " + std::to_string(world.delta()) + " · " +
                    world_name<World>()};
  render::Renderer renderer;
  const render::Scene scene = scene_of(world, state, scenario.field.cell_size, so);
  render::write_png(out, renderer.render(scene, size.width, size.height));
  std::printf("%s: %dx%d pixels, %d x %d cells; written to %s\n", scenario.name.c_str(), size.width,
              size.height, map.cols, map.rows, out.c_str());
  return 0;
}

}  // namespace

int cmd_render(const core::Scenario& scenario, const env::GridWorld& world, const std::string& out,
               const std::optional<std::string>& size) {
  return render_any(scenario, world, out, size);
}
int cmd_render(const core::Scenario& scenario, const env::PhysicsCoverageWorld& world,
               const std::string& out, const std::optional<std::string>& size) {
  return render_any(scenario, world, out, size);
}

void bench_render(const core::Scenario& paper, bool quick) {
  core::Scenario s = paper;
  s.robots.count = 5;
  const env::GridWorld world(s);
  // A random episode's states, so the frames change as in a real video.
  std::vector<env::GridState> states;
  learner::AnyQTable empty = learner::make_qtable(world.delta(), world.actions());
  core::Rng rng(7, "bench");
  observed_episode(world, empty, rng, 1.0, 1000,
                   [&](const env::GridState& st) { states.push_back(st); });
  render::Renderer renderer;
  GridSceneOptions so;
  so.sensing_fill = false;  // as in eval videos
  render::Image frame;
  auto scene_of = [&](std::size_t i) {
    const env::GridState& st = states[i % states.size()];
    so.overlay = {s.name + " · N = 5", "step " + std::to_string(st.steps)};
    return grid_scene(world, st, s.field.cell_size, so);
  };
  const int frames = quick ? 300 : 2000;
  renderer.render(scene_of(0), 640, 640, frame);  // warm-up: atlases, textures
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) renderer.render(scene_of(i), 640, 640, frame);
  const double render_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const int video_frames = quick ? 200 : 1000;
  const fs::path tmp =
      fs::temp_directory_path() / ("fieldcov-bench-" + std::to_string(::getpid()) + ".mp4");
  const auto t1 = std::chrono::steady_clock::now();
  {
    render::VideoConfig vc;
    vc.fps = 30;
    render::VideoWriter video(tmp.string(), vc);
    for (int i = 0; i < video_frames; ++i) {
      renderer.render(scene_of(i), 640, 640, frame);
      video.write(frame);
    }
    video.close();
  }
  const double video_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  std::error_code ec;
  fs::remove(tmp, ec);
  std::printf("\nrendering, %s, 5 robots, 640x640, %s\n", s.name.c_str(),
              renderer.describe().c_str());
  std::printf("| measure | frames | seconds | frames/s |\n|---|---:|---:|---:|\n");
  std::printf("| render to RGBA (no encoding) | %d | %.3f | %.0f |\n", frames, render_s,
              frames / render_s);
  std::printf("| render + MP4 (ffmpeg libx264) | %d | %.3f | %.0f |\n", video_frames, video_s,
              video_frames / video_s);
}

}  // namespace fieldcov::app
