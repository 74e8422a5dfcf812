// `fieldcov bench --scale` (app/bench_scale.h): the power-law fit, the growth exponents, the
// scale scenes, and a whole run on a tiny grid: scale.csv's columns and rows, exponents.csv,
// the figures. Times are measured, never asserted (CONTRIBUTING.md).
#include "app/bench_scale.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/bench_scenes.h"
#include "support/cli.h"

namespace fieldcov::testing {
namespace {

namespace scale = app::scale;

TEST(BenchScaleFit, ReturnsTheExponentOfAKnownPowerLaw) {
  const std::vector<double> x{144, 1024, 4096, 16384, 65536};
  std::vector<double> y;
  for (double v : x) y.push_back(3e-7 * std::pow(v, 1.5));
  const scale::PowerFit f = scale::fit_power_law(x, y);
  EXPECT_NEAR(f.exponent, 1.5, 1e-12);
  EXPECT_NEAR(std::exp(f.intercept), 3e-7, 1e-18);
  EXPECT_NEAR(f.r_squared, 1.0, 1e-12);
}

TEST(BenchScaleFit, IsTheLeastSquaresSlopeOfScatteredPoints) {
  // log y = 0, 1, 1, 2 against log x = 0, 1, 2, 3 (natural logs): slope 0.6, r^2 0.9.
  const double e = std::exp(1.0);
  const std::vector<double> x{1, e, e * e, e * e * e};
  const std::vector<double> y{1, e, e, e * e};
  const scale::PowerFit f = scale::fit_power_law(x, y);
  EXPECT_NEAR(f.exponent, 0.6, 1e-12);
  EXPECT_NEAR(f.intercept, 0.1, 1e-12);
  EXPECT_NEAR(f.r_squared, 0.9, 1e-12);
}

TEST(BenchScaleFit, RefusesTooFewOrNonPositivePoints) {
  const std::vector<double> one{2}, two{2, 4}, same{3, 3}, bad{0, 4};
  EXPECT_THROW(scale::fit_power_law(one, one), std::invalid_argument);
  EXPECT_THROW(scale::fit_power_law(same, two), std::invalid_argument);
  EXPECT_THROW(scale::fit_power_law(bad, two), std::invalid_argument);
  EXPECT_THROW(scale::fit_power_law(two, bad), std::invalid_argument);
}

TEST(BenchScaleExponents, FitEachSeriesOfTheRows) {
  scale::Options o;
  o.algorithms = {scale::Algorithm::Frontier, scale::Algorithm::Planner};
  o.sides = {12, 32, 64};
  o.side_robots = 4;
  o.robots = {1, 4, 16};
  o.robots_side = 32;
  std::vector<scale::Row> rows;
  for (const scale::Point& p : scale::points_of(o)) {
    scale::Row r = scale::Row::of(p);
    // Linear in cells, as the square root of robots; the plan quadratic in cells.
    r.seconds_per_joint_step = 1e-8 * static_cast<double>(r.cells()) * std::sqrt(p.robots);
    if (p.algorithm == scale::Algorithm::Planner)
      r.plan_seconds = 1e-9 * static_cast<double>(r.cells()) * static_cast<double>(r.cells());
    rows.push_back(r);
  }
  // A row outside both series does not enter the fits.
  rows.push_back(scale::Row::of({scale::Algorithm::Frontier, 256, 32}));
  rows.back().seconds_per_joint_step = 1.0;
  const std::vector<scale::Exponent> ex = scale::growth_exponents(rows, o);
  ASSERT_EQ(ex.size(), 6u);
  auto find = [&](scale::Algorithm a, const std::string& measure, const std::string& variable) {
    for (const scale::Exponent& e : ex) {
      if (e.algorithm == a && e.measure == measure && e.variable == variable) return e;
    }
    ADD_FAILURE() << measure << " " << variable;
    return scale::Exponent{};
  };
  for (scale::Algorithm a : o.algorithms) {
    const scale::Exponent cells = find(a, "seconds_per_joint_step", "cells");
    EXPECT_NEAR(cells.fit.exponent, 1.0, 1e-9);
    EXPECT_EQ(cells.points, 3);
    EXPECT_EQ(cells.fixed, 4);
    const scale::Exponent robots = find(a, "seconds_per_joint_step", "robots");
    EXPECT_NEAR(robots.fit.exponent, 0.5, 1e-9);
    EXPECT_EQ(robots.fixed, 32);
  }
  EXPECT_NEAR(find(scale::Algorithm::Planner, "plan_seconds", "cells").fit.exponent, 2.0, 1e-9);
  EXPECT_NEAR(find(scale::Algorithm::Planner, "plan_seconds", "robots").fit.exponent, 0.0, 1e-9);
}

TEST(BenchScaleScene, IsAWalledFieldWithTenPercentObstaclesAndSeededRobots) {
  const core::Scenario s = app::bench::scale_scene(32, 16, 7);
  ASSERT_EQ(s.field.cols, 32);
  ASSERT_EQ(s.field.rows, 32);
  EXPECT_EQ(s.robots.count, 16);
  EXPECT_EQ(app::bench::scale_obstacles(32), 90);  // 10 % of 30 x 30
  int blocked_inside = 0;
  for (int r = 1; r < 31; ++r) {
    for (int c = 1; c < 31; ++c) blocked_inside += s.field.at(c, r) != core::MapCell::Free;
  }
  EXPECT_EQ(blocked_inside, 90);
  EXPECT_EQ(app::bench::scale_free_cells(32), 810);
  // The same seed gives the same field; another seed another one.
  EXPECT_EQ(app::bench::scale_scene(32, 16, 7).field.cells, s.field.cells);
  EXPECT_NE(app::bench::scale_scene(32, 16, 8).field.cells, s.field.cells);
}

TEST(BenchScaleScene, SaysWhenTheRobotsDoNotFit) {
  EXPECT_EQ(app::bench::scale_misfit(12, 16), "");
  EXPECT_EQ(app::bench::scale_misfit(5, 16), "16 robots do not fit in 9 free cells");
  EXPECT_EQ(app::bench::scale_misfit(256, core::limits::kMaxRobots + 1),
            std::to_string(core::limits::kMaxRobots + 1) + " robots: at most " +
                std::to_string(core::limits::kMaxRobots));
}

// The CSV cells of `row`, quoted fields (the note) unquoted.
std::vector<std::string> csv_cells(const std::string& row) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < row.size(); ++i) {
    const char c = row[i];
    if (c == '"') {
      if (quoted && i + 1 < row.size() && row[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else {
        quoted = !quoted;
      }
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

TEST(BenchScaleRun, WritesOneRowPerPointAndTheExponentsAndFigures) {
  TestDir dir;
  scale::Options o;
  o.sides = {8, 12};
  o.side_robots = 2;
  o.robots = {1, 2};
  o.robots_side = 12;
  o.extra = {{scale::Algorithm::Frontier, 5, 16}};  // does not fit: skipped, and said so
  o.budget_s = 0.02;
  o.out = (dir.path() / "scale").string();
  const std::vector<scale::Point> points = scale::points_of(o);
  ASSERT_EQ(points.size(), 7u * 3u + 1u);  // (8, 2), (12, 2), (12, 1) per algorithm, the extra
  const std::vector<scale::Row> rows = scale::run(o);
  ASSERT_EQ(rows.size(), points.size());

  const std::vector<std::string> csv = lines(slurp(dir.path() / "scale" / "scale.csv"));
  ASSERT_EQ(csv.size(), points.size() + 1);
  const std::vector<std::string> header = fields(csv[0]);
  const std::vector<std::string> expected{"algorithm",
                                          "world",
                                          "side",
                                          "cells",
                                          "robots",
                                          "joint_steps",
                                          "seconds_per_joint_step",
                                          "robot_moves_per_s",
                                          "seconds_per_episode",
                                          "plan_seconds",
                                          "peak_rss_bytes",
                                          "target_cells",
                                          "episodes",
                                          "note"};
  ASSERT_EQ(header, expected);
  int skipped = 0;
  for (std::size_t i = 1; i < csv.size(); ++i) {
    const std::vector<std::string> c = csv_cells(csv[i]);
    ASSERT_EQ(c.size(), header.size()) << csv[i];
    const scale::Point& p = points[i - 1];
    EXPECT_EQ(c[0], scale::algorithm_name(p.algorithm));
    EXPECT_EQ(c[1], scale::world_name(p.algorithm));
    EXPECT_EQ(std::stoi(c[2]), p.side);
    EXPECT_EQ(std::stoll(c[3]), static_cast<long long>(p.side) * p.side);
    EXPECT_EQ(std::stoi(c[4]), p.robots);
    if (p.side == 5) {
      ++skipped;
      EXPECT_EQ(c[13], "skipped: 16 robots do not fit in 9 free cells");
      for (int k : {6, 7, 8, 9, 10}) EXPECT_EQ(c[k], "") << k;
      continue;
    }
    EXPECT_GT(std::stoll(c[5]), 0) << csv[i];
    const double per_step = std::stod(c[6]);
    EXPECT_GT(per_step, 0.0);
    EXPECT_NEAR(std::stod(c[7]) * per_step / p.robots, 1.0, 1e-4);
    EXPECT_GT(std::stoll(c[10]), 0);  // the child's peak RSS
    EXPECT_GT(std::stoi(c[11]), 0);
    // Only the planner has a plan time.
    EXPECT_EQ(c[9].empty(), p.algorithm != scale::Algorithm::Planner) << csv[i];
    // An episode time exactly when some episode finished.
    EXPECT_EQ(c[8].empty(), std::stoi(c[12]) == 0) << csv[i];
  }
  EXPECT_EQ(skipped, 1);

  const std::vector<std::string> ex = lines(slurp(dir.path() / "scale" / "exponents.csv"));
  ASSERT_EQ(ex.size(), 1u + 7u * 2u + 2u);  // each algorithm against cells and robots, the plan
  EXPECT_EQ(ex[0], "algorithm,world,measure,variable,fixed,points,exponent,r_squared");
  for (std::size_t i = 1; i < ex.size(); ++i) {
    const std::vector<std::string> c = fields(ex[i]);
    ASSERT_EQ(c.size(), 8u) << ex[i];
    EXPECT_EQ(c[5], "2") << ex[i];
    EXPECT_TRUE(std::isfinite(std::stod(c[6]))) << ex[i];
  }
  for (const char* f : {"scale.png", "scale-robots.png"}) {
    const std::string png = slurp(dir.path() / "scale" / f);
    ASSERT_GT(png.size(), 8u) << f;
    EXPECT_EQ(png.substr(1, 3), "PNG") << f;
  }
  for (const char* f : {"scale.svg", "scale-robots.svg"})
    EXPECT_NE(slurp(dir.path() / "scale" / f).find("<svg"), std::string::npos) << f;
}

TEST(BenchScaleCli, OutNeedsScale) {
  TestDir dir;
  expect_bad_input(run(dir, "bench --out x"), {"--scale"});
}

}  // namespace
}  // namespace fieldcov::testing
