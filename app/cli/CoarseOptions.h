#pragma once
// The options of `grid` and `simulate` that set up the coarse model, read from
// the parameter declarations of core so that names and ranges match the GUI.

#include "CliArgs.h"

#include "project/Project.h"

#include <set>
#include <string>

namespace sf::cli {

// Option names that take a value: grid resolution, supports, material, damping,
// time step, gravity.
std::set<std::string> coarseValueOptions();
std::set<std::string> coarseFlags();

// The grid options given on the command line over `base`.
HexGridOptions gridOptionsFrom(const CliArgs& args, const HexGridOptions& base);
// The supports given (--support box:X0,Y0,Z0,X1,Y1,Z1 | plane:PX,PY,PZ,NX,NY,NZ |
// bottom | bottom:H, the bottom slab one coarse cell or about H metres high), or
// `base` if none.
std::vector<SupportRegion> supportsFrom(const CliArgs& args, const std::vector<SupportRegion>& base);
// Material, damping, time step and gravity given over `base`.
CoarseSettings settingsFrom(const CliArgs& args, const CoarseSettings& base);

} // namespace sf::cli
