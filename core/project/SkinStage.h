#pragma once
// Stage 1, the skin: the mesh shown and enriched, how it was made from the imported
// mesh, and what a new skin invalidates. A coarse or accurate grid was voxelised
// from the skin it was built on, and its embedding is of that skin's vertices, so
// a new skin drops both; the next build makes them from the new skin.

#include "project/Project.h"

#include <optional>

namespace sf {

// The parts of a project that a skin edit changes, as one value (what an undo
// step keeps before and after).
struct SkinStage {
    IndexedMesh skin;
    SkinRecipe recipe;
    IndexedMesh importedMesh;
    std::optional<CoarseSetup> coarse;
    std::optional<AccurateSetup> accurate;

    bool operator==(const SkinStage&) const = default;
};

SkinStage skinStageOf(const Project& project);
void setSkinStage(Project& project, SkinStage stage);

// The project's skin stage with `skin`, made by `recipe` from project.sourceMesh():
// the imported mesh kept beside a built skin (and dropped for the imported one),
// the grids dropped unless the skin is the one they were built on.
SkinStage withSkin(const Project& project, IndexedMesh skin, const SkinRecipe& recipe);

} // namespace sf
