#pragma once
// One trial of a sweep: one configuration x one seed, run in a world of its own, and its
// result as stored in the trial's file (trials/<hash>.json) in the sweep's output folder.
//
//   qlearning  learner::train_grid / train_physics with the trial seed and the configuration's
//              learner (learner::learner_options: the learner axis, learner.state, explicit
//              hyperparameters win), then greedy (epsilon 0) evaluation episodes; the training
//              figures are recorded as summary.json has them
//   random     learner::random_episode_* with core::Rng(seed, "evaluation"), one stream for all
//              evaluation episodes of the trial (as `fieldcov eval`)
//   frontier,  baselines::baseline_episode_grid / baseline_episode_physics (deterministic: every
//   planner    seed gives the same episode)
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/scenario.h"
#include "env/episode.h"
#include "study/sweep_file.h"

namespace fieldcov::study {

/// The study metrics of one evaluation episode (env::EpisodeStats' detail fields, summed over
/// robots), as eval's summary.json "study" has them.
struct EpisodeDetail {
  std::int64_t redundant_cells = 0;  ///< target cells covered more than once
  double path_length = 0.0;          ///< cells (grid) or metres (physics), all robots
  std::int64_t idle_steps = 0;       ///< all robots
  env::MoveFailures move_failures;   ///< by cause
  std::int64_t messages = 0;
  std::int64_t bytes = 0;
  int failed_robots = 0;
  int lost_cells = 0;
  bool operator==(const EpisodeDetail&) const = default;
};

/// The detail of `e` (which has EpisodeStats::detail).
EpisodeDetail episode_detail(const env::EpisodeStats& e);

/// What one evaluation episode did.
struct EvalEpisode {
  std::int64_t steps = 0;   ///< joint steps
  bool completed = false;   ///< every target cell covered within the cap
  int covered = 0;          ///< target cells covered at the end
  int target = 0;           ///< target (reachable free) cells
  double sim_time_s = 0.0;  ///< simulated seconds (physics world), else 0
  /// Study metrics: set in every episode of a trial whose scenario has them
  /// (trial_reports_detail).
  std::optional<EpisodeDetail> detail = std::nullopt;
  double turn_time_s = 0.0;    ///< robot-seconds turning (trial_reports_turning), else 0
  double turn_energy_j = 0.0;  ///< turning's share of the energy, joules
  bool operator==(const EvalEpisode&) const = default;
};

/// Training figures of a qlearning trial (as `fieldcov train` writes them to summary.json).
struct TrainFigures {
  int episodes = 0;
  std::int64_t steps_max = 0;
  std::int64_t steps_min = 0;
  double steps_avg_after_500 = 0.0;  ///< mean over episodes after the 500th (all if fewer)
  std::int64_t moves = 0;            ///< robot-moves in training
  bool operator==(const TrainFigures&) const = default;
};

/// The deterministic outcome of a trial, and its timing (the one part that varies between runs).
struct TrialResult {
  int free_cells = 0;  ///< target (reachable free) cells, as summary.json's free_cells
  std::int64_t bound_counting = 0;
  std::int64_t bound_parity = 0;
  std::int64_t eval_max_steps = 0;  ///< the step cap the evaluation used
  std::vector<EvalEpisode> episodes;
  std::optional<std::size_t> q_states;  ///< qlearning: table states after training
  std::optional<TrainFigures> train;    ///< qlearning only
  bool physics = false;                 ///< ran in the physics world
  bool detail = false;                  ///< the episodes have study metrics (trial_reports_detail)
  bool turning = false;  ///< the episodes have turning figures (trial_reports_turning)
  // Timing (timings.csv, table.md; never results.csv).
  double seconds = 0.0;        ///< wall time of the whole trial
  double train_seconds = 0.0;  ///< wall time of the training loop (qlearning)

  /// Mean steps of the completed evaluation episodes; nullopt when none completed.
  std::optional<double> steps() const;
  /// Completed share of the evaluation episodes (0 or 1 with one episode).
  double completed() const;
  /// Mean covered fraction of the evaluation episodes.
  double coverage() const;
  /// Mean simulated seconds of the evaluation episodes (physics world).
  std::optional<double> sim_time_s() const;
  /// Mean over the evaluation episodes of `f(episode)` (0 without episodes).
  template <class F>
  double mean_of(F&& f) const {
    if (episodes.empty()) return 0.0;
    double sum = 0.0;
    for (const EvalEpisode& e : episodes) sum += static_cast<double>(f(e));
    return sum / static_cast<double>(episodes.size());
  }
};

/// True when a trial of `scenario` records study metrics: [failures], a finite
/// communication.range or [metrics] detail (the worlds' detailed()).
bool trial_reports_detail(const core::Scenario& scenario);
/// True when a trial of `scenario` in `world` records turning figures: the physics world with a
/// differential robot in the team.
bool trial_reports_turning(const core::Scenario& scenario, WorldKind world);

/// A trial: what it runs and how its file is named.
struct TrialSpec {
  int index = 0;   ///< configuration * seeds + seed position
  int config = 0;  ///< configuration index
  std::uint64_t seed = 1;
  nlohmann::ordered_json description;  ///< everything the result depends on
  std::string hash;                    ///< 16 hex digits of a 64-bit hash of the description
};

/// Version of the trial file layout; part of every description, so a change recomputes.
inline constexpr int kTrialFormat = 1;

/// The description of a trial. `scenario_digest` is a digest of the scenario's text (and of its
/// map file, if any), so an edited scenario recomputes; `scenario` is the configuration's loaded
/// scenario (its learner section decides the learner a qlearning trial trains).
nlohmann::ordered_json trial_description(const SweepSpec& spec, const Configuration& config,
                                         std::uint64_t seed, const std::string& scenario_digest,
                                         const core::Scenario& scenario);

/// 16 hex digits of FNV-1a 64 of `bytes`, finished by core::mix64.
std::string digest(const std::string& bytes);

/// A file a trial keeps under trials/<hash>/ ([output] keep).
struct TrialArtifact {
  std::string name;   ///< file name: qtable.bin, episodes.csv, learning-curve.svg, .png
  std::string bytes;  ///< its contents
  bool operator==(const TrialArtifact&) const = default;
};

/// Which artifacts a trial keeps.
struct KeepOptions {
  bool qtable = false;  ///< qtable.bin (qlearning trials)
  bool curves = false;  ///< episodes.csv (every trial) and learning-curve.svg, .png (qlearning)
  bool any() const { return qtable || curves; }
};

/// The names of the artifacts a trial of `config` keeps with `keep`, in the order run_trial
/// gives them.
std::vector<std::string> artifact_names(const KeepOptions& keep, const Configuration& config);

/// episodes.csv of a trial's episodes: the columns `fieldcov train` and `eval` write (episode,
/// steps, reward, epsilon, covered, free, q_states, sim_time_s, collisions, energy_j; with
/// `turning`, turn_time_s and turn_energy_j).
std::string episodes_csv(std::span<const env::EpisodeStats> episodes, bool turning = false);

/// Runs a trial of `config` with `seed` on `scenario` (loaded with the configuration's
/// overrides). `eval_episodes` >= 1; `eval_max_steps` nullopt: the CLI's default cap. With
/// `keep` and `artifacts`, the kept files are appended to `artifacts` (artifact_names' order):
/// a qlearning trial's training episodes (a baseline's or random trial's evaluation episodes)
/// and its table, exactly as `fieldcov train` / `eval` with the same scenario and seed write
/// them. The result does not depend on `keep`.
TrialResult run_trial(const core::Scenario& scenario, const Configuration& config,
                      std::uint64_t seed, int eval_episodes,
                      std::optional<std::int64_t> eval_max_steps, const KeepOptions& keep = {},
                      std::vector<TrialArtifact>* artifacts = nullptr);

/// The trial file: {"format", "hash", "description", "result", "timing", "checksum"}; the
/// checksum is digest() of the rest of the file (its JSON, keys sorted, compact), so an edited
/// or truncated file is found.
nlohmann::ordered_json trial_json(const TrialSpec& trial, const TrialResult& result);
/// Reads a trial file's result; nullopt when the file is not a trial file of `trial` (another
/// description, another format, or unreadable).
std::optional<TrialResult> read_trial_json(const nlohmann::json& j, const TrialSpec& trial);
/// Why a parsed trial file is not `trial`'s ("" when it is): another format, no or a wrong
/// checksum, another description. read_trial_json returns nullopt for each.
std::string trial_file_mismatch(const nlohmann::json& j, const TrialSpec& trial);

}  // namespace fieldcov::study
