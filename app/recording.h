#pragma once
// eval's recordings: the first episode as an MP4 video (--video) or PNG frames (--frames), and
// the checks of their flags and output paths. Bad flags throw core::InputError; a missing GL
// context, font or ffmpeg throws render::RenderError.
#include <cstdint>
#include <optional>
#include <string>

#include "baselines/baseline.h"
#include "core/rng.h"
#include "core/scenario.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "learner/qlearning.h"
#include "learner/qtable.h"
#include "render/scene.h"

namespace fieldcov::app {

/// An image size in pixels.
struct PixelSize {
  int width = 0;
  int height = 0;
};

/// Fields with more cells than this on a side are large: their pictures (render, frames, videos,
/// coverage.png) default to the field's aspect fitted in kLargeFieldBox instead of the small
/// fields' fixed sizes, so cells and robots stay visible.
inline constexpr int kLargeFieldCells = 64;
inline constexpr PixelSize kLargeFieldBox{1920, 1080};
/// Whether `map` is a large field (more than kLargeFieldCells columns or rows).
bool large_field(const discretizer::GridMap& map);
/// The default size of a picture of `scene` (a scene of `map`): `small` for small fields, else
/// the largest size in kLargeFieldBox that holds the field at its aspect and the text bands.
PixelSize default_picture_size(const discretizer::GridMap& map, const render::Scene& scene,
                               PixelSize small);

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
  std::string video;   ///< --video F.mp4 ("" = none)
  std::string frames;  ///< --frames DIR ("" = none)
  double fps = 10.0;   ///< --fps
  std::string size;    ///< --size WxH; "" = kSmallFrameSize, or fitted to a large field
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

/// Frame size of small fields' recordings when --size is not given.
inline constexpr PixelSize kSmallFrameSize{640, 640};

/// The default frame size of a recording of `map`: kSmallFrameSize, or for a large field its
/// aspect fitted in kLargeFieldBox with the two overlay lines of a frame (even sides).
PixelSize default_frame_size(const discretizer::GridMap& map);

/// Validates `r`'s flags (sizes, fps, writable paths) before any work; throws InputError.
/// Without --size: the frame size of `map` (default_frame_size), or kSmallFrameSize without it.
PixelSize check_record_options(const RecordOptions& r, const discretizer::GridMap* map = nullptr);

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

}  // namespace fieldcov::app
