#include "project/AccurateStage.h"

#include "common/Error.h"
#include "mesh/Embedding.h"
#include "mesh/ShellLayers.h"
#include "mesh/Voxeliser.h"
#include "sim/fem/Gravity.h"
#include "sim/fem/SupportAgreement.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sf {

double supportMismatchOf(const IndexedMesh& skin, const CoarseSetup& coarse,
                         const AccurateSetup& accurate) {
    return supportMismatch(embedPoints(skin.positions, coarse.grid), coarse.settings.fixedNodes,
                           embedPoints(skin.positions, accurate.grid), accurate.settings.fixedNodes);
}

std::string supportMismatchWarning(double mismatch) {
    if (!(mismatch > 0.0))
        return {};
    char text[320];
    std::snprintf(text, sizeof text,
                  "the supports hold different parts of the skin in the coarse and the accurate "
                  "model (%.2g%% of its vertices held in one only%s); hold the bottom slab, or "
                  "put boxes and planes on the coarse grid's node layers",
                  100.0 * mismatch,
                  mismatch > kSupportMismatchLimit ? ": tandem training refuses it" : "");
    return text;
}

AccurateRequest accurateRequestOf(const AccurateSetup& setup) {
    AccurateRequest r;
    r.gridOptions = setup.gridOptions;
    r.shellThickness = setup.shellThickness;
    r.shellStiffness = setup.shellStiffness;
    r.settings = setup.settings;
    r.constraint = setup.constraint;
    return r;
}

int accurateSubdivisions(const HexGrid& coarse, const HexGridOptions& accurate) {
    const double ratio = accurate.cellSize > 0
                             ? coarse.cellSize / accurate.cellSize
                             : double(accurate.cellsAlongLongestAxis) / coarse.cellCounts.maxCoeff();
    return std::max(1, int(std::lround(ratio)));
}

AccurateSetup buildAccurateSetup(const IndexedMesh& skin, UpAxis up, const CoarseSetup& coarse,
                                 const AccurateRequest& request) {
    kShellThickness.check(request.shellThickness);
    kShellStiffness.check(request.shellStiffness);
    request.settings.material.validate();
    AccurateSetup setup;
    if (coarse.grid.empty())
        throw Error("accurate grid: there is no coarse grid to refine");
    if (request.gridOptions.cellSize > 0)
        kCellSize.check(request.gridOptions.cellSize);
    else
        kAccurateCells.check(request.gridOptions.cellsAlongLongestAxis);
    const int subdivisions = accurateSubdivisions(coarse.grid, request.gridOptions);
    setup.gridOptions = request.gridOptions;
    setup.gridOptions.cellSize = 0.0;
    setup.gridOptions.cellsAlongLongestAxis = subdivisions * coarse.grid.cellCounts.maxCoeff();
    setup.grid = buildNestedHexGrid(skin, coarse.grid, subdivisions, request.gridOptions).grid;
    setup.shellThickness = request.shellThickness;
    setup.shellStiffness = request.shellStiffness;
    setup.settings = request.settings;
    setup.constraint = request.constraint;
    setup.settings.gravityEnabled = coarse.settings.gravityEnabled;
    setup.settings.gravity = gravityFor(up);
    setup.settings.youngsModuli =
        layeredYoungsModuli(setup.grid, request.settings.material.youngsModulus,
                            request.shellThickness, request.shellStiffness);
    setup.settings.fixedNodes = heldNodes(setup.grid, coarse.supports, coarse.grid, up);
    setup.settings.validate(setup.grid);
    return setup;
}

} // namespace sf
