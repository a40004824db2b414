#include "mesh/MeshImport.h"

#include "common/Error.h"
#include "mesh/DeclaredUpAxis.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <system_error>

namespace sf {
namespace {

namespace fs = std::filesystem;

void checkFileReadable(const std::string& path) {
    std::error_code ec;
    const auto status = fs::status(path, ec);
    if (ec || !fs::exists(status))
        throw ImportError(path, "no such file");
    if (fs::is_directory(status))
        throw ImportError(path, "is a directory, not a mesh file");
    if (fs::file_size(path, ec) == 0 && !ec)
        throw ImportError(path, "the file is empty");
}

// Why assimp refused the file, in words that fit after "FILE: ".
std::string readerFailure(const Assimp::Importer& importer) {
    std::string message = importer.GetErrorString();
    if (message.find("No suitable reader") != std::string::npos)
        return "unknown or unsupported mesh format";
    if (message.empty())
        return "the importer could not read the file";
    return "the importer could not read the file (" + message + ")";
}

struct SceneTriangles {
    IndexedMesh raw; // all meshes of the scene, vertex indices offset per mesh
    std::size_t pointsOrLines = 0;
};

void appendVertices(const aiMesh& mesh, unsigned m, const std::string& path, IndexedMesh& raw) {
    for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
        const aiVector3D& v = mesh.mVertices[i];
        const Eigen::Vector3d p(v.x, v.y, v.z);
        if (!p.allFinite())
            throw ImportError(path, "non-finite vertex coordinate (mesh " + std::to_string(m) +
                                        ", vertex " + std::to_string(i) + ")");
        raw.positions.push_back(p);
    }
}

SceneTriangles collectTriangles(const aiScene& scene, const std::string& path) {
    SceneTriangles out;
    for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
        const aiMesh& mesh = *scene.mMeshes[m];
        const auto offset = static_cast<int>(out.raw.positions.size());
        appendVertices(mesh, m, path, out.raw);
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3) {
                ++out.pointsOrLines;
                continue;
            }
            std::array<int, 3> t;
            for (unsigned k = 0; k < 3; ++k) {
                if (face.mIndices[k] >= mesh.mNumVertices)
                    throw ImportError(path, "a face refers to a vertex that does not exist");
                t[k] = offset + static_cast<int>(face.mIndices[k]);
            }
            out.raw.triangles.push_back(t);
        }
    }
    return out;
}

} // namespace

std::string meshFormatOf(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    if (!ext.empty() && ext.front() == '.')
        ext.erase(0, 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == "gltf" || ext == "glb")
        return "gltf2";
    return ext;
}

ImportedMesh importMesh(const std::string& path) {
    checkFileReadable(path);
    Assimp::Importer importer;
    const std::string format = meshFormatOf(path);
    // Keep a Collada file's coordinates as they are written (assimp would turn
    // Z_UP and X_UP to Y_UP); its <up_axis> becomes the project's up axis.
    if (format == "dae")
        importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    // Node transforms are baked in so multi-part glTF/FBX/Collada scenes come out
    // assembled; identical vertices are joined per mesh (we weld across meshes).
    const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                           aiProcess_PreTransformVertices | aiProcess_ValidateDataStructure;
    const aiScene* scene = importer.ReadFile(path, flags);
    if (!scene)
        throw ImportError(path, readerFailure(importer));
    SceneTriangles tris = collectTriangles(*scene, path);
    if (tris.raw.triangles.empty())
        throw ImportError(path, tris.pointsOrLines > 0
                                    ? "the file has points or lines but no triangles"
                                    : "the file contains no triangles");
    ImportedMesh out;
    out.format = format;
    out.up = declaredUpAxis(*scene, path, format);
    out.mesh = repairMesh(tris.raw, out.repair);
    if (out.mesh.triangles.empty())
        throw ImportError(path, "every triangle in the file is degenerate");
    return out;
}

} // namespace sf
