#include "app/paper.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "app/format.h"
#include "app/paper_trial.h"
#include "app/progress.h"
#include "app/recording.h"
#include "app/resume.h"
#include "app/train_figures.h"
#include "baselines/baseline.h"
#include "core/io.h"
#include "core/run_dir.h"
#include "env/grid_world.h"
#include "env/physics_world.h"
#include "env/world.h"
#include "learner/runner.h"
#include "render/color.h"
#include "render/renderer.h"
#include "render/svg.h"

namespace fieldcov::app {

namespace {

// The authors' own result files (docs/rules.md). They published no δ = 1 run (they
// stopped it after 300 episodes).
constexpr PaperRow kPaperRows[] = {
    {1, 2, 3180, 124, 133.1}, {2, 2, 1644, 55, 72.6}, {3, 2, 1172, 37, 46.2},
    {4, 2, 1364, 33, 79.6},   {5, 2, 1570, 30, 55.6}, {3, 3, 5134, 42, 95.2},
};

// One configuration of the paper's tables.
struct RunSpec {
  int robots, delta;
};
constexpr RunSpec kRuns[] = {{1, 2}, {2, 2}, {3, 2}, {4, 2}, {5, 2}, {3, 1}, {3, 3}};
constexpr int kRunCount = static_cast<int>(std::size(kRuns));
// Rows of Table I (delta 2, N = 1..5) and Table II (N = 3, delta = 1, 2, 3) in kRuns.
constexpr int kTable1[] = {0, 1, 2, 3, 4};
constexpr int kTable2[] = {5, 2, 6};

using TrialResult = PaperTrial;

struct Baselines {
  double random_mean = 0.0;  // over the seeds, completed episodes
  int random_done = 0;
  std::optional<std::int64_t> frontier, planner;  // steps, when completed
  discretizer::LowerBounds bounds;
};

struct Stat {
  double mean = 0.0, sd = 0.0;
  int n = 0;
};
Stat stat(const std::vector<double>& v) {
  Stat s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(s.sd / static_cast<double>(v.size()));
  return s;
}
std::string pm(const Stat& s, int digits) {
  if (s.n == 0) return "–";
  return fmt_fixed(s.mean, digits) + " ± " + fmt_fixed(s.sd, digits);
}

core::Scenario run_scenario(const core::Scenario& base, const RunSpec& r) {
  core::Scenario s = base;
  s.robots.count = r.robots;
  s.sensing.radius = r.delta;
  return s;
}

// One trial; nullopt when a stop signal (SIGINT, SIGTERM) ended it between two episodes.
template <env::CoverageWorld World>
std::optional<TrialResult> run_trial(const core::Scenario& base, const RunSpec& spec, int seed) {
  const core::Scenario s = run_scenario(base, spec);
  const World world(s);
  // The paper's learner, on the scenario's learner.state (the paper's window by default).
  learner::TrainOptions options = learner::make_train_options(
      s.learner, learner::LearnerName::Paper, {}, static_cast<std::uint64_t>(seed),
      learner::default_eval_cap(world, s.learner));
  options.control.at_boundary = [](const learner::TrainPoint&) {
    return StopSignals::received() != 0;
  };
  learner::AnyQTable table = learner::make_qtable(world.delta(), world.actions());
  const learner::TrainResult r = learner::train_on(world, options, table);
  if (r.interrupted) return std::nullopt;
  TrialResult t;
  for (const auto& e : r.episodes) t.steps.push_back(e.steps);
  const learner::TableOneFigures f = learner::table_one_figures(r.episodes);
  t.smax = f.steps_max;
  t.smin = f.steps_min;
  t.avg_after = f.steps_avg_after_500;
  t.greedy_done = r.greedy.completed;
  t.greedy_steps = r.greedy.steps;
  t.greedy_coverage = static_cast<double>(r.greedy.covered) / r.greedy.target;
  t.q_states = learner::table_states(table);
  t.seconds = r.train_seconds;
  if (seed == 1) t.table.emplace(std::move(table));
  return t;
}

template <env::CoverageWorld World>
Baselines run_baselines(const core::Scenario& base, const RunSpec& spec, int seeds) {
  const core::Scenario s = run_scenario(base, spec);
  const World world(s);
  const std::int64_t cap = learner::default_eval_cap(world, s.learner);
  Baselines b;
  b.bounds = world.bounds();
  double sum = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    core::Rng rng(static_cast<std::uint64_t>(seed), "evaluation");
    const learner::EpisodeStats e = learner::random_on(world, rng, cap);
    if (e.completed) {
      sum += static_cast<double>(e.steps);
      ++b.random_done;
    }
  }
  b.random_mean = b.random_done > 0 ? sum / b.random_done : 0.0;
  const learner::EpisodeStats f =
      baselines::baseline_episode(world, baselines::BaselineKind::Frontier, cap);
  if (f.completed) b.frontier = f.steps;
  const learner::EpisodeStats p =
      baselines::baseline_episode(world, baselines::BaselineKind::Planner, cap);
  if (p.completed) b.planner = p.steps;
  return b;
}

// Learning curves of some runs: per run, the moving average (20 episodes) of the steps, mean
// over seeds, with the min-max band over seeds.
render::Figure curves(const std::string& title, const std::vector<int>& runs,
                      const std::vector<std::vector<TrialResult>>& results,
                      const std::vector<std::string>& labels) {
  render::Figure f;
  f.title = title;
  f.x_label = "Episode";
  f.y_label = "Joint steps to full coverage (20-episode moving average)";
  f.log_y = true;
  constexpr std::size_t kWindow = 20;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const std::vector<TrialResult>& seeds = results[static_cast<std::size_t>(runs[k])];
    render::Series s;
    s.label = labels[k];
    s.color = render::robot_color(static_cast<int>(k) + 1);
    s.width = 2.0;
    const std::size_t n = seeds.front().steps.size();
    std::vector<double> sums(seeds.size(), 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      double mean = 0.0, lo = INFINITY, hi = 0.0;
      for (std::size_t j = 0; j < seeds.size(); ++j) {
        sums[j] += static_cast<double>(seeds[j].steps[i]);
        if (i >= kWindow) sums[j] -= static_cast<double>(seeds[j].steps[i - kWindow]);
        const double avg = sums[j] / static_cast<double>(std::min(i + 1, kWindow));
        mean += avg;
        lo = std::min(lo, avg);
        hi = std::max(hi, avg);
      }
      if (i + 1 < kWindow) continue;
      s.x.push_back(static_cast<double>(i + 1));
      s.y.push_back(mean / static_cast<double>(seeds.size()));
      s.band_lo.push_back(lo);
      s.band_hi.push_back(hi);
    }
    f.series.push_back(std::move(s));
  }
  return f;
}

// Where the trials of one paper run are kept between sessions (app/paper_trial.h).
struct TrialFiles {
  core::RunDir& dir;
  std::string scenario_digest;
  std::string world;
  int episodes = 0;

  std::string description(const RunSpec& r, int seed) const {
    return paper_trial_description(scenario_digest, world, r.robots, r.delta, seed, episodes);
  }
  // The finished trial of an earlier session, or nullopt (a warning when a file is unusable).
  std::optional<TrialResult> read(const RunSpec& r, int seed) const {
    std::string why;
    std::optional<TrialResult> t =
        read_paper_trial(dir.path(paper_trial_name(r.robots, r.delta, seed)),
                         dir.path(paper_trial_table_name(r.robots, r.delta, seed)),
                         description(r, seed), &why);
    if (!why.empty()) {
      std::fprintf(stderr, "fieldcov: warning: %s: %s; the trial is computed again\n",
                   dir.path(paper_trial_name(r.robots, r.delta, seed)).c_str(), why.c_str());
    }
    return t;
  }
  void write(const RunSpec& r, int seed, const TrialResult& t) const {
    std::string table;
    const std::string json = paper_trial_json(description(r, seed), t, &table);
    if (t.table) dir.write(paper_trial_table_name(r.robots, r.delta, seed), table);
    dir.write(paper_trial_name(r.robots, r.delta, seed), json);  // last: it names the table
  }
  // The run completed: its results are written, the trial files go.
  void remove_all(int seeds) const {
    std::error_code ec;
    for (const RunSpec& r : kRuns) {
      for (int seed = 1; seed <= seeds; ++seed) {
        std::filesystem::remove(dir.path(paper_trial_name(r.robots, r.delta, seed)), ec);
        std::filesystem::remove(dir.path(paper_trial_table_name(r.robots, r.delta, seed)), ec);
      }
    }
  }
};

// Every run's trials (one per seed) and baselines, and the wall time they took.
struct PaperResults {
  std::vector<std::vector<TrialResult>> trials;  // per run, per seed
  std::vector<Baselines> baselines;              // per run
  double seconds = 0.0;
  int reused = 0;       // trials taken from an earlier session's files
  int stop_signal = 0;  // SIGINT / SIGTERM stopped the run (trials missing), else 0
};

// Runs every (run, seed) trial, then one baseline item per run, on `o.jobs` threads; each item
// writes only its own slot, so the results do not depend on the number of threads. A trial
// found finished in `files` is taken from there; every trial computed is written there as soon
// as it ends. After a stop signal no new item starts, and the trials in flight stop at their
// next episode boundary and are dropped (at most --jobs trials are lost).
template <env::CoverageWorld World>
PaperResults run_all(const PaperOptions& o, const core::Scenario& base, const TrialFiles& files) {
  const int seeds = o.seeds;
  const int total = kRunCount * seeds;
  PaperResults out;
  out.trials.assign(kRunCount, std::vector<TrialResult>(seeds));
  out.baselines.resize(kRunCount);
  std::vector<char> have(static_cast<std::size_t>(total), 0);
  if (o.resume) {
    for (int i = 0; i < total; ++i) {
      std::optional<TrialResult> t = files.read(kRuns[i / seeds], i % seeds + 1);
      if (!t) continue;
      out.trials[i / seeds][i % seeds] = std::move(*t);
      have[static_cast<std::size_t>(i)] = 1;
      ++out.reused;
    }
    if (!o.quiet && out.reused > 0) {
      std::fprintf(stderr, "fieldcov: resuming %s: %d of %d training runs are done\n",
                   files.dir.dir().c_str(), out.reused, total);
    }
  }
  Progress progress(total + kRunCount, !o.quiet && Progress::stderr_is_terminal(), "paper");
  std::mutex lock;
  std::atomic<int> next{0};
  std::atomic<int> done{out.reused};
  const auto t0 = std::chrono::steady_clock::now();
  auto worker = [&] {
    // Joint steps inside long trials (large fields, the physics world): this thread's episode.
    const learner::StepHook inside = [&](std::int64_t steps) {
      const std::lock_guard<std::mutex> g(lock);
      progress.update_inside(done, steps, "trial");
    };
    const learner::ScopedStepHook hook(progress.enabled() ? &inside : nullptr);
    for (int i = next++; i < total + kRunCount; i = next++) {
      if (i < total && have[static_cast<std::size_t>(i)]) continue;
      if (StopSignals::received() != 0) break;
      if (i < total) {
        std::optional<TrialResult> t = run_trial<World>(base, kRuns[i / seeds], i % seeds + 1);
        if (!t) break;  // stopped by a signal
        files.write(kRuns[i / seeds], i % seeds + 1, *t);
        out.trials[i / seeds][i % seeds] = std::move(*t);
      } else {
        out.baselines[i - total] = run_baselines<World>(base, kRuns[i - total], seeds);
      }
      const std::lock_guard<std::mutex> g(lock);
      const int d = ++done;
      progress.update(d, std::to_string(d) + " of " + std::to_string(total + kRunCount));
    }
  };
  const StopSignals signals;
  std::vector<std::thread> pool;
  for (int j = 1; j < o.jobs; ++j) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  progress.finish();
  out.stop_signal = StopSignals::received();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

// runs.csv: every trial (no timing, so the file is identical run to run).
std::string runs_csv(const PaperResults& r) {
  std::string csv =
      "robots,delta,seed,steps_max,steps_min,steps_avg_after_500,final_greedy_steps,"
      "final_greedy_coverage,q_states\n";
  for (int run = 0; run < kRunCount; ++run) {
    for (std::size_t k = 0; k < r.trials[run].size(); ++k) {
      const TrialResult& t = r.trials[run][k];
      csv += std::to_string(kRuns[run].robots) + "," + std::to_string(kRuns[run].delta) + "," +
             std::to_string(k + 1) + "," + std::to_string(t.smax) + "," + std::to_string(t.smin) +
             "," + fmt_double(t.avg_after) + "," +
             (t.greedy_done ? std::to_string(t.greedy_steps) : std::string()) + "," +
             fmt_double(t.greedy_coverage) + "," + std::to_string(t.q_states) + "\n";
    }
  }
  return csv;
}

// One row of tables.md: run `run`'s figures over its seeds beside the authors' and the baselines.
std::string table_row(const core::Scenario& base, const PaperResults& r, int run) {
  const RunSpec& spec = kRuns[run];
  std::vector<double> mx, mn, av, greedy;
  for (const TrialResult& t : r.trials[run]) {
    mx.push_back(static_cast<double>(t.smax));
    mn.push_back(static_cast<double>(t.smin));
    av.push_back(t.avg_after);
    if (t.greedy_done) greedy.push_back(static_cast<double>(t.greedy_steps));
  }
  const Baselines& b = r.baselines[run];
  const PaperRow* authors = paper_row(base, spec.robots, spec.delta);
  auto paper = [&](double PaperRow::*v, int digits) {
    return authors ? fmt_fixed(authors->*v, digits) : "–";
  };
  const Stat g = stat(greedy);
  return "| " + std::to_string(spec.robots) + " | " + std::to_string(spec.delta) + " | " +
         pm(stat(mx), 0) + " | " + paper(&PaperRow::max, 0) + " | " + pm(stat(mn), 1) + " | " +
         paper(&PaperRow::min, 0) + " | " + pm(stat(av), 1) + " | " + paper(&PaperRow::avg, 1) +
         " | " + (g.n > 0 ? fmt_fixed(g.mean, 1) : "–") + " (" + std::to_string(g.n) + "/" +
         std::to_string(r.trials[run].size()) + ") | " + std::to_string(b.bounds.counting) +
         " | " + std::to_string(b.bounds.parity) + " | " +
         (b.random_done > 0 ? fmt_fixed(b.random_mean, 0) : "–") + " | " +
         (b.frontier ? std::to_string(*b.frontier) : "–") + " | " +
         (b.planner ? std::to_string(*b.planner) : "–") + " |\n";
}

std::string world_title(const PaperOptions& o) {
  return o.world == "physics" ? "physics world" : "grid world";
}

// tables.md: Table I and Table II beside the authors' numbers.
std::string tables_md(const PaperOptions& o, const core::Scenario& base, const PaperResults& r) {
  const std::string header =
      "| N | δ | max, ours | max, paper | min, ours | min, paper | avg after ep. 500, ours | "
      "avg after ep. 500, paper | final greedy, ours (completed) | counting bound | parity "
      "bound | random | frontier | planner |\n"
      "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::string md = "# The paper's experiments, " + world_title(o) + "\n\n" + base.name + ", " +
                   std::to_string(base.learner.episodes) +
                   " training episodes per run with the paper's hyperparameters (α " +
                   fmt_double(base.learner.alpha) + ", γ " + fmt_double(base.learner.gamma) +
                   ", ε " + fmt_double(base.learner.epsilon) + " decayed by " +
                   fmt_double(base.learner.decay) + " before each episode), seeds 1–" +
                   std::to_string(o.seeds) +
                   ". Ours: mean ± standard deviation over the seeds. Paper: the authors' "
                   "single unseeded run (their result files). Final greedy: one ε = 0 episode "
                   "after training, mean over the seeds whose episode completed. Baselines: "
                   "random (mean over the seeds), frontier and planner (deterministic), each "
                   "one evaluation episode.\n\n";
  md += "## Table I: robots (δ = 2)\n\n" + header;
  for (int run : kTable1) md += table_row(base, r, run);
  md += "\n## Table II: observation radius (N = 3)\n\n" + header;
  for (int run : kTable2) md += table_row(base, r, run);
  md +=
      "\nThe authors ran δ = 1 only for 300 episodes and stopped it (the last 100 averaged 851 "
      "steps): the paper's divergence. Figures: fig3-robots.png, fig5-delta.png (learning "
      "curves, mean over seeds with the min–max band), fig4-coverage-N*.png and "
      "fig6-coverage-d*.png (final greedy episode of seed 1, cells by the robot that covered "
      "them first).\n";
  return md;
}

// The figures: Fig. 3 and 5 (learning curves, .png and .svg), Fig. 4 and 6 (coverage maps of
// seed 1's final greedy episode). Throws render::RenderError.
template <env::CoverageWorld World>
void write_figures(const PaperOptions& o, const core::Scenario& base, PaperResults& r) {
  render::Renderer renderer;
  const std::string world_name = world_title(o);
  const std::string seeds = std::to_string(o.seeds) + " seeds";
  const std::vector<int> t1(std::begin(kTable1), std::end(kTable1));
  const std::vector<int> t2(std::begin(kTable2), std::end(kTable2));
  const render::Figure fig3 = curves(base.name + ", " + world_name + ": robots (δ = 2), " + seeds,
                                     t1, r.trials, {"N = 1", "N = 2", "N = 3", "N = 4", "N = 5"});
  const render::Figure fig5 =
      curves(base.name + ", " + world_name + ": observation radius (N = 3), " + seeds, t2,
             r.trials, {"δ = 1", "δ = 2", "δ = 3"});
  for (const auto& [name, fig] : {std::pair{"fig3-robots", &fig3}, {"fig5-delta", &fig5}}) {
    core::write_file_atomic(o.out + "/" + name + ".svg",
                            render::figure_svg(*fig, &renderer.font()));
    render::write_png(o.out + "/" + name + ".png", renderer.render(*fig));
  }
  auto coverage = [&](int run, const std::string& file) {
    const core::Scenario s = run_scenario(base, kRuns[run]);
    const World world(s);
    TrialResult& t = r.trials[run][0];
    const std::string how =
        t.greedy_done ? "covered in " + std::to_string(t.greedy_steps) + " joint steps"
                      : "did not complete (" + fmt_fixed(100.0 * t.greedy_coverage, 1) + " %)";
    const render::Scene scene = greedy_coverage_scene(
        world, s.field.cell_size, *t.table, learner::default_eval_cap(world, s.learner),
        {s.name + " · N = " + std::to_string(kRuns[run].robots) +
             ", δ = " + std::to_string(kRuns[run].delta) + " · seed 1 · " + world_name,
         "final greedy episode " + how});
    render::write_png(o.out + "/" + file, renderer.render(scene, 640, 720));
  };
  for (int run : kTable1) {
    coverage(run, "fig4-coverage-N" + std::to_string(kRuns[run].robots) + ".png");
  }
  for (int run : kTable2) {
    coverage(run, "fig6-coverage-d" + std::to_string(kRuns[run].delta) + ".png");
  }
}

// fieldcov paper in one world: run, write runs.csv and tables.md, print, draw the figures.
template <env::CoverageWorld World>
int paper_in(const PaperOptions& o, const core::Scenario& base, core::RunDir& run) {
  const TrialFiles files{run,
                         core::digest_hex(core::read_file_bounded(o.scenario, std::uint64_t{64} << 20,
                                                                  "scenario")),
                         o.world, base.learner.episodes};
  PaperResults results = run_all<World>(o, base, files);
  if (results.stop_signal != 0) {
    run.finish(core::RunStatus::Interrupted);
    int finished = 0;
    for (const auto& seeds : results.trials)
      for (const TrialResult& t : seeds) finished += t.steps.empty() ? 0 : 1;
    std::fprintf(stderr,
                 "fieldcov: paper stopped by %s with %d of %d training runs done (kept in %s/); "
                 "continue with the same command and --resume %s\n",
                 results.stop_signal == SIGTERM ? "SIGTERM" : "SIGINT", finished,
                 kRunCount * o.seeds, o.out.c_str(), o.out.c_str());
    return stopped_exit_status(results.stop_signal);
  }
  core::write_file_atomic(o.out + "/runs.csv", runs_csv(results));
  const std::string md = tables_md(o, base, results);
  core::write_file_atomic(o.out + "/tables.md", md);
  std::printf("%s", md.c_str());
  try {
    write_figures<World>(o, base, results);
  } catch (const render::RenderError& e) {
    std::fprintf(stderr, "fieldcov: figures not drawn (tables.md and runs.csv are written): %s\n",
                 e.what());
    return 1;
  }
  files.remove_all(o.seeds);
  std::printf("\n%d training runs and %d baseline sets in %.1f s on %d thread%s; results in %s/\n",
              kRunCount * o.seeds, kRunCount, results.seconds, o.jobs, o.jobs == 1 ? "" : "s",
              o.out.c_str());
  if (results.reused > 0) std::printf("%d training runs were taken from the interrupted run\n", results.reused);
  return 0;
}

}  // namespace

const PaperRow* paper_row(const core::Scenario& s, int robots, int delta) {
  if (s.name != "paper-12x12") return nullptr;
  for (const PaperRow& r : kPaperRows) {
    if (r.robots == robots && r.delta == delta) return &r;
  }
  return nullptr;
}

int cmd_paper(const PaperOptions& o) {
  if (o.seeds < 1 || o.seeds > 1000)
    throw core::InputError({"--seeds", 0, 0}, "seeds", "1..1000", std::to_string(o.seeds));
  if (o.jobs < 1 || o.jobs > 256)
    throw core::InputError({"--jobs", 0, 0}, "jobs", "1..256 threads", std::to_string(o.jobs));
  if (o.world != "grid" && o.world != "physics")
    throw core::InputError({"--world", 0, 0}, "world", "grid or physics", "'" + o.world + "'");
  check_writable_dir(o.out, "--out");
  const core::Scenario base = core::load_scenario(o.scenario);
  core::RunDir run(o.out, core::process_command_line("paper"),
                   {.overwrite = o.overwrite, .resume = o.resume});
  const int status = o.world == "physics" ? paper_in<env::PhysicsCoverageWorld>(o, base, run)
                                          : paper_in<env::GridWorld>(o, base, run);
  if (status >= 128) return status;  // stopped: run.json says interrupted
  run.finish(core::RunStatus::Complete);
  return status;
}

}  // namespace fieldcov::app
