// The robot palette at size: the first seven colours as they always were, every colour of up to
// 255 robots apart from the others and from the field's own colours (obstacles, free cells,
// cells outside), robot colours and covered colours alike; distances in OKLab.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "render/color.h"

namespace fieldcov::render {
namespace {

struct Lab {
  double l, a, b;
};

// OKLab of an sRGB colour (Björn Ottosson's matrices), as tests/render/generate_palette.py.
Lab oklab(Rgba c) {
  auto lin = [](std::uint8_t v) {
    const double x = v / 255.0;
    return x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4);
  };
  const double r = lin(c.r), g = lin(c.g), b = lin(c.b);
  const double l = std::cbrt(0.4122214708 * r + 0.5363325363 * g + 0.0514459929 * b);
  const double m = std::cbrt(0.2119034982 * r + 0.6806995451 * g + 0.1073969566 * b);
  const double s = std::cbrt(0.0883024619 * r + 0.2817188376 * g + 0.6299787005 * b);
  return {0.2104542553 * l + 0.7936177850 * m - 0.0040720468 * s,
          1.9779984951 * l - 2.4285922050 * m + 0.4505937099 * s,
          0.0259040371 * l + 0.7827717662 * m - 0.8086757660 * s};
}

double distance(Rgba p, Rgba q) {
  const Lab a = oklab(p), b = oklab(q);
  return std::hypot(a.l - b.l, a.a - b.a, a.b - b.b);
}

std::string name(int id) { return "robot " + std::to_string(id); }

TEST(Palette, FirstSevenAreTableauAsBefore) {
  const Rgba tableau[7] = {{31, 119, 180, 255}, {255, 127, 14, 255},  {44, 160, 44, 255},
                           {214, 39, 40, 255},  {148, 103, 189, 255}, {140, 86, 75, 255},
                           {227, 119, 194, 255}};
  for (int id = 1; id <= 7; ++id) EXPECT_EQ(robot_color(id), tableau[id - 1]) << name(id);
  // Robot 8 was Tableau's grey, whose covered cells looked like the cells outside the field.
  EXPECT_EQ(robot_color(8), (Rgba{23, 190, 207, 255}));
}

TEST(Palette, RobotEightIsNoLongerAGrey) {
  // The old robot 8 (127, 127, 127) fails this: its covered colour is 0.036 from the outside grey.
  EXPECT_GE(distance(coverage_color(8), colors::kOutOfBounds), 0.08);
}

// Minimum pairwise distance among robots 1..n, of robot colours and of covered colours.
void expect_spread(int n, double robots, double covered) {
  for (int a = 1; a <= n; ++a)
    for (int b = a + 1; b <= n; ++b) {
      ASSERT_GE(distance(robot_color(a), robot_color(b)), robots) << name(a) << " vs " << b;
      ASSERT_GE(distance(coverage_color(a), coverage_color(b)), covered)
          << name(a) << " vs " << b << ", covered";
    }
}

TEST(Palette, ColoursStayApartForEveryTeamSize) {
  // Farthest-point order: the smaller the team, the farther apart its colours.
  expect_spread(12, 0.14, 0.07);
  expect_spread(24, 0.10, 0.065);
  expect_spread(64, 0.06, 0.04);
  expect_spread(kPaletteSize, 0.03, 0.02);
}

TEST(Palette, ColoursStayClearOfTheFieldColours) {
  for (int id = 1; id <= kPaletteSize; ++id) {
    const Rgba c = robot_color(id), cov = coverage_color(id);
    const Lab lab = oklab(c);
    EXPECT_GE(std::hypot(lab.a, lab.b), 0.07) << name(id) << " is a grey";
    EXPECT_GE(distance(c, colors::kObstacle), 0.24) << name(id);
    EXPECT_GE(distance(c, colors::kOutOfBounds), 0.12) << name(id);
    EXPECT_GE(distance(cov, colors::kFree), 0.15) << name(id) << ": covered looks uncovered";
    EXPECT_GE(distance(cov, colors::kOutOfBounds), 0.075) << name(id) << ": covered looks outside";
    EXPECT_GE(distance(cov, colors::kObstacle), 0.4) << name(id);
    EXPECT_NE(c, cov) << name(id);
    EXPECT_EQ(c.a, 255) << name(id);
  }
}

TEST(Palette, IdsBeyondThePaletteRepeatIt) {
  EXPECT_EQ(robot_color(kPaletteSize + 1), robot_color(1));
  EXPECT_EQ(robot_color(kPaletteSize + 9), robot_color(9));
  EXPECT_EQ(robot_color(0), robot_color(kPaletteSize));
}

}  // namespace
}  // namespace fieldcov::render
