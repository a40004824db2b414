#include "mesh/MeshRepair.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <queue>
#include <unordered_map>

namespace sf {
namespace {

using Triangle = std::array<int, 3>;

struct CellKey {
    std::int64_t x, y, z;
    bool operator==(const CellKey&) const = default;
};

struct CellKeyHash {
    std::size_t operator()(const CellKey& k) const {
        std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
        h ^= static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
        h ^= static_cast<std::uint64_t>(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
        return static_cast<std::size_t>(h);
    }
};

// Merges vertices closer than `tolerance` (absolute, derived from the box).
// A uniform hash grid with cell = tolerance: a match lies in one of 27 cells.
std::vector<int> weldPositions(const std::vector<Eigen::Vector3d>& input, double tolerance,
                               const Eigen::Vector3d& origin, std::vector<Eigen::Vector3d>& welded) {
    std::vector<int> remap(input.size());
    std::unordered_map<CellKey, std::vector<int>, CellKeyHash> cells;
    cells.reserve(input.size());
    const double inv = tolerance > 0.0 ? 1.0 / tolerance : 0.0;
    const double tol2 = tolerance * tolerance;
    auto cellOf = [&](const Eigen::Vector3d& p) {
        if (tolerance <= 0.0) // a flat or single-point box: weld exact duplicates only
            return CellKey{std::bit_cast<std::int64_t>(p.x()), std::bit_cast<std::int64_t>(p.y()),
                           std::bit_cast<std::int64_t>(p.z())};
        const Eigen::Vector3d q = (p - origin) * inv;
        return CellKey{static_cast<std::int64_t>(std::floor(q.x())),
                       static_cast<std::int64_t>(std::floor(q.y())),
                       static_cast<std::int64_t>(std::floor(q.z()))};
    };
    for (std::size_t i = 0; i < input.size(); ++i) {
        const CellKey c = cellOf(input[i]);
        int found = -1;
        const int reach = tolerance > 0.0 ? 1 : 0;
        for (int dx = -reach; dx <= reach && found < 0; ++dx)
            for (int dy = -reach; dy <= reach && found < 0; ++dy)
                for (int dz = -reach; dz <= reach && found < 0; ++dz) {
                    auto it = cells.find({c.x + dx, c.y + dy, c.z + dz});
                    if (it == cells.end())
                        continue;
                    for (int v : it->second)
                        if ((welded[v] - input[i]).squaredNorm() <= tol2) {
                            found = v;
                            break;
                        }
                }
        if (found < 0) {
            found = static_cast<int>(welded.size());
            welded.push_back(input[i]);
            cells[c].push_back(found);
        }
        remap[i] = found;
    }
    return remap;
}

std::uint64_t edgeKey(int a, int b) {
    const auto lo = static_cast<std::uint32_t>(std::min(a, b));
    const auto hi = static_cast<std::uint32_t>(std::max(a, b));
    return (static_cast<std::uint64_t>(lo) << 32) | hi;
}

std::uint64_t directedKey(int a, int b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
           static_cast<std::uint32_t>(b);
}

// Drops triangles with a repeated vertex and triangles that repeat another's vertices.
std::vector<Triangle> dropDegenerateAndDuplicates(std::vector<Triangle> tris, RepairReport& report) {
    std::vector<Triangle> kept;
    kept.reserve(tris.size());
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> byEdge; // sorted-triple lookup
    for (const Triangle& t : tris) {
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
            ++report.degenerateTriangles;
            continue;
        }
        Triangle sorted = t;
        std::sort(sorted.begin(), sorted.end());
        auto& bucket = byEdge[edgeKey(sorted[0], sorted[1])];
        const bool duplicate = std::any_of(bucket.begin(), bucket.end(), [&](std::size_t k) {
            Triangle other = kept[k];
            std::sort(other.begin(), other.end());
            return other == sorted;
        });
        if (duplicate) {
            ++report.duplicateTriangles;
            continue;
        }
        bucket.push_back(kept.size());
        kept.push_back(t);
    }
    return kept;
}

// Edge -> incident triangles, for counting and for orientation propagation.
std::unordered_map<std::uint64_t, std::vector<int>> edgeIncidence(const std::vector<Triangle>& tris) {
    std::unordered_map<std::uint64_t, std::vector<int>> edges;
    edges.reserve(tris.size() * 2);
    for (int f = 0; f < static_cast<int>(tris.size()); ++f)
        for (int k = 0; k < 3; ++k)
            edges[edgeKey(tris[f][k], tris[f][(k + 1) % 3])].push_back(f);
    return edges;
}

bool hasDirectedEdge(const Triangle& t, int a, int b) {
    for (int k = 0; k < 3; ++k)
        if (t[k] == a && t[(k + 1) % 3] == b)
            return true;
    return false;
}

// Makes the orientation consistent across manifold edges, one component at a time,
// and orders the triangles breadth-first so that each one (after a component's
// first) shares an edge with one inserted before: OpenMesh's add_face then never
// has to re-link separate boundary patches around a vertex.
std::vector<Triangle> orientAndOrder(std::vector<Triangle> tris, RepairReport& report) {
    const auto edges = edgeIncidence(tris);
    for (const auto& [key, faces] : edges) {
        if (faces.size() > 2)
            ++report.nonManifoldEdges;
        else if (faces.size() == 2) {
            const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
            const Triangle &f0 = tris[faces[0]], &f1 = tris[faces[1]];
            if (hasDirectedEdge(f0, a, b) == hasDirectedEdge(f1, a, b))
                ++report.flippedEdges;
        }
    }
    std::vector<Triangle> ordered;
    ordered.reserve(tris.size());
    std::vector<char> visited(tris.size(), 0);
    for (std::size_t seed = 0; seed < tris.size(); ++seed) {
        if (visited[seed])
            continue;
        std::queue<int> queue;
        queue.push(static_cast<int>(seed));
        visited[seed] = 1;
        while (!queue.empty()) {
            const int f = queue.front();
            queue.pop();
            ordered.push_back(tris[f]);
            for (int k = 0; k < 3; ++k) {
                const int a = tris[f][k], b = tris[f][(k + 1) % 3];
                const auto& faces = edges.at(edgeKey(a, b));
                if (faces.size() != 2)
                    continue; // orientation is only propagated across manifold edges
                const int g = faces[0] == f ? faces[1] : faces[0];
                if (visited[g])
                    continue;
                if (hasDirectedEdge(tris[g], a, b)) // same direction: flip the neighbour
                    std::swap(tris[g][0], tris[g][1]);
                visited[g] = 1;
                queue.push(g);
            }
        }
    }
    return ordered;
}

// Puts each triangle in the first "layer" where its directed edges are unused and
// its undirected edges have fewer than two triangles. Layer 0 keeps the original
// vertices; layer k > 0 gets its own copy of each vertex it touches. Every layer is
// then edge-manifold and consistently oriented by construction.
void splitNonManifoldEdges(std::vector<Triangle>& tris, std::vector<Eigen::Vector3d>& positions,
                           RepairReport& report) {
    struct Layer {
        std::unordered_map<std::uint64_t, int> directed; // directed edge -> uses
        std::unordered_map<std::uint64_t, int> undirected;
        std::unordered_map<int, int> copies; // original vertex -> this layer's copy
    };
    std::vector<Layer> layers(1);
    auto fits = [](const Layer& layer, const Triangle& t) {
        for (int k = 0; k < 3; ++k) {
            const int a = t[k], b = t[(k + 1) % 3];
            if (layer.directed.count(directedKey(a, b)))
                return false;
            auto it = layer.undirected.find(edgeKey(a, b));
            if (it != layer.undirected.end() && it->second >= 2)
                return false;
        }
        return true;
    };
    for (Triangle& t : tris) {
        std::size_t l = 0;
        while (l < layers.size() && !fits(layers[l], t))
            ++l;
        if (l == layers.size())
            layers.emplace_back();
        Layer& layer = layers[l];
        for (int k = 0; k < 3; ++k) {
            layer.directed[directedKey(t[k], t[(k + 1) % 3])] = 1;
            ++layer.undirected[edgeKey(t[k], t[(k + 1) % 3])];
        }
        if (l == 0)
            continue;
        for (int& v : t) {
            auto [it, inserted] = layer.copies.try_emplace(v, static_cast<int>(positions.size()));
            if (inserted) {
                positions.push_back(positions[v]);
                ++report.splitVertices;
            }
            v = it->second;
        }
    }
}

int findRoot(std::vector<int>& parent, int i) {
    while (parent[i] != i)
        i = parent[i] = parent[parent[i]];
    return i;
}

// A vertex whose triangles form several fans (joined only at the vertex) gets one
// copy per extra fan.
void splitNonManifoldVertices(std::vector<Triangle>& tris, std::vector<Eigen::Vector3d>& positions,
                              RepairReport& report) {
    std::vector<std::vector<int>> incident(positions.size());
    for (int f = 0; f < static_cast<int>(tris.size()); ++f)
        for (int v : tris[f])
            incident[v].push_back(f);
    const std::size_t originalCount = positions.size();
    for (std::size_t v = 0; v < originalCount; ++v) {
        const auto& faces = incident[v];
        if (faces.size() < 2)
            continue;
        std::vector<int> parent(faces.size());
        std::iota(parent.begin(), parent.end(), 0);
        std::map<int, int> firstByNeighbour; // other vertex of an edge at v -> local face
        for (int i = 0; i < static_cast<int>(faces.size()); ++i)
            for (int w : tris[faces[i]]) {
                if (w == static_cast<int>(v))
                    continue;
                auto [it, inserted] = firstByNeighbour.try_emplace(w, i);
                if (!inserted)
                    parent[findRoot(parent, i)] = findRoot(parent, it->second);
            }
        std::map<int, int> copyOfFan;
        for (int i = 0; i < static_cast<int>(faces.size()); ++i) {
            const int root = findRoot(parent, i);
            if (root == findRoot(parent, 0))
                continue;
            auto [it, inserted] = copyOfFan.try_emplace(root, static_cast<int>(positions.size()));
            if (inserted) {
                positions.push_back(positions[v]);
                ++report.splitVertices;
            }
            for (int& corner : tris[faces[i]])
                if (corner == static_cast<int>(v))
                    corner = it->second;
        }
        if (!copyOfFan.empty())
            ++report.nonManifoldVertices;
    }
}

// Removes vertices no triangle uses and renumbers in order of first use.
IndexedMesh compact(const std::vector<Eigen::Vector3d>& positions, std::vector<Triangle> tris) {
    IndexedMesh mesh;
    std::vector<int> newIndex(positions.size(), -1);
    for (Triangle& t : tris)
        for (int& v : t) {
            if (newIndex[v] < 0) {
                newIndex[v] = static_cast<int>(mesh.positions.size());
                mesh.positions.push_back(positions[v]);
            }
            v = newIndex[v];
        }
    mesh.triangles = std::move(tris);
    return mesh;
}

} // namespace

IndexedMesh repairMesh(const IndexedMesh& raw, RepairReport& report,
                       double relativeWeldTolerance) {
    report = RepairReport{};
    report.inputVertices = raw.positions.size();
    report.inputTriangles = raw.triangles.size();
    const BoundingBox box = raw.bounds();
    std::vector<Eigen::Vector3d> positions;
    const std::vector<int> remap =
        weldPositions(raw.positions, relativeWeldTolerance * box.diagonal(), box.min, positions);
    report.weldedVertices = raw.positions.size() - positions.size();

    std::vector<Triangle> tris(raw.triangles.size());
    for (std::size_t f = 0; f < tris.size(); ++f)
        for (int k = 0; k < 3; ++k)
            tris[f][k] = remap[raw.triangles[f][k]];
    tris = dropDegenerateAndDuplicates(std::move(tris), report);
    tris = orientAndOrder(std::move(tris), report);
    splitNonManifoldEdges(tris, positions, report);
    splitNonManifoldVertices(tris, positions, report);
    return compact(positions, std::move(tris));
}

} // namespace sf
