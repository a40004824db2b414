#include "sim/LayeredMaterial.h"

#include "mesh/Lattice.h"
#include "sim/Material.h"

#include <deque>

namespace sf {

void ShellLayer::validate() const {
    kShellThickness.check(thickness);
    kShellStiffness.check(stiffnessFactor);
}

std::vector<int> surfaceDepth(const HexGrid& grid) {
    const Lattice lattice = latticeOf(grid);
    std::vector<int> elementAt(std::size_t(lattice.cellCount()), -1);
    for (int e = 0; e < grid.elementCount(); ++e)
        elementAt[std::size_t(lattice.index(grid.cells[std::size_t(e)]))] = e;
    const auto neighbour = [&](const Eigen::Vector3i& c, int axis, int side) {
        Eigen::Vector3i n = c;
        n[axis] += side;
        return lattice.contains(n) ? elementAt[std::size_t(lattice.index(n))] : -1;
    };
    std::vector<int> depth(std::size_t(grid.elementCount()), 0);
    std::deque<int> queue;
    for (int e = 0; e < grid.elementCount(); ++e)
        for (int axis = 0; axis < 3 && depth[std::size_t(e)] == 0; ++axis)
            for (int side : {-1, 1})
                if (neighbour(grid.cells[std::size_t(e)], axis, side) < 0 && depth[std::size_t(e)] == 0) {
                    depth[std::size_t(e)] = 1;
                    queue.push_back(e);
                }
    while (!queue.empty()) {
        const int e = queue.front();
        queue.pop_front();
        for (int axis = 0; axis < 3; ++axis)
            for (int side : {-1, 1}) {
                const int n = neighbour(grid.cells[std::size_t(e)], axis, side);
                if (n >= 0 && depth[std::size_t(n)] == 0) {
                    depth[std::size_t(n)] = depth[std::size_t(e)] + 1;
                    queue.push_back(n);
                }
            }
    }
    return depth;
}

std::vector<double> layeredYoungsModuli(const HexGrid& grid, double coreModulus,
                                        const ShellLayer& shell) {
    kYoungsModulus.check(coreModulus);
    shell.validate();
    kYoungsModulus.check(coreModulus * shell.stiffnessFactor);
    const double cells = shell.thicknessInCells ? shell.thickness : shell.thickness / grid.cellSize;
    const std::vector<int> depth = surfaceDepth(grid);
    std::vector<double> moduli(depth.size(), coreModulus);
    for (std::size_t e = 0; e < depth.size(); ++e)
        if (depth[e] - 0.5 < cells)
            moduli[e] = coreModulus * shell.stiffnessFactor;
    return moduli;
}

} // namespace sf
