#include "mesh/OutwardNormals.h"

#include <Eigen/Geometry>

#include <numeric>

namespace sf {

std::vector<double> outwardSigns(const IndexedMesh& skin) {
    std::vector<int> parent(skin.positions.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto root = [&](int v) {
        while (parent[std::size_t(v)] != v)
            v = parent[std::size_t(v)] = parent[std::size_t(parent[std::size_t(v)])];
        return v;
    };
    for (const auto& t : skin.triangles) {
        parent[std::size_t(root(t[1]))] = root(t[0]);
        parent[std::size_t(root(t[2]))] = root(t[0]);
    }
    const Eigen::Vector3d origin = 0.5 * (skin.bounds().min + skin.bounds().max);
    std::vector<double> volume(skin.positions.size(), 0.0);
    for (const auto& t : skin.triangles) {
        const Eigen::Vector3d a = skin.positions[t[0]] - origin, b = skin.positions[t[1]] - origin,
                              c = skin.positions[t[2]] - origin;
        volume[std::size_t(root(t[0]))] += a.dot(b.cross(c));
    }
    std::vector<double> sign(skin.triangles.size());
    for (std::size_t t = 0; t < sign.size(); ++t)
        sign[t] = volume[std::size_t(root(skin.triangles[t][0]))] < 0.0 ? -1.0 : 1.0;
    return sign;
}

namespace {

// Twice the area times the outward normal, per triangle.
std::vector<Eigen::Vector3d> outwardAreaVectors(const IndexedMesh& skin) {
    const std::vector<double> sign = outwardSigns(skin);
    std::vector<Eigen::Vector3d> area(skin.triangles.size());
    for (std::size_t t = 0; t < area.size(); ++t) {
        const auto& tri = skin.triangles[t];
        const Eigen::Vector3d &a = skin.positions[tri[0]], &b = skin.positions[tri[1]],
                              &c = skin.positions[tri[2]];
        area[t] = sign[t] * (b - a).cross(c - a);
    }
    return area;
}

Eigen::Vector3d unitOrZero(const Eigen::Vector3d& v) {
    const double length = v.norm();
    return length > 0.0 ? Eigen::Vector3d(v / length) : Eigen::Vector3d::Zero();
}

} // namespace

std::vector<Eigen::Vector3d> outwardTriangleNormals(const IndexedMesh& skin) {
    std::vector<Eigen::Vector3d> normals = outwardAreaVectors(skin);
    for (Eigen::Vector3d& n : normals)
        n = unitOrZero(n);
    return normals;
}

std::vector<Eigen::Vector3d> outwardVertexNormals(const IndexedMesh& skin) {
    const std::vector<Eigen::Vector3d> area = outwardAreaVectors(skin);
    std::vector<Eigen::Vector3d> normals(skin.positions.size(), Eigen::Vector3d::Zero());
    for (std::size_t t = 0; t < area.size(); ++t)
        for (int v : skin.triangles[t])
            normals[std::size_t(v)] += area[t];
    for (Eigen::Vector3d& n : normals)
        n = unitOrZero(n);
    return normals;
}

} // namespace sf
