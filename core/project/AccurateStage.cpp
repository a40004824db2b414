#include "project/AccurateStage.h"

#include "common/Error.h"
#include "mesh/ShellLayers.h"
#include "sim/fem/Gravity.h"

namespace sf {

std::vector<int> supportsOnGrid(const CoarseSetup& coarse, const HexGrid& grid, UpAxis up) {
    if (coarse.supports.empty())
        return {};
    const SupportRegion coarseBottom = bottomLayerSupport(coarse.grid, up);
    std::vector<SupportRegion> regions;
    for (const SupportRegion& r : coarse.supports)
        regions.push_back(r == coarseBottom ? bottomLayerSupport(grid, up) : r);
    return fixedNodes(grid.nodes, regions, 1e-6 * grid.cellSize);
}

AccurateSetup buildAccurateSetup(const IndexedMesh& skin, UpAxis up, const CoarseSetup& coarse,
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
    setup.settings.gravity = gravityFor(up);
    setup.settings.youngsModuli =
        layeredYoungsModuli(setup.grid, request.settings.material.youngsModulus,
                            request.shellThickness, request.shellStiffness);
    setup.settings.fixedNodes = supportsOnGrid(coarse, setup.grid, up);
    setup.settings.validate(setup.grid);
    return setup;
}

} // namespace sf
