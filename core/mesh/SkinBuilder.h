#pragma once
// Builds a skin from the imported mesh by a SkinRecipe, with OpenMesh's own tools:
// Subdivider::Uniform::LoopT and Sqrt3T, LongestEdgeT, and DecimaterT with
// ModQuadricT (boundary vertices locked, so they neither move nor go).

#include "mesh/IndexedMesh.h"
#include "mesh/SkinRecipe.h"

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

namespace sf {

// What a refused recipe is wrong about: the source mesh, or one of its settings.
enum class SkinField { Source, Method, Levels, EdgeLength, TargetVertices };

struct SkinProblem {
    SkinField field;
    std::string reason;
};

// Why `recipe` cannot be built from `source` (empty when it can): an empty or
// non-manifold source, a setting out of range, sqrt(3) on a mesh with a boundary
// (OpenMesh's Sqrt3T handles only faces with one boundary edge), more faces than
// kMaxSkinFaces by estimatedFaces, or a decimation target above the source's
// vertex count or below its boundary vertex count. Cheap: nothing is built.
std::optional<SkinProblem> skinProblem(const IndexedMesh& source, const SkinRecipe& recipe);

// The faces `recipe` makes from `source`, estimated before building: exact for
// Loop (x4 per level) and sqrt(3) (x3) on a closed mesh; for edge splitting, each
// triangle as if its edges were halved until no longer than the target.
std::size_t estimatedFaces(const IndexedMesh& source, const SkinRecipe& recipe);

// Called with the fraction done; returning false cancels the build.
using SkinProgress = std::function<bool(double fraction)>;

// The skin `recipe` makes from `source` (compacted: vertices no triangle uses are
// dropped); std::nullopt if `progress` cancelled it. Throws InvalidParameter
// naming the setting or the source for anything skinProblem reports.
// A decimation stops above the target only when no legal collapse is left.
std::optional<IndexedMesh> buildSkin(const IndexedMesh& source, const SkinRecipe& recipe,
                                     const SkinProgress& progress = {});

// The name of a problem's field for messages: "source mesh", "levels", ...
const char* skinFieldName(SkinField field);

} // namespace sf
