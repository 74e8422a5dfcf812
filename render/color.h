#pragma once
// Colours of the figures: a robot palette that keeps robots apart, and apart from the field's own
// colours, for teams of up to 255 robots (larger teams reuse the colours).
#include <cstdint>

namespace fieldcov::render {

/// An sRGB colour with alpha, 8 bits a channel.
struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Rgba&) const = default;
};

/// Robots a palette colour each; ids beyond kPaletteSize repeat from 1.
inline constexpr int kPaletteSize = 255;

/// Colour of robot `id` (1-based): robots 1..7 Tableau 10's first seven colours, robot 8 its
/// cyan; then colours picked one by one as far as possible (in OKLab) from all earlier ones,
/// robot colours and covered colours alike, and kept clear of the obstacle, outside and free
/// colours (tests/render/generate_palette.py made the table).
Rgba robot_color(int id);
/// Colour of a cell covered first by robot `id`: the robot colour blended 45 % towards white,
/// so robots stay visible on the cells they covered.
Rgba coverage_color(int id);
/// A colour blended towards white by `t` in [0, 1].
Rgba lighten(Rgba c, double t);

/// Fixed colours of the field drawing.
namespace colors {
inline constexpr Rgba kBackground{255, 255, 255, 255};   ///< page around the field
inline constexpr Rgba kFree{255, 255, 255, 255};         ///< uncovered free cell
inline constexpr Rgba kObstacle{40, 40, 46, 255};        ///< obstacle cell or polygon
inline constexpr Rgba kOutOfBounds{196, 196, 200, 255};  ///< cell outside the field
inline constexpr Rgba kGridLine{176, 176, 184, 255};     ///< lines between cells
inline constexpr Rgba kOutline{30, 30, 36, 255};         ///< field boundary, robot rims
inline constexpr Rgba kText{20, 20, 24, 255};            ///< overlay and axis text
}  // namespace colors

}  // namespace fieldcov::render
