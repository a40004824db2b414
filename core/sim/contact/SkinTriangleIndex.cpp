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
      elementBoxes_(elements.size()), elementBoxQuery_(elements.size(), -1),
      elementMaps_(elements.size()), elementSides_(elements.size()) {
    for (std::size_t e = 0; e < elements.size(); ++e)
        elementReach_.push_back({int(e), Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()});
    for (std::size_t v = 0; v < embedding.local.size(); ++v) {
        localInUnitCube_ = localInUnitCube_ && (embedding.local[v].array() >= 0.0).all() &&
                           (embedding.local[v].array() <= 1.0).all();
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

// The trilinear images of the corners of the carrier's local box, to `visit`
// until it returns true (then true). Their box holds the carrier's skin: the
// map restricted to that box is trilinear in the box's own coordinates, so
// every point of it is a convex combination of those images.
template <typename Visit>
bool SkinTriangleIndex::visitCorners(const Eigen::VectorXd& x, const Carrier& c,
                                     Visit&& visit) const {
    const auto& nodes = elements_[std::size_t(c.element)];
    auto node = [&](int dx, int dy, int dz) -> Eigen::Vector3d {
        return x.segment<3>(3 * nodes[std::size_t(cornerIndex(dx, dy, dz))]);
    };
    if (isUnitBox(c.lo, c.hi)) {
        for (int n : nodes)
            if (visit(Eigen::Vector3d(x.segment<3>(3 * n))))
                return true;
        return false;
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
            if (visit(Eigen::Vector3d((1 - c.lo.z()) * z0 + c.lo.z() * z1)) ||
                visit(Eigen::Vector3d((1 - c.hi.z()) * z0 + c.hi.z() * z1)))
                return true;
        }
    }
    return false;
}

Eigen::AlignedBox3d SkinTriangleIndex::deformedBox(const Eigen::VectorXd& x,
                                                   const Carrier& c) const {
    Eigen::AlignedBox3d box;
    visitCorners(x, c, [&](const Eigen::Vector3d& p) {
        box.extend(p);
        return false;
    });
    return box;
}

// Bounds on deformedBox(c) from the element's map, about `centre`. Along each
// axis the affine part spans [middle - extent, middle + extent] over the
// carrier's box and the rest adds [bendLo, bendHi]: the box lies within
// [middle - extent + bendLo, middle + extent + bendHi], and reaches at least
// below middle - extent + bendHi and above middle + extent + bendLo, so its
// gap from the centre is at most the gap beyond those two. The map's bound
// holds inside the unit cube only.
SkinTriangleIndex::MapBounds SkinTriangleIndex::mapBounds(const Carrier& c,
                                                          const Eigen::Vector3d& centre) const {
    const ElementMap& map = elementMaps_[std::size_t(c.element)];
    const Eigen::Vector3d mid = 0.5 * (c.lo + c.hi), half = 0.5 * (c.hi - c.lo);
    MapBounds bounds;
    for (int k = 0; k < 3; ++k) {
        const double middle = map.origin[k] + map.axes(k, 0) * mid[0] + map.axes(k, 1) * mid[1] +
                              map.axes(k, 2) * mid[2];
        const double extent = std::abs(map.axes(k, 0)) * half[0] + std::abs(map.axes(k, 1)) * half[1] +
                              std::abs(map.axes(k, 2)) * half[2];
        bounds.lo[k] = middle - extent + map.bendLo[k];
        bounds.hi[k] = middle + extent + map.bendHi[k];
        const double below = middle - extent + map.bendHi[k], above = middle + extent + map.bendLo[k];
        bounds.gapAtMost[k] = std::max(std::max(below - centre[k], centre[k] - above), 0.0);
    }
    return bounds;
}

// An element's carried skin lies in the image of its local-coordinate reach:
// the unit cube (its node box) unless some vertex's coordinates lie outside.
const Eigen::AlignedBox3d& SkinTriangleIndex::elementBox(const Eigen::VectorXd& x, int e) {
    if (elementBoxQuery_[std::size_t(e)] != queries_) {
        elementBoxes_[std::size_t(e)] = deformedBox(x, elementReach_[std::size_t(e)]);
        elementBoxQuery_[std::size_t(e)] = queries_;
    }
    return elementBoxes_[std::size_t(e)];
}

// Per element, the sides of the slabs |x_k - centre_k| <= radius (k = x, y,
// z) that all its nodes lie beyond: bit 2k below, bit 2k + 1 above. A cluster
// whose elements all lie beyond the same side is farther than `radius`, its
// box unneeded. None for an element whose skin reaches beyond its nodes.
void SkinTriangleIndex::refreshElementSides(const Eigen::VectorXd& x, const Eigen::Vector3d& centre,
                                            double radius) {
    const double reach = (1.0 + 1e-12) * radius; // clear of the box test's round-off
    nodeSides_.resize(std::size_t(x.size() / 3));
    for (std::size_t i = 0; i < nodeSides_.size(); ++i) {
        unsigned sides = 0;
        for (int k = 0; k < 3; ++k) {
            const double d = x[Eigen::Index(3 * i) + k] - centre[k];
            sides |= (d < -reach ? 1u : 0u) << (2 * k);
            sides |= (d > reach ? 1u : 0u) << (2 * k + 1);
        }
        nodeSides_[i] = static_cast<unsigned char>(sides);
    }
    for (std::size_t e = 0; e < elements_.size(); ++e) {
        unsigned sides = isUnitBox(elementReach_[e].lo, elementReach_[e].hi) ? 0x3fu : 0u;
        for (int n : elements_[e])
            sides &= nodeSides_[std::size_t(n)];
        elementSides_[e] = static_cast<unsigned char>(sides);
    }
}

void SkinTriangleIndex::refreshElementMap(const Eigen::VectorXd& x, int e) {
    const auto& nodes = elements_[std::size_t(e)];
    auto node = [&](int dx, int dy, int dz) -> Eigen::Vector3d {
        return x.segment<3>(3 * nodes[std::size_t(cornerIndex(dx, dy, dz))]);
    };
    const Eigen::Vector3d n000 = node(0, 0, 0), n100 = node(1, 0, 0), n010 = node(0, 1, 0),
                          n001 = node(0, 0, 1), n110 = node(1, 1, 0), n101 = node(1, 0, 1),
                          n011 = node(0, 1, 1), n111 = node(1, 1, 1);
    ElementMap& map = elementMaps_[std::size_t(e)];
    map.origin = n000;
    map.axes << n100 - n000, n010 - n000, n001 - n000;
    // Each of uv, uw, vw and uvw lies in [0, 1] inside the unit cube.
    const Eigen::Vector3d bend[4] = {n110 - n100 - n010 + n000, n101 - n100 - n001 + n000,
                                     n011 - n010 - n001 + n000,
                                     n111 - n110 - n101 - n011 + n100 + n010 + n001 - n000};
    // The round-off of either box is a few units in the last place of the coordinates.
    const Eigen::AlignedBox3d& box = elementBox(x, e);
    const double slack = 1e-12 * box.min().cwiseAbs().cwiseMax(box.max().cwiseAbs()).maxCoeff();
    map.bendLo = map.bendHi = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& b : bend) {
        map.bendLo += b.cwiseMin(0.0);
        map.bendHi += b.cwiseMax(0.0);
    }
    map.bendLo.array() -= slack;
    map.bendHi.array() += slack;
    map.query = queries_;
}

// Whether the leaf's box reaches within sqrt(r2) of `centre`: from its
// carriers' map bounds unless the distance lies between theirs, else as soon
// as one of its corners does.
bool SkinTriangleIndex::leafNear(const Eigen::VectorXd& x, int leaf, const Eigen::Vector3d& centre,
                                 double r2) const {
    const int begin = carrierStart_[std::size_t(leaf)], end = carrierStart_[std::size_t(leaf) + 1];
    if (localInUnitCube_) {
        // The leaf's box, as bounded by its carriers' map bounds.
        constexpr double huge = std::numeric_limits<double>::max();
        double lo[3] = {huge, huge, huge}, hi[3] = {-huge, -huge, -huge};
        double gapAtMost[3] = {huge, huge, huge};
        // Clear of the round-off of summing the squares in another order.
        const double near = (1.0 - 1e-12) * r2, far = (1.0 + 1e-12) * r2;
        for (int c = begin; c < end; ++c) {
            const MapBounds b = mapBounds(carriers_[std::size_t(c)], centre);
            double atMost = 0.0;
            for (int k = 0; k < 3; ++k) {
                lo[k] = std::min(lo[k], b.lo[k]);
                hi[k] = std::max(hi[k], b.hi[k]);
                gapAtMost[k] = std::min(gapAtMost[k], b.gapAtMost[k]);
                atMost += gapAtMost[k] * gapAtMost[k];
            }
            if (atMost < near) // each carrier's bound holds for the whole leaf
                return true;
        }
        double atLeast = 0.0;
        for (int k = 0; k < 3; ++k) {
            const double gap = std::max(std::max(lo[k] - centre[k], centre[k] - hi[k]), 0.0);
            atLeast += gap * gap;
        }
        if (atLeast > far)
            return false;
    }
    Eigen::AlignedBox3d box;
    for (int c = begin; c < end; ++c)
        if (visitCorners(x, carriers_[std::size_t(c)], [&](const Eigen::Vector3d& p) {
                box.extend(p);
                return (p - centre).squaredNorm() <= r2;
            }))
            return true;
    return squaredDistance(box, centre) <= r2;
}

void SkinTriangleIndex::query(const Eigen::VectorXd& x, const Eigen::Vector3d& centre,
                              double radius, std::vector<int>& out) {
    ++queries_;
    refreshElementSides(x, centre, radius);
    const double r2 = radius * radius;
    for (int cluster = 0; cluster < clusterCount(); ++cluster) {
        const int begin = clusterElementStart_[std::size_t(cluster)],
                  end = clusterElementStart_[std::size_t(cluster) + 1];
        unsigned sides = 0x3fu;
        for (int k = begin; k < end; ++k)
            sides &= elementSides_[std::size_t(clusterElements_[std::size_t(k)])];
        if (sides != 0)
            continue;
        Eigen::AlignedBox3d box;
        for (int k = begin; k < end; ++k)
            box.extend(elementBox(x, clusterElements_[std::size_t(k)]));
        if (squaredDistance(box, centre) > r2)
            continue;
        for (int k = clusterElementStart_[std::size_t(cluster)];
             k < clusterElementStart_[std::size_t(cluster) + 1]; ++k) {
            const int e = clusterElements_[std::size_t(k)];
            if (elementMaps_[std::size_t(e)].query != queries_)
                refreshElementMap(x, e);
        }
        for (int k = clusterLeafStart_[std::size_t(cluster)];
             k < clusterLeafStart_[std::size_t(cluster) + 1]; ++k) {
            const int leaf = clusterLeaves_[std::size_t(k)];
            if (leafNear(x, leaf, centre, r2))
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
