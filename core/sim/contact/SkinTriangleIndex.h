#pragma once
// A spatial index over the skin's triangles that follows the grid carrying
// the skin, so that finding the triangles near the tool costs what the
// contact costs, not what the skin costs.
//
// Built once in reference space: the triangles are split by their centres
// into leaves of a few triangles (a bounding-volume hierarchy, also used for
// closest-point queries on the reference skin). A skin vertex is the trilinear
// image of its local coordinates in its element, so the vertices of a leaf
// lie, in any deformed state, inside the hull of the images of the corners of
// their local-coordinate box in each element that carries them; a triangle
// lies inside the hull of its vertices. Leaves carried by the same elements
// form a cluster, bounded by the union of those elements' node boxes.
//
// Per query, then: the node box of every element (cheap: the coarse grid is
// small), a box test per cluster, and the leaves and triangles of the clusters
// near the tool only. A leaf's box is computed only when bounds on it from the
// elements' affine parts and a bound on the rest leave open whether it
// reaches the tool, and only until one of its corners does.

#include "mesh/Embedding.h"
#include "mesh/IndexedMesh.h"

#include <Eigen/Geometry>

#include <array>
#include <limits>
#include <vector>

namespace sf {

class SkinTriangleIndex {
public:
    // `restSkin`: reference positions and triangles; `embedding` of those
    // positions in the grid whose elements (node indices) are `elements`.
    SkinTriangleIndex(const IndexedMesh& restSkin, const Embedding& embedding,
                      const std::vector<std::array<int, 8>>& elements);

    // Appends to `out` every triangle that may come within `radius` of
    // `centre` for node positions `x` (a superset, never missing one).
    // Allocates nothing once `out` and the scratch have grown.
    void query(const Eigen::VectorXd& x, const Eigen::Vector3d& centre, double radius,
               std::vector<int>& out);

    // The closest point on the reference skin to `p`, and its triangle.
    struct ReferencePoint {
        Eigen::Vector3d point = Eigen::Vector3d::Zero();
        int triangle = -1;
    };
    ReferencePoint closestReferencePoint(const Eigen::Vector3d& p) const;

    int leafCount() const { return int(leafStart_.size()) - 1; }
    int clusterCount() const { return int(clusterLeafStart_.size()) - 1; }

private:
    struct Carrier { // the local-coordinate box of a leaf's vertices in one element
        int element;
        Eigen::Vector3d lo, hi;
    };
    struct BvhNode { // reference space; a leaf when `leaf` >= 0
        Eigen::AlignedBox3d box;
        int left = -1, right = -1, leaf = -1;
    };
    // An element's trilinear map in query `query`, x(u) = origin + axes u + bend(u),
    // where bend(u) (the terms in uv, uw, vw and uvw) lies in [bendLo, bendHi]
    // over the unit cube, widened by the round-off of the two ways of computing
    // a box.
    struct ElementMap {
        Eigen::Vector3d origin;
        Eigen::Matrix3d axes;
        Eigen::Vector3d bendLo, bendHi;
        long query = -1;
    };

    int build(std::vector<int>& triangles, int begin, int end, int depth);
    void addLeaf(const std::vector<int>& triangles, int begin, int end);
    void buildClusters();
    template <typename Visit>
    bool visitCorners(const Eigen::VectorXd& x, const Carrier& c, Visit&& visit) const;
    Eigen::AlignedBox3d deformedBox(const Eigen::VectorXd& x, const Carrier& c) const;
    struct MapBounds { // see mapBounds
        double lo[3], hi[3], gapAtMost[3];
    };
    MapBounds mapBounds(const Carrier& c, const Eigen::Vector3d& centre) const;
    bool leafNear(const Eigen::VectorXd& x, int leaf, const Eigen::Vector3d& centre, double r2) const;
    const Eigen::AlignedBox3d& elementBox(const Eigen::VectorXd& x, int e);
    void refreshElementSides(const Eigen::VectorXd& x, const Eigen::Vector3d& centre, double radius);
    void refreshElementMap(const Eigen::VectorXd& x, int e);

    const IndexedMesh& skin_;
    const Embedding& embedding_;
    const std::vector<std::array<int, 8>>& elements_;
    std::vector<BvhNode> bvh_;
    std::vector<int> leafStart_{0}, leafTriangles_;   // CSR: leaf -> triangles
    std::vector<int> carrierStart_{0};                // CSR: leaf -> carriers
    std::vector<Carrier> carriers_;
    std::vector<int> clusterLeafStart_{0}, clusterLeaves_;       // CSR: cluster -> leaves
    std::vector<int> clusterElementStart_{0}, clusterElements_;  // CSR: cluster -> elements
    std::vector<Carrier> elementReach_; // per element: [0,1]^3 and its vertices' local coordinates
    // Per query, of the elements near the tool: their deformed boxes (when
    // computed: elementBoxQuery_) and maps; and of all, the sides of the
    // tool's slabs they lie beyond (see refreshElementSides).
    long queries_ = 0;
    std::vector<Eigen::AlignedBox3d> elementBoxes_;
    std::vector<long> elementBoxQuery_;
    std::vector<ElementMap> elementMaps_;
    std::vector<unsigned char> elementSides_, nodeSides_;
    bool localInUnitCube_ = true; // as embedPoints leaves them: the maps' bound holds
};

} // namespace sf
