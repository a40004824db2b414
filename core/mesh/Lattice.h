#pragma once
// The regular lattice under a HexGrid: cubic cells of edge `cellSize` from
// `origin`, `counts` cells per axis, numbered x fastest, then y, then z.
// The voxeliser and the embedding work in lattice coordinates,
// u = (p - origin) / cellSize, where cell (i, j, k) is the box [i, i+1] x ...;
// that makes every decision independent of the mesh's scale.

#include "mesh/HexGrid.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

namespace sf {

// A point this close (in cells) to a cell's face counts as on it, so a vertex that
// rounding put a hair outside a kept cell is still embedded in it.
inline constexpr double kOnFaceTolerance = 1e-9;

struct Lattice {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    double cellSize = 1.0;
    Eigen::Vector3i counts = Eigen::Vector3i::Zero();

    std::int64_t cellCount() const { return std::int64_t(counts.x()) * counts.y() * counts.z(); }
    std::int64_t nodeCount() const {
        return std::int64_t(counts.x() + 1) * (counts.y() + 1) * (counts.z() + 1);
    }
    bool contains(const Eigen::Vector3i& c) const {
        return (c.array() >= 0).all() && (c.array() < counts.array()).all();
    }
    int index(const Eigen::Vector3i& c) const {
        return c.x() + counts.x() * (c.y() + counts.y() * c.z());
    }
    Eigen::Vector3i cell(int index) const {
        return {index % counts.x(), (index / counts.x()) % counts.y(),
                index / (counts.x() * counts.y())};
    }
    // Index offset of one step along each axis.
    Eigen::Vector3i strides() const { return {1, counts.x(), counts.x() * counts.y()}; }
    Eigen::Vector3d toLattice(const Eigen::Vector3d& p) const { return (p - origin) / cellSize; }
    // The cell whose half-open box holds u, clamped into the lattice.
    Eigen::Vector3i clampedCell(const Eigen::Vector3d& u) const {
        Eigen::Vector3i c;
        for (int a = 0; a < 3; ++a)
            c[a] = int(std::clamp(std::floor(u[a]), 0.0, double(counts[a] - 1)));
        return c;
    }

    // The first cell (lowest index first) whose closed box, grown by
    // kOnFaceTolerance, holds u and satisfies `accept`: at most 8 candidates.
    template <class Accept>
    std::optional<Eigen::Vector3i> findCellAround(const Eigen::Vector3d& u, Accept&& accept) const {
        Eigen::Vector3i lo, hi;
        for (int a = 0; a < 3; ++a) {
            // Clamped in double first: a far-away point must not overflow the int.
            const double top = double(counts[a] - 1);
            lo[a] = int(std::clamp(std::floor(u[a] - kOnFaceTolerance), 0.0, top + 1.0));
            hi[a] = int(std::clamp(std::floor(u[a] + kOnFaceTolerance), -1.0, top));
        }
        for (int k = lo.z(); k <= hi.z(); ++k)
            for (int j = lo.y(); j <= hi.y(); ++j)
                for (int i = lo.x(); i <= hi.x(); ++i)
                    if (accept(Eigen::Vector3i(i, j, k)))
                        return Eigen::Vector3i(i, j, k);
        return std::nullopt;
    }
};

inline Lattice latticeOf(const HexGrid& grid) {
    return {grid.origin, grid.cellSize, grid.cellCounts};
}

} // namespace sf
