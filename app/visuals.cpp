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
#include "core/io.h"
#include "learner/runner.h"
#include "render/renderer.h"
#include "render/video.h"

namespace fieldcov::app {

namespace fs = std::filesystem;

namespace {

// The grid world with a hook after reset and after every joint step, so that the learner's own
// episode loop (learner::run_episode) drives the recording: the recorded episode is exactly the
// episode eval would have run.
template <class F>
struct RecordingWorld {
  using State = env::GridState;
  const env::GridWorld& world;
  F& on_state;

  int robots() const { return world.robots(); }
  int actions() const { return world.actions(); }
  int target_cells() const { return world.target_cells(); }
  int covered(const State& s) const { return world.covered(s); }
  bool is_done(const State& s) const { return world.is_done(s); }
  void reset(State& s) const {
    world.reset(s);
    on_state(s);
  }
  bool step(State& s, std::span<const env::Action> a, std::span<double> r) const {
    const bool done = world.step(s, a, r);
    on_state(s);
    return done;
  }
  template <int W, int Cells>
  discretizer::ObsKey<W> observe(const State& s, int robot) const {
    return world.template observe<W, Cells>(s, robot);
  }
};

// One episode of `table` at `epsilon` without learning, calling on_state(state) after reset and
// after each joint step.
template <class F>
learner::EpisodeStats observed_episode(const env::GridWorld& world, learner::AnyQTable& table,
                                       core::Rng& rng, double epsilon, std::int64_t max_steps,
                                       F&& on_state) {
  return learner::with_delta(world.delta(), [&](auto delta) {
    constexpr int kDelta = decltype(delta)::value;
    constexpr int W = discretizer::key_words(kDelta);
    constexpr int kCells = discretizer::key_cells(kDelta);
    RecordingWorld<std::remove_reference_t<F>> rw{world, on_state};
    env::GridState state;
    learner::EpisodeParams p;
    p.epsilon = epsilon;
    p.learn = false;
    p.max_steps = max_steps;
    if (world.actions() == 4)
      return learner::run_episode<kCells>(rw, std::get<learner::QTable<W, 4>>(table), state, rng,
                                          p);
    return learner::run_episode<kCells>(rw, std::get<learner::QTable<W, 8>>(table), state, rng, p);
  });
}

std::string fmt_pct(double fraction) { return fmt_fixed(100.0 * fraction, 1) + " %"; }

std::string team_text(const env::GridWorld& world) {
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

PixelSize check_record_options(const RecordOptions& r) {
  const PixelSize size = parse_size(r.size, "--size", !r.video.empty());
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

learner::EpisodeStats record_episode(const core::Scenario& scenario, const env::GridWorld& world,
                                     learner::AnyQTable* table, core::Rng& rng,
                                     std::int64_t max_steps, const std::string& policy_name,
                                     const RecordOptions& options, PixelSize size) {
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
  trails.limit(12);
  render::Image frame;
  GridSceneOptions so;
  so.sensing_fill = false;
  int index = 0;
  const std::string title =
      scenario.name + " · " + policy_name + " · " + team_text(world) + " · grid world";
  auto on_state = [&](const env::GridState& s) {
    trails.add(world, s, scenario.field.cell_size);
    so.overlay = {title, "episode 1   step " + std::to_string(s.steps) + "   coverage " +
                             fmt_pct(static_cast<double>(world.covered(s)) / world.target_cells()) +
                             (s.done ? "   done" : "")};
    render::Scene scene = grid_scene(world, s, scenario.field.cell_size, so);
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
  learner::EpisodeStats stats;
  if (table) {
    core::Rng unused(0, "greedy");
    stats = observed_episode(world, *table, unused, 0.0, max_steps, on_state);
  } else {
    // Epsilon 1 on an empty table: the same draws as learner::random_episode_grid.
    learner::AnyQTable empty = learner::make_qtable(world.delta(), world.actions());
    stats = observed_episode(world, empty, rng, 1.0, max_steps, on_state);
  }
  if (video) video->close();
  return stats;
}

render::Figure learning_curve(const core::Scenario& scenario, const env::GridWorld& world,
                              const learner::TrainResult& result, std::uint64_t seed) {
  render::Figure f;
  f.title = scenario.name + ": " + team_text(world) + ", seed " + std::to_string(seed);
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

void write_train_figures(const std::string& dir, const core::Scenario& scenario,
                         const env::GridWorld& world, const learner::TrainResult& result,
                         learner::AnyQTable& table, const TrainFigures& tf) {
  const learner::EpisodeStats& g = result.greedy;
  const double coverage = static_cast<double>(g.covered) / g.target;
  // summary.md: a Table-I style row, and the paper's row when there is one.
  std::string md = "# " + scenario.name + ", grid world, N = " + std::to_string(world.robots()) +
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
  md +=
      "![learning curve](learning-curve.png)\n\n![coverage of the final greedy episode]"
      "(coverage.png)\n";
  core::write_file_atomic(dir + "/summary.md", md);

  const render::Figure curve = learning_curve(scenario, world, result, tf.seed);
  render::Renderer renderer;  // throws RenderError without GL or font
  core::write_file_atomic(dir + "/learning-curve.svg", render::figure_svg(curve, &renderer.font()));
  render::write_png(dir + "/learning-curve.png", renderer.render(curve));

  // The final greedy episode again (deterministic), keeping its last state and paths.
  env::GridState last;
  TrailRecorder trails;
  core::Rng unused(0, "greedy");
  const learner::EpisodeStats again = observed_episode(
      world, table, unused, 0.0, scenario.learner.max_steps, [&](const env::GridState& s) {
        last = s;
        trails.add(world, s, scenario.field.cell_size);
      });
  FIELDCOV_ASSERT(again.steps == g.steps);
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
  const render::Scene scene = grid_scene(world, last, scenario.field.cell_size, so);
  render::write_png(dir + "/coverage.png", renderer.render(scene, 800, 880));
}

int cmd_render(const core::Scenario& scenario, const env::GridWorld& world, const std::string& out,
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
  env::GridState state;
  world.reset(state);
  GridSceneOptions so;
  so.coverage = false;
  const int unreachable = world.free_cells() - world.target_cells();
  so.overlay = {scenario.name + ": " + std::to_string(map.cols) + " x " + std::to_string(map.rows) +
                    " cells of " + fmt_double(scenario.field.cell_size) + " m",
                std::to_string(world.free_cells()) + " free cells (" + std::to_string(unreachable) +
                    " unreachable), " + std::to_string(world.robots()) +
                    " robots at their starts, δ = " + std::to_string(world.delta())};
  render::Renderer renderer;
  const render::Scene scene = grid_scene(world, state, scenario.field.cell_size, so);
  render::write_png(out, renderer.render(scene, size.width, size.height));
  std::printf("%s: %dx%d pixels, %d x %d cells; written to %s\n", scenario.name.c_str(), size.width,
              size.height, map.cols, map.rows, out.c_str());
  return 0;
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
