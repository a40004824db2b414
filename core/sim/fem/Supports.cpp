#include "sim/fem/Supports.h"

#include "common/Error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sf {
namespace {

std::string vectorText(const Eigen::Vector3d& v) {
    char text[96];
    std::snprintf(text, sizeof text, "(%g, %g, %g)", v.x(), v.y(), v.z());
    return text;
}

} // namespace

bool SupportRegion::contains(const Eigen::Vector3d& x, double tolerance) const {
    if (kind == Kind::Bottom)
        throw InvalidParameter("supports", "the bottom slab is placed on a grid first (worldRegion)");
    if (kind == Kind::Box)
        return (x.array() >= a.array() - tolerance).all() &&
               (x.array() <= b.array() + tolerance).all();
    return (x - a).dot(b.normalized()) <= tolerance;
}

std::string SupportRegion::name() const {
    if (kind == Kind::Box)
        return "box";
    if (kind == Kind::HalfSpace)
        return "half-space";
    if (height == 0.0)
        return "bottom slab, one coarse cell";
    char text[64];
    std::snprintf(text, sizeof text, "bottom slab, %g m", height);
    return text;
}

std::string SupportRegion::describe() const {
    if (kind == Kind::Box)
        return "box " + vectorText(a) + " to " + vectorText(b);
    if (kind == Kind::Bottom)
        return name() + " high, in whole coarse cells from the coarse grid's lowest nodes";
    return "half-space through " + vectorText(a) + " with normal " + vectorText(b);
}

SupportRegion boxSupport(const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
    if (!min.allFinite() || !max.allFinite() || (min.array() > max.array()).any())
        throw InvalidParameter("supports", "a box needs finite corners with min <= max");
    return {SupportRegion::Kind::Box, min, max};
}

SupportRegion halfSpaceSupport(const Eigen::Vector3d& point, const Eigen::Vector3d& outwardNormal) {
    if (!point.allFinite() || !outwardNormal.allFinite() || !(outwardNormal.norm() > 0.0))
        throw InvalidParameter("supports", "a half-space needs a point and a non-zero normal");
    return {SupportRegion::Kind::HalfSpace, point, outwardNormal};
}

SupportRegion boxAround(const std::vector<Eigen::Vector3d>& points, double margin) {
    if (points.empty())
        throw InvalidParameter("supports", "the box holds no node");
    Eigen::Vector3d min = points.front(), max = points.front();
    for (const Eigen::Vector3d& p : points) {
        min = min.cwiseMin(p);
        max = max.cwiseMax(p);
    }
    return boxSupport(min.array() - margin, max.array() + margin);
}

SupportRegion bottomSupport(double height) {
    if (!std::isfinite(height) || height < 0.0)
        throw InvalidParameter("supports", "the bottom slab's height must be 0 or more metres");
    SupportRegion r;
    r.kind = SupportRegion::Kind::Bottom;
    r.height = height;
    return r;
}

SupportRegion worldRegion(const SupportRegion& region, const HexGrid& coarse, UpAxis up) {
    if (region.kind != SupportRegion::Kind::Bottom)
        return region;
    if (coarse.nodes.empty())
        throw InvalidParameter("supports", "the grid has no nodes to hold");
    double lowest = heightOf(coarse.nodes.front(), up), highest = lowest;
    for (const Eigen::Vector3d& n : coarse.nodes) {
        lowest = std::min(lowest, heightOf(n, up));
        highest = std::max(highest, heightOf(n, up));
    }
    // (A height of more cells than any grid has is capped, not overflowed.)
    const int cells = std::max(1, int(std::lround(std::min(region.height / coarse.cellSize, 1e9))));
    const int bodyCells = int(std::lround((highest - lowest) / coarse.cellSize));
    if (cells >= bodyCells)
        throw InvalidParameter(
            "supports", "the bottom slab, " + std::to_string(cells) +
                            " coarse cell(s) high, would hold the whole body, which is " +
                            std::to_string(bodyCells) +
                            " cell(s) high along up: use more cells, or hold it with a box");
    // Exactly a node layer of the coarse lattice, so a nested grid has the same one.
    const Eigen::Vector3d u = upVector(up);
    return halfSpaceSupport((lowest + cells * coarse.cellSize) * u, u);
}

std::vector<int> fixedNodes(const std::vector<Eigen::Vector3d>& nodes,
                            const std::vector<SupportRegion>& regions, double tolerance) {
    std::vector<char> fixed(nodes.size(), 0);
    for (const SupportRegion& region : regions) {
        bool any = false;
        for (std::size_t i = 0; i < nodes.size(); ++i)
            if (region.contains(nodes[i], tolerance)) {
                fixed[i] = 1;
                any = true;
            }
        if (!any)
            throw InvalidParameter("supports", "the " + region.describe() +
                                                   " holds no grid node: move or enlarge it");
    }
    std::vector<int> out;
    for (std::size_t i = 0; i < nodes.size(); ++i)
        if (fixed[i])
            out.push_back(static_cast<int>(i));
    if (!nodes.empty() && out.size() == nodes.size())
        throw InvalidParameter("supports", "every grid node is fixed: nothing is left to move");
    return out;
}

std::vector<int> heldNodes(const HexGrid& grid, const std::vector<SupportRegion>& supports,
                           const HexGrid& coarse, UpAxis up) {
    std::vector<SupportRegion> world;
    world.reserve(supports.size());
    for (const SupportRegion& r : supports)
        world.push_back(worldRegion(r, coarse, up));
    return fixedNodes(grid.nodes, world, 1e-6 * grid.cellSize);
}

} // namespace sf
