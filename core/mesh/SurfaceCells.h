#pragma once
// The lattice cells the skin passes through, so that with them every skin
// vertex lies in some cell and the embedding needs no extrapolation.

#include "mesh/Lattice.h"

#include <Eigen/Core>
#include <array>
#include <vector>

namespace sf {

// Does the triangle (in lattice coordinates) meet the interior of the cell?
// Separating-axis test (Akenine-Moeller 2001) against the cell shrunk by a hair,
// so that a face lying exactly in a lattice plane claims neither side.
bool triangleCrossesCell(const std::array<Eigen::Vector3d, 3>& triangle,
                         const Eigen::Vector3i& cell);

// Sets `kept` for every cell a triangle crosses, then for the cell of every
// vertex not yet in a kept cell (a face lying in a lattice plane crosses no
// cell interior). Returns how many cells it added.
int addSurfaceCells(const std::vector<Eigen::Vector3d>& latticePositions,
                    const std::vector<std::array<int, 3>>& triangles, const Lattice& lattice,
                    std::vector<char>& kept);

} // namespace sf
