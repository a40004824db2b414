#pragma once
// Which lattice cells have their centre inside the skin: ray parity along the
// three lattice axes through every cell centre, by scanlines (each triangle is
// intersected only with the lattice rows its projection covers, so the cost is
// O(triangles + cells + crossings), not cells x triangles), and a majority vote
// of the three axes so that a few holes in the skin do not flip whole rows.

#include "mesh/Lattice.h"

#include <Eigen/Core>
#include <array>
#include <vector>

namespace sf {

struct InsideCells {
    std::vector<char> inside; // per lattice cell: 1 if its centre is inside the skin
    int insideCount = 0;
    // Rows whose line crosses the skin an odd number of times: they pass through
    // a hole (or an open sheet) and abstain from the vote.
    int oddRows = 0;
};

// `latticePositions` are the skin's vertices in lattice coordinates.
InsideCells classifyCellCentres(const std::vector<Eigen::Vector3d>& latticePositions,
                                const std::vector<std::array<int, 3>>& triangles,
                                const Lattice& lattice);

} // namespace sf
