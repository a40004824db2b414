#include "sim/fem/Supports.h"

#include "common/Error.h"

#include <algorithm>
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
    if (kind == Kind::Box)
        return (x.array() >= a.array() - tolerance).all() &&
               (x.array() <= b.array() + tolerance).all();
    return (x - a).dot(b.normalized()) <= tolerance;
}

std::string SupportRegion::describe() const {
    if (kind == Kind::Box)
        return "box " + vectorText(a) + " to " + vectorText(b);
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

SupportRegion bottomLayerSupport(const HexGrid& grid, UpAxis up) {
    if (grid.nodes.empty())
        throw InvalidParameter("supports", "the grid has no nodes to hold");
    double lowest = heightOf(grid.nodes.front(), up);
    for (const Eigen::Vector3d& n : grid.nodes)
        lowest = std::min(lowest, heightOf(n, up));
    // A quarter cell above the lowest layer: that layer, and nothing of the next.
    const Eigen::Vector3d u = upVector(up);
    return halfSpaceSupport((lowest + 0.25 * grid.cellSize) * u, u);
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

} // namespace sf
