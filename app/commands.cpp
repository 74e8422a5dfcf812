#include "app/commands.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <numeric>

#include <nlohmann/json.hpp>

#include "app/format.h"
#include "app/layouts.h"
#include "app/paper.h"
#include "app/progress.h"
#include "app/replay.h"
#include "baselines/baseline.h"
#include "core/io.h"
#include "core/version.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "learner/designs.h"
#include "learner/runner.h"
#include "physics/world.h"
#include "render/gl_context.h"

namespace fieldcov::app {

namespace {

using nlohmann::ordered_json;

void check_world(const RunOptions& o) {
  if (o.world == "grid" || o.world == "physics") return;
  throw core::InputError({"--world", 0, 0}, "world", "grid or physics", "'" + o.world + "'");
}

// Builds the world --world names and calls f(world).
template <class F>
int with_world(const RunOptions& o, const core::Scenario& s, F&& f) {
  check_world(o);
  if (o.world == "physics") {
    const env::PhysicsCoverageWorld world(s);
    return f(world);
  }
  const env::GridWorld world(s);
  return f(world);
}

template <class World>
constexpr bool is_physics() {
  return std::is_same_v<World, env::PhysicsCoverageWorld>;
}

std::string scenario_stem(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

template <class World>
std::string default_run_dir(const RunOptions& o, const World& w) {
  return "runs/" + scenario_stem(o.scenario) + "-" + o.world + "-N" + std::to_string(w.robots()) +
         "-d" + std::to_string(w.delta()) + "-s" + std::to_string(o.seed);
}

std::string episodes_csv(const std::vector<learner::EpisodeStats>& eps) {
  std::string out =
      "episode,steps,reward,epsilon,covered,free,q_states,sim_time_s,collisions,energy_j\n";
  for (const auto& e : eps) {
    out += std::to_string(e.episode) + "," + std::to_string(e.steps) + "," + fmt_double(e.reward) +
           "," + fmt_double(e.epsilon) + "," + std::to_string(e.covered) + "," +
           std::to_string(e.target) + "," + std::to_string(e.q_states) + ",";
    if (e.physics) {
      out += fmt_double(e.sim_time_s) + "," + std::to_string(e.collisions) + "," +
             fmt_double(e.energy_j) + "\n";
    } else {
      out += ",,\n";
    }
  }
  return out;
}

void write_json(const std::string& path, const ordered_json& j) {
  core::write_file_atomic(path, j.dump(2) + "\n");
}

}  // namespace

std::vector<std::string> explicit_keys(const RunOptions& o) {
  std::vector<std::string> keys;
  if (o.robots) keys.emplace_back("robots.count");
  if (o.delta) keys.emplace_back("sensing.radius");
  if (o.episodes) keys.emplace_back("learner.episodes");
  for (const std::string& text : o.sets) keys.push_back(core::parse_override(text).key);
  return keys;
}

core::Scenario load_with_flags(const RunOptions& o) {
  std::vector<core::Override> overrides;
  if (o.robots)
    overrides.push_back(
        {"robots.count", std::to_string(*o.robots), "--robots " + std::to_string(*o.robots)});
  if (o.delta)
    overrides.push_back(
        {"sensing.radius", std::to_string(*o.delta), "--delta " + std::to_string(*o.delta)});
  if (o.episodes)
    overrides.push_back({"learner.episodes", std::to_string(*o.episodes),
                         "--episodes " + std::to_string(*o.episodes)});
  for (const std::string& s : o.sets) overrides.push_back(core::parse_override(s));
  return core::load_scenario(o.scenario, overrides);
}

namespace {

// Physics totals of a run's episodes.
struct PhysicsTotals {
  double sim_time_s = 0.0;
  std::int64_t collisions = 0;
  double energy_j = 0.0;
  std::int64_t failed_primitives = 0;
  void add(const learner::EpisodeStats& e) {
    sim_time_s += e.sim_time_s;
    collisions += e.collisions;
    energy_j += e.energy_j;
    failed_primitives += e.failed_primitives;
  }
};

template <class World>
int train_in(const RunOptions& o, const core::Scenario& scenario, const World& base) {
  const std::string dir = o.out.empty() ? default_run_dir(o, base) : o.out;
  const int layouts = o.layouts.value_or(1);
  check_layouts(scenario, layouts, "--layouts");

  // --learner and learner.state, with what the user set explicitly (--episodes, --set
  // learner.KEY=...) winning over the named configuration (learner/options.h).
  const learner::TrainOptions options = learner::make_train_options(
      scenario.learner, *learner::parse_learner_name(o.learner), explicit_keys(o), o.seed,
      learner::default_eval_cap(base, scenario.learner));
  const core::LearnerSpec& spec = options.learner;
  learner::AnyQTable table = learner::make_qtable(base.delta(), base.actions());
  Progress progress(spec.episodes, !o.quiet && Progress::stderr_is_terminal(), "train");
  auto on_episode = [&](const learner::EpisodeStats& e) {
    std::string line = "eps " + fmt_fixed(e.epsilon, 3) + "  steps " + std::to_string(e.steps) +
                       "  states " + std::to_string(e.q_states);
    if (e.physics) line += "  sim " + fmt_fixed(e.sim_time_s, 0) + " s";
    progress.update(e.episode, line);
  };
  // --layouts K: one table across K generated layouts, a new one each episode.
  std::optional<LayoutCycle<World>> cycle;
  if (layouts > 1) cycle.emplace(scenario, scenario.layout_seed, layouts);
  const learner::TrainResult r = cycle ? learner::train_table(*cycle, options, table, on_episode)
                                       : learner::train_on(base, options, table, on_episode);
  progress.finish();
  // The world the final greedy episode ran on (the layout after the last training episode);
  // bounds and figures are that layout's.
  const World& world = cycle ? cycle->world(spec.episodes % layouts) : base;
  const std::uint64_t greedy_layout_seed =
      cycle ? scenario.layout_seed + static_cast<std::uint64_t>(spec.episodes % layouts)
            : scenario.layout_seed;

  // Table I figures.
  const learner::TableOneFigures t1 = learner::table_one_figures(r.episodes);
  const std::int64_t smax = t1.steps_max, smin = t1.steps_min;
  const double avg_after = t1.steps_avg_after_500;
  const bool long_run = t1.long_run;

  core::write_file_atomic(dir + "/episodes.csv", episodes_csv(r.episodes));
  learner::save_qtable(table, dir + "/qtable.bin");
  ordered_json j;
  j["scenario"] = scenario.name;
  j["scenario_file"] = o.scenario;
  j["world"] = o.world;
  j["robots"] = world.robots();
  j["delta"] = world.delta();
  j["actions"] = world.actions();
  j["episodes"] = spec.episodes;
  j["seed"] = o.seed;
  j["layout_seed"] = scenario.layout_seed;
  j["layouts"] = layouts;
  j["final_greedy_layout_seed"] = greedy_layout_seed;
  j["free_cells"] = world.target_cells();
  j["bound_counting"] = world.bounds().counting;
  j["bound_parity"] = world.bounds().parity;
  j["steps_max"] = smax;
  j["steps_min"] = smin;
  j["steps_avg_after_500"] = avg_after;
  j["final_greedy_steps"] =
      r.greedy.completed ? ordered_json(r.greedy.steps) : ordered_json(nullptr);
  j["final_greedy_coverage"] = static_cast<double>(r.greedy.covered) / r.greedy.target;
  j["moves"] = r.moves;
  j["train_seconds"] = r.train_seconds;
  j["moves_per_second"] =
      r.train_seconds > 0 ? static_cast<double>(r.moves) / r.train_seconds : 0.0;
  j["q_states"] = learner::table_states(table);
  j["greedy_max_steps"] = options.greedy_max_steps;
  PhysicsTotals totals;
  for (const auto& e : r.episodes) totals.add(e);
  if constexpr (is_physics<World>()) {
    // Training totals, then the final greedy episode's own figures.
    j["sim_time_s"] = totals.sim_time_s;
    j["collisions"] = totals.collisions;
    j["energy_j"] = totals.energy_j;
    j["failed_primitives"] = totals.failed_primitives;
    j["real_time_factor"] = r.train_seconds > 0 ? totals.sim_time_s / r.train_seconds : 0.0;
    j["joint_steps_per_second"] =
        r.train_seconds > 0 ? static_cast<double>(r.moves) / world.robots() / r.train_seconds : 0.0;
    j["final_greedy_sim_time_s"] = r.greedy.sim_time_s;
    j["final_greedy_collisions"] = r.greedy.collisions;
    j["final_greedy_energy_j"] = r.greedy.energy_j;
    j["final_greedy_failed_primitives"] = r.greedy.failed_primitives;
    j["physics"] = {
        {"dt", scenario.physics.dt},
        {"velocity_iterations", scenario.physics.velocity_iterations},
        {"position_iterations", scenario.physics.position_iterations},
        {"robot_radius", scenario.robots.radius},
        {"max_speed", scenario.robots.max_speed},
        {"max_accel", scenario.robots.max_accel},
        {"sensing_shape", scenario.sensing.shape == core::SensingShape::Disc ? "disc" : "square"},
        {"occlusion", scenario.sensing.occlusion},
        {"memory", scenario.sensing.memory == core::SensingMemory::Shared ? "shared" : "none"}};
  }
  j["learner"] = {
      {"name", o.learner},
      {"state", learner::state_design_name(options.variant.state)},
      {"alpha", spec.alpha},
      {"gamma", spec.gamma},
      {"epsilon", spec.epsilon},
      {"decay", spec.decay},
      {"max_steps", spec.max_steps}};
  j["version"] = kVersion;
  write_json(dir + "/summary.json", j);

  std::printf(
      "%s  %s  N=%d delta=%d seed=%llu  episodes %d: max %lld  min %lld  %s %.1f"
      "  greedy %s  (bounds %lld counting, %lld parity)\n",
      scenario.name.c_str(), o.world.c_str(), world.robots(), world.delta(),
      static_cast<unsigned long long>(o.seed), spec.episodes, static_cast<long long>(smax),
      static_cast<long long>(smin), long_run ? "avg after ep. 500" : "avg", avg_after,
      r.greedy.completed ? std::to_string(r.greedy.steps).c_str() : "did not finish",
      static_cast<long long>(world.bounds().counting),
      static_cast<long long>(world.bounds().parity));
  if (const PaperRow* p = paper_row(scenario, world.robots(), world.delta())) {
    std::printf("%*s  paper (Table %s, grid):  max %.0f  min %.0f  avg after ep. 500 %.1f\n",
                static_cast<int>(scenario.name.size() + o.world.size() + 2), "",
                p->delta == 2 ? "I" : "II", p->max, p->min, p->avg);
  }
  if (is_physics<World>()) {
    std::printf("%.0f joint steps/s, %zu Q-table states; results in %s/\n",
                r.train_seconds > 0 ? r.moves / world.robots() / r.train_seconds : 0.0,
                learner::table_states(table), dir.c_str());
  } else {
    std::printf("%.2f M robot-moves/s, %zu Q-table states; results in %s/\n",
                r.train_seconds > 0 ? r.moves / r.train_seconds / 1e6 : 0.0,
                learner::table_states(table), dir.c_str());
  }
  if constexpr (is_physics<World>()) {
    std::printf(
        "physics: %.0f simulated s in %.1f s of training (real-time factor %.0f), %lld contact "
        "begins, %.0f J, %lld failed primitives\n",
        totals.sim_time_s, r.train_seconds,
        r.train_seconds > 0 ? totals.sim_time_s / r.train_seconds : 0.0,
        static_cast<long long>(totals.collisions), totals.energy_j,
        static_cast<long long>(totals.failed_primitives));
  }

  TrainFigures figures;
  figures.steps_max = smax;
  figures.steps_min = smin;
  figures.steps_avg = avg_after;
  figures.long_run = long_run;
  figures.seed = o.seed;
  figures.greedy_max_steps = options.greedy_max_steps;
  if (const PaperRow* p = paper_row(scenario, world.robots(), world.delta()))
    figures.paper = std::array<double, 3>{p->max, p->min, p->avg};
  try {
    write_train_figures(dir, scenario, world, r, table, figures);
  } catch (const render::RenderError& e) {
    std::fprintf(stderr, "fieldcov: figures not drawn (summary.md and results are written): %s\n",
                 e.what());
    return 1;
  }
  std::printf("figures: %s/learning-curve.png (.svg), %s/coverage.png, %s/summary.md\n",
              dir.c_str(), dir.c_str(), dir.c_str());
  return 0;
}

}  // namespace

int cmd_train(const RunOptions& o) {
  check_world(o);
  const core::Scenario scenario = load_with_flags(o);
  return with_world(o, scenario, [&](const auto& world) { return train_in(o, scenario, world); });
}

namespace {

template <class World>
int eval_in(const RunOptions& o, const EvalOptions& e, const core::Scenario& scenario,
            const World& base, std::optional<learner::AnyQTable>& table,
            const learner::QTableInfo& info, bool builtin) {
  const std::optional<baselines::BaselineKind> baseline = baselines::parse_baseline(e.policy);
  // --layout-seed S / --layouts K: episode k runs on layout S + (k - 1) mod K.
  const bool on_layouts = o.layouts || o.layout_seed;
  const int layouts = o.layouts.value_or(1);
  check_layouts(scenario, layouts, "--layouts");
  std::optional<LayoutCycle<World>> cycle;
  if (on_layouts) cycle.emplace(scenario, o.layout_seed.value_or(scenario.layout_seed), layouts);
  auto world_of = [&](int k) -> const World& {
    return cycle ? cycle->world((k - 1) % layouts) : base;
  };
  const World& world = world_of(1);
  // One episode of the policy: the table greedily, a baseline, or random moves.
  if (!(e.epsilon >= 0.0 && e.epsilon <= 1.0))
    throw core::InputError({"--epsilon", 0, 0}, "epsilon", "a rate in [0, 1]",
                           fmt_double(e.epsilon));
  if (e.epsilon > 0.0 && !table) {
    throw core::InputError::message({"--epsilon", 0, 0}, "epsilon",
                                    "only a qtable policy explores; the baselines and random "
                                    "take no --epsilon");
  }
  auto episode = [&](const World& w, core::Rng& rng, std::int64_t cap) {
    if (table && e.epsilon > 0.0) return learner::evaluate_on(w, *table, rng, e.epsilon, cap);
    if (table) return learner::greedy_on(w, *table, cap);
    if (baseline) return baselines::baseline_episode(w, *baseline, cap);
    return learner::random_on(w, rng, cap);
  };
  if (table) {
    if (info.delta != world.delta()) {
      throw core::InputError({e.policy, 0, 0}, "qtable.header.delta",
                             "delta " + std::to_string(world.delta()) + " (the run's --delta)",
                             std::to_string(info.delta));
    }
    if (info.actions != world.actions()) {
      throw core::InputError(
          {e.policy, 0, 0}, "qtable.header.actions",
          std::to_string(world.actions()) + " actions (robots.actions of " + o.scenario + ")",
          std::to_string(info.actions));
    }
  }
  const int episodes = o.episodes.value_or(on_layouts ? layouts : 10);
  const std::int64_t cap = e.max_steps.value_or(learner::default_eval_cap(world, scenario.learner));
  if (episodes < 1)
    throw core::InputError({"--episodes", 0, 0}, "episodes", ">= 1", std::to_string(episodes));
  if (cap < 1)
    throw core::InputError({"--max-steps", 0, 0}, "max_steps", ">= 1", std::to_string(cap));

  const bool recording = !e.record.video.empty() || !e.record.frames.empty();
  const PixelSize frame_size = recording ? check_record_options(e.record) : PixelSize{};

  core::Rng rng(o.seed, "evaluation");
  RecordOptions record = e.record;
  if (is_physics<World>() && recording && record.speed == 0) {
    // The automatic playback speed needs the episode's length: run it once unrecorded (it is
    // deterministic; a copy of the random stream gives the same draws).
    core::Rng probe = rng;
    record.episode_sim_seconds = episode(world, probe, cap).sim_time_s;
  }
  int frames = 0;
  std::vector<learner::EpisodeStats> eps;
  Progress progress(episodes, !o.quiet && Progress::stderr_is_terminal(), "eval");
  for (int k = 1; k <= episodes; ++k) {
    learner::EpisodeStats s =
        recording && k == 1
            ? record_episode(
                  scenario, world, PolicyRef{table ? &*table : nullptr, baseline, e.epsilon}, rng,
                  cap, builtin ? e.policy : std::string("qtable"), record, frame_size, &frames)
            : episode(world_of(k), rng, cap);
    s.episode = k;
    eps.push_back(s);
    progress.update(k, "steps " + std::to_string(s.steps));
  }
  progress.finish();

  std::vector<double> done_steps;
  double coverage = 0.0, ratio = 0.0;
  for (const auto& s : eps) {
    if (s.completed) {
      done_steps.push_back(static_cast<double>(s.steps));
      // Each episode against its own layout's bound.
      const double parity = static_cast<double>(world_of(s.episode).bounds().parity);
      ratio += parity > 0 ? static_cast<double>(s.steps) / parity : 0.0;
    }
    coverage += static_cast<double>(s.covered) / s.target;
  }
  coverage /= episodes;
  ordered_json j;
  j["policy"] = builtin ? e.policy : std::string("qtable");
  j["policy_file"] = builtin ? ordered_json(nullptr) : ordered_json(e.policy);
  j["epsilon"] = e.epsilon;
  j["scenario"] = scenario.name;
  j["world"] = o.world;
  j["robots"] = world.robots();
  j["delta"] = world.delta();
  j["episodes"] = episodes;
  j["seed"] = o.seed;
  j["max_steps"] = cap;
  j["free_cells"] = world.target_cells();
  if (done_steps.empty()) {
    for (const char* k : {"steps_mean", "steps_std", "steps_min", "steps_max", "ratio_parity"})
      j[k] = nullptr;
  } else {
    const double mean =
        std::accumulate(done_steps.begin(), done_steps.end(), 0.0) / done_steps.size();
    double var = 0.0;
    for (double s : done_steps) var += (s - mean) * (s - mean);
    j["steps_mean"] = mean;
    j["steps_std"] = std::sqrt(var / done_steps.size());
    j["steps_min"] =
        static_cast<std::int64_t>(*std::min_element(done_steps.begin(), done_steps.end()));
    j["steps_max"] =
        static_cast<std::int64_t>(*std::max_element(done_steps.begin(), done_steps.end()));
    j["ratio_parity"] = ratio / static_cast<double>(done_steps.size());
  }
  j["completed_fraction"] = static_cast<double>(done_steps.size()) / episodes;
  j["coverage_mean"] = coverage;
  j["bound_counting"] = world.bounds().counting;
  j["bound_parity"] = world.bounds().parity;
  if (on_layouts) {
    // Bounds above are the first layout's; ratio_parity is per episode against its own layout.
    j["layouts"] = layouts;
    j["layout_seed"] = o.layout_seed.value_or(scenario.layout_seed);
  }
  if constexpr (is_physics<World>()) {
    PhysicsTotals t;
    for (const auto& s : eps) t.add(s);
    j["sim_time_s_mean"] = t.sim_time_s / episodes;
    j["collisions_mean"] = static_cast<double>(t.collisions) / episodes;
    j["energy_j_mean"] = t.energy_j / episodes;
    j["failed_primitives"] = t.failed_primitives;
  }
  j["version"] = kVersion;

  if (!o.out.empty()) {
    core::write_file_atomic(o.out + "/episodes.csv", episodes_csv(eps));
    write_json(o.out + "/summary.json", j);
  }
  std::printf("%s on %s (%s)  N=%d delta=%d: %zu/%d episodes completed",
              j["policy"].get<std::string>().c_str(), scenario.name.c_str(), o.world.c_str(),
              world.robots(), world.delta(), done_steps.size(), episodes);
  if (!done_steps.empty()) {
    std::printf(", steps mean %.1f (min %.0f, max %.0f), %.2fx the parity bound",
                j["steps_mean"].get<double>(), j["steps_min"].get<std::int64_t>() * 1.0,
                j["steps_max"].get<std::int64_t>() * 1.0, j["ratio_parity"].get<double>());
    if (!on_layouts) std::printf(" %lld", static_cast<long long>(world.bounds().parity));
  }
  std::printf(", mean coverage %.1f%%\n", 100.0 * coverage);
  if constexpr (is_physics<World>()) {
    std::printf(
        "physics: %.1f simulated s, %.1f contact begins, %.1f J per episode; %lld failed "
        "primitives\n",
        j["sim_time_s_mean"].get<double>(), j["collisions_mean"].get<double>(),
        j["energy_j_mean"].get<double>(),
        static_cast<long long>(j["failed_primitives"].get<std::int64_t>()));
  }
  if (!o.out.empty()) std::printf("results in %s/\n", o.out.c_str());
  if (!e.record.video.empty())
    std::printf("video of episode 1 (%d frames, %dx%d) in %s\n", frames, frame_size.width,
                frame_size.height, e.record.video.c_str());
  if (!e.record.frames.empty())
    std::printf("frames of episode 1 (%d PNGs) in %s/\n", frames, e.record.frames.c_str());
  return 0;
}

}  // namespace

int cmd_eval(const RunOptions& o, const EvalOptions& e) {
  check_world(o);
  RunOptions flags = o;
  flags.episodes.reset();  // eval's --episodes counts evaluation episodes, not learner.episodes
  std::optional<learner::AnyQTable> table;
  const bool builtin = e.policy == "random" || e.policy == "frontier" || e.policy == "planner";
  learner::QTableInfo info;
  if (!builtin) {
    table = learner::load_qtable(e.policy, &info);
    // The policy fixes the radius and the move set unless the user asks for others.
    if (!flags.delta) flags.delta = info.delta;
  }
  const core::Scenario scenario = load_with_flags(flags);
  return with_world(o, scenario, [&](const auto& world) {
    return eval_in(o, e, scenario, world, table, info, builtin);
  });
}

int cmd_render(const RunOptions& o, const std::string& out,
               const std::optional<std::string>& size) {
  check_world(o);
  if (size) parse_size(*size, "--size", false);
  check_writable_file(out, "--out");
  const core::Scenario s = load_with_flags(o);
  return with_world(o, s, [&](const auto& world) { return cmd_render(s, world, out, size); });
}

namespace {

template <class World>
int validate_in(const RunOptions& o, const core::Scenario& s, const World& world) {
  const auto& map = world.map();
  std::printf("scenario     %s (%s)\n", s.name.c_str(), o.scenario.c_str());
  if (!s.description.empty()) std::printf("description  %s\n", s.description.c_str());
  std::printf("grid         %d x %d cells of %g m\n", map.cols, map.rows, s.field.cell_size);
  const int unreachable = world.free_cells() - world.target_cells();
  std::printf("free cells   %d (%d reachable from the starts, %d unreachable)\n",
              world.free_cells(), world.target_cells(), unreachable);
  if (unreachable > 0) {
    std::printf("unreachable ");
    int shown = 0;
    for (int r = 0; r < map.rows; ++r) {
      for (int c = 0; c < map.cols; ++c) {
        if (map.at(c, r) == discretizer::CellClass::Free &&
            !world.target_mask()[map.index({c, r})] && shown++ < 20) {
          std::printf(" [%d,%d]", c, r);
        }
      }
    }
    std::printf("%s\n", shown > 20 ? " ..." : "");
  }
  std::printf("robots       %d, starts", world.robots());
  for (const core::Cell& c : world.starts()) std::printf(" [%d,%d]", c.col, c.row);
  std::printf("\nsensing      delta %d (%dx%d window), %d actions\n", world.delta(),
              discretizer::window_side(world.delta()), discretizer::window_side(world.delta()),
              world.actions());
  std::printf("bounds       %lld joint steps (counting), %lld (parity)\n",
              static_cast<long long>(world.bounds().counting),
              static_cast<long long>(world.bounds().parity));
  std::printf("learner      alpha %g gamma %g epsilon %g decay %g, %d episodes\n", s.learner.alpha,
              s.learner.gamma, s.learner.epsilon, s.learner.decay, s.learner.episodes);
  if constexpr (is_physics<World>()) {
    std::printf(
        "physics      robot radius %g m, max speed %g m/s, max accel %g m/s^2, dt %g s, "
        "%d/%d iterations\n",
        s.robots.radius, s.robots.max_speed, s.robots.max_accel, s.physics.dt,
        s.physics.velocity_iterations, s.physics.position_iterations);
    std::printf("sensing      %s, occlusion %s, memory %s\n",
                s.sensing.shape == core::SensingShape::Disc ? "disc" : "square",
                s.sensing.occlusion ? "on" : "off",
                s.sensing.memory == core::SensingMemory::Shared ? "shared" : "none");
  }
  std::printf("world        %s\nok\n", o.world.c_str());
  return 0;
}

}  // namespace

int cmd_validate(const RunOptions& o) {
  check_world(o);
  const core::Scenario s = load_with_flags(o);
  return with_world(o, s, [&](const auto& world) { return validate_in(o, s, world); });
}

int cmd_replay(const RunOptions& o, const std::string& actions_csv, const std::string& trace_out) {
  check_world(o);
  const core::Scenario s = load_with_flags(o);
  return with_world(o, s, [&](const auto& world) {
    const ActionScript script = parse_action_csv(core::read_file(actions_csv, "actions"),
                                                 actions_csv, world.robots(), world.actions());
    core::write_file_atomic(trace_out, replay_trace(world, script));
    std::printf("replayed %zu steps of %d robots; trace in %s\n", script.size(), world.robots(),
                trace_out.c_str());
    return 0;
  });
}

namespace {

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
  m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  m.step_s = physics::step_seconds_this_thread() - step0;
  return m;
}

}  // namespace

void bench_physics(const core::Scenario& paper, bool quick) {
  std::printf(
      "\nphysics-world throughput, %s, single thread (share outside b2World::Step: everything "
      "but Box2D's solver, from Box2D's own profile)\n",
      paper.name.c_str());
  std::printf(
      "| run | robots | joint steps | seconds | joint steps/s | real-time factor | outside "
      "Step |\n|---|---:|---:|---:|---:|---:|---:|\n");
  for (int n : {3, 5}) {
    core::Scenario s = paper;
    s.robots.count = n;
    // The paper's full run for N = 3 (the target: under 60 s); a shorter slice else.
    const bool full = n == 3 && !quick;
    s.learner.episodes = full ? 1000 : (quick ? 20 : 100);
    const env::PhysicsCoverageWorld world(s);
    learner::TrainOptions options;
    options.learner = s.learner;
    options.seed = 1;
    options.greedy_max_steps = 1;
    const PhysicsRun m = measure_physics([&] {
      learner::AnyQTable table = learner::make_qtable(world.delta(), world.actions());
      return learner::train_physics(world, options, table).episodes;
    });
    const std::string what = "train, " + std::to_string(s.learner.episodes) + " episodes";
    m.print(what.c_str(), n);
  }
  {
    // 32 robots on an open 64 x 64 m field, uniformly random joint steps.
    const core::Scenario open = core::load_scenario_string(
        "name = \"open-64x64\"\n[field]\ncell_size = 1.0\n"
        "boundary = [[0, 0], [64, 0], [64, 64], [0, 64]]\n[robots]\ncount = 1\n",
        "open-64x64.toml");
    env::PhysicsCoverageConfig config;
    config.robots = 32;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 8; ++c) config.starts.push_back({4 + 8 * c, 8 + 16 * r});
    }
    const env::PhysicsCoverageWorld world(open, config);
    core::Rng rng(1, "bench");
    const int episodes = quick ? 2 : 10;
    const PhysicsRun m = measure_physics([&] {
      std::vector<learner::EpisodeStats> eps;
      for (int k = 0; k < episodes; ++k)
        eps.push_back(learner::random_episode_physics(world, rng, 20));
      return eps;
    });
    m.print("random moves, 64 x 64 m open field", 32);
  }
}

int cmd_bench(const std::string& scenario_path, bool quick) {
  const core::Scenario scenario = core::load_scenario(scenario_path);
  const int repeats = quick ? 1 : 3;
  const int episodes = quick ? 300 : 1000;
  std::printf("grid-world training throughput, %s, N=3, %d episodes, best of %d, single thread\n",
              scenario.name.c_str(), episodes, repeats);
  std::printf("| delta | robot-moves | seconds | M moves/s | Q states | bytes/state |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|\n");
  for (int delta : {2, 3}) {
    core::Scenario s = scenario;
    s.robots.count = 3;
    s.sensing.radius = delta;
    s.learner.episodes = episodes;
    const env::GridWorld world(s);
    double best = 0.0, seconds = 0.0, bytes = 0.0;
    std::int64_t moves = 0;
    std::size_t states = 0;
    for (int rep = 0; rep < repeats; ++rep) {
      learner::TrainOptions options;
      options.learner = s.learner;
      options.seed = 1 + static_cast<std::uint64_t>(rep);
      learner::AnyQTable table = learner::make_qtable(delta, world.actions());
      const learner::TrainResult r = learner::train_grid(world, options, table);
      const double rate = r.moves / r.train_seconds;
      if (rate > best) {
        best = rate;
        seconds = r.train_seconds;
        moves = r.moves;
        states = learner::table_states(table);
        bytes = learner::table_bytes_per_state(table);
      }
    }
    std::printf("| %d | %lld | %.3f | %.1f | %zu | %.0f |\n", delta, static_cast<long long>(moves),
                seconds, best / 1e6, states, bytes);
  }
  std::fflush(stdout);
  bench_physics(scenario, quick);
  std::fflush(stdout);
  bench_render(scenario, quick);
  return 0;
}

}  // namespace fieldcov::app
