#include "sim/contact/SkinTriangleIndex.h"

#include "mesh/TriangleGeometry.h"

#include <algorithm>
#include <limits>
#include <map>

namespace sf {
namespace {

constexpr int kLeafTriangles = 8;

// The element's node at corner offsets (dx, dy, dz), in kHexCorners order.
int cornerIndex(int dx, int dy, int dz) { return 4 * dz + (dy ? (dx ? 2 : 3) : (dx ? 1 : 0)); }

bool isUnitBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    return lo == Eigen::Vector3d::Zero() && hi == Eigen::Vector3d::Ones();
}

double squaredDistance(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& p) {
    return (p.cwiseMax(box.min()).cwiseMin(box.max()) - p).squaredNorm();
}

} // namespace

SkinTriangleIndex::SkinTriangleIndex(const IndexedMesh& restSkin, const Embedding& embedding,
                                     const std::vector<std::array<int, 8>>& elements)
    : skin_(restSkin), embedding_(embedding), elements_(elements),
      elementBoxes_(elements.size()) {
    for (std::size_t e = 0; e < elements.size(); ++e)
        elementReach_.push_back({int(e), Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()});
    for (std::size_t v = 0; v < embedding.local.size(); ++v) {
        Carrier& reach = elementReach_[std::size_t(embedding.elementOf[v])];
        reach.lo = reach.lo.cwiseMin(embedding.local[v]);
        reach.hi = reach.hi.cwiseMax(embedding.local[v]);
    }
    std::vector<int> triangles(restSkin.triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t)
        triangles[t] = int(t);
    if (!triangles.empty())
        build(triangles, 0, int(triangles.size()), 0);
    buildClusters();
}

// Median split along the longest axis of the triangles' centres.
int SkinTriangleIndex::build(std::vector<int>& triangles, int begin, int end, int depth) {
    auto centre = [&](int t) {
        const auto& tri = skin_.triangles[std::size_t(t)];
        return Eigen::Vector3d((skin_.positions[tri[0]] + skin_.positions[tri[1]] +
                                skin_.positions[tri[2]]) / 3.0);
    };
    const int node = int(bvh_.size());
    bvh_.emplace_back();
    Eigen::AlignedBox3d box, centres;
    for (int i = begin; i < end; ++i) {
        for (int v : skin_.triangles[std::size_t(triangles[std::size_t(i)])])
            box.extend(skin_.positions[std::size_t(v)]);
        centres.extend(centre(triangles[std::size_t(i)]));
    }
    bvh_[std::size_t(node)].box = box;
    if (end - begin <= kLeafTriangles || depth > 60) {
        bvh_[std::size_t(node)].leaf = leafCount();
        addLeaf(triangles, begin, end);
        return node;
    }
    int axis = 0;
    centres.sizes().maxCoeff(&axis);
    const int middle = (begin + end) / 2;
    std::nth_element(triangles.begin() + begin, triangles.begin() + middle, triangles.begin() + end,
                     [&](int a, int b) { return centre(a)[axis] < centre(b)[axis]; });
    const int left = build(triangles, begin, middle, depth + 1);
    const int right = build(triangles, middle, end, depth + 1);
    bvh_[std::size_t(node)].left = left;
    bvh_[std::size_t(node)].right = right;
    return node;
}

// A leaf's triangles and, per element carrying one of their vertices, the box
// of those vertices' local coordinates.
void SkinTriangleIndex::addLeaf(const std::vector<int>& triangles, int begin, int end) {
    const std::size_t firstCarrier = carriers_.size();
    for (int i = begin; i < end; ++i) {
        const int t = triangles[std::size_t(i)];
        leafTriangles_.push_back(t);
        for (int v : skin_.triangles[std::size_t(t)]) {
            const int e = embedding_.elementOf[std::size_t(v)];
            const Eigen::Vector3d& local = embedding_.local[std::size_t(v)];
            auto it = std::find_if(carriers_.begin() + std::ptrdiff_t(firstCarrier), carriers_.end(),
                                   [e](const Carrier& c) { return c.element == e; });
            if (it == carriers_.end())
                carriers_.push_back({e, local, local});
            else {
                it->lo = it->lo.cwiseMin(local);
                it->hi = it->hi.cwiseMax(local);
            }
        }
    }
    std::sort(carriers_.begin() + std::ptrdiff_t(firstCarrier), carriers_.end(),
              [](const Carrier& a, const Carrier& b) { return a.element < b.element; });
    leafStart_.push_back(int(leafTriangles_.size()));
    carrierStart_.push_back(int(carriers_.size()));
}

// Leaves carried by the same set of elements share a cluster.
void SkinTriangleIndex::buildClusters() {
    std::map<std::vector<int>, std::vector<int>> byElements;
    for (int leaf = 0; leaf < leafCount(); ++leaf) {
        std::vector<int> key;
        for (int c = carrierStart_[std::size_t(leaf)]; c < carrierStart_[std::size_t(leaf) + 1]; ++c)
            key.push_back(carriers_[std::size_t(c)].element);
        byElements[key].push_back(leaf);
    }
    for (const auto& [elements, leaves] : byElements) {
        clusterElements_.insert(clusterElements_.end(), elements.begin(), elements.end());
        clusterElementStart_.push_back(int(clusterElements_.size()));
        clusterLeaves_.insert(clusterLeaves_.end(), leaves.begin(), leaves.end());
        clusterLeafStart_.push_back(int(clusterLeaves_.size()));
    }
}

// The box of the trilinear images of the corners of the carrier's local box:
// the map restricted to that box is trilinear in the box's own coordinates,
// so every point of it is a convex combination of those images.
Eigen::AlignedBox3d SkinTriangleIndex::deformedBox(const Eigen::VectorXd& x,
                                                   const Carrier& c) const {
    const auto& nodes = elements_[std::size_t(c.element)];
    auto node = [&](int dx, int dy, int dz) -> Eigen::Vector3d {
        return x.segment<3>(3 * nodes[std::size_t(cornerIndex(dx, dy, dz))]);
    };
    Eigen::AlignedBox3d box;
    if (isUnitBox(c.lo, c.hi)) {
        for (int n : nodes)
            box.extend(Eigen::Vector3d(x.segment<3>(3 * n)));
        return box;
    }
    for (int i = 0; i < 2; ++i) {
        const double u = i ? c.hi.x() : c.lo.x();
        Eigen::Vector3d alongX[2][2]; // [y][z]
        for (int y = 0; y < 2; ++y)
            for (int z = 0; z < 2; ++z)
                alongX[y][z] = (1 - u) * node(0, y, z) + u * node(1, y, z);
        for (int j = 0; j < 2; ++j) {
            const double v = j ? c.hi.y() : c.lo.y();
            const Eigen::Vector3d z0 = (1 - v) * alongX[0][0] + v * alongX[1][0];
            const Eigen::Vector3d z1 = (1 - v) * alongX[0][1] + v * alongX[1][1];
            box.extend(Eigen::Vector3d((1 - c.lo.z()) * z0 + c.lo.z() * z1));
            box.extend(Eigen::Vector3d((1 - c.hi.z()) * z0 + c.hi.z() * z1));
        }
    }
    return box;
}

// An element's carried skin lies in the image of its local-coordinate reach:
// the unit cube (its node box) unless some vertex's coordinates lie outside.
void SkinTriangleIndex::refreshElementBoxes(const Eigen::VectorXd& x) {
    for (std::size_t e = 0; e < elements_.size(); ++e)
        elementBoxes_[e] = deformedBox(x, elementReach_[e]);
}

void SkinTriangleIndex::query(const Eigen::VectorXd& x, const Eigen::Vector3d& centre,
                              double radius, std::vector<int>& out) {
    refreshElementBoxes(x);
    const double r2 = radius * radius;
    for (int cluster = 0; cluster < clusterCount(); ++cluster) {
        Eigen::AlignedBox3d box;
        for (int k = clusterElementStart_[std::size_t(cluster)];
             k < clusterElementStart_[std::size_t(cluster) + 1]; ++k)
            box.extend(elementBoxes_[std::size_t(clusterElements_[std::size_t(k)])]);
        if (squaredDistance(box, centre) > r2)
            continue;
        for (int k = clusterLeafStart_[std::size_t(cluster)];
             k < clusterLeafStart_[std::size_t(cluster) + 1]; ++k) {
            const int leaf = clusterLeaves_[std::size_t(k)];
            Eigen::AlignedBox3d leafBox;
            for (int c = carrierStart_[std::size_t(leaf)]; c < carrierStart_[std::size_t(leaf) + 1];
                 ++c)
                leafBox.extend(deformedBox(x, carriers_[std::size_t(c)]));
            if (squaredDistance(leafBox, centre) > r2)
                continue;
            out.insert(out.end(), leafTriangles_.begin() + leafStart_[std::size_t(leaf)],
                       leafTriangles_.begin() + leafStart_[std::size_t(leaf) + 1]);
        }
    }
}

// Branch and bound over the reference hierarchy, nearer child first.
SkinTriangleIndex::ReferencePoint
SkinTriangleIndex::closestReferencePoint(const Eigen::Vector3d& p) const {
    ReferencePoint best;
    double bestDistance = std::numeric_limits<double>::infinity();
    if (bvh_.empty())
        return best;
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const BvhNode& node = bvh_[std::size_t(stack[--top])];
        if (squaredDistance(node.box, p) >= bestDistance)
            continue;
        if (node.leaf >= 0) {
            for (int k = leafStart_[std::size_t(node.leaf)]; k < leafStart_[std::size_t(node.leaf) + 1];
                 ++k) {
                const int t = leafTriangles_[std::size_t(k)];
                const auto& tri = skin_.triangles[std::size_t(t)];
                const ClosestPoint q = closestPointOnTriangle(p, skin_.positions[tri[0]],
                                                              skin_.positions[tri[1]],
                                                              skin_.positions[tri[2]]);
                const double d = (q.point - p).squaredNorm();
                if (d < bestDistance) {
                    bestDistance = d;
                    best = {q.point, t};
                }
            }
            continue;
        }
        const double dl = squaredDistance(bvh_[std::size_t(node.left)].box, p);
        const double dr = squaredDistance(bvh_[std::size_t(node.right)].box, p);
        // Push the farther child first, so the nearer one is visited first.
        stack[top++] = dl <= dr ? node.right : node.left;
        stack[top++] = dl <= dr ? node.left : node.right;
    }
    return best;
}

} // namespace sf
