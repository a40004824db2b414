#include "AccurateOptions.h"

#include "common/Error.h"

#include <cmath>

namespace sf::cli {
namespace {

const ParameterInfo* const kMaterialParameters[] = {&kYoungsModulus, &kPoissonRatio, &kDensity};
const ParameterInfo* const kSolverParameters[] = {&kNewtonTolerance, &kNewtonMaxIterations,
                                                  &kTandemStiffness, &kLoadHalvings,
                                                  &kSolverThreads};

} // namespace

std::set<std::string> accurateGridOptions() {
    std::set<std::string> names = {optionName(kAccurateCells), optionName(kShellThickness),
                                   optionName(kShellStiffness), optionName(kVolumeIntegration)};
    for (const ParameterInfo* p : kMaterialParameters)
        names.insert(optionName(*p, "accurate"));
    names.merge(accurateSolverOptions());
    return names;
}

std::set<std::string> accurateSolverOptions() {
    std::set<std::string> names = {"constraint", optionName(kFootprintMargin)};
    for (const ParameterInfo* p : kSolverParameters)
        names.insert(optionName(*p));
    return names;
}

AccurateRequest accurateRequestFrom(const CliArgs& args, const Project& project,
                                    const CoarseSetup& coarse) {
    AccurateRequest r = project.accurate ? accurateRequestOf(*project.accurate) : AccurateRequest{};
    if (!project.accurate)
        r.settings.material = coarse.settings.material;
    r.gridOptions.keepSurfaceCells = coarse.gridOptions.keepSurfaceCells;
    r.gridOptions.cellsAlongLongestAxis =
        args.wholeParameter(kAccurateCells, r.gridOptions.cellsAlongLongestAxis);
    r.shellThickness = args.parameter(kShellThickness, r.shellThickness);
    r.shellStiffness = args.parameter(kShellStiffness, r.shellStiffness);
    ElasticMaterial& m = r.settings.material;
    m.youngsModulus = args.parameter(kYoungsModulus, m.youngsModulus, "accurate");
    m.poissonRatio = args.parameter(kPoissonRatio, m.poissonRatio, "accurate");
    m.density = args.parameter(kDensity, m.density, "accurate");
    r.settings.volumeIntegration =
        VolumeIntegration(args.choice(kVolumeIntegration, int(r.settings.volumeIntegration)));
    r.settings = solverSettingsFrom(args, r.settings);
    r.constraint = constraintFrom(args, r.constraint);
    return r;
}

TandemConstraint constraintFrom(const CliArgs& args, const TandemConstraint& base) {
    TandemConstraint c = base;
    if (const auto v = args.value("constraint")) {
        const auto region = regionNamed(*v);
        if (!region)
            throw InvalidParameter("--constraint", "'" + *v + "' is neither touched nor footprint");
        c.region = *region;
    }
    c.footprintMargin = args.parameter(kFootprintMargin, c.footprintMargin);
    return c;
}

AccurateSettings solverSettingsFrom(const CliArgs& args, const AccurateSettings& base) {
    AccurateSettings s = base;
    s.newtonTolerance = args.parameter(kNewtonTolerance, s.newtonTolerance);
    s.newtonMaxIterations = args.wholeParameter(kNewtonMaxIterations, s.newtonMaxIterations);
    s.tandemStiffness = args.parameter(kTandemStiffness, s.tandemStiffness);
    s.loadHalvings = args.wholeParameter(kLoadHalvings, s.loadHalvings);
    s.threads = args.wholeParameter(kSolverThreads, s.threads);
    return s;
}

} // namespace sf::cli
