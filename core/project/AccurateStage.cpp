#include "project/AccurateStage.h"

#include "common/Error.h"
#include "mesh/ShellLayers.h"

namespace sf {

std::vector<int> supportsOnGrid(const CoarseSetup& coarse, const HexGrid& grid) {
    if (coarse.supports.empty())
        return {};
    const SupportRegion coarseBottom = bottomLayerSupport(coarse.grid);
    std::vector<SupportRegion> regions;
    for (const SupportRegion& r : coarse.supports)
        regions.push_back(r == coarseBottom ? bottomLayerSupport(grid) : r);
    return fixedNodes(grid.nodes, regions, 1e-6 * grid.cellSize);
}

AccurateSetup buildAccurateSetup(const IndexedMesh& skin, const CoarseSetup& coarse,
                                 const AccurateRequest& request) {
    kShellThickness.check(request.shellThickness);
    kShellStiffness.check(request.shellStiffness);
    request.settings.material.validate();
    AccurateSetup setup;
    setup.gridOptions = request.gridOptions;
    setup.grid = buildHexGrid(skin, request.gridOptions).grid;
    setup.shellThickness = request.shellThickness;
    setup.shellStiffness = request.shellStiffness;
    setup.settings = request.settings;
    setup.constraint = request.constraint;
    setup.settings.youngsModuli =
        layeredYoungsModuli(setup.grid, request.settings.material.youngsModulus,
                            request.shellThickness, request.shellStiffness);
    setup.settings.fixedNodes = supportsOnGrid(coarse, setup.grid);
    setup.settings.validate(setup.grid);
    return setup;
}

} // namespace sf
