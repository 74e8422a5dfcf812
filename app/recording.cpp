#include "app/recording.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "app/format.h"
#include "app/grid_scene.h"
#include "app/observed_episode.h"
#include "app/physics_scene.h"
#include "app/world_text.h"
#include "env/world.h"
#include "render/renderer.h"
#include "render/video.h"

namespace fieldcov::app {

namespace fs = std::filesystem;

namespace {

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

bool large_field(const discretizer::GridMap& map) {
  return map.cols > kLargeFieldCells || map.rows > kLargeFieldCells;
}

PixelSize default_picture_size(const discretizer::GridMap& map, const render::Scene& scene,
                               PixelSize small) {
  if (!large_field(map)) return small;
  const render::ImageSize fit =
      render::fit_scene_size(scene, kLargeFieldBox.width, kLargeFieldBox.height);
  return {fit.width, fit.height};
}

PixelSize default_frame_size(const discretizer::GridMap& map) {
  // A frame's layout: the field and two overlay lines (the title and the step line).
  render::Scene frame;
  frame.width = map.cols;
  frame.height = map.rows;
  frame.overlay = {"title", "step"};
  return default_picture_size(map, frame, kSmallFrameSize);
}

PixelSize check_record_options(const RecordOptions& r, const discretizer::GridMap* map) {
  const PixelSize size = !r.size.empty() ? parse_size(r.size, "--size", !r.video.empty())
                         : map           ? default_frame_size(*map)
                                         : kSmallFrameSize;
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

// Where a recording's frames go: an MP4 (an ffmpeg pipe) and/or numbered PNGs, drawn by one
// renderer into one frame buffer.
class FrameSink {
 public:
  FrameSink(const RecordOptions& options, PixelSize size) : m_frames(options.frames), m_size(size) {
    if (!options.video.empty()) {
      render::VideoConfig vc;
      vc.width = size.width;
      vc.height = size.height;
      vc.fps = options.fps;
      m_video.emplace(options.video, vc);
    }
  }
  void add(const render::Scene& scene) {
    m_renderer.render(scene, m_size.width, m_size.height, m_frame);
    if (m_video) m_video->write(m_frame);
    if (!m_frames.empty()) {
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%05d.png", m_count);
      render::write_png((fs::path(m_frames) / name).string(), m_frame);
    }
    ++m_count;
  }
  /// Frames added so far.
  int count() const { return m_count; }
  void close() {
    if (m_video) m_video->close();
  }

 private:
  render::Renderer m_renderer;
  std::optional<render::VideoWriter> m_video;
  std::string m_frames;
  PixelSize m_size;
  render::Image m_frame;
  int m_count = 0;
};

// One episode of `policy` (a baseline, a table, or random moves) with on_state(state) after the
// reset and every joint step, and on_physics(state) after every physics step (physics world).
template <env::CoverageWorld World, class OnState, class OnPhysics>
learner::EpisodeStats recorded_episode(const World& world, const PolicyRef& policy, core::Rng& rng,
                                       std::int64_t max_steps, OnState& on_state,
                                       OnPhysics& on_physics) {
  using State = typename World::State;
  if (policy.baseline) {
    // The baseline's own loop, with the physics steps observed for the frames.
    baselines::Baseline b(*policy.baseline);
    State state;
    auto step = [&](State& s, std::span<const env::Action> a, std::span<double> r) {
      if (s.steps == 0) on_state(s);  // the reset state, before the first joint step
      if constexpr (std::is_same_v<World, env::PhysicsCoverageWorld>) {
        return world.step(s, a, r, [&](const State& st) { on_physics(st); });
      } else {
        return world.step(s, a, r);
      }
    };
    const learner::EpisodeStats stats = baselines::run_episode(
        world, b, state, max_steps, std::function<void(const State&)>(on_state), step);
    if (stats.steps == 0) on_state(state);
    return stats;
  }
  // Random: epsilon 1 on an empty table, the same draws as learner::random_episode_*.
  std::optional<learner::AnyQTable> empty;
  if (!policy.table) empty.emplace(learner::make_qtable(world.delta(), world.actions()));
  learner::AnyQTable* table = policy.table ? policy.table : &*empty;
  const double epsilon = policy.table ? policy.epsilon : 1.0;
  core::Rng unused(0, "greedy");
  core::Rng* draws = policy.table && policy.epsilon == 0.0 ? &unused : &rng;
  const StateFn<World> state_fn = [&](const State& s) { on_state(s); };
  if constexpr (std::is_same_v<World, env::PhysicsCoverageWorld>) {
    const StateFn<World> physics_fn = [&](const State& s) { on_physics(s); };
    return observed_episode(world, *table, *draws, epsilon, max_steps, state_fn, &physics_fn);
  } else {
    return observed_episode(world, *table, *draws, epsilon, max_steps, state_fn);
  }
}

template <env::CoverageWorld World>
learner::EpisodeStats record_any(const core::Scenario& scenario, const World& world,
                                 const PolicyRef& policy, core::Rng& rng, std::int64_t max_steps,
                                 const std::string& policy_name, const RecordOptions& options,
                                 PixelSize size, int* frames_out) {
  constexpr bool kPhysics = std::is_same_v<World, env::PhysicsCoverageWorld>;
  using State = typename World::State;
  FrameSink sink(options, size);
  TrailRecorder trails;
  GridSceneOptions so;
  so.sensing_fill = false;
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
    sink.add(scene);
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
  const learner::EpisodeStats stats =
      recorded_episode(world, policy, rng, max_steps, on_state, on_physics);
  sink.close();
  if (frames_out) *frames_out = sink.count();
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

}  // namespace fieldcov::app
