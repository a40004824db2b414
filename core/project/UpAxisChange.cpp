#include "project/UpAxisChange.h"

#include "project/AccurateStage.h"
#include "sim/fem/Gravity.h"

namespace sf {
namespace {

// The bottom slab moves to the new bottom; boxes and planes stay where they are.
CoarseSetup reorientedCoarse(CoarseSetup coarse, UpAxis to) {
    coarse.settings.fixedNodes = heldNodes(coarse.grid, coarse.supports, coarse.grid, to);
    coarse.settings.gravity = gravityFor(to);
    return coarse;
}

} // namespace

void changeUpAxis(Project& project, UpAxis up) {
    std::optional<CoarseSetup> coarse = project.coarse;
    std::optional<AccurateSetup> accurate = project.accurate;
    if (coarse)
        coarse = reorientedCoarse(std::move(*coarse), up);
    if (accurate) {
        accurate->settings.gravity = gravityFor(up);
        if (coarse)
            accurate->settings.fixedNodes = heldNodes(accurate->grid, coarse->supports, coarse->grid, up);
    }
    project.coarse = std::move(coarse);
    project.accurate = std::move(accurate);
    project.up = up;
}

} // namespace sf
