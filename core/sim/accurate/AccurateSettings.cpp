#include "sim/accurate/AccurateSettings.h"

#include <cmath>
#include <string>

namespace sf {
namespace {

void checkIndices(const char* what, const std::vector<int>& indices, int count) {
    for (int i : indices)
        if (i < 0 || i >= count)
            throw InvalidParameter(what, std::to_string(i) + " is out of range: must be in [0, " +
                                             std::to_string(count) + ")");
}

} // namespace

void AccurateSettings::validate(const HexGrid& grid) const {
    if (grid.empty())
        throw InvalidParameter("grid", "has no elements");
    material.validate();
    if (!youngsModuli.empty()) {
        if (youngsModuli.size() != grid.elements.size())
            throw InvalidParameter("youngs_moduli", "needs one value per element (" +
                                                        std::to_string(grid.elementCount()) + ")");
        for (double E : youngsModuli)
            kYoungsModulus.check(E);
    }
    if (!gravity.allFinite())
        throw InvalidParameter("gravity", "must be finite");
    checkIndices("fixed_nodes", fixedNodes, grid.nodeCount());
    checkIndices("fixed_dofs", fixedDofs, 3 * grid.nodeCount());
    kNewtonTolerance.check(newtonTolerance);
    kNewtonMaxIterations.check(newtonMaxIterations);
    kTandemStiffness.check(tandemStiffness);
    kLoadHalvings.check(loadHalvings);
    kSolverThreads.check(threads);
}

} // namespace sf
