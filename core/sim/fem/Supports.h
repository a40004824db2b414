#pragma once
// Where the object is held: regions whose grid nodes are fixed (Dirichlet
// conditions of both the coarse and the accurate model). A region is a box, a
// half-space, or the bottom slab of the body; painted node sets come later with
// the GUI's paint tool. Every region is one place in world space, resolved on
// both grids (heldNodes), so that both models hold the same part of the body.

#include "mesh/HexGrid.h"
#include "mesh/UpAxis.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace sf {

struct SupportRegion {
    enum class Kind { Box, HalfSpace, Bottom };
    Kind kind = Kind::Box;
    // Box: the nodes within [a, b] (component-wise, a <= b).
    // HalfSpace: the nodes x with (x - a) . b <= 0, b the outward normal.
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    // Bottom: the slab of the body from the coarse grid's lowest node layer
    // along up to `height` above it, rounded to whole coarse cells, at least
    // one (0: one cell). Its top is then a node layer of the coarse grid, which
    // a grid nested in it shares: both models hold exactly the same cells.
    double height = 0.0;

    // Box and HalfSpace only: a Bottom region is placed by worldRegion().
    bool contains(const Eigen::Vector3d& x, double tolerance) const;
    std::string name() const;     // in words: "bottom slab, one coarse cell", "box", "half-space"
    std::string describe() const; // with its coordinates
    bool operator==(const SupportRegion&) const = default;
};

SupportRegion boxSupport(const Eigen::Vector3d& min, const Eigen::Vector3d& max);
SupportRegion halfSpaceSupport(const Eigen::Vector3d& point, const Eigen::Vector3d& outwardNormal);
// The smallest box holding `points`, grown by `margin` on every side (a box picked
// on screen: the nodes the user framed, through the whole depth). Throws
// InvalidParameter for no points.
SupportRegion boxAround(const std::vector<Eigen::Vector3d>& points, double margin);
// "Fix the bottom": the bottom slab, `height` high (0: one coarse cell). Throws
// InvalidParameter for a negative or non-finite height.
SupportRegion bottomSupport(double height = 0.0);

// The region in world space for the coarse grid `coarse`: a Bottom slab becomes
// the half-space below its top node layer; boxes and half-spaces are as they
// are. Throws InvalidParameter when the slab would hold the whole body.
SupportRegion worldRegion(const SupportRegion& region, const HexGrid& coarse, UpAxis up);

// The sorted indices of the nodes inside any region (in world space). `tolerance`
// (absolute, e.g. a small fraction of the cell size) keeps nodes lying on a
// region's boundary. Throws InvalidParameter("supports", ...) when a region
// selects no node or when every node would be fixed (nothing left to move).
std::vector<int> fixedNodes(const std::vector<Eigen::Vector3d>& nodes,
                            const std::vector<SupportRegion>& regions, double tolerance);

// The nodes of `grid` (the coarse grid itself or one nested in it) that the
// project's supports hold, the supports having been set on the coarse grid
// `coarse`; nodes on a region's boundary (within a millionth of `grid`'s cell)
// count as inside. Throws as fixedNodes() and worldRegion().
std::vector<int> heldNodes(const HexGrid& grid, const std::vector<SupportRegion>& supports,
                           const HexGrid& coarse, UpAxis up);

} // namespace sf
