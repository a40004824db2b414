#pragma once
// How the skin is made from the imported mesh: as is, refined (uniform Loop or
// sqrt(3) subdivision, or longest-edge splitting to a target edge length) or
// simplified (quadric decimation to a target vertex count). The project keeps
// the recipe and the imported mesh, so a skin is always rebuilt from the source
// and repeating a recipe never compounds.

#include "common/Parameter.h"

#include <cstddef>
#include <optional>
#include <string>

namespace sf {

enum class SkinMethod { Imported, Loop, Sqrt3, EdgeLength, Decimate };

struct SkinRecipe {
    SkinMethod method = SkinMethod::Imported;
    int levels = 0;                 // Loop, Sqrt3: subdivision steps
    double edgeLength = 0.0;        // EdgeLength: no edge longer than this, m
    std::size_t targetVertices = 0; // Decimate

    bool operator==(const SkinRecipe&) const = default;
};

inline constexpr ParameterInfo kSkinLevels{
    "levels", "Levels", "", 1, 8, true, true, 1,
    "Subdivision steps: each multiplies the faces by 4 (Loop) or 3 (sqrt(3))"};
inline constexpr ParameterInfo kSkinEdgeLength{
    "edge_length", "Longest edge", "m", 0, 1e4, false, true, 0.01,
    "Edges longer than this are split at their midpoints, longest first"};
inline constexpr ParameterInfo kSkinTargetVertices{
    "target_vertices", "Target vertices", "", 4, 1e9, true, true, 1000,
    "Quadric decimation collapses edges until this many vertices remain; boundary "
    "vertices never move or go"};

// A skin of more faces than this is refused before any work (about 0.5 GB as an
// OpenMesh mesh, and more than the run time embeds at interactive rates).
inline constexpr std::size_t kMaxSkinFaces = 5'000'000;

// "imported", "loop", "sqrt3", "edge_length", "decimate": the project file's and
// show's names.
const char* skinMethodName(SkinMethod method);
std::optional<SkinMethod> skinMethodFromName(const std::string& name);

// A short human description: "Loop subdivision, 2 levels".
std::string describe(const SkinRecipe& recipe);

} // namespace sf
