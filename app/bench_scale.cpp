#include "app/bench_scale.h"

#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "app/bench_scenes.h"
#include "baselines/baseline.h"
#include "core/io.h"
#include "core/rng.h"
#include "learner/runner.h"
#include "render/figure.h"
#include "render/font.h"
#include "render/image.h"
#include "render/raster_canvas.h"
#include "render/svg.h"

namespace fieldcov::app::scale {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// What a child process reports, in fixed-size records over a pipe (each write is atomic, below
// PIPE_BUF): the last record received says how far it got if it has to be stopped.
struct Snapshot {
  enum Stage : int { Started = 0, SetUp = 1, Planned = 2, Finished = 3 };
  int stage = Started;
  int target_cells = 0;
  std::int64_t joint_steps = 0;
  double seconds_per_joint_step = -1.0;  // < 0: not measured
  double seconds_per_episode = -1.0;
  int episodes = 0;
  double plan_seconds = -1.0;
  char note[200] = {};

  void set_note(const std::string& text) { std::snprintf(note, sizeof note, "%s", text.c_str()); }
};
static_assert(sizeof(Snapshot) < PIPE_BUF);

// Thrown from a training run's episode callback when the point's budget is spent.
struct BudgetSpent {};

// Joint steps timed one by one at most, per point (a bounded sample for the median).
constexpr std::size_t kMaxTimedSteps = 1 << 17;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Uniformly random joint steps (the physics world's floor), as a policy.
struct RandomPolicy {
  core::Rng rng;
  template <class World>
  void reset(const World&, const typename World::State&) {}
  template <class World>
  void act(const World& world, const typename World::State&, std::span<env::Action> out) {
    for (env::Action& a : out)
      a = static_cast<env::Action>(rng.below(static_cast<std::uint64_t>(world.actions())));
  }
};

// A policy's joint steps (policy.act + world.step) timed one by one, episode after episode,
// until the budget or kMaxTimedSteps; the planner's first reset (its plan) is timed apart and
// left out of the episode's time.
template <class World, class Policy, class Report>
void measure_policy(const World& world, const core::LearnerSpec& spec, Policy& policy, bool plans,
                    const Options& options, Snapshot& snap, Report&& report) {
  const int n = world.robots();
  std::vector<env::Action> act(static_cast<std::size_t>(n));
  std::vector<double> reward(static_cast<std::size_t>(n));
  const std::int64_t cap = learner::default_eval_cap(world, spec);
  typename World::State state;
  std::vector<double> step_s;
  step_s.reserve(kMaxTimedSteps);
  double finished_s = 0.0;
  bool first = true;
  Clock::time_point t0;
  auto spent = [&] {
    return step_s.size() >= kMaxTimedSteps || seconds_since(t0) >= options.budget_s;
  };
  while (true) {
    auto r0 = Clock::now();
    world.reset(state);
    double episode_s = seconds_since(r0);
    if (first && plans) {
      // The plan is made by the first reset on a field; it is reported on its own.
      const auto p0 = Clock::now();
      policy.reset(world, state);
      snap.plan_seconds = seconds_since(p0);
      snap.stage = Snapshot::Planned;
      report(snap);
    } else {
      r0 = Clock::now();
      policy.reset(world, state);
      episode_s += seconds_since(r0);
    }
    if (first) t0 = Clock::now();
    first = false;
    bool done = world.is_done(state);
    while (!done && state.steps < cap && !spent()) {
      const auto s0 = Clock::now();
      policy.act(world, state, act);
      done = world.step(state, act, reward);
      step_s.push_back(seconds_since(s0));
      episode_s += step_s.back();
    }
    if (done) {
      finished_s += episode_s;
      ++snap.episodes;
    }
    if (spent()) break;
  }
  snap.joint_steps = static_cast<std::int64_t>(step_s.size());
  if (!step_s.empty()) snap.seconds_per_joint_step = median(step_s);
  if (snap.episodes > 0) snap.seconds_per_episode = finished_s / snap.episodes;
}

// A learner training on the grid world: a short pilot (2 joint steps) estimates the cost of a
// step, episodes are then capped at the joint steps the budget buys, and training stops after
// the first episode that ends beyond the budget.
template <class Report>
void measure_learner(const env::GridWorld& world, const core::LearnerSpec& scene_spec,
                     learner::LearnerName name, const Options& options, Snapshot& snap,
                     Report&& report) {
  // Episodes and the step cap are this benchmark's, not the named configuration's.
  const std::vector<std::string> explicit_keys{"learner.episodes", "learner.max_steps"};
  core::LearnerSpec spec = scene_spec;
  const int episodes = name == learner::LearnerName::Tuned
                           ? learner::tuned_options().episodes.value_or(spec.episodes)
                           : spec.episodes;
  spec.episodes = 1;
  spec.max_steps = 2;
  {
    learner::AnyQTable pilot_table = learner::make_qtable(world.delta(), world.actions());
    const learner::TrainResult pilot = learner::train_on(
        world, learner::make_train_options(spec, name, explicit_keys, options.seed, 1),
        pilot_table);
    const double per_step =
        pilot.train_seconds / std::max<std::int64_t>(1, pilot.episodes[0].steps);
    spec.max_steps =
        static_cast<std::int64_t>(std::clamp(options.budget_s / std::max(per_step, 1e-9), 1.0,
                                             static_cast<double>(scene_spec.max_steps)));
  }
  spec.episodes = episodes;
  snap.stage = Snapshot::SetUp;
  report(snap);

  learner::AnyQTable table = learner::make_qtable(world.delta(), world.actions());
  std::int64_t steps = 0;
  double finished_s = 0.0;
  const auto t0 = Clock::now();
  auto last = t0;
  try {
    learner::train_on(world,
                      learner::make_train_options(spec, name, explicit_keys, options.seed, 1),
                      table, [&](const learner::EpisodeStats& e) {
                        const auto now = Clock::now();
                        steps += e.steps;
                        if (e.completed) {
                          finished_s += std::chrono::duration<double>(now - last).count();
                          ++snap.episodes;
                        }
                        last = now;
                        if (std::chrono::duration<double>(now - t0).count() >= options.budget_s)
                          throw BudgetSpent{};
                      });
  } catch (const BudgetSpent&) {
  }
  snap.joint_steps = steps;
  if (steps > 0)
    snap.seconds_per_joint_step = std::chrono::duration<double>(last - t0).count() / steps;
  if (snap.episodes > 0) snap.seconds_per_episode = finished_s / snap.episodes;
}

// Runs in the child: builds the point's world and measures it.
template <class Report>
void measure_here(const Point& point, const Options& options, Snapshot& snap, Report&& report) {
  const core::Scenario s = bench::scale_scene(point.side, point.robots, options.seed);
  auto baseline = [&](const auto& world, baselines::BaselineKind kind) {
    snap.target_cells = world.target_cells();
    snap.stage = Snapshot::SetUp;
    report(snap);
    baselines::Baseline policy(kind);
    measure_policy(world, s.learner, policy, kind == baselines::BaselineKind::Planner, options,
                   snap, report);
  };
  switch (point.algorithm) {
    case Algorithm::PaperLearner:
    case Algorithm::TunedLearner:
    case Algorithm::TunedIncremental: {
      const env::GridWorld world(s);
      snap.target_cells = world.target_cells();
      core::LearnerSpec spec = s.learner;
      if (point.algorithm == Algorithm::TunedIncremental) {
        spec.state = core::LearnerState::ObservationClaimedIncremental;
      }
      measure_learner(world, spec,
                      point.algorithm == Algorithm::PaperLearner ? learner::LearnerName::Paper
                                                                 : learner::LearnerName::Tuned,
                      options, snap, report);
      break;
    }
    case Algorithm::Frontier:
      baseline(env::GridWorld(s), baselines::BaselineKind::Frontier);
      break;
    case Algorithm::Planner:
      baseline(env::GridWorld(s), baselines::BaselineKind::Planner);
      break;
    case Algorithm::PhysicsRandom: {
      const env::PhysicsCoverageWorld world(s);
      snap.target_cells = world.target_cells();
      snap.stage = Snapshot::SetUp;
      report(snap);
      RandomPolicy policy{core::Rng(options.seed, "bench")};
      measure_policy(world, s.learner, policy, false, options, snap, report);
      break;
    }
    case Algorithm::PhysicsFrontier:
      baseline(env::PhysicsCoverageWorld(s), baselines::BaselineKind::Frontier);
      break;
  }
  if (snap.joint_steps == 0 && snap.note[0] == 0) snap.set_note("no joint step measured");
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

template <class T>
std::string opt(const std::optional<T>& v, const char* format = "%.6g") {
  if (!v) return "";
  return fmt(format, static_cast<double>(*v));
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

// The rows of one algorithm's series: cells (robots fixed) or robots (side fixed).
struct SeriesData {
  std::vector<double> x, y;
};
SeriesData series_of(const std::vector<Row>& rows, Algorithm a, bool against_cells,
                     const Options& options, bool plan) {
  SeriesData d;
  const std::vector<int>& values = against_cells ? options.sides : options.robots;
  for (int v : values) {
    const int side = against_cells ? v : options.robots_side;
    const int robots = against_cells ? options.side_robots : v;
    for (const Row& r : rows) {
      if (r.algorithm != a || r.side != side || r.robots != robots) continue;
      const std::optional<double>& y = plan ? r.plan_seconds : r.seconds_per_joint_step;
      if (!y || *y <= 0.0) continue;
      d.x.push_back(against_cells ? static_cast<double>(r.cells()) : robots);
      d.y.push_back(*y);
      break;
    }
  }
  return d;
}

constexpr std::array<render::Rgba, 6> kColors{{{31, 119, 180, 255},
                                               {255, 127, 14, 255},
                                               {44, 160, 44, 255},
                                               {214, 39, 40, 255},
                                               {148, 103, 189, 255},
                                               {140, 86, 75, 255}}};

// The log-log figure of the cost per joint step against cells or robots (x as log10: the
// figure code has a logarithmic y axis only), with a slope-1 line for reference.
render::Figure growth_figure(const std::vector<Row>& rows, const Options& options,
                             bool against_cells) {
  render::Figure f;
  f.title =
      against_cells
          ? "cost per joint step against field size, N = " + std::to_string(options.side_robots) +
                " (log-log)"
          : "cost per joint step against robots, " + std::to_string(options.robots_side) + " x " +
                std::to_string(options.robots_side) + " cells (log-log)";
  f.x_label = against_cells ? "log10 cells (side x side)" : "log10 robots";
  f.y_label = "seconds per joint step";
  f.log_y = true;
  double ref_x = 0.0, ref_y = 0.0, max_x = 0.0;
  bool have_ref = false;
  for (Algorithm a : options.algorithms) {
    const SeriesData d = series_of(rows, a, against_cells, options, false);
    if (d.x.empty()) continue;
    render::Series s;
    s.label = std::string(algorithm_name(a));
    s.color = kColors[static_cast<std::size_t>(a) % kColors.size()];
    s.width = 2.0;
    for (std::size_t i = 0; i < d.x.size(); ++i) {
      s.x.push_back(std::log10(d.x[i]));
      s.y.push_back(d.y[i]);
    }
    if (!have_ref || s.y.front() < ref_y) {
      ref_x = s.x.front();
      ref_y = s.y.front();
      have_ref = true;
    }
    max_x = std::max(max_x, s.x.back());
    f.series.push_back(std::move(s));
  }
  if (have_ref && max_x > ref_x) {
    render::Series ref;
    ref.label = against_cells ? "slope 1 (linear in cells)" : "slope 1 (linear in robots)";
    ref.color = {127, 127, 127, 255};
    ref.dash = 6.0;
    ref.x = {ref_x, max_x};
    ref.y = {ref_y, ref_y * std::pow(10.0, max_x - ref_x)};
    f.series.push_back(std::move(ref));
  }
  return f;
}

void write_figure(const render::Figure& f, const std::filesystem::path& stem, render::Font& font) {
  core::write_file_atomic(stem.string() + ".svg", render::figure_svg(f, &font));
  render::write_png(stem.string() + ".png", render::raster_figure(f, font),
                    render::PngCompression::Fast);
}

void print_header() {
  std::printf(
      "| algorithm | world | side | cells | robots | joint steps | us/joint step | M robot-moves/s "
      "| s/episode | plan s | peak RSS MB | note |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
}

void print_row(const Row& r) {
  std::printf("| %s | %s | %d | %lld | %d | %lld | %s | %s | %s | %s | %s | %s |\n",
              std::string(algorithm_name(r.algorithm)).c_str(),
              std::string(world_name(r.algorithm)).c_str(), r.side,
              static_cast<long long>(r.cells()), r.robots, static_cast<long long>(r.joint_steps),
              r.seconds_per_joint_step ? fmt("%.1f", *r.seconds_per_joint_step * 1e6).c_str() : "",
              r.robot_moves_per_s ? fmt("%.3g", *r.robot_moves_per_s / 1e6).c_str() : "",
              opt(r.seconds_per_episode, "%.3g").c_str(), opt(r.plan_seconds, "%.3g").c_str(),
              r.peak_rss_bytes ? fmt("%.0f", *r.peak_rss_bytes / 1048576.0).c_str() : "",
              r.note.c_str());
  std::fflush(stdout);
}

}  // namespace

std::string_view algorithm_name(Algorithm a) {
  switch (a) {
    case Algorithm::PaperLearner:
      return "paper";
    case Algorithm::TunedLearner:
      return "tuned";
    case Algorithm::TunedIncremental:
      return "tuned-incremental";
    case Algorithm::Frontier:
      return "frontier";
    case Algorithm::Planner:
      return "planner";
    case Algorithm::PhysicsRandom:
      return "physics-random";
    case Algorithm::PhysicsFrontier:
      return "physics-frontier";
  }
  return "?";
}

std::string_view world_name(Algorithm a) {
  return a == Algorithm::PhysicsRandom || a == Algorithm::PhysicsFrontier ? "physics" : "grid";
}

Options default_options(bool quick) {
  Options o;
  // The targets of issue 13: the tuned learner on 256 x 256 with N = 32, the frontier's and
  // the planner's 256 x 256 with N = 32, the physics world with 128 robots, and the tuned
  // learner's peak memory on 256 x 256 with N = 64.
  o.extra = {{Algorithm::TunedLearner, 256, 32},     {Algorithm::TunedLearner, 256, 64},
             {Algorithm::TunedIncremental, 256, 32}, {Algorithm::TunedIncremental, 256, 64},
             {Algorithm::Frontier, 256, 32},         {Algorithm::Planner, 256, 32},
             {Algorithm::PhysicsRandom, 128, 128}};
  if (quick) {
    o.budget_s = 0.15;
    o.setup_limit_s = 10.0;
    o.plan_limit_s = 3.0;
  }
  return o;
}

PowerFit fit_power_law(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size() || x.size() < 2)
    throw std::invalid_argument("fit_power_law: needs two or more (x, y) pairs");
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0.0) || !(y[i] > 0.0))
      throw std::invalid_argument("fit_power_law: x and y must be positive");
    sx += std::log(x[i]);
    sy += std::log(y[i]);
  }
  const double mx = sx / n, my = sy / n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = std::log(x[i]) - mx, dy = std::log(y[i]) - my;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  if (sxx == 0.0) throw std::invalid_argument("fit_power_law: needs two distinct x");
  PowerFit f;
  f.exponent = sxy / sxx;
  f.intercept = my - f.exponent * mx;
  const double ss_res = syy - f.exponent * sxy;
  f.r_squared = syy == 0.0 ? 1.0 : std::max(0.0, 1.0 - ss_res / syy);
  return f;
}

std::vector<Exponent> growth_exponents(const std::vector<Row>& rows, const Options& options) {
  std::vector<Exponent> out;
  for (Algorithm a : options.algorithms) {
    for (bool plan : {false, true}) {
      if (plan && a != Algorithm::Planner) continue;
      for (bool cells : {true, false}) {
        const SeriesData d = series_of(rows, a, cells, options, plan);
        if (d.x.size() < 2) continue;
        Exponent e{a,
                   plan ? "plan_seconds" : "seconds_per_joint_step",
                   cells ? "cells" : "robots",
                   cells ? options.side_robots : options.robots_side,
                   static_cast<int>(d.x.size()),
                   fit_power_law(d.x, d.y)};
        out.push_back(e);
      }
    }
  }
  return out;
}

std::vector<Point> points_of(const Options& options) {
  std::vector<Point> points;
  auto add = [&](Point p) {
    for (const Point& q : points) {
      if (q.algorithm == p.algorithm && q.side == p.side && q.robots == p.robots) return;
    }
    points.push_back(p);
  };
  for (Algorithm a : options.algorithms) {
    for (int side : options.sides) add({a, side, options.side_robots});
    for (int robots : options.robots) add({a, options.robots_side, robots});
    for (const Point& p : options.extra) {
      if (p.algorithm == a) add(p);
    }
  }
  return points;
}

Row measure(const Point& point, const Options& options) {
  Row row = Row::of(point);
  if (const std::string misfit = bench::scale_misfit(point.side, point.robots); !misfit.empty()) {
    row.note = "skipped: " + misfit;
    return row;
  }
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("bench --scale: pipe failed");
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("bench --scale: fork failed");
  if (pid == 0) {
    // The child: measure, report every stage, and leave without running the parent's exit
    // handlers.
    ::close(fds[0]);
    Snapshot snap;
    auto report = [&](const Snapshot& s) {
      [[maybe_unused]] const ssize_t w = ::write(fds[1], &s, sizeof s);
    };
    try {
      measure_here(point, options, snap, report);
    } catch (const std::exception& e) {
      snap.set_note(std::string("error: ") + e.what());
    }
    snap.stage = Snapshot::Finished;
    report(snap);
    ::close(fds[1]);
    ::_exit(0);
  }
  ::close(fds[1]);
  // The parent: read the child's records until it finishes or overruns its stage's limit.
  Snapshot last;
  bool got = false;
  std::array<char, sizeof(Snapshot)> buf{};
  std::size_t have = 0;
  const bool planner = point.algorithm == Algorithm::Planner;
  auto limit_of = [&](int stage) {
    if (stage == Snapshot::Started) return options.setup_limit_s;
    if (stage == Snapshot::SetUp && planner) return options.plan_limit_s;
    // Measuring: the budget, and the one episode or step that may end beyond it.
    return 4.0 * options.budget_s + 10.0;
  };
  auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(limit_of(Snapshot::Started)));
  bool timed_out = false;
  while (true) {
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0.0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::ceil(left * 1000.0)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;  // the deadline is checked above
    const ssize_t n = ::read(fds[0], buf.data() + have, buf.size() - have);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // the child closed its end
    have += static_cast<std::size_t>(n);
    if (have == buf.size()) {
      std::memcpy(&last, buf.data(), sizeof last);
      got = true;
      have = 0;
      deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(limit_of(last.stage)));
      if (last.stage == Snapshot::Finished) break;
    }
  }
  if (timed_out) ::kill(pid, SIGKILL);
  ::close(fds[0]);
  int status = 0;
  rusage usage{};
  while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  if (got) {
    row.target_cells = last.target_cells;
    row.joint_steps = last.joint_steps;
    if (last.seconds_per_joint_step > 0.0) {
      row.seconds_per_joint_step = last.seconds_per_joint_step;
      row.robot_moves_per_s = point.robots / last.seconds_per_joint_step;
    }
    if (last.seconds_per_episode > 0.0) row.seconds_per_episode = last.seconds_per_episode;
    row.episodes = last.episodes;
    if (last.plan_seconds >= 0.0) row.plan_seconds = last.plan_seconds;
    row.note = last.note;
  }
  if (timed_out) {
    const int stage = got ? last.stage : Snapshot::Started;
    const char* what = stage == Snapshot::Started              ? "setup"
                       : (stage == Snapshot::SetUp && planner) ? "plan"
                                                               : "measurement";
    row.note =
        std::string("stopped: ") + what + " over its limit of " + fmt("%g", limit_of(stage)) + " s";
  } else if (!got || last.stage != Snapshot::Finished) {
    row.note = "the measuring process ended early";
  }
  // ru_maxrss is in KiB on Linux; a killed child's is still its peak so far.
  row.peak_rss_bytes = static_cast<std::int64_t>(usage.ru_maxrss) * 1024;
  if (!row.seconds_per_episode && row.seconds_per_joint_step && row.note.empty())
    row.note = "no episode finished within the budget";
  return row;
}

std::string scale_csv(const std::vector<Row>& rows) {
  std::string out =
      "algorithm,world,side,cells,robots,joint_steps,seconds_per_joint_step,robot_moves_per_s,"
      "seconds_per_episode,plan_seconds,peak_rss_bytes,target_cells,episodes,note\n";
  for (const Row& r : rows) {
    out += std::string(algorithm_name(r.algorithm)) + "," + std::string(world_name(r.algorithm)) +
           "," + std::to_string(r.side) + "," + std::to_string(r.cells()) + "," +
           std::to_string(r.robots) + "," + std::to_string(r.joint_steps) + "," +
           opt(r.seconds_per_joint_step) + "," + opt(r.robot_moves_per_s) + "," +
           opt(r.seconds_per_episode) + "," + opt(r.plan_seconds) + "," +
           (r.peak_rss_bytes ? std::to_string(*r.peak_rss_bytes) : "") + "," +
           std::to_string(r.target_cells) + "," + std::to_string(r.episodes) + "," +
           csv_field(r.note) + "\n";
  }
  return out;
}

std::string exponents_csv(const std::vector<Exponent>& exponents) {
  std::string out = "algorithm,world,measure,variable,fixed,points,exponent,r_squared\n";
  for (const Exponent& e : exponents) {
    out += std::string(algorithm_name(e.algorithm)) + "," + std::string(world_name(e.algorithm)) +
           "," + e.measure + "," + e.variable + "," + std::to_string(e.fixed) + "," +
           std::to_string(e.points) + "," + fmt("%.4f", e.fit.exponent) + "," +
           fmt("%.4f", e.fit.r_squared) + "\n";
  }
  return out;
}

std::vector<Row> run(const Options& options) {
  namespace fs = std::filesystem;
  fs::create_directories(options.out);
  rusage self{};
  ::getrusage(RUSAGE_SELF, &self);
  std::printf(
      "growth with field size and robot count: %zu points, budget %.2f s each, one child "
      "process per point (its peak RSS counts the pages it shares with this process, whose peak so "
      "far is %.0f MB)\n",
      points_of(options).size(), options.budget_s, self.ru_maxrss / 1024.0);
  print_header();
  std::vector<Row> rows;
  for (const Point& p : points_of(options)) {
    // A point that ran over its limit is not followed by larger fields with as many robots.
    const Row* over = nullptr;
    for (const Row& r : rows) {
      if (r.algorithm == p.algorithm && r.robots == p.robots && r.side < p.side &&
          r.note.rfind("stopped:", 0) == 0)
        over = &r;
    }
    if (over) {
      Row r = Row::of(p);
      r.note = "skipped: side " + std::to_string(over->side) + " with as many robots was " +
               over->note.substr(std::string("stopped: ").size());
      rows.push_back(r);
    } else {
      rows.push_back(measure(p, options));
    }
    print_row(rows.back());
  }
  const std::vector<Exponent> exponents = growth_exponents(rows, options);
  std::printf("\ngrowth exponents (least-squares slope of log cost against log variable)\n");
  std::printf("| algorithm | measure | against | fixed | points | exponent | r^2 |\n");
  std::printf("|---|---|---|---:|---:|---:|---:|\n");
  for (const Exponent& e : exponents) {
    std::printf("| %s | %s | %s | %s %d | %d | %.2f | %.3f |\n",
                std::string(algorithm_name(e.algorithm)).c_str(), e.measure.c_str(),
                e.variable.c_str(), e.variable == "cells" ? "robots" : "side", e.fixed, e.points,
                e.fit.exponent, e.fit.r_squared);
  }
  const fs::path out(options.out);
  core::write_file_atomic((out / "scale.csv").string(), scale_csv(rows));
  core::write_file_atomic((out / "exponents.csv").string(), exponents_csv(exponents));
  render::Font font;
  write_figure(growth_figure(rows, options, true), out / "scale", font);
  write_figure(growth_figure(rows, options, false), out / "scale-robots", font);
  std::printf("\nwrote %s: scale.csv, exponents.csv, scale.png/.svg, scale-robots.png/.svg\n",
              options.out.c_str());
  return rows;
}

int cmd_bench_scale(bool quick, const std::string& out) {
  Options options = default_options(quick);
  if (!out.empty()) options.out = out;
  run(options);
  return 0;
}

}  // namespace fieldcov::app::scale
