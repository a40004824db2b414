#pragma once
// One trilinear hexahedron of stable Neo-Hookean material (StableNeoHookean.h):
// its energy, gradient and Hessian with respect to its 24 nodal coordinates.
//
// Locking: trilinear hexahedra cannot deform at constant volume in bending, so
// with lambda >> mu the volumetric term, integrated at the 2x2x2 Gauss points,
// stiffens the element by orders of magnitude. Selective reduced integration
// (Hughes, The Finite Element Method, 4.4; Malkus & Hughes 1978) evaluates the
// volumetric term lambda/2 (J - 1)^2 once per element, with the element's mean
// deformation gradient (one constraint per element instead of eight), and the
// isochoric terms with the full rule, which also keeps the hourglass modes
// stiff. Full integration stays available for
// comparison (it locks) and for agreement with the coarse model's stiffness.

#include "sim/fem/HexElement.h"
#include "sim/accurate/StableNeoHookean.h"

#include <array>

namespace sf {

enum class VolumeIntegration { SelectiveReduced, Full };

// The quadrature of one element at rest: shape-function gradients dN/dX and
// weights (det J times the Gauss weight) at the 2x2x2 points, and the mean
// gradient (1/V) integral dN/dX dV with the volume V for the volumetric term.
// For a voxel grid every element is the same cube, so one table serves all.
struct HexQuadrature {
    std::array<HexGradients, 8> gradients;
    std::array<double, 8> weights{};
    HexGradients centreGradients;
    double centreWeight = 0.0; // V
};
HexQuadrature hexQuadrature(const HexNodes& rest);

struct HexMaterialPoint {
    double lambda = 0.0; // snhLame: Lame lambda + mu
    double mu = 0.0;
};

struct HexDerivatives {
    double energy = 0.0;
    HexVector gradient;
    HexStiffness hessian;
    double minDetF = 0.0; // over the quadrature points used
};

// `u`: the corners' displacements from rest, so that F = I + u G^T keeps its
// digits for small strains (x G^T would lose those of the position's size).
// Energy only (for the line search); minDetF optional.
double hexEnergy(const HexNodes& u, const HexQuadrature& q, const HexMaterialPoint& m,
                 VolumeIntegration integration, double* minDetF = nullptr);
// Energy, gradient and Hessian; with `projectHessian` each quadrature point's
// d^2 Psi / dF^2 is clamped to positive semi-definite (projectedFHessian), so
// the element Hessian, a sum of B^T A B, is positive semi-definite too.
void hexDerivatives(const HexNodes& u, const HexQuadrature& q, const HexMaterialPoint& m,
                    VolumeIntegration integration, bool projectHessian, HexDerivatives& out);

} // namespace sf
