#include "mesh/ShellLayers.h"

#include "mesh/Lattice.h"

#include <cmath>
#include <deque>

namespace sf {

std::vector<int> surfaceDepths(const HexGrid& grid) {
    const Lattice lattice{grid.origin, grid.cellSize, grid.cellCounts};
    std::vector<int> elementAt(std::size_t(lattice.cellCount()), -1);
    for (int e = 0; e < grid.elementCount(); ++e)
        elementAt[std::size_t(lattice.index(grid.cells[std::size_t(e)]))] = e;
    const Eigen::Vector3i steps[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                      {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    auto neighbour = [&](int e, int s) {
        const Eigen::Vector3i c = grid.cells[std::size_t(e)] + steps[s];
        return lattice.contains(c) ? elementAt[std::size_t(lattice.index(c))] : -1;
    };
    // Breadth-first from the open elements inwards: depth = face steps to the outside.
    std::vector<int> depth(grid.elements.size(), -1);
    std::deque<int> queue;
    for (int e = 0; e < grid.elementCount(); ++e)
        for (int s = 0; s < 6; ++s)
            if (neighbour(e, s) < 0) {
                depth[std::size_t(e)] = 0;
                queue.push_back(e);
                break;
            }
    while (!queue.empty()) {
        const int e = queue.front();
        queue.pop_front();
        for (int s = 0; s < 6; ++s) {
            const int n = neighbour(e, s);
            if (n >= 0 && depth[std::size_t(n)] < 0) {
                depth[std::size_t(n)] = depth[std::size_t(e)] + 1;
                queue.push_back(n);
            }
        }
    }
    return depth;
}

std::vector<double> layeredYoungsModuli(const HexGrid& grid, double coreModulus,
                                        double thickness, double stiffness) {
    if (!(thickness > 0.0) || stiffness == 1.0)
        return {};
    // An element's centre lies (depth + 1/2) cells below the surface.
    // (The 1e-9 keeps 0.15 / 0.1 = 1.4999... from losing a layer to rounding.)
    const double layers = std::max(1.0, std::floor(thickness / grid.cellSize + 0.5 + 1e-9));
    const std::vector<int> depth = surfaceDepths(grid);
    std::vector<double> moduli(depth.size(), coreModulus);
    for (std::size_t e = 0; e < depth.size(); ++e)
        if (depth[e] < layers)
            moduli[e] = stiffness * coreModulus;
    return moduli;
}

} // namespace sf
