#pragma once
// A regular hexahedral grid of the object: the coarse (and, at a finer
// resolution, the accurate) simulation mesh. Cells of a uniform lattice are kept
// when they lie inside the skin (and optionally when the skin crosses them);
// kept cells are the elements, their corners the nodes.

#include <Eigen/Core>

#include <array>
#include <vector>

namespace sf {

// Node order of an element, as offsets (dx, dy, dz) from its lowest corner:
// 0 (0,0,0), 1 (1,0,0), 2 (1,1,0), 3 (0,1,0), 4 (0,0,1), 5 (1,0,1), 6 (1,1,1), 7 (0,1,1).
inline constexpr std::array<std::array<int, 3>, 8> kHexCorners = {
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

struct HexGrid {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero(); // lattice corner (0,0,0)
    double cellSize = 0.0;                            // edge length of every cell
    Eigen::Vector3i cellCounts = Eigen::Vector3i::Zero(); // lattice size in cells
    std::vector<Eigen::Vector3i> cells;               // lattice index of each element
    std::vector<std::array<int, 8>> elements;         // node indices, kHexCorners order
    std::vector<Eigen::Vector3d> nodes;               // rest positions

    int elementCount() const { return static_cast<int>(elements.size()); }
    int nodeCount() const { return static_cast<int>(nodes.size()); }
    bool empty() const { return elements.empty(); }
    bool operator==(const HexGrid&) const = default;
};

} // namespace sf
