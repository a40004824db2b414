#include "mesh/TriangleTree.h"

#include "mesh/TriangleGeometry.h"

#include <algorithm>
#include <cassert>
#include <limits>

namespace sf {
namespace {

constexpr int kLeafSize = 4;

double boxSquaredDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& min,
                          const Eigen::Vector3d& max) {
    const Eigen::Vector3d outside = (min - p).cwiseMax(p - max).cwiseMax(0.0);
    return outside.squaredNorm();
}

} // namespace

TriangleTree::TriangleTree(const IndexedMesh& mesh) : mesh_(mesh) {
    assert(!mesh.triangles.empty());
    const int n = int(mesh.triangles.size());
    order_.resize(std::size_t(n));
    centroids_.resize(std::size_t(n));
    for (int t = 0; t < n; ++t) {
        order_[std::size_t(t)] = t;
        const auto& tri = mesh.triangles[std::size_t(t)];
        centroids_[std::size_t(t)] =
            (mesh.positions[std::size_t(tri[0])] + mesh.positions[std::size_t(tri[1])] +
             mesh.positions[std::size_t(tri[2])]) /
            3.0;
    }
    nodes_.reserve(std::size_t(2 * n / kLeafSize + 2));
    build(0, n);
}

// Splits at the median centroid along the box's longest axis.
int TriangleTree::build(int first, int count) {
    const int index = int(nodes_.size());
    nodes_.emplace_back();
    Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d max = -min;
    for (int i = first; i < first + count; ++i)
        for (int v : mesh_.triangles[std::size_t(order_[std::size_t(i)])]) {
            min = min.cwiseMin(mesh_.positions[std::size_t(v)]);
            max = max.cwiseMax(mesh_.positions[std::size_t(v)]);
        }
    nodes_[std::size_t(index)].min = min;
    nodes_[std::size_t(index)].max = max;
    if (count <= kLeafSize) {
        nodes_[std::size_t(index)].first = first;
        nodes_[std::size_t(index)].count = count;
        return index;
    }
    int axis = 0;
    (max - min).maxCoeff(&axis);
    const auto begin = order_.begin() + first;
    std::nth_element(begin, begin + count / 2, begin + count, [&](int a, int b) {
        return centroids_[std::size_t(a)][axis] < centroids_[std::size_t(b)][axis];
    });
    const int left = build(first, count / 2);
    const int right = build(first + count / 2, count - count / 2);
    nodes_[std::size_t(index)].left = left;
    nodes_[std::size_t(index)].right = right;
    return index;
}

double TriangleTree::triangleDistance(int triangle, const Eigen::Vector3d& p) const {
    const auto& t = mesh_.triangles[std::size_t(triangle)];
    const auto& x = mesh_.positions;
    return (closestPointOnTriangle(p, x[std::size_t(t[0])], x[std::size_t(t[1])],
                                   x[std::size_t(t[2])]).point -
            p)
        .squaredNorm();
}

// Branch and bound: the nearer child first, a subtree skipped when its box is
// farther than the best triangle so far.
double TriangleTree::squaredDistance(const Eigen::Vector3d& p) const {
    double best = std::numeric_limits<double>::infinity();
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[std::size_t(stack[--top])];
        if (boxSquaredDistance(p, node.min, node.max) >= best)
            continue;
        if (node.left < 0) {
            for (int i = node.first; i < node.first + node.count; ++i)
                best = std::min(best, triangleDistance(order_[std::size_t(i)], p));
            continue;
        }
        const Node& l = nodes_[std::size_t(node.left)];
        const Node& r = nodes_[std::size_t(node.right)];
        const bool leftNearer =
            boxSquaredDistance(p, l.min, l.max) < boxSquaredDistance(p, r.min, r.max);
        stack[top++] = leftNearer ? node.right : node.left;
        stack[top++] = leftNearer ? node.left : node.right;
    }
    return best;
}

} // namespace sf
