#include "render/geometry2d.h"

#include <numeric>

namespace fieldcov::render {

namespace {
double cross(Px o, Px a, Px b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }
}  // namespace

std::vector<std::array<std::size_t, 3>> triangulate(const std::vector<Px>& p) {
  std::vector<std::array<std::size_t, 3>> out;
  if (p.size() < 3) return out;
  std::vector<std::size_t> idx(p.size());
  std::iota(idx.begin(), idx.end(), 0);
  double area = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Px a = p[i], b = p[(i + 1) % p.size()];
    area += a.x * b.y - b.x * a.y;
  }
  const double sign = area >= 0 ? 1.0 : -1.0;
  std::size_t guard = 0;
  while (idx.size() > 3 && guard++ < 4 * p.size() * p.size()) {
    bool clipped = false;
    for (std::size_t i = 0; i < idx.size(); ++i) {
      const std::size_t ia = idx[(i + idx.size() - 1) % idx.size()], ib = idx[i],
                        ic = idx[(i + 1) % idx.size()];
      if (sign * cross(p[ia], p[ib], p[ic]) <= 0) continue;  // reflex or degenerate
      bool inside = false;
      for (std::size_t j : idx) {
        if (j == ia || j == ib || j == ic) continue;
        if (sign * cross(p[ia], p[ib], p[j]) >= 0 && sign * cross(p[ib], p[ic], p[j]) >= 0 &&
            sign * cross(p[ic], p[ia], p[j]) >= 0) {
          inside = true;
          break;
        }
      }
      if (inside) continue;
      out.push_back({ia, ib, ic});
      idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
      break;
    }
    if (!clipped) break;  // not simple: fall back to a fan of what is left
  }
  for (std::size_t i = 1; i + 1 < idx.size(); ++i) out.push_back({idx[0], idx[i], idx[i + 1]});
  return out;
}

}  // namespace fieldcov::render
