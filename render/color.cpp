#include "render/color.h"

#include <algorithm>
#include <cmath>

namespace fieldcov::render {

namespace {
constexpr Rgba kTableau[20] = {
    {31, 119, 180, 255},  {255, 127, 14, 255}, {44, 160, 44, 255},   {214, 39, 40, 255},
    {148, 103, 189, 255}, {140, 86, 75, 255},  {227, 119, 194, 255}, {127, 127, 127, 255},
    {188, 189, 34, 255},  {23, 190, 207, 255}, {16, 64, 110, 255},   {166, 78, 0, 255},
    {20, 96, 20, 255},    {128, 16, 18, 255},  {84, 50, 120, 255},   {82, 46, 38, 255},
    {158, 42, 122, 255},  {60, 60, 60, 255},   {110, 112, 10, 255},  {6, 110, 122, 255},
};

std::uint8_t channel(double v) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(v * 255.0), 0L, 255L));
}
}  // namespace

Rgba robot_color(int id) {
  if (id >= 1 && id <= 20) return kTableau[id - 1];
  // HSV with the golden angle between hues, alternating value, beyond the first 20.
  const double h = std::fmod(0.1 + 0.618033988749895 * id, 1.0) * 6.0;
  const double s = 0.75, v = id % 2 ? 0.85 : 0.6;
  const int i = static_cast<int>(h);
  const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (i % 6) {
    case 1:
      r = q, g = v, b = p;
      break;
    case 2:
      r = p, g = v, b = t;
      break;
    case 3:
      r = p, g = q, b = v;
      break;
    case 4:
      r = t, g = p, b = v;
      break;
    case 5:
      r = v, g = p, b = q;
      break;
    default:
      break;
  }
  return {channel(r), channel(g), channel(b), 255};
}

Rgba lighten(Rgba c, double t) {
  auto mix = [t](std::uint8_t v) {
    return static_cast<std::uint8_t>(std::lround(v + (255.0 - v) * t));
  };
  return {mix(c.r), mix(c.g), mix(c.b), c.a};
}

Rgba coverage_color(int id) { return lighten(robot_color(id), 0.45); }

}  // namespace fieldcov::render
