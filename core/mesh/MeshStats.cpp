#include "mesh/MeshStats.h"

#include <vector>

namespace sf {
namespace {

std::size_t countComponents(const SurfaceMesh& mesh) {
    std::vector<char> seen(mesh.n_vertices(), 0);
    std::vector<SurfaceMesh::VertexHandle> stack;
    std::size_t components = 0;
    for (auto seed : mesh.vertices()) {
        if (seen[seed.idx()] || mesh.is_isolated(seed))
            continue;
        ++components;
        seen[seed.idx()] = 1;
        stack.push_back(seed);
        while (!stack.empty()) {
            const auto v = stack.back();
            stack.pop_back();
            for (auto w : mesh.vv_range(v))
                if (!seen[w.idx()]) {
                    seen[w.idx()] = 1;
                    stack.push_back(w);
                }
        }
    }
    return components;
}

} // namespace

MeshStats computeStats(const SurfaceMesh& mesh) {
    MeshStats stats;
    stats.vertices = mesh.n_vertices();
    stats.faces = mesh.n_faces();
    stats.components = countComponents(mesh);
    double edgeLengths = 0.0;
    for (auto e : mesh.edges()) {
        if (e.is_boundary())
            ++stats.boundaryEdges;
        edgeLengths += mesh.calc_edge_length(e);
    }
    if (mesh.n_edges() > 0)
        stats.meanEdgeLength = edgeLengths / double(mesh.n_edges());
    stats.closed = stats.faces > 0 && stats.boundaryEdges == 0;
    if (mesh.n_vertices() > 0) {
        const auto& p0 = mesh.point(*mesh.vertices_begin());
        stats.bounds.min = stats.bounds.max = Eigen::Vector3d(p0[0], p0[1], p0[2]);
        for (auto v : mesh.vertices()) {
            const auto& p = mesh.point(v);
            const Eigen::Vector3d q(p[0], p[1], p[2]);
            stats.bounds.min = stats.bounds.min.cwiseMin(q);
            stats.bounds.max = stats.bounds.max.cwiseMax(q);
        }
    }
    return stats;
}

} // namespace sf
