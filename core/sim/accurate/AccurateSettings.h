#pragma once
// The accurate model's settings (method.md, pre-computation step 3): material
// (stable Neo-Hookean, per-element Young's moduli allowed), how the volumetric
// term is integrated, supports, gravity, and the quasi-static Newton solver.
// Each number is declared once with its metadata (common/Parameter.h).

#include "common/Parameter.h"
#include "mesh/HexGrid.h"
#include "sim/fem/Material.h"
#include "sim/accurate/NeoHookeanHex.h"

#include <Eigen/Core>
#include <vector>

namespace sf {

// 1e-6 of the frame's forces in play (elastic forces and reactions, loads,
// tandem penalty), and of at least the force of a 0.1% strain on one cell
// face, mu h^2 / 1000 (AccurateModel.cpp): far below what shows on the skin,
// and Newton gets there in a few iterations once close.
inline constexpr ParameterInfo kNewtonTolerance{
    .key = "newton_tolerance",
    .label = "Newton tolerance",
    .unit = "",
    .minimum = 0.0,
    .maximum = 0.1,
    .minimumIncluded = false,
    .maximumIncluded = true,
    .defaultValue = 1e-6,
    .tooltip = "Relative residual (net force on the free nodes over this frame's forces in play, "
               "at least those of a 0.1% strain on one cell face) at which the quasi-static solve "
               "has converged."};
inline constexpr ParameterInfo kNewtonMaxIterations{
    .key = "newton_max_iterations",
    .label = "Newton iterations (max)",
    .unit = "",
    .minimum = 1.0,
    .maximum = 1000.0,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 60.0,
    .tooltip = "Upper bound on Newton iterations per load step; past it the load step is halved "
               "(a solve with nothing to halve, such as a body relaxing from where it was put, "
               "gets the iterations of all its halvings at once)."};
// k = tandem_stiffness * mu * cell size per contact vertex: with 1e6 a vertex
// carrying a force of mu h^2 (a 100% strain on one cell face) is off its target
// by 1e-6 of a cell. That needs targets the accurate grid can meet: it is
// nested in the coarse one (buildNestedHexGrid), so the coarse skin's motion
// is one of its own. Fitted to the skin on its own, a fine skin put dozens of
// contact vertices in one accurate element whose trilinear field could not
// meet all of the coarse field's targets (it kinks across coarse cells), and
// at 1e6 the misfit times k crushed those elements inside out (Wuson, 24
// accurate cells: 25 of 30 press frames failed). Nested, the Wuson press
// converges every frame at 18 to 36 accurate cells with the constraint held
// to 0.5-3.6e-4 cells (1e4: 2.3-3.5e-3; 1e5: 0.3-1.2e-3), in as many Newton
// iterations.
inline constexpr ParameterInfo kTandemStiffness{
    .key = "tandem_stiffness",
    .label = "Tandem constraint stiffness",
    .unit = "",
    .minimum = 1.0,
    .maximum = 1e10,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 1e6,
    .tooltip = "Penalty stiffness holding the accurate skin on the coarse skin in the contact "
               "region, in units of shear modulus times cell size."};
inline constexpr ParameterInfo kLoadHalvings{
    .key = "load_halvings",
    .label = "Load step halvings (max)",
    .unit = "",
    .minimum = 0.0,
    .maximum = 30.0,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 10.0,
    .tooltip = "When Newton fails, the frame's change of targets and loads is applied in halved "
               "steps, at most this many times."};
inline constexpr ParameterInfo kSolverThreads{
    .key = "threads",
    .label = "Threads",
    .unit = "",
    .minimum = 0.0,
    .maximum = 256.0,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 0.0,
    .tooltip = "Threads for the element loops; 0 uses every core. Results are bit-identical for "
               "any count."};

struct AccurateSettings {
    ElasticMaterial material; // E, nu, density (ElasticMaterial's declarations)
    VolumeIntegration volumeIntegration = VolumeIntegration(kVolumeIntegration.defaultValue);
    std::vector<double> youngsModuli; // per element; empty: material's (layeredYoungsModuli)
    bool gravityEnabled = false;
    Eigen::Vector3d gravity{0.0, 0.0, -9.81}; // m/s^2
    std::vector<int> fixedNodes;              // held where they are (Dirichlet), as the coarse
    std::vector<int> fixedDofs;               // single DOFs 3 node + axis (e.g. plane strain)
    double newtonTolerance = kNewtonTolerance.defaultValue;
    int newtonMaxIterations = int(kNewtonMaxIterations.defaultValue);
    double tandemStiffness = kTandemStiffness.defaultValue;
    int loadHalvings = int(kLoadHalvings.defaultValue);
    int threads = int(kSolverThreads.defaultValue);

    // Throws InvalidParameter naming the first parameter out of range.
    void validate(const HexGrid& grid) const;
    bool operator==(const AccurateSettings&) const = default;
};

} // namespace sf
