#pragma once
// The CLI's pictures: figures after training, eval videos and frames, `fieldcov render`, and the
// render benchmark. Bad flags throw core::InputError; a missing GL context, font or ffmpeg throws
// render::RenderError.
#include <cstdint>
#include <optional>
#include <string>

#include "baselines/baseline.h"
#include "core/scenario.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "learner/qlearning.h"
#include "learner/qtable.h"
#include "render/figure.h"
#include "render/scene.h"

namespace fieldcov::app {

/// An image size in pixels.
struct PixelSize {
  int width = 0;
  int height = 0;
};

/// Parses "WxH" (16..8192 each); `even` also demands even sides (H.264). Throws InputError
/// naming `flag`.
PixelSize parse_size(const std::string& text, const std::string& flag, bool even);

/// Creates the parent folder of `path` and checks a file can be written there; throws
/// InputError naming `flag` otherwise.
void check_writable_file(const std::string& path, const std::string& flag);
/// Creates folder `dir` and checks files can be written in it; throws InputError otherwise.
void check_writable_dir(const std::string& dir, const std::string& flag);

/// What `eval` should record of its first episode.
struct RecordOptions {
  std::string video;             ///< --video F.mp4 ("" = none)
  std::string frames;            ///< --frames DIR ("" = none)
  double fps = 10.0;             ///< --fps
  std::string size = "640x640";  ///< --size WxH
  /// --speed: physics world only, simulated seconds per second of video; 0 = real time, sped up
  /// as needed so that the video lasts at most kMaxAutoVideoSeconds.
  double speed = 0.0;
  /// How long the episode to record will simulate (the caller runs it once first; the episode is
  /// deterministic); sets the automatic speed. 0 = unknown: real time.
  double episode_sim_seconds = 0.0;
};

/// Longest physics video the automatic --speed makes, in seconds.
inline constexpr double kMaxAutoVideoSeconds = 120.0;

/// Simulated seconds per video second for a physics recording of `r`.
double playback_speed(const RecordOptions& r);

/// Validates `r`'s flags (sizes, fps, writable paths) before any work; throws InputError.
PixelSize check_record_options(const RecordOptions& r);

/// What an eval runs: a Q-table greedily, a baseline, or (neither) uniformly random moves.
struct PolicyRef {
  learner::AnyQTable* table = nullptr;
  std::optional<baselines::BaselineKind> baseline;
  double epsilon = 0.0;  ///< with a table: exploration rate of the evaluation (0 = greedy)
};

/// Runs one episode of `policy` (a table greedily, no learning; a baseline; or uniformly random
/// moves as in learner::random_episode_*) and writes its frames: in the grid world one for the
/// reset state and each joint step; in the physics world one per 1/fps simulated seconds (real-time
/// playback), plus the first and the last state. `frames` (optional) gets the number written.
learner::EpisodeStats record_episode(const core::Scenario& scenario, const env::GridWorld& world,
                                     const PolicyRef& policy, core::Rng& rng,
                                     std::int64_t max_steps, const std::string& policy_name,
                                     const RecordOptions& options, PixelSize size,
                                     int* frames = nullptr);
learner::EpisodeStats record_episode(const core::Scenario& scenario,
                                     const env::PhysicsCoverageWorld& world,
                                     const PolicyRef& policy, core::Rng& rng,
                                     std::int64_t max_steps, const std::string& policy_name,
                                     const RecordOptions& options, PixelSize size,
                                     int* frames = nullptr);

/// The last state of one greedy episode of `table` (at most `max_steps` joint steps) as a
/// coverage map: cells coloured by the robot that covered them first, a robot legend, `overlay`.
render::Scene greedy_coverage_scene(const env::GridWorld& world, double cell_size,
                                    learner::AnyQTable& table, std::int64_t max_steps,
                                    const std::vector<std::string>& overlay);
render::Scene greedy_coverage_scene(const env::PhysicsCoverageWorld& world, double cell_size,
                                    learner::AnyQTable& table, std::int64_t max_steps,
                                    const std::vector<std::string>& overlay);

/// Table I figures of a training run.
struct TrainFigures {
  std::int64_t steps_max = 0, steps_min = 0;
  double steps_avg = 0.0;                      ///< mean after episode 500 (all episodes if fewer)
  bool long_run = false;                       ///< more than 500 episodes
  std::optional<std::array<double, 3>> paper;  ///< the paper's max, min, avg for this N, delta
  std::uint64_t seed = 1;
  std::int64_t greedy_max_steps = 100000;  ///< the cap the final greedy episode ran with
};

/// The learning-curve figure of a run: steps per episode, moving average, parity bound.
render::Figure learning_curve(const core::Scenario& scenario, const env::GridWorld& world,
                              const learner::TrainResult& result, std::uint64_t seed);
render::Figure learning_curve(const core::Scenario& scenario,
                              const env::PhysicsCoverageWorld& world,
                              const learner::TrainResult& result, std::uint64_t seed);

/// Writes learning-curve.png/.svg, coverage.png and summary.md into `dir`. summary.md and the
/// SVG are written first, so they exist even when no GL context can be made.
void write_train_figures(const std::string& dir, const core::Scenario& scenario,
                         const env::GridWorld& world, const learner::TrainResult& result,
                         learner::AnyQTable& table, const TrainFigures& figures);
void write_train_figures(const std::string& dir, const core::Scenario& scenario,
                         const env::PhysicsCoverageWorld& world, const learner::TrainResult& result,
                         learner::AnyQTable& table, const TrainFigures& figures);

/// `fieldcov render`: the scenario as loaded, with its raster, starts and windows.
int cmd_render(const core::Scenario& scenario, const env::GridWorld& world, const std::string& out,
               const std::optional<std::string>& size);
int cmd_render(const core::Scenario& scenario, const env::PhysicsCoverageWorld& world,
               const std::string& out, const std::optional<std::string>& size);

/// The render section of `fieldcov bench`: frames/s at 640x640 and seconds for a 1000-frame MP4.
void bench_render(const core::Scenario& scenario, bool quick);

}  // namespace fieldcov::app
