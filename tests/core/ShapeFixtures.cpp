#include "ShapeFixtures.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>
#include <utility>

namespace sf::test {
namespace {

using Cell = std::array<int, 3>;

void subdivide(IndexedMesh& mesh) {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
        const auto key = std::minmax(a, b);
        if (const auto it = midpoints.find(key); it != midpoints.end())
            return it->second;
        mesh.positions.push_back((mesh.positions[a] + mesh.positions[b]).normalized());
        return midpoints[key] = int(mesh.positions.size()) - 1;
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto& [a, b, c] : mesh.triangles) {
        const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
        finer.insert(finer.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    mesh.triangles = std::move(finer);
}

} // namespace

IndexedMesh icosphere(int subdivisions, double radius, const Eigen::Vector3d& centre) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    IndexedMesh mesh;
    for (const auto& p : std::vector<Eigen::Vector3d>{{-1, t, 0},
                                                      {1, t, 0},
                                                      {-1, -t, 0},
                                                      {1, -t, 0},
                                                      {0, -1, t},
                                                      {0, 1, t},
                                                      {0, -1, -t},
                                                      {0, 1, -t},
                                                      {t, 0, -1},
                                                      {t, 0, 1},
                                                      {-t, 0, -1},
                                                      {-t, 0, 1}})
        mesh.positions.push_back(p.normalized());
    mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                      {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                      {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                      {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (int i = 0; i < subdivisions; ++i)
        subdivide(mesh);
    return scaled(std::move(mesh), radius, centre);
}

IndexedMesh octahedron() {
    IndexedMesh mesh;
    mesh.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    mesh.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                      {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    return mesh;
}

IndexedMesh uvSphere(int rings, int segments, double radius) {
    IndexedMesh mesh;
    const double pi = std::numbers::pi;
    mesh.positions.push_back({0, 0, radius});
    for (int i = 1; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const double theta = pi * i / rings, phi = 2 * pi * j / segments;
            mesh.positions.push_back(radius * Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                                                              std::sin(theta) * std::sin(phi),
                                                              std::cos(theta)));
        }
    mesh.positions.push_back({0, 0, -radius});
    const int south = int(mesh.positions.size()) - 1;
    auto at = [&](int ring, int j) { return 1 + (ring - 1) * segments + (j % segments); };
    for (int j = 0; j < segments; ++j) {
        mesh.triangles.push_back({0, at(1, j), at(1, j + 1)});
        mesh.triangles.push_back({south, at(rings - 1, j + 1), at(rings - 1, j)});
        for (int i = 1; i + 1 < rings; ++i) {
            mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    }
    return mesh;
}

IndexedMesh torus(double ring, double tube, int ringSegments, int tubeSegments) {
    IndexedMesh mesh;
    const double pi = std::numbers::pi;
    for (int i = 0; i < ringSegments; ++i)
        for (int j = 0; j < tubeSegments; ++j) {
            const double u = 2 * pi * i / ringSegments, v = 2 * pi * j / tubeSegments;
            const double r = ring + tube * std::cos(v);
            mesh.positions.push_back({r * std::cos(u), r * std::sin(u), tube * std::sin(v)});
        }
    auto at = [&](int i, int j) { return (i % ringSegments) * tubeSegments + j % tubeSegments; };
    for (int i = 0; i < ringSegments; ++i)
        for (int j = 0; j < tubeSegments; ++j) {
            mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return mesh;
}

IndexedMesh unionOfCubes(const std::vector<Eigen::Vector3i>& cubes) {
    std::set<Cell> occupied;
    for (const auto& c : cubes)
        occupied.insert({c.x(), c.y(), c.z()});
    IndexedMesh mesh;
    std::map<Cell, int> corners;
    auto corner = [&](const Eigen::Vector3i& p) {
        const auto [it, added] = corners.try_emplace({p.x(), p.y(), p.z()}, int(corners.size()));
        if (added)
            mesh.positions.push_back(p.cast<double>());
        return it->second;
    };
    for (const Cell& c : occupied)
        for (int a = 0; a < 3; ++a)
            for (int side : {0, 1}) {
                Cell n = c;
                n[a] += side ? 1 : -1;
                if (occupied.count(n))
                    continue;
                // Corners counter-clockwise seen from outside (axes a, b, c cyclic).
                const Eigen::Vector3i o =
                    Eigen::Vector3i(c[0], c[1], c[2]) + side * Eigen::Vector3i::Unit(a);
                Eigen::Vector3i eb = Eigen::Vector3i::Unit((a + 1) % 3);
                Eigen::Vector3i ec = Eigen::Vector3i::Unit((a + 2) % 3);
                if (!side)
                    std::swap(eb, ec);
                const int q0 = corner(o), q1 = corner(o + eb), q2 = corner(o + eb + ec),
                          q3 = corner(o + ec);
                mesh.triangles.push_back({q0, q1, q2});
                mesh.triangles.push_back({q0, q2, q3});
            }
    return mesh;
}

std::vector<Eigen::Vector3i> blockOfCubes(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi) {
    std::vector<Eigen::Vector3i> cubes;
    for (int z = lo.z(); z <= hi.z(); ++z)
        for (int y = lo.y(); y <= hi.y(); ++y)
            for (int x = lo.x(); x <= hi.x(); ++x)
                cubes.emplace_back(x, y, z);
    return cubes;
}

IndexedMesh openSheet(int n) {
    IndexedMesh mesh;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            mesh.positions.push_back({double(i) / n, double(j) / n, 0.1 * i / n + 0.05 * j / n});
    auto at = [&](int i, int j) { return j * (n + 1) + i; };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return mesh;
}

IndexedMesh namedShape(const std::string& name) {
    if (name == "sphere")
        return icosphere(3);
    if (name == "fine sphere")
        return icosphere(4);
    if (name == "octahedron")
        return octahedron();
    if (name == "torus")
        return torus(2.0, 0.7, 48, 24);
    if (name == "cube")
        return unionOfCubes({{0, 0, 0}});
    if (name == "slab")
        return unionOfCubes(blockOfCubes({0, 0, 0}, {3, 1, 0}));
    if (name == "L")
        return unionOfCubes({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 2, 0}});
    if (name == "flap") { // a 2x2x2 block and a flat flap in the lattice plane z = 0
        IndexedMesh m = unionOfCubes(blockOfCubes({0, 0, 0}, {1, 1, 1}));
        const int first = int(m.positions.size());
        m.positions.insert(m.positions.end(), {{2, 0, 0}, {3, 0, 0}, {2, 0.5, 0}});
        m.triangles.push_back({first, first + 1, first + 2});
        return m;
    }
    if (name == "two boxes") { // 3x3x3 and 2x2x2 cubes, 3 cubes apart
        std::vector<Eigen::Vector3i> cubes = blockOfCubes({0, 0, 0}, {2, 2, 2});
        const auto small = blockOfCubes({9, 5, 0}, {10, 6, 1});
        cubes.insert(cubes.end(), small.begin(), small.end());
        return unionOfCubes(cubes);
    }
    if (name == "sheet")
        return openSheet(8);
    if (name == "point")
        return {std::vector<Eigen::Vector3d>{{1, 2, 3}},
                std::vector<std::array<int, 3>>{{0, 0, 0}}};
    if (name == "bad index")
        return {std::vector<Eigen::Vector3d>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
                std::vector<std::array<int, 3>>{{0, 1, 7}}};
    if (name == "empty")
        return {};
    throw std::invalid_argument("unknown shape " + name);
}

IndexedMesh withoutTriangles(IndexedMesh mesh, const std::vector<int>& removed) {
    const std::set<int> gone(removed.begin(), removed.end());
    std::vector<std::array<int, 3>> kept;
    for (int i = 0; i < int(mesh.triangles.size()); ++i)
        if (!gone.count(i))
            kept.push_back(mesh.triangles[std::size_t(i)]);
    mesh.triangles = std::move(kept);
    return mesh;
}

IndexedMesh scaled(IndexedMesh mesh, double scale, const Eigen::Vector3d& shift) {
    for (Eigen::Vector3d& p : mesh.positions)
        p = scale * p + shift;
    return mesh;
}

} // namespace sf::test
