#pragma once
// A box of nx * ny * nz cubes as a HexGrid, built directly (no voxeliser), for
// the coarse-model tests and the benchmark.
#include "mesh/HexGrid.h"

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <vector>

namespace sf::test {

inline int boxNode(const Eigen::Vector3i& n, int i, int j, int k) {
    return i + (n.x() + 1) * (j + (n.y() + 1) * k);
}

inline HexGrid boxGrid(int nx, int ny, int nz, double cellSize,
                       const Eigen::Vector3d& origin = Eigen::Vector3d::Zero()) {
    HexGrid grid;
    grid.origin = origin;
    grid.cellSize = cellSize;
    grid.cellCounts = {nx, ny, nz};
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= nx; ++i)
                grid.nodes.push_back(origin + cellSize * Eigen::Vector3d(i, j, k));
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                grid.cells.emplace_back(i, j, k);
                std::array<int, 8> element{};
                for (std::size_t a = 0; a < 8; ++a)
                    element[a] = boxNode(grid.cellCounts, i + kHexCorners[a][0],
                                         j + kHexCorners[a][1], k + kHexCorners[a][2]);
                grid.elements.push_back(element);
            }
    return grid;
}

// The nodes with the given coordinate (0 x, 1 y, 2 z) equal to `value`.
inline std::vector<int> nodesAt(const HexGrid& grid, int axis, double value) {
    std::vector<int> nodes;
    for (int n = 0; n < grid.nodeCount(); ++n)
        if (std::abs(grid.nodes[std::size_t(n)][axis] - value) < 1e-9 * (1.0 + grid.cellSize))
            nodes.push_back(n);
    return nodes;
}

} // namespace sf::test
