#pragma once
// `fieldcov bench --scale`: how the cost of a joint step (and of an episode) grows with the
// field's size and the number of robots, per algorithm, on the scale scenes of
// app/bench_scenes.h. Every measurement runs in a child process (fork) with a time budget and a
// hard time limit, so a slow algorithm cannot stall the run and each row gets its own peak RSS.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fieldcov::app::scale {

/// What is measured: a learner training, a baseline policy acting, or random moves.
enum class Algorithm : std::uint8_t {
  PaperLearner,  ///< the paper's learner training (grid world)
  TunedLearner,  ///< the tuned learner training (grid world)
  /// the tuned learner with the claims for large fields (learner.state =
  /// "observation+claimed-incremental"), training (grid world)
  TunedIncremental,
  Frontier,         ///< the frontier baseline (grid world)
  Planner,          ///< the planner baseline (grid world): plan, then execution
  PhysicsRandom,    ///< uniformly random joint steps in the physics world
  PhysicsFrontier,  ///< the frontier baseline in the physics world
};
inline constexpr Algorithm kAllAlgorithms[] = {
    Algorithm::PaperLearner,   Algorithm::TunedLearner, Algorithm::TunedIncremental,
    Algorithm::Frontier,       Algorithm::Planner,      Algorithm::PhysicsRandom,
    Algorithm::PhysicsFrontier};

/// "paper", "tuned", "tuned-incremental", "frontier", "planner", "physics-random",
/// "physics-frontier".
std::string_view algorithm_name(Algorithm a);
/// "grid" or "physics".
std::string_view world_name(Algorithm a);

/// One (side, robots) point of one algorithm.
struct Point {
  Algorithm algorithm = Algorithm::PaperLearner;
  int side = 0;
  int robots = 0;
};

/// What `fieldcov bench --scale` measures, and how long it may take.
struct Options {
  std::vector<Algorithm> algorithms{std::begin(kAllAlgorithms), std::end(kAllAlgorithms)};
  std::vector<int> sides{12, 32, 64, 128, 256};  ///< the side series, at `side_robots` robots
  int side_robots = 16;
  std::vector<int> robots{1, 4, 16, 64};  ///< the robot series, on fields of `robots_side`
  int robots_side = 64;
  /// Points measured besides the two series (the targets of issue 13), for their algorithm only.
  std::vector<Point> extra;
  double budget_s = 2.0;            ///< wall time of the measured steps per point
  double setup_limit_s = 30.0;      ///< building the world (and a learner's pilot) at most this
  double plan_limit_s = 60.0;       ///< the planner's plan at most this
  std::uint64_t seed = 1111;        ///< of the scenes (layout and placement) and of the algorithms
  std::string out = "bench-scale";  ///< scale.csv, exponents.csv, scale.png/.svg, ...
};

/// The options of `fieldcov bench --scale` (`quick`: budgets for well under a minute).
Options default_options(bool quick);

/// One measured point: a row of scale.csv. Optional fields are blank in the CSV when unset.
struct Row {
  /// The row of `p`, nothing measured yet.
  static Row of(const Point& p) {
    Row r;
    r.algorithm = p.algorithm;
    r.side = p.side;
    r.robots = p.robots;
    return r;
  }
  Algorithm algorithm = Algorithm::PaperLearner;
  int side = 0;
  int robots = 0;
  int target_cells = 0;          ///< free cells reachable from the starts
  std::int64_t joint_steps = 0;  ///< measured joint steps
  std::optional<double> seconds_per_joint_step;
  std::optional<double> robot_moves_per_s;     ///< robots / seconds_per_joint_step
  std::optional<double> seconds_per_episode;   ///< only from episodes that finished in budget
  int episodes = 0;                            ///< finished episodes seconds_per_episode is over
  std::optional<double> plan_seconds;          ///< the planner's plan
  std::optional<std::int64_t> peak_rss_bytes;  ///< of the child process that measured the point
  std::string note;                            ///< why something is blank, or skipped
  std::int64_t cells() const { return static_cast<std::int64_t>(side) * side; }
};

/// The least-squares line through (log x, log y): y = exp(intercept) * x^exponent.
struct PowerFit {
  double exponent = 0.0;
  double intercept = 0.0;
  double r_squared = 0.0;
};
/// Fits y = c x^k by least squares on the logarithms. Needs at least two points with distinct
/// x, every x and y > 0 (throws std::invalid_argument otherwise).
PowerFit fit_power_law(std::span<const double> x, std::span<const double> y);

/// A growth exponent: the fit of one measure of one algorithm against cells (at the side
/// series' robot count) or against robots (on the robot series' side). A row of exponents.csv.
struct Exponent {
  Algorithm algorithm = Algorithm::PaperLearner;
  std::string measure;   ///< "seconds_per_joint_step" or "plan_seconds"
  std::string variable;  ///< "cells" or "robots"
  int fixed = 0;         ///< the robots (variable cells) or the side (variable robots)
  int points = 0;
  PowerFit fit;
};
/// The exponents of `rows` for the series of `options` (series with fewer than two measured
/// points are left out).
std::vector<Exponent> growth_exponents(const std::vector<Row>& rows, const Options& options);

/// The points of `options` in measuring order: per algorithm, the side series, the robot
/// series (without the point both share), then its extra points.
std::vector<Point> points_of(const Options& options);

/// Measures one point in a child process (see the file comment).
Row measure(const Point& point, const Options& options);

/// scale.csv's text: header and one line per row.
std::string scale_csv(const std::vector<Row>& rows);
/// exponents.csv's text.
std::string exponents_csv(const std::vector<Exponent>& exponents);

/// Measures every point of `options`, prints the table and the exponents, writes scale.csv,
/// exponents.csv, scale.png / scale.svg (cost per joint step against cells) and
/// scale-robots.png / scale-robots.svg (against robots) into options.out. Returns the rows.
std::vector<Row> run(const Options& options);

/// `fieldcov bench --scale [--quick] [--out DIR]`.
int cmd_bench_scale(bool quick, const std::string& out);

}  // namespace fieldcov::app::scale
