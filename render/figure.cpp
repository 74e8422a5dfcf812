#include "render/figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "render/svg.h"

namespace fieldcov::render {

namespace {

std::string tick_text(double v, double step) {
  char buf[32];
  const int decimals = step >= 1 ? 0 : std::min(6, static_cast<int>(std::ceil(-std::log10(step))));
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  std::string s = buf;
  return s == "-0" ? "0" : s;
}

}  // namespace

std::vector<Tick> linear_ticks(double lo, double hi, int target) {
  std::vector<Tick> out;
  if (!(hi > lo)) hi = lo + 1;
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
    out.push_back({v, tick_text(v, step)});
  return out;
}

std::vector<Tick> log_ticks(double lo, double hi) {
  std::vector<Tick> out;
  const int k0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
  const int k1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
  for (int k = k0; k <= k1; ++k) {
    const double d = std::pow(10.0, k);
    for (int m = 1; m <= 9; ++m) {
      const double v = m * d;
      if (v < lo * (1 - 1e-9) || v > hi * (1 + 1e-9)) continue;
      const bool label = m == 1 || ((m == 2 || m == 5) && hi / lo < 500);
      out.push_back({v, label ? tick_text(v, std::min(1.0, d)) : std::string()});
    }
  }
  return out;
}

void draw_figure(const Figure& f, Canvas& c) {
  const double unit = std::min(f.width, f.height) / 560.0;
  const int title_px = static_cast<int>(std::lround(20 * unit));
  const int label_px = static_cast<int>(std::lround(17 * unit));
  const int tick_px = static_cast<int>(std::lround(15 * unit));
  const Rgba ink{30, 30, 36, 255}, grid{226, 226, 232, 255};

  // Data ranges.
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo, ylo = xlo, yhi = -xlo;
  auto has_band = [](const Series& s) {
    return !s.band_lo.empty() && s.band_lo.size() == s.x.size() && s.band_hi.size() == s.x.size();
  };
  for (const Series& s : f.series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (f.log_y && s.y[i] <= 0) continue;
      xlo = std::min(xlo, s.x[i]);
      xhi = std::max(xhi, s.x[i]);
      ylo = std::min(ylo, s.y[i]);
      yhi = std::max(yhi, s.y[i]);
      if (has_band(s)) {
        if (!f.log_y || s.band_lo[i] > 0) ylo = std::min(ylo, s.band_lo[i]);
        yhi = std::max(yhi, s.band_hi[i]);
      }
    }
  }
  if (!std::isfinite(xlo)) xlo = 0, xhi = 1, ylo = 1, yhi = 10;
  if (xhi <= xlo) xhi = xlo + 1;
  if (xlo > 0 && xlo <= 0.05 * (xhi - xlo) + 1) xlo = 0;  // episodes from 1: start the axis at 0
  std::vector<Tick> yt;
  if (f.log_y) {
    // Round outward to 1, 2 or 5 x 10^k, so no near-empty decade is drawn.
    auto down = [](double v) {
      const double d = std::pow(10.0, std::floor(std::log10(v) + 1e-9));
      return v >= 5 * d ? 5 * d : v >= 2 * d ? 2 * d : d;
    };
    auto up = [](double v) {
      const double d = std::pow(10.0, std::floor(std::log10(v) + 1e-9));
      return v <= d * (1 + 1e-9) ? d : v <= 2 * d ? 2 * d : v <= 5 * d ? 5 * d : 10 * d;
    };
    ylo = down(ylo);
    yhi = up(yhi * 1.05);
    if (yhi <= ylo) yhi = ylo * 10;
    yt = log_ticks(ylo, yhi);
  } else {
    ylo = std::min(0.0, ylo);
    yt = linear_ticks(ylo, yhi * 1.05, 6);
    yhi = std::max(yhi * 1.05, yt.back().value);
  }
  const std::vector<Tick> xt = linear_ticks(xlo, xhi, 8);

  double ytw = 0;
  for (const Tick& t : yt) ytw = std::max(ytw, c.text_width(t.label, tick_px));
  const double pad = 10 * unit;
  const double left = pad + label_px * 1.3 + ytw + 12 * unit;
  const double right = f.width - 24 * unit;
  const double top = f.title.empty() ? 20 * unit : title_px * 2.2;
  const double bottom = f.height - (pad + label_px * 1.4 + tick_px * 1.5 + 6 * unit);
  auto X = [&](double x) { return left + (x - xlo) / (xhi - xlo) * (right - left); };
  auto Y = [&](double y) {
    const double t = f.log_y
                         ? (std::log10(y) - std::log10(ylo)) / (std::log10(yhi) - std::log10(ylo))
                         : (y - ylo) / (yhi - ylo);
    return bottom - t * (bottom - top);
  };

  // Grid, then data, then axes on top.
  for (const Tick& t : yt)
    if (!t.label.empty() || f.log_y) {
      Rgba g = grid;
      if (t.label.empty()) g.a = 110;
      c.polyline({{left, Y(t.value)}, {right, Y(t.value)}}, g, 1.0, false);
    }
  for (const Tick& t : xt) c.polyline({{X(t.value), top}, {X(t.value), bottom}}, grid, 1.0, false);
  // Bands first, under every line: one trapezoid per segment (each convex, so any canvas fills it).
  for (const Series& s : f.series) {
    if (!has_band(s)) continue;
    Rgba fill = s.color;
    fill.a = s.band_alpha;
    auto at = [&](std::size_t i, double y) {
      return Px{X(s.x[i]), Y(std::clamp(f.log_y ? std::max(y, ylo) : y, ylo, yhi))};
    };
    for (std::size_t i = 0; i + 1 < s.x.size(); ++i) {
      c.fill_polygon({at(i, s.band_lo[i]), at(i + 1, s.band_lo[i + 1]), at(i + 1, s.band_hi[i + 1]),
                      at(i, s.band_hi[i])},
                     fill);
    }
  }
  for (const Series& s : f.series) {
    std::vector<Px> pts;
    pts.reserve(s.x.size());
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (f.log_y && s.y[i] <= 0) continue;
      pts.push_back({X(s.x[i]), Y(std::clamp(s.y[i], ylo, yhi))});
    }
    c.polyline(pts, s.color, s.width * unit, false, s.dash * unit);
  }
  const double axis_w = std::max(1.0, 1.3 * unit);
  c.polyline({{left, top}, {left, bottom}, {right, bottom}}, ink, axis_w, false);
  TextStyle ts;
  ts.pixel_size = tick_px;
  ts.color = ink;
  ts.h = HAlign::Right;
  ts.v = VAlign::Middle;
  for (const Tick& t : yt) {
    const double y = Y(t.value), len = (t.label.empty() ? 3 : 6) * unit;
    c.polyline({{left - len, y}, {left, y}}, ink, axis_w, false);
    if (!t.label.empty()) c.text({left - 9 * unit, y}, t.label, ts);
  }
  ts.h = HAlign::Center;
  ts.v = VAlign::Top;
  for (const Tick& t : xt) {
    c.polyline({{X(t.value), bottom}, {X(t.value), bottom + 6 * unit}}, ink, axis_w, false);
    c.text({X(t.value), bottom + 9 * unit}, t.label, ts);
  }
  TextStyle ls;
  ls.pixel_size = label_px;
  ls.color = ink;
  ls.h = HAlign::Center;
  ls.v = VAlign::Bottom;
  c.text({(left + right) / 2, f.height - pad}, f.x_label, ls);
  ls.v = VAlign::Top;
  ls.vertical = true;
  c.text({pad, (top + bottom) / 2}, f.y_label, ls);
  if (!f.title.empty()) {
    TextStyle tt;
    tt.pixel_size = title_px;
    tt.color = ink;
    tt.h = HAlign::Center;
    tt.v = VAlign::Middle;
    c.text({(left + right) / 2, top / 2}, f.title, tt);
  }

  // Legend, top right inside the axes.
  double lw = 0;
  int n = 0;
  for (const Series& s : f.series)
    if (!s.label.empty()) lw = std::max(lw, c.text_width(s.label, tick_px)), ++n;
  if (n > 0) {
    const double row = tick_px * 1.5, sample = 28 * unit;
    const double bw = lw + sample + 24 * unit, bh = row * n + 10 * unit;
    const double bx = right - bw - 10 * unit, by = top + 10 * unit;
    c.fill_rect({bx, by}, {bx + bw, by + bh}, {255, 255, 255, 230});
    c.polyline({{bx, by}, {bx + bw, by}, {bx + bw, by + bh}, {bx, by + bh}}, {190, 190, 196, 255},
               1.0, true);
    ts.h = HAlign::Left;
    ts.v = VAlign::Middle;
    double y = by + 5 * unit + row / 2;
    for (const Series& s : f.series) {
      if (s.label.empty()) continue;
      const double x0 = bx + 8 * unit;
      c.polyline({{x0, y}, {x0 + sample, y}}, s.color, std::max(2.0, s.width) * unit, false,
                 s.dash * unit);
      c.text({x0 + sample + 8 * unit, y}, s.label, ts);
      y += row;
    }
  }
}

std::string figure_svg(const Figure& figure, Font* font) {
  SvgCanvas canvas(figure.width, figure.height, font);
  canvas.fill_rect({0, 0}, {static_cast<double>(figure.width), static_cast<double>(figure.height)},
                   {255, 255, 255, 255});
  draw_figure(figure, canvas);
  return canvas.str();
}

}  // namespace fieldcov::render
