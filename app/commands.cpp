#include "app/commands.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <numeric>

#include <nlohmann/json.hpp>

#include "app/format.h"
#include "app/progress.h"
#include "app/replay.h"
#include "core/io.h"
#include "core/version.h"
#include "env/grid_world.h"
#include "learner/runner.h"
#include "render/gl_context.h"

namespace fieldcov::app {

namespace {

using nlohmann::ordered_json;

// The authors' own result files (shared/docs/paper-facts.md): max, min, avg after episode 500.
struct PaperRow {
  int robots, delta;
  double max, min, avg;
};
constexpr PaperRow kPaperRows[] = {
    {1, 2, 3180, 124, 133.1}, {2, 2, 1644, 55, 72.6}, {3, 2, 1172, 37, 46.2},
    {4, 2, 1364, 33, 79.6},   {5, 2, 1570, 30, 55.6}, {3, 3, 5134, 42, 95.2},
};

const PaperRow* paper_row(const core::Scenario& s, int robots, int delta) {
  if (s.name != "paper-12x12") return nullptr;
  for (const PaperRow& r : kPaperRows) {
    if (r.robots == robots && r.delta == delta) return &r;
  }
  return nullptr;
}

void require_grid_world(const RunOptions& o) {
  if (o.world == "grid") return;
  if (o.world == "physics") {
    throw core::InputError::message({"--world", 0, 0}, "world",
                                    "the physics world is not available in this version; use "
                                    "--world grid");
  }
  throw core::InputError({"--world", 0, 0}, "world", "grid or physics", "'" + o.world + "'");
}

std::string scenario_stem(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

std::string default_run_dir(const RunOptions& o, const env::GridWorld& w) {
  return "runs/" + scenario_stem(o.scenario) + "-" + o.world + "-N" + std::to_string(w.robots()) +
         "-d" + std::to_string(w.delta()) + "-s" + std::to_string(o.seed);
}

std::string episodes_csv(const std::vector<learner::EpisodeStats>& eps) {
  std::string out =
      "episode,steps,reward,epsilon,covered,free,q_states,sim_time_s,collisions,energy_j\n";
  for (const auto& e : eps) {
    out += std::to_string(e.episode) + "," + std::to_string(e.steps) + "," + fmt_double(e.reward) +
           "," + fmt_double(e.epsilon) + "," + std::to_string(e.covered) + "," +
           std::to_string(e.target) + "," + std::to_string(e.q_states) + ",,,\n";
  }
  return out;
}

void write_json(const std::string& path, const ordered_json& j) {
  core::write_file_atomic(path, j.dump(2) + "\n");
}

}  // namespace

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

int cmd_train(const RunOptions& o) {
  require_grid_world(o);
  const core::Scenario scenario = load_with_flags(o);
  const env::GridWorld world(scenario);
  const std::string dir = o.out.empty() ? default_run_dir(o, world) : o.out;

  learner::TrainOptions options;
  options.learner = scenario.learner;
  options.seed = o.seed;
  learner::AnyQTable table = learner::make_qtable(world.delta(), world.actions());
  Progress progress(scenario.learner.episodes, !o.quiet && Progress::stderr_is_terminal(), "train");
  const learner::TrainResult r =
      learner::train_grid(world, options, table, [&](const learner::EpisodeStats& e) {
        progress.update(e.episode, "eps " + fmt_fixed(e.epsilon, 3) + "  steps " +
                                       std::to_string(e.steps) + "  states " +
                                       std::to_string(e.q_states));
      });
  progress.finish();

  // Table I figures.
  std::int64_t smax = 0, smin = 0;
  double after = 0.0;
  int after_n = 0;
  const bool long_run = r.episodes.size() > 500;
  for (const auto& e : r.episodes) {
    smax = std::max(smax, e.steps);
    smin = smin == 0 ? e.steps : std::min(smin, e.steps);
    if (!long_run || e.episode > 500) {
      after += static_cast<double>(e.steps);
      ++after_n;
    }
  }
  const double avg_after = after_n > 0 ? after / after_n : 0.0;

  core::write_file_atomic(dir + "/episodes.csv", episodes_csv(r.episodes));
  learner::save_qtable(table, dir + "/qtable.bin");
  ordered_json j;
  j["scenario"] = scenario.name;
  j["scenario_file"] = o.scenario;
  j["world"] = o.world;
  j["robots"] = world.robots();
  j["delta"] = world.delta();
  j["actions"] = world.actions();
  j["episodes"] = scenario.learner.episodes;
  j["seed"] = o.seed;
  j["layout_seed"] = scenario.seed;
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
  j["learner"] = {{"alpha", scenario.learner.alpha},
                  {"gamma", scenario.learner.gamma},
                  {"epsilon", scenario.learner.epsilon},
                  {"decay", scenario.learner.decay},
                  {"max_steps", scenario.learner.max_steps}};
  j["version"] = kVersion;
  write_json(dir + "/summary.json", j);

  std::printf(
      "%s  N=%d delta=%d seed=%llu  episodes %d: max %lld  min %lld  %s %.1f"
      "  greedy %s  (bounds %lld counting, %lld parity)\n",
      scenario.name.c_str(), world.robots(), world.delta(), static_cast<unsigned long long>(o.seed),
      scenario.learner.episodes, static_cast<long long>(smax), static_cast<long long>(smin),
      long_run ? "avg after ep. 500" : "avg", avg_after,
      r.greedy.completed ? std::to_string(r.greedy.steps).c_str() : "did not finish",
      static_cast<long long>(world.bounds().counting),
      static_cast<long long>(world.bounds().parity));
  if (const PaperRow* p = paper_row(scenario, world.robots(), world.delta())) {
    std::printf("%*s  paper (Table %s):    max %.0f  min %.0f  avg after ep. 500 %.1f\n",
                static_cast<int>(scenario.name.size()), "", p->delta == 2 ? "I" : "II", p->max,
                p->min, p->avg);
  }
  std::printf("%.2f M robot-moves/s, %zu Q-table states; results in %s/\n",
              r.train_seconds > 0 ? r.moves / r.train_seconds / 1e6 : 0.0,
              learner::table_states(table), dir.c_str());

  TrainFigures figures;
  figures.steps_max = smax;
  figures.steps_min = smin;
  figures.steps_avg = avg_after;
  figures.long_run = long_run;
  figures.seed = o.seed;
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

int cmd_eval(const RunOptions& o, const EvalOptions& e) {
  require_grid_world(o);
  RunOptions flags = o;
  flags.episodes.reset();  // eval's --episodes counts evaluation episodes, not learner.episodes
  std::optional<learner::AnyQTable> table;
  const bool builtin = e.policy == "random" || e.policy == "frontier" || e.policy == "planner";
  if (e.policy == "frontier" || e.policy == "planner") {
    throw core::InputError::message({"--policy", 0, 0}, "policy",
                                    "the '" + e.policy +
                                        "' baseline is not available in this version; use a "
                                        "qtable.bin or 'random'");
  }
  learner::QTableInfo info;
  if (!builtin) {
    table = learner::load_qtable(e.policy, &info);
    // The policy fixes the radius and the move set unless the user asks for others.
    if (!flags.delta) flags.delta = info.delta;
  }
  const core::Scenario scenario = load_with_flags(flags);
  const env::GridWorld world(scenario);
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
  const int episodes = o.episodes.value_or(10);
  const std::int64_t cap = e.max_steps.value_or(scenario.learner.max_steps);
  if (episodes < 1)
    throw core::InputError({"--episodes", 0, 0}, "episodes", ">= 1", std::to_string(episodes));
  if (cap < 1)
    throw core::InputError({"--max-steps", 0, 0}, "max_steps", ">= 1", std::to_string(cap));

  const bool recording = !e.record.video.empty() || !e.record.frames.empty();
  const PixelSize frame_size = recording ? check_record_options(e.record) : PixelSize{};

  core::Rng rng(o.seed, "evaluation");
  std::vector<learner::EpisodeStats> eps;
  Progress progress(episodes, !o.quiet && Progress::stderr_is_terminal(), "eval");
  for (int k = 1; k <= episodes; ++k) {
    learner::EpisodeStats s =
        recording && k == 1
            ? record_episode(scenario, world, table ? &*table : nullptr, rng, cap,
                             builtin ? e.policy : std::string("qtable"), e.record, frame_size)
        : table ? learner::greedy_episode_grid(world, *table, cap)
                : learner::random_episode_grid(world, rng, cap);
    s.episode = k;
    eps.push_back(s);
    progress.update(k, "steps " + std::to_string(s.steps));
  }
  progress.finish();

  std::vector<double> done_steps;
  double coverage = 0.0;
  for (const auto& s : eps) {
    if (s.completed) done_steps.push_back(static_cast<double>(s.steps));
    coverage += static_cast<double>(s.covered) / s.target;
  }
  coverage /= episodes;
  ordered_json j;
  j["policy"] = builtin ? e.policy : std::string("qtable");
  j["policy_file"] = builtin ? ordered_json(nullptr) : ordered_json(e.policy);
  j["scenario"] = scenario.name;
  j["world"] = o.world;
  j["robots"] = world.robots();
  j["delta"] = world.delta();
  j["episodes"] = episodes;
  j["seed"] = o.seed;
  j["max_steps"] = cap;
  j["free_cells"] = world.target_cells();
  const double parity = static_cast<double>(world.bounds().parity);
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
    j["ratio_parity"] = parity > 0 ? mean / parity : 0.0;
  }
  j["completed_fraction"] = static_cast<double>(done_steps.size()) / episodes;
  j["coverage_mean"] = coverage;
  j["bound_counting"] = world.bounds().counting;
  j["bound_parity"] = world.bounds().parity;
  j["version"] = kVersion;

  if (!o.out.empty()) {
    core::write_file_atomic(o.out + "/episodes.csv", episodes_csv(eps));
    write_json(o.out + "/summary.json", j);
  }
  std::printf("%s on %s  N=%d delta=%d: %zu/%d episodes completed",
              j["policy"].get<std::string>().c_str(), scenario.name.c_str(), world.robots(),
              world.delta(), done_steps.size(), episodes);
  if (!done_steps.empty()) {
    std::printf(", steps mean %.1f (min %.0f, max %.0f), %.2fx the parity bound %lld",
                j["steps_mean"].get<double>(), j["steps_min"].get<std::int64_t>() * 1.0,
                j["steps_max"].get<std::int64_t>() * 1.0, j["ratio_parity"].get<double>(),
                static_cast<long long>(world.bounds().parity));
  }
  std::printf(", mean coverage %.1f%%\n", 100.0 * coverage);
  if (!o.out.empty()) std::printf("results in %s/\n", o.out.c_str());
  if (!e.record.video.empty())
    std::printf("video of episode 1 (%lld frames, %dx%d) in %s\n",
                static_cast<long long>(eps.front().steps + 1), frame_size.width, frame_size.height,
                e.record.video.c_str());
  if (!e.record.frames.empty())
    std::printf("frames of episode 1 (%lld PNGs) in %s/\n",
                static_cast<long long>(eps.front().steps + 1), e.record.frames.c_str());
  return 0;
}

int cmd_render(const RunOptions& o, const std::string& out,
               const std::optional<std::string>& size) {
  require_grid_world(o);
  if (size) parse_size(*size, "--size", false);
  check_writable_file(out, "--out");
  const core::Scenario s = load_with_flags(o);
  const env::GridWorld world(s);
  return cmd_render(s, world, out, size);
}

int cmd_validate(const RunOptions& o) {
  require_grid_world(o);
  const core::Scenario s = load_with_flags(o);
  const env::GridWorld world(s);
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
  std::printf("ok\n");
  return 0;
}

int cmd_replay(const RunOptions& o, const std::string& actions_csv, const std::string& trace_out) {
  require_grid_world(o);
  const core::Scenario s = load_with_flags(o);
  const env::GridWorld world(s);
  const ActionScript script = parse_action_csv(core::read_file(actions_csv, "actions"), actions_csv,
                                               world.robots(), world.actions());
  core::write_file_atomic(trace_out, replay_trace(world, script));
  std::printf("replayed %zu steps of %d robots; trace in %s\n", script.size(), world.robots(),
              trace_out.c_str());
  return 0;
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
  bench_render(scenario, quick);
  return 0;
}

}  // namespace fieldcov::app
