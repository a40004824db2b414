#pragma once
// Skins and probes for the contact tests: a closed box skin tessellated with
// n x n quads a face, a box grid around it, and what a contact test asks of
// the deformed skin (is a point inside it, how far is it from it).
#include "BoxGrid.h"
#include "mesh/Embedding.h"
#include "mesh/IndexedMesh.h"
#include "mesh/MeshRepair.h"
#include "sim/contact/ProbeContact.h"
#include "mesh/TriangleGeometry.h"

#include <cmath>
#include <limits>

namespace sf::test {

// The surface of the box [0, size], n x n quads (2n^2 triangles) a face, outward, welded.
inline IndexedMesh boxSkin(const Eigen::Vector3d& size, int n) {
    IndexedMesh soup;
    auto quad = [&](const Eigen::Vector3d& o, const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                const Eigen::Vector3d p = o + u * i / n + v * j / n;
                const int b = static_cast<int>(soup.positions.size());
                soup.positions.insert(soup.positions.end(),
                                      {p, p + u / n, p + u / n + v / n, p + v / n});
                soup.triangles.push_back({b, b + 1, b + 2});
                soup.triangles.push_back({b, b + 2, b + 3});
            }
    };
    const Eigen::Vector3d x(size.x(), 0, 0), y(0, size.y(), 0), z(0, 0, size.z());
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    quad(zero, y, x); // bottom, facing -z
    quad(z, x, y);    // top
    quad(zero, x, z); // front, -y
    quad(y, z, x);    // back
    quad(zero, z, y); // left, -x
    quad(x, y, z);    // right
    RepairReport report;
    return repairMesh(soup, report);
}

inline std::vector<Eigen::Vector3d> deformedSkin(const Embedding& e, const Eigen::VectorXd& x) {
    std::vector<Eigen::Vector3d> s;
    embeddedPoints(e.weights, x, s);
    return s;
}

// Ray parity along a slightly tilted direction (no ray along a face or an edge).
inline bool insideSkin(const std::vector<Eigen::Vector3d>& s,
                       const std::vector<std::array<int, 3>>& triangles, const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = Eigen::Vector3d(0.1234, 0.2345, 1.0).normalized();
    int crossings = 0;
    for (const auto& t : triangles) {
        const Eigen::Vector3d e1 = s[t[1]] - s[t[0]], e2 = s[t[2]] - s[t[0]];
        const Eigen::Vector3d h = d.cross(e2);
        const double det = e1.dot(h);
        if (std::abs(det) < 1e-300)
            continue;
        const Eigen::Vector3d o = p - s[t[0]];
        const double u = o.dot(h) / det;
        const Eigen::Vector3d q = o.cross(e1);
        const double v = d.dot(q) / det;
        if (u < 0 || v < 0 || u + v > 1)
            continue;
        crossings += e2.dot(q) / det > 0;
    }
    return crossings % 2 == 1;
}

inline double distanceToSkin(const std::vector<Eigen::Vector3d>& s,
                             const std::vector<std::array<int, 3>>& triangles,
                             const Eigen::Vector3d& p) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : triangles)
        best = std::min(best, (closestPointOnTriangle(p, s[t[0]], s[t[1]], s[t[2]]).point - p).norm());
    return best;
}

inline Eigen::VectorXd flatten(const std::vector<Eigen::Vector3d>& nodes) {
    Eigen::VectorXd x(3 * nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i)
        x.segment<3>(3 * Eigen::Index(i)) = nodes[i];
    return x;
}

inline double meanEdgeLength(const IndexedMesh& m) {
    double sum = 0.0;
    for (const auto& t : m.triangles)
        for (int k = 0; k < 3; ++k)
            sum += (m.positions[t[k]] - m.positions[t[(k + 1) % 3]]).norm();
    return sum / (3.0 * double(m.triangles.size()));
}

} // namespace sf::test
