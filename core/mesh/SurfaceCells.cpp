#include "mesh/SurfaceCells.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace sf {
namespace {

// Half the edge of the cell that a triangle must reach into: a face within this
// distance of a lattice plane counts as lying in it.
constexpr double kHalfSize = 0.5 - kOnFaceTolerance;

bool separatedAlong(const Eigen::Vector3d& axis, const std::array<Eigen::Vector3d, 3>& v) {
    const double p0 = axis.dot(v[0]), p1 = axis.dot(v[1]), p2 = axis.dot(v[2]);
    const double radius = kHalfSize * axis.cwiseAbs().sum();
    return std::min({p0, p1, p2}) > radius || std::max({p0, p1, p2}) < -radius;
}

} // namespace

bool triangleCrossesCell(const std::array<Eigen::Vector3d, 3>& triangle,
                         const Eigen::Vector3i& cell) {
    const Eigen::Vector3d centre = cell.cast<double>().array() + 0.5;
    const std::array<Eigen::Vector3d, 3> v = {triangle[0] - centre, triangle[1] - centre,
                                              triangle[2] - centre};
    // The cell's own face normals: the triangle's bounding box against the cell.
    for (int a = 0; a < 3; ++a)
        if (std::min({v[0][a], v[1][a], v[2][a]}) > kHalfSize ||
            std::max({v[0][a], v[1][a], v[2][a]}) < -kHalfSize)
            return false;
    const std::array<Eigen::Vector3d, 3> edges = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
    if (separatedAlong(edges[0].cross(edges[1]), v))
        return false;
    for (int a = 0; a < 3; ++a)
        for (const Eigen::Vector3d& e : edges)
            if (separatedAlong(Eigen::Vector3d::Unit(a).cross(e), v))
                return false;
    return true;
}

int addSurfaceCells(const std::vector<Eigen::Vector3d>& latticePositions,
                    const std::vector<std::array<int, 3>>& triangles, const Lattice& lattice,
                    std::vector<char>& kept) {
    int added = 0;
    auto keep = [&](const Eigen::Vector3i& c) {
        char& k = kept[std::size_t(lattice.index(c))];
        added += !k;
        k = 1;
    };
    for (const auto& tri : triangles) {
        const std::array<Eigen::Vector3d, 3> v = {
            latticePositions[tri[0]], latticePositions[tri[1]], latticePositions[tri[2]]};
        const Eigen::Vector3i lo = lattice.clampedCell(v[0].cwiseMin(v[1]).cwiseMin(v[2]));
        const Eigen::Vector3i hi = lattice.clampedCell(v[0].cwiseMax(v[1]).cwiseMax(v[2]));
        for (int k = lo.z(); k <= hi.z(); ++k)
            for (int j = lo.y(); j <= hi.y(); ++j)
                for (int i = lo.x(); i <= hi.x(); ++i)
                    if (triangleCrossesCell(v, {i, j, k}))
                        keep({i, j, k});
    }
    auto isKept = [&](const Eigen::Vector3i& c) { return kept[std::size_t(lattice.index(c))]; };
    for (const Eigen::Vector3d& u : latticePositions)
        if (!lattice.findCellAround(u, isKept))
            keep(lattice.clampedCell(u));
    return added;
}

} // namespace sf
