#pragma once
// One trilinear hexahedron of stable Neo-Hookean material (StableNeoHookean.h):
// its energy, gradient and Hessian with respect to its 24 nodal coordinates.
//
// Selective reduced integration (the default) is that of the linear element
// (HexElement.h; Malkus & Hughes 1978) carried over to the non-linear energy
// by its split Psi = Psi_mu + Psi_lambda (StableNeoHookean.h):
//
//   E(u) = sum_gauss w_p Psi_mu(F_p) + V Psi_lambda(Fm),
//   F_p = I + u G_p^T,  Fm = I + u Gm^T,  Gm = (1/V) integral dN/dX dV,
//
// Psi_mu at the 8 Gauss points, Psi_lambda = lambda/2 (J - 1)^2 once with the
// element's mean deformation gradient (for small strains, its mean
// dilatation). At rest (u = 0) the Hessian is the linear selective reduced
// element of the same Lame parameters (hexStiffness): the 8-point part
// sum_p w_p B_p^T (2 mu sym) B_p carries no Lame-lambda term and is positive
// semi-definite (its null space the rigid motions), the centre part
// V lambda gm gm^T all of lambda. So the per-point PSD projection changes
// nothing at rest. Full integration evaluates Psi_mu + Psi_lambda, the
// unsplit energy, at the 8 points: it locks, and is kept for comparison.

#include "sim/fem/HexElement.h"
#include "sim/accurate/StableNeoHookean.h"

namespace sf {

struct HexMaterialPoint {
    double lambda = 0.0; // Lame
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
