#pragma once
// The skin as a half-edge mesh (OpenMesh), with vertex and face normals: what the
// voxeliser, the embedding and the stamp charts walk over.

#include "mesh/IndexedMesh.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace sf {

struct SurfaceMeshTraits : public OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3d;
    using Normal = OpenMesh::Vec3d;
    VertexAttributes(OpenMesh::Attributes::Normal);
    FaceAttributes(OpenMesh::Attributes::Normal);
};

using SurfaceMesh = OpenMesh::TriMesh_ArrayKernelT<SurfaceMeshTraits>;

// `mesh` must be repaired (repairMesh): then vertex i and triangle f of the
// result are vertex i and triangle f of `mesh`. Throws Error if OpenMesh still
// refuses a face, which a repaired mesh never makes it do.
SurfaceMesh buildSurfaceMesh(const IndexedMesh& mesh);

} // namespace sf
