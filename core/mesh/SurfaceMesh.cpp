#include "mesh/SurfaceMesh.h"

#include "common/Error.h"

#include <string>

namespace sf {

SurfaceMesh buildSurfaceMesh(const IndexedMesh& mesh) {
    SurfaceMesh out;
    out.reserve(mesh.positions.size(), 3 * mesh.triangles.size(), mesh.triangles.size());
    for (const Eigen::Vector3d& p : mesh.positions)
        out.add_vertex(SurfaceMesh::Point(p.x(), p.y(), p.z()));
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        const auto& t = mesh.triangles[f];
        const auto face = out.add_face(out.vertex_handle(t[0]), out.vertex_handle(t[1]),
                                       out.vertex_handle(t[2]));
        if (!face.is_valid())
            throw Error("internal: OpenMesh refused repaired triangle " + std::to_string(f));
    }
    out.update_normals();
    return out;
}

} // namespace sf
