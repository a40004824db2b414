#include "TrainingFixtures.h"

#include "mesh/Voxeliser.h"
#include "sim/fem/Supports.h"

namespace sf::test {

Project heldProject(IndexedMesh skin, int coarseCells, int nesting) {
    Project p;
    p.name = "held";
    p.skin = std::move(skin);
    p.skinSource = {"held.obj", "obj", {}};
    HexGridOptions options;
    options.cellsAlongLongestAxis = coarseCells;
    CoarseSetup coarse;
    coarse.gridOptions = options;
    coarse.grid = buildHexGrid(p.skin, options).grid;
    coarse.supports = {bottomSupport()};
    coarse.settings.fixedNodes = heldNodes(coarse.grid, coarse.supports, coarse.grid, UpAxis::PlusZ);
    AccurateSetup accurate;
    accurate.gridOptions = options;
    accurate.gridOptions.cellsAlongLongestAxis = nesting * coarseCells;
    accurate.grid = buildNestedHexGrid(p.skin, coarse.grid, nesting, options).grid;
    accurate.settings.fixedNodes = heldNodes(accurate.grid, coarse.supports, coarse.grid, UpAxis::PlusZ);
    accurate.settings.material = coarse.settings.material;
    p.coarse = coarse;
    p.accurate = accurate;
    return p;
}

} // namespace sf::test
