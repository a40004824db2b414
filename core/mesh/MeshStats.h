#pragma once
// What `stampforge-cli info` and the mesh panel report about a skin.

#include "mesh/IndexedMesh.h"
#include "mesh/SurfaceMesh.h"

#include <cstddef>

namespace sf {

struct MeshStats {
    std::size_t vertices = 0;
    std::size_t faces = 0;
    std::size_t components = 0;   // connected by shared vertices
    std::size_t boundaryEdges = 0;
    bool closed = false;          // no boundary edge (and at least one face)
    double meanEdgeLength = 0.0;
    BoundingBox bounds;
};

MeshStats computeStats(const SurfaceMesh& mesh);

} // namespace sf
