#pragma once
// The options that set up and drive the accurate model: its grid and layered
// material (grid), its solver (grid and accurate). Names and ranges come from
// core's parameter declarations; the material options that the coarse model has
// too are prefixed: --accurate-poisson-ratio.

#include "CliArgs.h"

#include "project/AccurateStage.h"

#include <set>
#include <string>

namespace sf::cli {

std::set<std::string> accurateGridOptions();
std::set<std::string> accurateSolverOptions();

// The accurate stage's request from the command line over what the project has
// (or, for a first build, the coarse material over the defaults).
AccurateRequest accurateRequestFrom(const CliArgs& args, const Project& project,
                                    const CoarseSetup& coarse);
// The tandem constraint given (--constraint touched|footprint, --footprint-margin) over `base`.
TandemConstraint constraintFrom(const CliArgs& args, const TandemConstraint& base);
// The solver settings given over `base`.
AccurateSettings solverSettingsFrom(const CliArgs& args, const AccurateSettings& base);

} // namespace sf::cli
