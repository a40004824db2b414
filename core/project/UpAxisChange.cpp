#include "project/UpAxisChange.h"

#include "project/AccurateStage.h"
#include "sim/fem/Gravity.h"

namespace sf {
namespace {

CoarseSetup reorientedCoarse(CoarseSetup coarse, UpAxis from, UpAxis to) {
    const SupportRegion oldBottom = bottomLayerSupport(coarse.grid, from);
    for (SupportRegion& r : coarse.supports)
        if (r == oldBottom)
            r = bottomLayerSupport(coarse.grid, to);
    // A millionth of a cell: nodes on a region's boundary count as inside.
    coarse.settings.fixedNodes =
        fixedNodes(coarse.grid.nodes, coarse.supports, 1e-6 * coarse.grid.cellSize);
    coarse.settings.gravity = gravityFor(to);
    return coarse;
}

} // namespace

void changeUpAxis(Project& project, UpAxis up) {
    std::optional<CoarseSetup> coarse = project.coarse;
    std::optional<AccurateSetup> accurate = project.accurate;
    if (coarse)
        coarse = reorientedCoarse(std::move(*coarse), project.up, up);
    if (accurate) {
        accurate->settings.gravity = gravityFor(up);
        if (coarse)
            accurate->settings.fixedNodes = supportsOnGrid(*coarse, accurate->grid, up);
    }
    project.coarse = std::move(coarse);
    project.accurate = std::move(accurate);
    project.up = up;
}

} // namespace sf
