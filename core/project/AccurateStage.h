#pragma once
// Setting up the accurate stage from the skin and the coarse stage: a finer grid
// from the same voxeliser, the coarse supports resolved on it, and the material
// (homogeneous, or a stiffer shell over a soft core). Shared by `stampforge-cli
// grid` and the GUI's accurate panel.

#include "common/Parameter.h"
#include "project/Project.h"

namespace sf {

// Three times the coarse default along each axis: about 27 accurate elements per
// coarse one, near the paper's meniscus (about 100 coarse, 900 accurate).
inline constexpr ParameterInfo kAccurateCells{
    .key = "accurate_cells",
    .label = "Accurate cells along longest axis",
    .unit = "",
    .minimum = 1,
    .maximum = 1000,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 18,
    .tooltip = "Resolution of the accurate model's hexahedral grid: cubic cells across the longest "
               "side of the skin's bounding box, a whole number per coarse cell (rounded to the "
               "nearest), so the accurate grid can follow the coarse one exactly."};
inline constexpr ParameterInfo kShellThickness{
    .key = "shell_thickness",
    .label = "Shell thickness",
    .unit = "m",
    .minimum = 0.0,
    .maximum = 1e3,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 0.0,
    .tooltip = "A layered material: elements this close to the surface form a shell of their own "
               "stiffness over the core (0: homogeneous)."};
inline constexpr ParameterInfo kShellStiffness{
    .key = "shell_stiffness",
    .label = "Shell stiffness",
    .unit = "x core",
    .minimum = 0.0,
    .maximum = 1e4,
    .minimumIncluded = false,
    .maximumIncluded = true,
    .defaultValue = 1.0,
    .tooltip = "The shell's Young's modulus over the core's: a stiff skin over soft tissue wrinkles "
               "and bulges."};

struct AccurateRequest {
    HexGridOptions gridOptions; // cellsAlongLongestAxis defaults to kAccurateCells
    double shellThickness = kShellThickness.defaultValue;
    double shellStiffness = kShellStiffness.defaultValue;
    AccurateSettings settings; // material and solver; the moduli and fixed nodes are derived
    TandemConstraint constraint;
    AccurateRequest() { gridOptions.cellsAlongLongestAxis = int(kAccurateCells.defaultValue); }
};

// How many accurate cells span a coarse cell along each axis for the requested
// resolution: the nearest whole number, at least 1 (buildNestedHexGrid).
int accurateSubdivisions(const HexGrid& coarse, const HexGridOptions& accurate);

// The accurate grid is nested in the coarse one (accurateSubdivisions), and
// gridOptions records the resolution used. Gravity is the scene's, as the coarse
// stage has it (on or off), pulling along -up; the supports are the coarse
// stage's, the same places in world space (heldNodes). Throws InvalidParameter (a setting out of range, a support
// that holds no node of the finer grid) or Error (a skin that encloses no volume).
AccurateSetup buildAccurateSetup(const IndexedMesh& skin, UpAxis up, const CoarseSetup& coarse,
                                 const AccurateRequest& request);

// The fraction of the skin's vertices held by the supports in one model and not
// in the other (SupportAgreement.h): 0 when both hold the same part of the body.
double supportMismatchOf(const IndexedMesh& skin, const CoarseSetup& coarse,
                         const AccurateSetup& accurate);
// What the grid build says of a mismatch: "" for none.
std::string supportMismatchWarning(double mismatch);

// The request that rebuilds `setup` as it is: every setting the user made is kept
// (the grid's resolution, the shell, the material, the solver, the constraint).
AccurateRequest accurateRequestOf(const AccurateSetup& setup);

} // namespace sf
