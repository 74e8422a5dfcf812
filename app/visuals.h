#pragma once
// The CLI's pictures: figures after training, eval videos and frames, `fieldcov render`, and the
// render benchmark. Bad flags throw core::InputError; a missing GL context, font or ffmpeg throws
// render::RenderError.
#include <cstdint>
#include <optional>
#include <string>

#include "core/scenario.h"
#include "env/grid_world.h"
#include "learner/qlearning.h"
#include "learner/qtable.h"
#include "render/figure.h"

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
};

/// Validates `r`'s flags (sizes, fps, writable paths) before any work; throws InputError.
PixelSize check_record_options(const RecordOptions& r);

/// Runs one episode of `table` (epsilon-greedy, no learning; `random` = uniformly random moves
/// as in learner::random_episode_grid) and writes a frame for the reset state and each joint step.
learner::EpisodeStats record_episode(const core::Scenario& scenario, const env::GridWorld& world,
                                     learner::AnyQTable* table, core::Rng& rng,
                                     std::int64_t max_steps, const std::string& policy_name,
                                     const RecordOptions& options, PixelSize size);

/// Table I figures of a training run.
struct TrainFigures {
  std::int64_t steps_max = 0, steps_min = 0;
  double steps_avg = 0.0;                      ///< mean after episode 500 (all episodes if fewer)
  bool long_run = false;                       ///< more than 500 episodes
  std::optional<std::array<double, 3>> paper;  ///< the paper's max, min, avg for this N, delta
  std::uint64_t seed = 1;
};

/// The learning-curve figure of a run: steps per episode, moving average, parity bound.
render::Figure learning_curve(const core::Scenario& scenario, const env::GridWorld& world,
                              const learner::TrainResult& result, std::uint64_t seed);

/// Writes learning-curve.png/.svg, coverage.png and summary.md into `dir`. summary.md and the
/// SVG are written first, so they exist even when no GL context can be made.
void write_train_figures(const std::string& dir, const core::Scenario& scenario,
                         const env::GridWorld& world, const learner::TrainResult& result,
                         learner::AnyQTable& table, const TrainFigures& figures);

/// `fieldcov render`: the scenario as loaded, with its raster, starts and windows.
int cmd_render(const core::Scenario& scenario, const env::GridWorld& world, const std::string& out,
               const std::optional<std::string>& size);

/// The render section of `fieldcov bench`: frames/s at 640x640 and seconds for a 1000-frame MP4.
void bench_render(const core::Scenario& scenario, bool quick);

}  // namespace fieldcov::app
