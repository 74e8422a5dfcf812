#include "app/summary.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "app/format.h"
#include "core/version.h"
#include "learner/runner.h"

namespace fieldcov::app {

using nlohmann::ordered_json;

void PhysicsTotals::add(const env::EpisodeStats& e) {
  sim_time_s += e.sim_time_s;
  collisions += e.collisions;
  energy_j += e.energy_j;
  failed_primitives += e.failed_primitives;
  turn_time_s += e.turn_time_s;
  turn_energy_j += e.turn_energy_j;
}

PhysicsTotals physics_totals(std::span<const env::EpisodeStats> episodes) {
  PhysicsTotals t;
  for (const env::EpisodeStats& e : episodes) t.add(e);
  return t;
}

PhysicsSettings physics_settings(const core::Scenario& s) {
  return {s.physics.dt,
          s.physics.velocity_iterations,
          s.physics.position_iterations,
          s.robots.radius,
          s.robots.max_speed,
          s.robots.max_accel,
          s.sensing.shape == core::SensingShape::Disc ? "disc" : "square",
          s.sensing.occlusion,
          s.sensing.memory == core::SensingMemory::Shared ? "shared" : "none"};
}

bool reports_turning(const core::Scenario& s) {
  for (int r = 0; r < s.robots.count; ++r) {
    if (s.robots.model(r).drive == core::Drive::Differential) return true;
  }
  return false;
}

namespace {

// A rate that is 0 for a run too short to time.
double per_second(double amount, double seconds) { return seconds > 0 ? amount / seconds : 0.0; }

TrainPhysics train_physics(const core::Scenario& scenario, const WorldFacts& world,
                           const TrainOutcome& run) {
  TrainPhysics p;
  p.totals = physics_totals(run.episodes);
  p.real_time_factor = per_second(p.totals.sim_time_s, run.train_seconds);
  p.joint_steps_per_second =
      per_second(static_cast<double>(run.moves) / world.robots, run.train_seconds);
  p.final_greedy.add(run.greedy);
  p.settings = physics_settings(scenario);
  p.turning = reports_turning(scenario);
  return p;
}

}  // namespace

TrainSummary make_train_summary(const core::Scenario& scenario, const std::string& scenario_file,
                                const std::string& world_name, const WorldFacts& world,
                                const TrainOutcome& run) {
  const std::vector<env::EpisodeStats> episodes(run.episodes.begin(), run.episodes.end());
  const learner::TableOneFigures t1 = learner::table_one_figures(episodes);
  TrainSummary s;
  s.scenario = scenario.name;
  s.scenario_file = scenario_file;
  s.world = world_name;
  s.robots = world.robots;
  s.delta = world.delta;
  s.actions = world.actions;
  s.episodes = run.spec.episodes;
  s.seed = run.seed;
  s.layout_seed = scenario.layout_seed;
  s.layouts = run.layouts;
  s.final_greedy_layout_seed = run.final_greedy_layout_seed;
  s.layout_kind = generated_layout_kind(scenario);
  s.free_cells = world.free_cells;
  s.bound_counting = world.bounds.counting;
  s.bound_parity = world.bounds.parity;
  s.steps_max = t1.steps_max;
  s.steps_min = t1.steps_min;
  s.steps_avg_after_500 = t1.steps_avg_after_500;
  s.long_run = t1.long_run;
  if (run.greedy.completed) s.final_greedy_steps = run.greedy.steps;
  s.final_greedy_coverage = static_cast<double>(run.greedy.covered) / run.greedy.target;
  s.final_greedy_cycle = cycle_summary(std::span<const env::EpisodeStats>(&run.greedy, 1));
  s.study = study_summary(std::span<const env::EpisodeStats>(&run.greedy, 1));
  s.moves = run.moves;
  s.train_seconds = run.train_seconds;
  s.moves_per_second = per_second(static_cast<double>(run.moves), run.train_seconds);
  s.q_states = run.q_states;
  s.q_states_cap = run.spec.max_states;
  if (s.q_states_cap > 0) {
    for (const env::EpisodeStats& e : run.episodes) {
      if (static_cast<std::int64_t>(e.q_states) >= s.q_states_cap) {
        s.q_states_cap_episode = e.episode;
        break;
      }
    }
  }
  s.greedy_max_steps = run.greedy_max_steps;
  if (world.physics) s.physics = train_physics(scenario, world, run);
  s.learner = {run.learner_name, run.state_design, run.spec.alpha,    run.spec.gamma,
               run.spec.epsilon, run.spec.decay,   run.spec.max_steps};
  s.version = kVersion;
  return s;
}

EvalAggregate eval_aggregate(std::span<const env::EpisodeStats> episodes,
                             std::span<const std::int64_t> parity) {
  EvalAggregate a;
  a.episodes = static_cast<int>(episodes.size());
  std::vector<double> done_steps;
  double coverage = 0.0, ratio = 0.0;
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    const env::EpisodeStats& e = episodes[i];
    if (e.completed) {
      done_steps.push_back(static_cast<double>(e.steps));
      const double bound = static_cast<double>(parity[i]);
      ratio += bound > 0 ? static_cast<double>(e.steps) / bound : 0.0;
    }
    coverage += static_cast<double>(e.covered) / e.target;
  }
  a.completed = static_cast<int>(done_steps.size());
  a.completed_fraction = static_cast<double>(a.completed) / a.episodes;
  a.coverage_mean = coverage / a.episodes;
  if (done_steps.empty()) return a;
  const double n = static_cast<double>(done_steps.size());
  const double mean = std::accumulate(done_steps.begin(), done_steps.end(), 0.0) / n;
  double var = 0.0;
  for (double s : done_steps) var += (s - mean) * (s - mean);
  a.steps_mean = mean;
  a.steps_std = std::sqrt(var / n);
  a.steps_min = static_cast<std::int64_t>(*std::min_element(done_steps.begin(), done_steps.end()));
  a.steps_max = static_cast<std::int64_t>(*std::max_element(done_steps.begin(), done_steps.end()));
  a.ratio_parity = ratio / n;
  return a;
}

std::optional<StudySummary> study_summary(std::span<const env::EpisodeStats> episodes) {
  std::optional<StudySummary> out;
  double sim_full = 0.0;
  int full = 0;
  for (const env::EpisodeStats& e : episodes) {
    if (!e.detail) continue;
    if (!out) out.emplace();
    StudySummary& s = *out;
    ++s.episodes;
    s.redundant_cells_mean += static_cast<double>(e.redundant_cells);
    s.path_length_mean += env::total_path(e);
    if (s.path_length_per_robot_mean.size() < e.path.size()) {
      s.path_length_per_robot_mean.resize(e.path.size(), 0.0);
    }
    for (std::size_t i = 0; i < e.path.size(); ++i) s.path_length_per_robot_mean[i] += e.path[i];
    s.idle_steps_mean += static_cast<double>(env::total_idle(e));
    s.move_failures.blocked += e.move_failures.blocked;
    s.move_failures.robot += e.move_failures.robot;
    s.move_failures.corner += e.move_failures.corner;
    s.move_failures.stalled += e.move_failures.stalled;
    s.move_failures.timed_out += e.move_failures.timed_out;
    s.messages_mean += static_cast<double>(e.messages);
    s.bytes_mean += static_cast<double>(e.bytes);
    s.failed_robots_mean += e.failed_robots;
    s.lost_cells_mean += e.lost_cells;
    if (e.physics && e.completed) {
      sim_full += e.sim_time_s;
      ++full;
    }
    s.traces.push_back(e.trace);
  }
  if (!out) return out;
  StudySummary& s = *out;
  const double n = s.episodes;
  s.redundant_cells_mean /= n;
  s.path_length_mean /= n;
  for (double& p : s.path_length_per_robot_mean) p /= n;
  s.idle_steps_mean /= n;
  s.messages_mean /= n;
  s.bytes_mean /= n;
  s.failed_robots_mean /= n;
  s.lost_cells_mean /= n;
  if (full > 0) s.sim_time_to_full_s_mean = sim_full / full;
  return out;
}

std::string coverage_csv(const StudySummary& study, bool physics) {
  std::string out = "episode,step,sim_time_s,covered\n";
  for (std::size_t e = 0; e < study.traces.size(); ++e) {
    for (const env::CoveragePoint& p : study.traces[e]) {
      out += std::to_string(e + 1) + "," + std::to_string(p.step) + "," +
             (physics ? fmt_double(p.sim_time_s) : std::string()) + "," +
             std::to_string(p.covered) + "\n";
    }
  }
  return out;
}

namespace {

EvalPhysics eval_physics(std::span<const env::EpisodeStats> episodes, bool turning) {
  const PhysicsTotals t = physics_totals(episodes);
  const int n = static_cast<int>(episodes.size());
  return {t.sim_time_s / n,
          static_cast<double>(t.collisions) / n,
          t.energy_j / n,
          t.failed_primitives,
          turning,
          t.turn_time_s / n,
          t.turn_energy_j / n};
}

}  // namespace

std::optional<std::string> generated_layout_kind(const core::Scenario& scenario) {
  const auto& random = scenario.field.random;
  if (!random || random->kind == core::LayoutKind::Scatter) return std::nullopt;
  return std::string(core::kLayoutKindNames[static_cast<std::size_t>(random->kind)]);
}

std::optional<CycleSummary> cycle_summary(std::span<const env::EpisodeStats> episodes) {
  std::optional<CycleSummary> c;
  for (const env::EpisodeStats& e : episodes) {
    if (e.cycle_after == 0) continue;
    if (c) {
      ++c->episodes;
    } else {
      c = CycleSummary{e.cycle_after, e.cycle_period, 1};
    }
  }
  return c;
}

EvalSummary make_eval_summary(const core::Scenario& scenario, const std::string& world_name,
                              const WorldFacts& world, const EvalRun& run) {
  EvalSummary s;
  s.policy = run.builtin ? run.policy : std::string("qtable");
  if (!run.builtin) s.policy_file = run.policy;
  s.epsilon = run.epsilon;
  s.scenario = scenario.name;
  s.world = world_name;
  s.robots = world.robots;
  s.delta = world.delta;
  s.episodes = static_cast<int>(run.episodes.size());
  s.seed = run.seed;
  s.max_steps = run.max_steps;
  s.free_cells = world.free_cells;
  s.aggregate = eval_aggregate(run.episodes, run.parity);
  s.cycle = cycle_summary(run.episodes);
  s.bound_counting = world.bounds.counting;
  s.bound_parity = world.bounds.parity;
  s.layouts = run.layouts;
  s.layout_seed = run.layout_seed;
  s.layout_kind = generated_layout_kind(scenario);
  if (world.physics) s.physics = eval_physics(run.episodes, reports_turning(scenario));
  s.study = study_summary(run.episodes);
  s.version = kVersion;
  return s;
}

namespace {

// An optional value, or null.
template <class T>
ordered_json or_null(const std::optional<T>& v) {
  return v ? ordered_json(*v) : ordered_json(nullptr);
}

ordered_json settings_json(const PhysicsSettings& p) {
  return {{"dt", p.dt},
          {"velocity_iterations", p.velocity_iterations},
          {"position_iterations", p.position_iterations},
          {"robot_radius", p.robot_radius},
          {"max_speed", p.max_speed},
          {"max_accel", p.max_accel},
          {"sensing_shape", p.sensing_shape},
          {"occlusion", p.occlusion},
          {"memory", p.memory}};
}

void add_train_physics(ordered_json& j, const TrainPhysics& p) {
  j["sim_time_s"] = p.totals.sim_time_s;
  j["collisions"] = p.totals.collisions;
  j["energy_j"] = p.totals.energy_j;
  j["failed_primitives"] = p.totals.failed_primitives;
  if (p.turning) {
    j["turn_time_s"] = p.totals.turn_time_s;
    j["turn_energy_j"] = p.totals.turn_energy_j;
  }
  j["real_time_factor"] = p.real_time_factor;
  j["joint_steps_per_second"] = p.joint_steps_per_second;
  j["final_greedy_sim_time_s"] = p.final_greedy.sim_time_s;
  j["final_greedy_collisions"] = p.final_greedy.collisions;
  j["final_greedy_energy_j"] = p.final_greedy.energy_j;
  j["final_greedy_failed_primitives"] = p.final_greedy.failed_primitives;
  if (p.turning) {
    j["final_greedy_turn_time_s"] = p.final_greedy.turn_time_s;
    j["final_greedy_turn_energy_j"] = p.final_greedy.turn_energy_j;
  }
  j["physics"] = settings_json(p.settings);
}

ordered_json study_json(const StudySummary& s) {
  ordered_json j;
  j["episodes"] = s.episodes;
  j["redundant_cells_mean"] = s.redundant_cells_mean;
  j["path_length_mean"] = s.path_length_mean;
  j["path_length_per_robot_mean"] = s.path_length_per_robot_mean;
  j["idle_steps_mean"] = s.idle_steps_mean;
  j["move_failures"] = {{"blocked", s.move_failures.blocked},
                        {"robot", s.move_failures.robot},
                        {"corner", s.move_failures.corner},
                        {"stalled", s.move_failures.stalled},
                        {"timed_out", s.move_failures.timed_out}};
  j["messages_mean"] = s.messages_mean;
  j["bytes_mean"] = s.bytes_mean;
  j["failed_robots_mean"] = s.failed_robots_mean;
  j["lost_cells_mean"] = s.lost_cells_mean;
  j["sim_time_to_full_s_mean"] = or_null(s.sim_time_to_full_s_mean);
  return j;
}

void add_aggregate(ordered_json& j, const EvalAggregate& a) {
  j["steps_mean"] = or_null(a.steps_mean);
  j["steps_std"] = or_null(a.steps_std);
  j["steps_min"] = or_null(a.steps_min);
  j["steps_max"] = or_null(a.steps_max);
  j["ratio_parity"] = or_null(a.ratio_parity);
  j["completed_fraction"] = a.completed_fraction;
  j["coverage_mean"] = a.coverage_mean;
}

}  // namespace

void to_json(ordered_json& j, const TrainSummary& s) {
  j = ordered_json::object();
  j["scenario"] = s.scenario;
  j["scenario_file"] = s.scenario_file;
  j["world"] = s.world;
  j["robots"] = s.robots;
  j["delta"] = s.delta;
  j["actions"] = s.actions;
  j["episodes"] = s.episodes;
  j["seed"] = s.seed;
  j["layout_seed"] = s.layout_seed;
  j["layouts"] = s.layouts;
  j["final_greedy_layout_seed"] = s.final_greedy_layout_seed;
  if (s.layout_kind) j["layout_kind"] = *s.layout_kind;
  j["free_cells"] = s.free_cells;
  j["bound_counting"] = s.bound_counting;
  j["bound_parity"] = s.bound_parity;
  j["steps_max"] = s.steps_max;
  j["steps_min"] = s.steps_min;
  j["steps_avg_after_500"] = s.steps_avg_after_500;
  j["final_greedy_steps"] = or_null(s.final_greedy_steps);
  j["final_greedy_coverage"] = s.final_greedy_coverage;
  if (s.final_greedy_cycle) {
    j["final_greedy_cycle"] = {{"after", s.final_greedy_cycle->after},
                               {"period", s.final_greedy_cycle->period}};
  }
  j["moves"] = s.moves;
  j["train_seconds"] = s.train_seconds;
  j["moves_per_second"] = s.moves_per_second;
  j["q_states"] = s.q_states;
  if (s.q_states_cap > 0) {  // learner.max_states: the keys only then
    j["q_states_cap"] = s.q_states_cap;
    j["q_states_cap_episode"] = or_null(s.q_states_cap_episode);
  }
  j["greedy_max_steps"] = s.greedy_max_steps;
  if (s.physics) add_train_physics(j, *s.physics);
  const LearnerSummary& l = s.learner;
  j["learner"] = {{"name", l.name},          {"state", l.state},     {"alpha", l.alpha},
                  {"gamma", l.gamma},        {"epsilon", l.epsilon}, {"decay", l.decay},
                  {"max_steps", l.max_steps}};
  if (s.study) j["study"] = study_json(*s.study);
  j["version"] = s.version;
}

void to_json(ordered_json& j, const EvalSummary& s) {
  j = ordered_json::object();
  j["policy"] = s.policy;
  j["policy_file"] = or_null(s.policy_file);
  j["epsilon"] = s.epsilon;
  j["scenario"] = s.scenario;
  j["world"] = s.world;
  j["robots"] = s.robots;
  j["delta"] = s.delta;
  j["episodes"] = s.episodes;
  j["seed"] = s.seed;
  j["max_steps"] = s.max_steps;
  j["free_cells"] = s.free_cells;
  add_aggregate(j, s.aggregate);
  if (s.cycle) {
    j["cycle"] = {
        {"after", s.cycle->after}, {"period", s.cycle->period}, {"episodes", s.cycle->episodes}};
  }
  j["bound_counting"] = s.bound_counting;
  j["bound_parity"] = s.bound_parity;
  if (s.layouts) {
    // Bounds above are the first layout's; ratio_parity is per episode against its own layout.
    j["layouts"] = *s.layouts;
    j["layout_seed"] = s.layout_seed;
  }
  if (s.layout_kind) j["layout_kind"] = *s.layout_kind;
  if (s.physics) {
    j["sim_time_s_mean"] = s.physics->sim_time_s_mean;
    j["collisions_mean"] = s.physics->collisions_mean;
    j["energy_j_mean"] = s.physics->energy_j_mean;
    j["failed_primitives"] = s.physics->failed_primitives;
    if (s.physics->turning) {
      j["turn_time_s_mean"] = s.physics->turn_time_s_mean;
      j["turn_energy_j_mean"] = s.physics->turn_energy_j_mean;
    }
  }
  if (s.study) j["study"] = study_json(*s.study);
  j["version"] = s.version;
}

std::string summary_json_text(const TrainSummary& s) { return ordered_json(s).dump(2) + "\n"; }
std::string summary_json_text(const EvalSummary& s) { return ordered_json(s).dump(2) + "\n"; }

}  // namespace fieldcov::app
