#include "app/bench.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/bench_scenes.h"
#include "core/io.h"
#include "learner/runner.h"
#include "physics/world.h"
#include "render/renderer.h"
#include "render/video.h"

namespace fieldcov::app {

namespace fs = std::filesystem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A scratch path in the temporary folder, unique to this process.
fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("fieldcov-bench-" + std::to_string(::getpid()) + "-" + name);
}

// The best of `repeats` grid training runs (by robot-moves per second).
struct GridRun {
  double rate = 0.0, seconds = 0.0, bytes = 0.0;
  std::int64_t moves = 0;
  std::size_t states = 0;
};

GridRun best_grid_run(const core::Scenario& s, int repeats) {
  const env::GridWorld world(s);
  GridRun best;
  for (int rep = 0; rep < repeats; ++rep) {
    learner::AnyQTable table = learner::make_qtable(world.delta(), world.actions());
    const learner::TrainResult r = learner::train_grid(
        world, bench::train_options(s, 1 + static_cast<std::uint64_t>(rep)), table);
    const double rate = r.moves / r.train_seconds;
    if (rate > best.rate) {
      best = {rate, r.train_seconds, learner::table_bytes_per_state(table), r.moves,
              learner::table_states(table)};
    }
  }
  return best;
}

// One physics-world measurement: joint steps, simulated and wall seconds, time inside Box2D.
struct PhysicsRun {
  std::int64_t joint_steps = 0;
  double sim_s = 0.0, wall_s = 0.0, step_s = 0.0;
  void print(const char* what, int robots) const {
    std::printf("| %s | %d | %lld | %.2f | %.0f | %.0f | %.0f %% |\n", what, robots,
                static_cast<long long>(joint_steps), wall_s, joint_steps / wall_s, sim_s / wall_s,
                100.0 * (wall_s - step_s) / wall_s);
  }
};

template <class F>
PhysicsRun measure_physics(F&& run) {
  PhysicsRun m;
  const double step0 = physics::step_seconds_this_thread();
  const auto t0 = std::chrono::steady_clock::now();
  for (const learner::EpisodeStats& e : run()) {
    m.joint_steps += e.steps;
    m.sim_s += e.sim_time_s;
  }
  m.wall_s = seconds_since(t0);
  m.step_s = physics::step_seconds_this_thread() - step0;
  return m;
}

void bench_physics_training(const core::Scenario& paper, int robots, bool quick) {
  // The paper's full run for N = 3 (the target: under 60 s); a shorter slice else.
  const bool full = robots == 3 && !quick;
  const core::Scenario s =
      bench::paper_training(paper, robots, paper.sensing.radius, full ? 1000 : (quick ? 20 : 100));
  const env::PhysicsCoverageWorld world(s);
  const PhysicsRun m = measure_physics([&] {
    learner::AnyQTable table = learner::make_qtable(world.delta(), world.actions());
    return learner::train_physics(world, bench::train_options(s, 1, 1), table).episodes;
  });
  const std::string what = "train, " + std::to_string(s.learner.episodes) + " episodes";
  m.print(what.c_str(), robots);
}

void bench_open_field(bool quick) {
  const env::PhysicsCoverageWorld world(bench::open_field(), bench::open_field_robots());
  core::Rng rng(1, "bench");
  const int episodes = quick ? 2 : 10;
  const PhysicsRun m = measure_physics([&] {
    std::vector<learner::EpisodeStats> eps;
    for (int k = 0; k < episodes; ++k)
      eps.push_back(learner::random_episode_physics(world, rng, bench::kOpenFieldSteps));
    return eps;
  });
  m.print("random moves, 64 x 64 m open field", world.robots());
}

// Seconds to render `frames` frames of the render scenes (after one warm-up frame).
double time_frames(render::Renderer& renderer, const bench::RenderScenes& scenes, int frames) {
  render::Image frame;
  renderer.render(scenes.scene(0), bench::kRenderSide, bench::kRenderSide, frame);  // warm-up
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i)
    renderer.render(scenes.scene(i), bench::kRenderSide, bench::kRenderSide, frame);
  return seconds_since(t0);
}

// Seconds to render and encode `frames` frames into an MP4 (ffmpeg libx264).
double time_video(render::Renderer& renderer, const bench::RenderScenes& scenes, int frames) {
  const fs::path tmp = scratch("video.mp4");
  render::Image frame;
  const auto t0 = std::chrono::steady_clock::now();
  {
    render::VideoConfig vc;
    vc.fps = 30;
    render::VideoWriter video(tmp.string(), vc);
    for (int i = 0; i < frames; ++i) {
      renderer.render(scenes.scene(i), bench::kRenderSide, bench::kRenderSide, frame);
      video.write(frame);
    }
    video.close();
  }
  const double s = seconds_since(t0);
  std::error_code ec;
  fs::remove(tmp, ec);
  return s;
}

// Seconds to write a train run's figures with `write` (bench_scenes.h), the first time in this
// process (as in a `train` process) and then the best of `repeats` more.
template <class Write>
std::pair<double, double> time_train_figures(bench::TrainedPaperRun& run, int repeats,
                                             Write&& write) {
  const fs::path dir = scratch("figures");
  fs::create_directories(dir);
  auto once = [&] {
    const auto t0 = std::chrono::steady_clock::now();
    write(run, dir.string());
    return seconds_since(t0);
  };
  const double first = once();
  double best = first;
  for (int i = 0; i < repeats; ++i) best = std::min(best, once());
  std::error_code ec;
  fs::remove_all(dir, ec);
  return {first, best};
}

}  // namespace

void bench_grid(const core::Scenario& paper, bool quick) {
  const int repeats = quick ? 1 : 3;
  const int episodes = quick ? 300 : 1000;
  std::printf("grid-world training throughput, %s, N=3, %d episodes, best of %d, single thread\n",
              paper.name.c_str(), episodes, repeats);
  std::printf("| delta | robot-moves | seconds | M moves/s | Q states | bytes/state |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|\n");
  for (int delta : {2, 3}) {
    const GridRun b = best_grid_run(bench::paper_training(paper, 3, delta, episodes), repeats);
    std::printf("| %d | %lld | %.3f | %.1f | %zu | %.0f |\n", delta,
                static_cast<long long>(b.moves), b.seconds, b.rate / 1e6, b.states, b.bytes);
  }
}

void bench_physics(const core::Scenario& paper, bool quick) {
  std::printf(
      "\nphysics-world throughput, %s, single thread (share outside b2World::Step: everything "
      "but Box2D's solver, from Box2D's own profile)\n",
      paper.name.c_str());
  std::printf(
      "| run | robots | joint steps | seconds | joint steps/s | real-time factor | outside "
      "Step |\n|---|---:|---:|---:|---:|---:|---:|\n");
  for (int n : {3, 5}) bench_physics_training(paper, n, quick);
  // 32 robots on an open 64 x 64 m field, uniformly random joint steps.
  bench_open_field(quick);
}

void bench_render(const core::Scenario& paper, bool quick) {
  // The train figures on the CPU first, as `train` draws them (no GL context yet in this
  // process); then with GL for comparison, while no GL context has been made yet either.
  bench::TrainedPaperRun run(paper);
  const int repeats = quick ? 1 : 3;
  const auto [cpu_first, cpu_best] = time_train_figures(run, repeats, bench::write_figures_of);
  const auto [gl_first, gl_best] = time_train_figures(run, repeats, bench::write_gl_figures_of);
  const bench::RenderScenes scenes(paper);
  render::Renderer renderer;
  const int frames = quick ? 300 : 2000;
  const double render_s = time_frames(renderer, scenes, frames);
  const int video_frames = quick ? 200 : 1000;
  const double video_s = time_video(renderer, scenes, video_frames);
  std::printf("\nrendering, %s, 5 robots, 640x640, %s\n", scenes.scenario().name.c_str(),
              renderer.describe().c_str());
  std::printf("| measure | frames | seconds | frames/s |\n|---|---:|---:|---:|\n");
  std::printf("| render to RGBA (no encoding) | %d | %.3f | %.0f |\n", frames, render_s,
              frames / render_s);
  std::printf("| render + MP4 (ffmpeg libx264) | %d | %.3f | %.0f |\n", video_frames, video_s,
              video_frames / video_s);
  const char* what = "learning curve PNG + SVG, coverage map";
  std::printf("| train figures on the CPU, first in the process (%s) | 3 | %.3f | %.0f |\n", what,
              cpu_first, 3 / cpu_first);
  std::printf("| train figures on the CPU, again (warm caches, a fresh font) | 3 | %.3f | %.0f |\n",
              cpu_best, 3 / cpu_best);
  std::printf("| train figures with GL, first GL context in the process | 3 | %.3f | %.0f |\n",
              gl_first, 3 / gl_first);
  std::printf("| train figures with GL, again (a fresh renderer each time) | 3 | %.3f | %.0f |\n",
              gl_best, 3 / gl_best);
}

void bench_train_overhead(const std::string& scenario_path, const std::string& fieldcov_binary,
                          bool quick) {
  const int runs = quick ? 2 : 5;
  const fs::path out = scratch("train");
  std::vector<double> figures, none;
  for (int i = 0; i < 2 * runs; ++i) {
    const bool with_figures = i % 2 == 0;
    const std::string cmd = "'" + fieldcov_binary + "' train '" + scenario_path +
                            "' --quiet --out '" + out.string() + "'" +
                            (with_figures ? "" : " --no-figures") + " >/dev/null";
    const auto t0 = std::chrono::steady_clock::now();
    if (std::system(cmd.c_str()) != 0) {
      std::printf("\n(train overhead: `%s` failed)\n", cmd.c_str());
      return;
    }
    const double wall = seconds_since(t0);
    const auto summary =
        nlohmann::json::parse(core::read_file((out / "summary.json").string(), "summary.json"));
    (with_figures ? figures : none).push_back(wall - summary["train_seconds"].get<double>());
  }
  std::error_code ec;
  fs::remove_all(out, ec);
  std::sort(figures.begin(), figures.end());
  std::sort(none.begin(), none.end());
  std::printf(
      "\none `fieldcov train %s --quiet` process beyond its training loop (wall time minus "
      "summary.json's train_seconds), median of %d\n",
      scenario_path.c_str(), runs);
  std::printf("| run | seconds |\n|---|---:|\n");
  std::printf("| with figures | %.3f |\n", figures[figures.size() / 2]);
  std::printf("| --no-figures | %.3f |\n", none[none.size() / 2]);
}

int cmd_bench(const std::string& scenario_path, bool quick) {
  const core::Scenario scenario = core::load_scenario(scenario_path);
  bench_grid(scenario, quick);
  std::fflush(stdout);
  bench_physics(scenario, quick);
  std::fflush(stdout);
  bench_render(scenario, quick);
  std::fflush(stdout);
  // This very binary, so that the overhead measured is of the build being benchmarked.
  bench_train_overhead(scenario_path, fs::read_symlink("/proc/self/exe").string(), quick);
  return 0;
}

}  // namespace fieldcov::app
