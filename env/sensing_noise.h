#pragma once
// [noise.sensing]'s misread of one window cell (core::SensingNoise, docs/scenario-format.md),
// as both worlds define it: with the cell's draw u (uniform in [0, 1)), an Obstacle or
// OutOfBounds cell reads Uncovered when u < missed_obstacle; an Uncovered or Covered one reads
// Obstacle when u < phantom_obstacle, else a Covered one reads Uncovered when
// u < phantom_obstacle + stale_coverage. Robot and Unknown cells are never misread.
#include "core/scenario.h"
#include "discretizer/observation.h"

namespace fieldcov::env {

/// The type cell type `t` reads as with draw `u` under sensing noise `n`.
inline discretizer::CellType misread_cell(const core::SensingNoise& n, discretizer::CellType t,
                                          double u) {
  using discretizer::CellType;
  switch (t) {
    case CellType::Obstacle:
    case CellType::OutOfBounds:
      return u < n.missed_obstacle ? CellType::Uncovered : t;
    case CellType::Uncovered:
      return u < n.phantom_obstacle ? CellType::Obstacle : t;
    case CellType::Covered:
      if (u < n.phantom_obstacle) return CellType::Obstacle;
      return u < n.phantom_obstacle + n.stale_coverage ? CellType::Uncovered : t;
    default:
      return t;  // Robot, Unknown
  }
}

}  // namespace fieldcov::env
