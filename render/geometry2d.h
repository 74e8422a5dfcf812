#pragma once
// Ear-clipping triangulation of simple polygons (concave allowed), for filled obstacles.
#include <array>
#include <cstddef>
#include <vector>

#include "render/canvas.h"

namespace fieldcov::render {

/// Triangles (vertex indices) covering the simple polygon `points`, either winding.
std::vector<std::array<std::size_t, 3>> triangulate(const std::vector<Px>& points);

}  // namespace fieldcov::render
