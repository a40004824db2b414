#include "mesh/DeclaredUpAxis.h"

#include <assimp/scene.h>

#include <algorithm>
#include <fstream>
#include <optional>
#include <string_view>

namespace sf {
namespace {

// The root <asset> comes first in a Collada document; a long comment before
// it is the most there is to skip.
constexpr std::size_t kColladaHeadBytes = 1 << 20;

std::string fileHead(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string head(kColladaHeadBytes, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    // UTF-16 (which assimp reads): the markup is ASCII, so drop the zero bytes.
    if (head.size() >= 2 && ((head[0] == '\xFF' && head[1] == '\xFE') ||
                             (head[0] == '\xFE' && head[1] == '\xFF')))
        head.erase(std::remove(head.begin(), head.end(), '\0'), head.end());
    return head;
}

std::optional<UpAxis> fbxMetadataUpAxis(const aiScene& scene) {
    int axis = -1, sign = 1;
    if (!scene.mMetaData || !scene.mMetaData->Get("UpAxis", axis) || axis < 0 || axis > 2)
        return std::nullopt;
    scene.mMetaData->Get("UpAxisSign", sign);
    return upAxisAlong(axis, sign >= 0);
}

} // namespace

UpAxis colladaUpAxis(const std::string& path) {
    const std::string head = fileHead(path);
    const std::size_t asset = head.find("<asset");
    const std::size_t assetEnd = head.find("</asset>", asset);
    constexpr std::string_view kTag = "<up_axis>";
    const std::size_t tag = head.find(kTag, asset);
    if (asset == std::string::npos || tag == std::string::npos || tag > assetEnd)
        return UpAxis::PlusY;
    const std::size_t begin = head.find_first_not_of(" \t\r\n", tag + kTag.size());
    const std::string value = begin == std::string::npos ? "" : head.substr(begin, 4);
    if (value == "X_UP")
        return UpAxis::PlusX;
    if (value == "Z_UP")
        return UpAxis::PlusZ;
    return UpAxis::PlusY;
}

UpAxis declaredUpAxis(const aiScene& scene, const std::string& path, const std::string& format) {
    if (format == "dae")
        return colladaUpAxis(path);
    // glTF by its specification; a zipped Collada because assimp's reader turned
    // it to Y_UP (importMesh cannot read its <up_axis> to keep it as it is).
    if (format == "gltf2" || format == "zae")
        return UpAxis::PlusY;
    return fbxMetadataUpAxis(scene).value_or(kDefaultUpAxis);
}

} // namespace sf
