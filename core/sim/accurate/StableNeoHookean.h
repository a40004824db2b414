#pragma once
// Stable Neo-Hookean elasticity (Smith, de Goes and Kim 2018, "Stable
// Neo-Hookean Flesh Simulation", Eq. 14 in the simplified form of their
// Sec. 3.4):
//
//   Psi(F) = mu/2 (I_C - 3) - mu (J - 1) + lambda/2 (J - 1)^2,
//
// I_C = tr(F^T F), J = det F. At F = I it is stress free, it is defined (and
// pushes back) for inverted F, and its linearisation is linear elasticity with
// Lame (lambda - mu, mu): so lambda is the Lame lambda plus mu (snhLame).
//
// The energy is split into its isochoric part (the mu terms) and its
// volumetric part (the lambda term) so that an element can integrate them with
// different rules (selective reduced integration, NeoHookeanHexes.h).
//
// Every Hessian with respect to F met here has the form
//   a I + b H_J + c g g^T,   g = vec(dJ/dF) = vec(cof F), H_J = d^2 J / dF^2,
// and these share one eigen-system built from the SVD of F (Smith et al.,
// Sec. 4.2-4.3: the "twist" and "flip" matrices and the three scaling modes).
// projectedFHessian uses it to clamp negative eigenvalues analytically.

#include <Eigen/Core>
#include <Eigen/LU>

namespace sf {

using Matrix9d = Eigen::Matrix<double, 9, 9>;
using Vector9d = Eigen::Matrix<double, 9, 1>;

// Column-major vec(F): entry 3 j + i is F(i, j).
inline Vector9d vec(const Eigen::Matrix3d& F) {
    return Eigen::Map<const Vector9d>(F.data());
}

// cof F = dJ/dF (columns f1 x f2, f2 x f0, f0 x f1).
Eigen::Matrix3d cofactor(const Eigen::Matrix3d& F);
// H_J = d^2 J / dF^2 in vec order (Smith et al., Eq. 20): linear in F.
Matrix9d jacobianHessian(const Eigen::Matrix3d& F);

// The Lame parameters of the energy above for a material of Young's modulus E
// and Poisson ratio nu: (lambda_Lame + mu, mu).
Eigen::Vector2d snhLame(double youngsModulus, double poissonRatio);

// The energies take the displacement gradient H = F - I: for small strains
// I_C - 3 and J - 1 are differences of numbers near 3 and 1, and the energy
// a cancellation between them, which would leave the line search nothing to
// compare near convergence. In H they are sums of small terms.
// J - 1 = tr H + (tr^2 H - tr H^2) / 2 + det H.
double jacobianMinusOne(const Eigen::Matrix3d& H);
// The stresses too, so that the net nodal forces, small differences of
// element forces, keep their digits: cof F = I + tr H I - H^T + cof H.
// Psi_iso = mu/2 (I_C - 3) - mu (J - 1) = mu/2 (|H|^2 - tr^2 H + tr H^2) - mu det H,
// and its stress P = mu (F - cof F) = mu (H + H^T - tr H I - cof H).
double isochoricEnergy(const Eigen::Matrix3d& H, double mu);
Eigen::Matrix3d isochoricStress(const Eigen::Matrix3d& H, double mu);
// Psi_vol = lambda/2 (J - 1)^2 and its stress P = lambda (J - 1) cof F.
double volumetricEnergy(const Eigen::Matrix3d& H, double lambda);
Eigen::Matrix3d volumetricStress(const Eigen::Matrix3d& H, double lambda);

// a I + b H_J + c g g^T: d^2 Psi/dF^2 of either part.
struct FHessianForm {
    double a = 0.0, b = 0.0, c = 0.0;
};
inline FHessianForm isochoricHessianForm(double mu) {
    return {mu, -mu, 0.0};
}
inline FHessianForm volumetricHessianForm(const Eigen::Matrix3d& F, double lambda) {
    return {0.0, lambda * (F.determinant() - 1.0), lambda};
}

// The 9 x 9 matrix of the form at F, exactly, or with its negative
// eigenvalues set to zero (the nearest positive semi-definite matrix).
Matrix9d fHessian(const Eigen::Matrix3d& F, const FHessianForm& form);
Matrix9d projectedFHessian(const Eigen::Matrix3d& F, const FHessianForm& form);

} // namespace sf
