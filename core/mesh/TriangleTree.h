#pragma once
// A bounding-volume hierarchy over a mesh's triangles, for the closest point on
// the surface to a query point (what the Hausdorff distance between two skins
// asks once per vertex). Built once; queries are exact and thread-safe.

#include "mesh/IndexedMesh.h"

#include <Eigen/Core>
#include <vector>

namespace sf {

class TriangleTree {
public:
    // `mesh` must outlive the tree; it must have at least one triangle.
    explicit TriangleTree(const IndexedMesh& mesh);

    // The squared distance from p to the closest point on the mesh's surface.
    double squaredDistance(const Eigen::Vector3d& p) const;

private:
    struct Node {
        Eigen::Vector3d min, max;
        int first = 0, count = 0;  // a leaf: triangles order_[first, first + count)
        int left = -1, right = -1; // an inner node: its children
    };

    int build(int first, int count);
    double triangleDistance(int triangle, const Eigen::Vector3d& p) const;

    const IndexedMesh& mesh_;
    std::vector<int> order_;
    std::vector<Eigen::Vector3d> centroids_;
    std::vector<Node> nodes_;
};

} // namespace sf
