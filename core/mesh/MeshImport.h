#pragma once
// Mesh import: assimp reads the file, its triangles are welded and repaired into
// an IndexedMesh that buildSurfaceMesh accepts. Runs in the calling process:
// for files from users, prefer importMeshIsolated (IsolatedImport.h), because
// Debian's assimp can abort or hang on malformed input.

#include "mesh/IndexedMesh.h"
#include "mesh/MeshRepair.h"
#include "mesh/UpAxis.h"

#include <string>

namespace sf {

struct ImportedMesh {
    IndexedMesh mesh;
    std::string format;  // lower-case file extension, "gltf2" for .gltf/.glb
    RepairReport repair;
    UpAxis up = kDefaultUpAxis; // as the file declares it (DeclaredUpAxis.h)
};

// Throws ImportError("FILE", reason) for a missing or empty file, an unknown
// format, a file with no triangles, non-finite coordinates or a reader error.
ImportedMesh importMesh(const std::string& path);

// The format id importMesh reports for `path` (from its extension).
std::string meshFormatOf(const std::string& path);

} // namespace sf
