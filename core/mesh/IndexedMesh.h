#pragma once
// The skin as stored: reference positions and triangles, indices into positions.
// It is what the project file keeps (exactly), and what SurfaceMesh is built from.

#include <Eigen/Core>

#include <array>
#include <vector>

namespace sf {

struct BoundingBox {
    Eigen::Vector3d min = Eigen::Vector3d::Constant(0.0);
    Eigen::Vector3d max = Eigen::Vector3d::Constant(0.0);
    double diagonal() const { return (max - min).norm(); }
};

struct IndexedMesh {
    std::vector<Eigen::Vector3d> positions;
    std::vector<std::array<int, 3>> triangles;

    bool empty() const { return triangles.empty(); }
    BoundingBox bounds() const;
    bool operator==(const IndexedMesh& other) const = default;
};

} // namespace sf
