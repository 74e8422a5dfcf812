#pragma once
// Spanning-tree coverage (STC) as a start order for a region's route. The region's cells are
// grouped into 2 x 2 blocks (of the one of the four block alignments that puts the most cells
// in full blocks, ties: the first); the full blocks 4-connected to the one nearest the start
// are joined by a BFS spanning tree, and walking around the tree gives a Hamiltonian cycle
// through their cells (each block a 4-cycle; a tree edge between two blocks replaces the two
// facing sides by two edges across). The region's other cells (partial blocks) are added one at
// a time by cheapest insertion into the cycle, nearest the cycle first, and the cycle is cut
// next to the start cell (at its longer edge). On a region made of full blocks this is a
// Hamiltonian path, n - 1 moves; elsewhere the route improvement (baselines/routes.h) goes on
// from it.
#include "baselines/routes.h"

namespace fieldcov::baselines::routes {

/// The STC start order through `g` from local cell `start` (see above).
Route stc_route(RegionGraph& g, int start);

}  // namespace fieldcov::baselines::routes
