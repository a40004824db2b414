#pragma once
// The up axis a mesh file declares for its coordinates, as importMesh stores
// them: FBX's GlobalSettings (assimp's scene metadata UpAxis/UpAxisSign),
// Collada's <up_axis> (read from the file, because importMesh tells assimp's
// Collada reader to keep the file's coordinates rather than turn them to Y_UP),
// glTF's +Y by its specification; kDefaultUpAxis for formats that say nothing.

#include "mesh/UpAxis.h"

#include <string>

struct aiScene;

namespace sf {

UpAxis declaredUpAxis(const aiScene& scene, const std::string& path, const std::string& format);

// The <up_axis> of a Collada document's <asset> (Y_UP if it has none, as the
// Collada specification says).
UpAxis colladaUpAxis(const std::string& path);

} // namespace sf
