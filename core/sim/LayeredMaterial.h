#pragma once
// A layered object (method.md, step 3: heterogeneous per-element parameters):
// a stiffer shell of elements within a given thickness of the surface over a
// soft core, as Young's moduli per element for AccurateSettings::youngsModuli
// (or CoarseSettings::youngsModuli).

#include "common/Parameter.h"
#include "mesh/HexGrid.h"

#include <vector>

namespace sf {

inline constexpr ParameterInfo kShellThickness{
    .key = "shell_thickness",
    .label = "Shell thickness",
    .unit = "",
    .minimum = 0.0,
    .maximum = 1e6,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 1.0,
    .tooltip = "Thickness of the stiff outer layer, in cells or in metres (see its unit); 0: no "
               "shell."};
inline constexpr ParameterInfo kShellStiffness{
    .key = "shell_stiffness_factor",
    .label = "Shell stiffness factor",
    .unit = "",
    .minimum = 0.0,
    .maximum = 1e6,
    .minimumIncluded = false,
    .maximumIncluded = true,
    .defaultValue = 10.0,
    .tooltip = "Young's modulus of the shell over that of the core."};

struct ShellLayer {
    double thickness = kShellThickness.defaultValue;
    bool thicknessInCells = true; // else metres
    double stiffnessFactor = kShellStiffness.defaultValue;

    void validate() const; // throws InvalidParameter
    bool operator==(const ShellLayer&) const = default;
};

// Per element, its depth in cells: 1 for an element with a face on the
// surface (a face-neighbour cell missing), 2 for their neighbours, ...
// (breadth-first over face neighbours).
std::vector<int> surfaceDepth(const HexGrid& grid);

// coreModulus * stiffnessFactor for the elements whose centre lies within the
// shell thickness of the surface ((depth - 1/2) cells < thickness), else
// coreModulus.
std::vector<double> layeredYoungsModuli(const HexGrid& grid, double coreModulus,
                                        const ShellLayer& shell);

} // namespace sf
