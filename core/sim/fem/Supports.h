#pragma once
// Where the object is held: regions whose grid nodes are fixed (Dirichlet
// conditions of both the coarse and the accurate model). A region is a box or
// a half-space; painted node sets come later with the GUI's paint tool.

#include "mesh/HexGrid.h"
#include "mesh/UpAxis.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace sf {

struct SupportRegion {
    enum class Kind { Box, HalfSpace };
    Kind kind = Kind::Box;
    // Box: the nodes within [a, b] (component-wise, a <= b).
    // HalfSpace: the nodes x with (x - a) . b <= 0, b the outward normal.
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();

    bool contains(const Eigen::Vector3d& x, double tolerance) const;
    std::string describe() const;
    bool operator==(const SupportRegion&) const = default;
};

SupportRegion boxSupport(const Eigen::Vector3d& min, const Eigen::Vector3d& max);
SupportRegion halfSpaceSupport(const Eigen::Vector3d& point, const Eigen::Vector3d& outwardNormal);
// The smallest box holding `points`, grown by `margin` on every side (a box picked
// on screen: the nodes the user framed, through the whole depth). Throws
// InvalidParameter for no points.
SupportRegion boxAround(const std::vector<Eigen::Vector3d>& points, double margin);
// The half-space holding the grid's lowest node layer along `up`: "fix the bottom".
SupportRegion bottomLayerSupport(const HexGrid& grid, UpAxis up);

// The sorted indices of the nodes inside any region. `tolerance` (absolute, e.g.
// a small fraction of the cell size) keeps nodes lying on a region's boundary.
// Throws InvalidParameter("supports", ...) when a region selects no node or when
// every node would be fixed (nothing left to move).
std::vector<int> fixedNodes(const std::vector<Eigen::Vector3d>& nodes,
                            const std::vector<SupportRegion>& regions, double tolerance);

} // namespace sf
