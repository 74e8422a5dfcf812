#include "study/trial.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>

#include "baselines/baseline.h"
#include "core/io.h"
#include "core/rng.h"
#include "core/version.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "env/world.h"
#include "learner/options.h"
#include "learner/qtable.h"
#include "learner/runner.h"
#include "render/figure.h"
#include "render/font.h"
#include "render/image.h"
#include "render/raster_canvas.h"

namespace fieldcov::study {

namespace {

using nlohmann::ordered_json;

// The episode as a trial stores it; the study metrics and turning figures only when `r` records
// them (the trial's scenario has them on), so other trials' files stay as they were.
EvalEpisode to_episode(const learner::EpisodeStats& s, const TrialResult& r) {
  EvalEpisode e{s.steps, s.completed, s.covered, s.target, s.physics ? s.sim_time_s : 0.0};
  if (r.detail) e.detail = episode_detail(s);
  if (r.turning) {
    e.turn_time_s = s.turn_time_s;
    e.turn_energy_j = s.turn_energy_j;
  }
  return e;
}

ordered_json detail_json(const EpisodeDetail& d) {
  return {{"redundant_cells", d.redundant_cells},
          {"path_length", d.path_length},
          {"idle_steps", d.idle_steps},
          {"blocked", d.move_failures.blocked},
          {"robot", d.move_failures.robot},
          {"corner", d.move_failures.corner},
          {"stalled", d.move_failures.stalled},
          {"timed_out", d.move_failures.timed_out},
          {"messages", d.messages},
          {"bytes", d.bytes},
          {"failed_robots", d.failed_robots},
          {"lost_cells", d.lost_cells}};
}

EpisodeDetail read_detail(const nlohmann::json& j) {
  EpisodeDetail d;
  d.redundant_cells = j.at("redundant_cells").get<std::int64_t>();
  d.path_length = j.at("path_length").get<double>();
  d.idle_steps = j.at("idle_steps").get<std::int64_t>();
  d.move_failures.blocked = j.at("blocked").get<std::int64_t>();
  d.move_failures.robot = j.at("robot").get<std::int64_t>();
  d.move_failures.corner = j.at("corner").get<std::int64_t>();
  d.move_failures.stalled = j.at("stalled").get<std::int64_t>();
  d.move_failures.timed_out = j.at("timed_out").get<std::int64_t>();
  d.messages = j.at("messages").get<std::int64_t>();
  d.bytes = j.at("bytes").get<std::int64_t>();
  d.failed_robots = j.at("failed_robots").get<int>();
  d.lost_cells = j.at("lost_cells").get<int>();
  return d;
}

// The keys a configuration sets: as `fieldcov train --set KEY=...`, they win over the named
// learner configuration.
std::vector<std::string> set_keys(const Configuration& config) {
  std::vector<std::string> keys;
  for (const core::Override& o : config.overrides) keys.push_back(o.key);
  return keys;
}

// The learner's options of a qlearning trial: as `fieldcov train --learner NAME --set ...`.
learner::LearnerOptions trial_learner(const core::Scenario& scenario, const Configuration& config) {
  return learner::learner_options(scenario.learner, config.learner, set_keys(config));
}

std::string number_text(double v) {
  char buffer[40];
  const auto r = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, r.ptr);
}

// The learning curve of a trial's training: steps per episode, moving average, parity bound (as
// `fieldcov train` draws it).
render::Figure learning_curve(const std::vector<env::EpisodeStats>& episodes, std::int64_t parity,
                              const std::string& title) {
  render::Figure f;
  f.title = title;
  f.x_label = "Episode";
  f.y_label = "Joint steps to full coverage";
  f.log_y = true;
  render::Series raw, avg, bound;
  raw.label = "per episode";
  raw.color = {140, 170, 214, 255};
  raw.width = 1.0;
  const std::size_t n = episodes.size();
  const std::size_t window = std::clamp<std::size_t>(n / 20, 1, 50);
  avg.label = "moving average (" + std::to_string(window) + " episodes)";
  avg.color = {16, 64, 140, 255};
  avg.width = 2.4;
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double steps = static_cast<double>(episodes[i].steps);
    raw.x.push_back(episodes[i].episode);
    raw.y.push_back(steps);
    sum += steps;
    if (i >= window) sum -= static_cast<double>(episodes[i - window].steps);
    if (i + 1 >= window) {
      avg.x.push_back(episodes[i].episode);
      avg.y.push_back(sum / static_cast<double>(window));
    }
  }
  bound.label = "parity lower bound (" + std::to_string(parity) + ")";
  bound.color = {200, 40, 40, 255};
  bound.width = 1.8;
  bound.dash = 9;
  bound.x = {n > 0 ? raw.x.front() : 0.0, n > 0 ? raw.x.back() : 1.0};
  bound.y = {static_cast<double>(parity), static_cast<double>(parity)};
  f.series = {raw, avg, bound};
  return f;
}

template <env::CoverageWorld World>
TrialResult run_in(const World& world, const core::Scenario& scenario, const Configuration& config,
                   std::uint64_t seed, int eval_episodes,
                   std::optional<std::int64_t> eval_max_steps, const KeepOptions& keep,
                   std::vector<TrialArtifact>* artifacts) {
  const bool want = artifacts != nullptr && keep.any();
  std::vector<env::EpisodeStats> shown;  // episodes.csv's episodes
  TrialResult r;
  r.free_cells = world.target_cells();
  r.bound_counting = world.bounds().counting;
  r.bound_parity = world.bounds().parity;
  r.physics = std::is_same_v<World, env::PhysicsCoverageWorld>;
  r.detail = trial_reports_detail(scenario);
  r.turning = r.physics && trial_reports_turning(scenario, WorldKind::Physics);
  const std::int64_t cap =
      eval_max_steps.value_or(learner::default_eval_cap(world, scenario.learner));
  r.eval_max_steps = cap;
  switch (config.policy) {
    case PolicyKind::QLearning: {
      const learner::TrainOptions options = learner::make_train_options(
          scenario.learner, config.learner, set_keys(config), seed, cap);
      learner::AnyQTable table = learner::make_qtable(world.delta(), world.actions());
      const learner::TrainResult t = learner::train_on(world, options, table);
      TrainFigures f;
      f.episodes = static_cast<int>(t.episodes.size());
      const learner::TableOneFigures t1 = learner::table_one_figures(t.episodes);
      f.steps_max = t1.steps_max;
      f.steps_min = t1.steps_min;
      f.steps_avg_after_500 = t1.steps_avg_after_500;
      f.moves = t.moves;
      r.train = f;
      r.train_seconds = t.train_seconds;
      r.q_states = learner::table_states(table);
      // The trainer's own greedy episode is the first evaluation episode (same cap).
      r.episodes.push_back(to_episode(t.greedy, r));
      for (int k = 1; k < eval_episodes; ++k)
        r.episodes.push_back(to_episode(learner::greedy_on(world, table, cap), r));
      if (want) {
        if (keep.qtable) artifacts->push_back({"qtable.bin", learner::serialize_qtable(table)});
        if (keep.curves) {
          artifacts->push_back({"episodes.csv", episodes_csv(t.episodes, r.turning)});
          const render::Figure curve =
              learning_curve(t.episodes, world.bounds().parity,
                             scenario.name + ": " + std::to_string(world.robots()) +
                                 " robots, delta " + std::to_string(world.delta()) + ", " +
                                 world_name(config.world) + ", seed " + std::to_string(seed));
          // Drawn on the CPU, as `fieldcov train` draws it (throws RenderError without the font).
          render::Font font;
          artifacts->push_back({"learning-curve.svg", render::figure_svg(curve, &font)});
          artifacts->push_back(
              {"learning-curve.png", render::encode_png(render::raster_figure(curve, font),
                                                        render::PngCompression::Fast)});
        }
      }
      return r;
    }
    case PolicyKind::Random: {
      core::Rng rng(seed, "evaluation");
      for (int k = 0; k < eval_episodes; ++k) {
        shown.push_back(learner::random_on(world, rng, cap));
        shown.back().episode = k + 1;
        r.episodes.push_back(to_episode(shown.back(), r));
      }
      break;
    }
    case PolicyKind::Frontier:
    case PolicyKind::Planner: {
      const auto kind = config.policy == PolicyKind::Frontier ? baselines::BaselineKind::Frontier
                                                              : baselines::BaselineKind::Planner;
      for (int k = 0; k < eval_episodes; ++k) {
        shown.push_back(baselines::baseline_episode(world, kind, cap));
        shown.back().episode = k + 1;
        r.episodes.push_back(to_episode(shown.back(), r));
      }
      break;
    }
  }
  if (want && keep.curves) artifacts->push_back({"episodes.csv", episodes_csv(shown, r.turning)});
  return r;
}

template <class T>
ordered_json optional_json(const std::optional<T>& v) {
  return v ? ordered_json(*v) : ordered_json(nullptr);
}

}  // namespace

std::optional<double> TrialResult::steps() const {
  double sum = 0.0;
  int n = 0;
  for (const EvalEpisode& e : episodes) {
    if (!e.completed) continue;
    sum += static_cast<double>(e.steps);
    ++n;
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

double TrialResult::completed() const {
  if (episodes.empty()) return 0.0;
  const auto n = std::count_if(episodes.begin(), episodes.end(),
                               [](const EvalEpisode& e) { return e.completed; });
  return static_cast<double>(n) / static_cast<double>(episodes.size());
}

double TrialResult::coverage() const {
  if (episodes.empty()) return 0.0;
  double sum = 0.0;
  for (const EvalEpisode& e : episodes) {
    sum += e.target > 0 ? static_cast<double>(e.covered) / e.target : 1.0;
  }
  return sum / static_cast<double>(episodes.size());
}

std::optional<double> TrialResult::sim_time_s() const {
  if (!physics || episodes.empty()) return std::nullopt;
  double sum = 0.0;
  for (const EvalEpisode& e : episodes) sum += e.sim_time_s;
  return sum / static_cast<double>(episodes.size());
}

std::string digest(const std::string& bytes) { return core::digest_hex(bytes); }

std::vector<std::string> artifact_names(const KeepOptions& keep, const Configuration& config) {
  std::vector<std::string> out;
  const bool q = config.policy == PolicyKind::QLearning;
  if (keep.qtable && q) out.push_back("qtable.bin");
  if (keep.curves) {
    out.push_back("episodes.csv");
    if (q) {
      out.push_back("learning-curve.svg");
      out.push_back("learning-curve.png");
    }
  }
  return out;
}

std::string episodes_csv(std::span<const env::EpisodeStats> episodes, bool turning) {
  std::string out =
      "episode,steps,reward,epsilon,covered,free,q_states,sim_time_s,collisions,energy_j";
  out += turning ? ",turn_time_s,turn_energy_j\n" : "\n";
  for (const auto& e : episodes) {
    out += std::to_string(e.episode) + "," + std::to_string(e.steps) + "," + number_text(e.reward) +
           "," + number_text(e.epsilon) + "," + std::to_string(e.covered) + "," +
           std::to_string(e.target) + "," + std::to_string(e.q_states) + ",";
    if (e.physics) {
      out += number_text(e.sim_time_s) + "," + std::to_string(e.collisions) + "," +
             number_text(e.energy_j);
    } else {
      out += ",";
    }
    if (turning) {
      out += ',';
      out += number_text(e.turn_time_s);
      out += ',';
      out += number_text(e.turn_energy_j);
    }
    out += '\n';
  }
  return out;
}

EpisodeDetail episode_detail(const env::EpisodeStats& e) {
  return {e.redundant_cells, env::total_path(e), env::total_idle(e), e.move_failures, e.messages,
          e.bytes,           e.failed_robots,    e.lost_cells};
}

bool trial_reports_detail(const core::Scenario& s) {
  return s.failures.enabled() || s.communication.limited() || s.metrics.detail;
}

bool trial_reports_turning(const core::Scenario& s, WorldKind world) {
  if (world != WorldKind::Physics) return false;
  for (int r = 0; r < s.robots.count; ++r) {
    if (s.robots.model(r).drive == core::Drive::Differential) return true;
  }
  return false;
}

ordered_json trial_description(const SweepSpec& spec, const Configuration& config,
                               std::uint64_t seed, const std::string& scenario_digest,
                               const core::Scenario& scenario) {
  ordered_json overrides = ordered_json::array();
  for (const core::Override& o : config.overrides) overrides.push_back({o.key, o.value});
  ordered_json d;
  d["format"] = kTrialFormat;
  d["version"] = kVersion;
  d["scenario"] = spec.scenario_written;
  d["scenario_digest"] = scenario_digest;
  d["overrides"] = std::move(overrides);
  d["world"] = world_name(config.world);
  d["policy"] = policy_name(config.policy);
  d["seed"] = seed;
  d["eval_episodes"] = spec.eval_episodes;
  d["eval_max_steps"] = optional_json(spec.eval_max_steps);
  // The learner, when it is not the paper's on the paper's state: trials of the paper's learner
  // keep their hashes, and trials that a sweep ran before it honoured learner.state and the
  // learner axis are recomputed.
  if (config.policy == PolicyKind::QLearning) {
    const learner::LearnerOptions l = trial_learner(scenario, config);
    if (config.learner != LearnerKind::Paper || l.state != learner::StateDesign::Observation) {
      d["learner"] = {{"name", learner::learner_name(config.learner)},
                      {"state", learner::state_design_name(l.state)}};
    }
  }
  // Trials that record study metrics or turning figures say so, so their files from before
  // these were recorded are computed again; every other trial keeps its hash.
  const bool detail = trial_reports_detail(scenario);
  const bool turning = trial_reports_turning(scenario, config.world);
  if (detail || turning) d["records"] = {{"detail", detail}, {"turning", turning}};
  return d;
}

TrialResult run_trial(const core::Scenario& scenario, const Configuration& config,
                      std::uint64_t seed, int eval_episodes,
                      std::optional<std::int64_t> eval_max_steps, const KeepOptions& keep,
                      std::vector<TrialArtifact>* artifacts) {
  const auto t0 = std::chrono::steady_clock::now();
  TrialResult r;
  if (config.world == WorldKind::Physics) {
    const env::PhysicsCoverageWorld world(scenario);
    r = run_in(world, scenario, config, seed, eval_episodes, eval_max_steps, keep, artifacts);
  } else {
    const env::GridWorld world(scenario);
    r = run_in(world, scenario, config, seed, eval_episodes, eval_max_steps, keep, artifacts);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

ordered_json trial_json(const TrialSpec& trial, const TrialResult& r) {
  ordered_json episodes = ordered_json::array();
  for (const EvalEpisode& e : r.episodes) {
    ordered_json j;
    j["steps"] = e.steps;
    j["completed"] = e.completed;
    j["covered"] = e.covered;
    j["target"] = e.target;
    if (r.physics) j["sim_time_s"] = e.sim_time_s;
    if (e.detail) j["detail"] = detail_json(*e.detail);
    if (r.turning) {
      j["turn_time_s"] = e.turn_time_s;
      j["turn_energy_j"] = e.turn_energy_j;
    }
    episodes.push_back(std::move(j));
  }
  ordered_json result;
  result["free_cells"] = r.free_cells;
  result["bound_counting"] = r.bound_counting;
  result["bound_parity"] = r.bound_parity;
  result["eval_max_steps"] = r.eval_max_steps;
  result["physics"] = r.physics;
  result["episodes"] = std::move(episodes);
  result["q_states"] = optional_json(r.q_states);
  if (r.train) {
    result["train"] = {{"episodes", r.train->episodes},
                       {"steps_max", r.train->steps_max},
                       {"steps_min", r.train->steps_min},
                       {"steps_avg_after_500", r.train->steps_avg_after_500},
                       {"moves", r.train->moves}};
  } else {
    result["train"] = nullptr;
  }
  ordered_json j;
  j["format"] = kTrialFormat;
  j["hash"] = trial.hash;
  j["trial"] = trial.index;
  j["description"] = trial.description;
  j["result"] = std::move(result);
  j["timing"] = {{"seconds", r.seconds}, {"train_seconds", r.train_seconds}};
  j["checksum"] = digest(nlohmann::json::parse(j.dump()).dump());
  return j;
}

std::string trial_file_mismatch(const nlohmann::json& j, const TrialSpec& trial) {
  if (!j.is_object() || !j.contains("format") || j.at("format") != kTrialFormat)
    return "not a trial file of format " + std::to_string(kTrialFormat);
  if (!j.contains("checksum") || !j.at("checksum").is_string()) return "it has no checksum";
  nlohmann::json rest = j;
  rest.erase("checksum");
  if (j.at("checksum").get<std::string>() != digest(rest.dump()))
    return "its checksum does not match its contents (edited or truncated)";
  // Compare descriptions key by key, whatever the order they were read in.
  if (!j.contains("description") ||
      j.at("description") != nlohmann::json::parse(trial.description.dump()) ||
      j.value("hash", std::string()) != trial.hash)
    return "it holds another trial's description";
  return "";
}

std::optional<TrialResult> read_trial_json(const nlohmann::json& j, const TrialSpec& trial) {
  try {
    if (!trial_file_mismatch(j, trial).empty()) return std::nullopt;
    const auto& res = j.at("result");
    TrialResult r;
    r.free_cells = res.at("free_cells").get<int>();
    r.bound_counting = res.at("bound_counting").get<std::int64_t>();
    r.bound_parity = res.at("bound_parity").get<std::int64_t>();
    r.eval_max_steps = res.at("eval_max_steps").get<std::int64_t>();
    r.physics = res.at("physics").get<bool>();
    for (const auto& e : res.at("episodes")) {
      EvalEpisode ep;
      ep.steps = e.at("steps").get<std::int64_t>();
      ep.completed = e.at("completed").get<bool>();
      ep.covered = e.at("covered").get<int>();
      ep.target = e.at("target").get<int>();
      if (r.physics) ep.sim_time_s = e.at("sim_time_s").get<double>();
      if (e.contains("detail")) ep.detail = read_detail(e.at("detail"));
      if (e.contains("turn_time_s")) {
        ep.turn_time_s = e.at("turn_time_s").get<double>();
        ep.turn_energy_j = e.at("turn_energy_j").get<double>();
      }
      r.detail = r.detail || ep.detail.has_value();
      r.turning = r.turning || e.contains("turn_time_s");
      r.episodes.push_back(ep);
    }
    if (r.episodes.empty()) return std::nullopt;
    if (!res.at("q_states").is_null()) r.q_states = res.at("q_states").get<std::size_t>();
    if (!res.at("train").is_null()) {
      const auto& t = res.at("train");
      TrainFigures f;
      f.episodes = t.at("episodes").get<int>();
      f.steps_max = t.at("steps_max").get<std::int64_t>();
      f.steps_min = t.at("steps_min").get<std::int64_t>();
      f.steps_avg_after_500 = t.at("steps_avg_after_500").get<double>();
      f.moves = t.at("moves").get<std::int64_t>();
      r.train = f;
    }
    r.seconds = j.at("timing").at("seconds").get<double>();
    r.train_seconds = j.at("timing").at("train_seconds").get<double>();
    return r;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace fieldcov::study
