#pragma once
// The summary.json schemas of `train` and `eval`: one struct each, built from a run's results by
// plain functions and serialised in one place (to_json below), so the key order and the value
// types (an integer stays an integer, a missing value is null) are fixed by the struct.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/scenario.h"
#include "discretizer/grid_map.h"
#include "env/episode.h"
#include "env/world.h"

namespace fieldcov::app {

/// What a summary needs to know of the world a run ended on.
struct WorldFacts {
  int robots = 0;
  int delta = 0;
  int actions = 0;
  int free_cells = 0;  ///< target (reachable free) cells
  discretizer::LowerBounds bounds;
  bool physics = false;  ///< the physics world: the summaries get their physics keys
};

/// The facts of any coverage world.
template <env::CoverageWorld World>
WorldFacts world_facts(const World& w, bool physics) {
  return {w.robots(), w.delta(), w.actions(), w.target_cells(), w.bounds(), physics};
}

/// Physics totals over episodes.
struct PhysicsTotals {
  double sim_time_s = 0.0;
  std::int64_t collisions = 0;
  double energy_j = 0.0;
  std::int64_t failed_primitives = 0;
  double turn_time_s = 0.0;    ///< robot-seconds turning in place (differential drive)
  double turn_energy_j = 0.0;  ///< turning's share of energy_j
  void add(const env::EpisodeStats& e);
};
PhysicsTotals physics_totals(std::span<const env::EpisodeStats> episodes);

/// The physics settings of a scenario, as train's summary.json states them.
struct PhysicsSettings {
  double dt = 0.0;
  int velocity_iterations = 0;
  int position_iterations = 0;
  double robot_radius = 0.0;
  double max_speed = 0.0;
  double max_accel = 0.0;
  std::string sensing_shape;  ///< "square" or "disc"
  bool occlusion = false;
  std::string memory;  ///< "none" or "shared"
};
PhysicsSettings physics_settings(const core::Scenario& scenario);

/// True when a robot of `scenario`'s team has the differential drive: the summaries and
/// episodes.csv then carry the turning figures (a holonomic run's files stay as they were).
bool reports_turning(const core::Scenario& scenario);

/// The study metrics ([metrics] detail, [failures], [communication]; env/realism.h): the key
/// "study" of summary.json, only when the episodes have them. Means are per episode.
struct StudySummary {
  int episodes = 0;
  double redundant_cells_mean = 0.0;  ///< target cells covered more than once
  double path_length_mean = 0.0;      ///< summed over robots: cells (grid) or metres (physics)
  std::vector<double> path_length_per_robot_mean;
  double idle_steps_mean = 0.0;     ///< summed over robots
  env::MoveFailures move_failures;  ///< in all episodes, by cause
  double messages_mean = 0.0;
  double bytes_mean = 0.0;
  double failed_robots_mean = 0.0;
  double lost_cells_mean = 0.0;
  std::optional<double> sim_time_to_full_s_mean;  ///< physics: completed episodes' simulated time
  /// Not serialised: the coverage curves (one per episode) for coverage.csv.
  std::vector<std::vector<env::CoveragePoint>> traces;
};
/// The study summary of `episodes`, or nullopt when none has the metrics (EpisodeStats::detail).
std::optional<StudySummary> study_summary(std::span<const env::EpisodeStats> episodes);
/// coverage.csv: "episode,step,sim_time_s,covered", one row per point of each curve (episodes
/// numbered from 1; sim_time_s empty in the grid world).
std::string coverage_csv(const StudySummary& study, bool physics);

/// train's physics keys: training totals, then the final greedy episode's own figures.
struct TrainPhysics {
  PhysicsTotals totals;
  double real_time_factor = 0.0;
  double joint_steps_per_second = 0.0;
  PhysicsTotals final_greedy;
  PhysicsSettings settings;
  bool turning = false;  ///< reports_turning: the turn_* keys are written
};

/// train's "learner" object.
struct LearnerSummary {
  std::string name;   ///< --learner
  std::string state;  ///< the state design
  double alpha = 0.0, gamma = 0.0, epsilon = 0.0, decay = 0.0;
  std::int64_t max_steps = 0;
};

/// A greedy grid-world episode that cycles (learner::CycleWatch): stopped after `after` joint
/// steps, its state recurring every `period`; `episodes` of eval's episodes cycled (the figures
/// are the first one's).
struct CycleSummary {
  std::int64_t after = 0, period = 0;
  int episodes = 1;
};
/// `field.random.kind` of a field generated as rooms, maze, warehouse or cave: summary.json's
/// "layout_kind". Empty for the paper's scattered obstacles and for fixed fields, whose summaries
/// stay as they were.
std::optional<std::string> generated_layout_kind(const core::Scenario& scenario);

/// The cycle of the first episode of `episodes` that cycled, if any.
std::optional<CycleSummary> cycle_summary(std::span<const env::EpisodeStats> episodes);

/// train's summary.json, in key order.
struct TrainSummary {
  std::string scenario, scenario_file, world;
  int robots = 0, delta = 0, actions = 0, episodes = 0;
  std::uint64_t seed = 0, layout_seed = 0;
  int layouts = 1;
  std::uint64_t final_greedy_layout_seed = 0;
  std::optional<std::string> layout_kind;  ///< generated_layout_kind(): "layout_kind" when set
  int free_cells = 0;
  std::int64_t bound_counting = 0, bound_parity = 0;
  std::int64_t steps_max = 0, steps_min = 0;
  double steps_avg_after_500 = 0.0;
  bool long_run = false;  ///< more than 500 episodes (not serialised: the report's wording)
  std::optional<std::int64_t> final_greedy_steps;  ///< null: the greedy episode did not finish
  double final_greedy_coverage = 0.0;
  /// The greedy episode cycled: "final_greedy_cycle" {after, period} (the key only then).
  std::optional<CycleSummary> final_greedy_cycle;
  std::int64_t moves = 0;
  double train_seconds = 0.0, moves_per_second = 0.0;
  std::size_t q_states = 0;
  /// learner.max_states when set (> 0): "q_states_cap", and "q_states_cap_episode", the first
  /// episode after which the table held that many states (null: the cap was never reached).
  std::int64_t q_states_cap = 0;
  std::optional<int> q_states_cap_episode;
  std::int64_t greedy_max_steps = 0;
  std::optional<TrainPhysics> physics;  ///< physics world only
  LearnerSummary learner;
  std::optional<StudySummary> study;  ///< the final greedy episode's study metrics, when on
  std::string version;
};

/// What a training run produced, for its summary.
struct TrainOutcome {
  std::string learner_name;  ///< --learner
  core::LearnerSpec spec;    ///< the learner settings the run trained with
  std::string state_design;  ///< learner::state_design_name of the run's design
  std::int64_t greedy_max_steps = 0;
  std::uint64_t seed = 1;
  int layouts = 1;
  std::uint64_t final_greedy_layout_seed = 0;
  std::span<const env::EpisodeStats> episodes;
  env::EpisodeStats greedy;
  std::int64_t moves = 0;
  double train_seconds = 0.0;
  std::size_t q_states = 0;
};

/// train's summary of a run of `scenario` (loaded from `scenario_file`) ending on `world`.
TrainSummary make_train_summary(const core::Scenario& scenario, const std::string& scenario_file,
                                const std::string& world_name, const WorldFacts& world,
                                const TrainOutcome& run);

/// eval's aggregate over its episodes. Steps figures are of the completed episodes (null when
/// none completed); ratio_parity is each completed episode's steps over its own layout's parity
/// bound, averaged.
struct EvalAggregate {
  int episodes = 0;
  int completed = 0;
  std::optional<double> steps_mean, steps_std;
  std::optional<std::int64_t> steps_min, steps_max;
  std::optional<double> ratio_parity;
  double completed_fraction = 0.0;
  double coverage_mean = 0.0;
};
/// `parity[i]` is the parity bound of the layout episode i ran on.
EvalAggregate eval_aggregate(std::span<const env::EpisodeStats> episodes,
                             std::span<const std::int64_t> parity);

/// eval's physics keys: means per episode, and the failed primitives in all.
struct EvalPhysics {
  double sim_time_s_mean = 0.0;
  double collisions_mean = 0.0;
  double energy_j_mean = 0.0;
  std::int64_t failed_primitives = 0;
  bool turning = false;  ///< reports_turning: the turn_*_mean keys are written
  double turn_time_s_mean = 0.0;
  double turn_energy_j_mean = 0.0;
};

/// eval's summary.json, in key order.
struct EvalSummary {
  std::string policy;                      ///< "qtable" or the baseline's name
  std::optional<std::string> policy_file;  ///< the qtable.bin; null for a baseline
  double epsilon = 0.0;
  std::string scenario, world;
  int robots = 0, delta = 0, episodes = 0;
  std::uint64_t seed = 0;
  std::int64_t max_steps = 0;
  int free_cells = 0;
  EvalAggregate aggregate;
  /// Episodes cycled: "cycle" {after, period, episodes} (the key only then).
  std::optional<CycleSummary> cycle;
  std::int64_t bound_counting = 0, bound_parity = 0;  ///< the first layout's
  std::optional<int> layouts;                         ///< with --layouts / --layout-seed
  std::uint64_t layout_seed = 0;                      ///< the first layout's (with `layouts`)
  std::optional<std::string> layout_kind;             ///< generated_layout_kind()
  std::optional<EvalPhysics> physics;                 ///< physics world only
  std::optional<StudySummary> study;                  ///< study metrics, when on
  std::string version;
};

/// What an eval ran, for its summary.
struct EvalRun {
  std::string policy;    ///< --policy as given
  bool builtin = false;  ///< a baseline or random, not a qtable.bin
  double epsilon = 0.0;
  std::uint64_t seed = 1;
  std::int64_t max_steps = 0;
  std::optional<int> layouts;  ///< set when episodes cycle through layouts
  std::uint64_t layout_seed = 0;
  std::span<const env::EpisodeStats> episodes;
  std::vector<std::int64_t> parity;  ///< per episode: its layout's parity bound
};

/// eval's summary of `run` on `scenario`, the first episode's world being `world`.
EvalSummary make_eval_summary(const core::Scenario& scenario, const std::string& world_name,
                              const WorldFacts& world, const EvalRun& run);

void to_json(nlohmann::ordered_json& j, const TrainSummary& s);
void to_json(nlohmann::ordered_json& j, const EvalSummary& s);

/// summary.json's text: the JSON indented by 2, and a line end.
std::string summary_json_text(const TrainSummary& s);
std::string summary_json_text(const EvalSummary& s);

}  // namespace fieldcov::app
