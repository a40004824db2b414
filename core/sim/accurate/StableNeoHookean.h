#pragma once
// Stable Neo-Hookean elasticity (Smith, de Goes and Kim 2018, "Stable
// Neo-Hookean Flesh Simulation", Eq. 14 in the simplified form of their
// Sec. 3.4):
//
//   Psi(F) = mu/2 (I_C - 3) - mu (J - 1) + lambda'/2 (J - 1)^2,
//
// I_C = tr(F^T F), J = det F. At F = I it is stress free, it is defined (and
// pushes back) for inverted F, and its linearisation is linear elasticity with
// Lame (lambda' - mu, mu): lambda' is the Lame lambda plus mu.
//
// For selective reduced integration (NeoHookeanHex.h) the energy is split
// into a mu part and a lambda part, lambda = lambda' - mu the Lame lambda:
//
//   Psi = Psi_mu + Psi_lambda,
//   Psi_mu = mu/2 (I_C - 3) - mu (J - 1) + mu/2 (J - 1)^2,
//   Psi_lambda = lambda/2 (J - 1)^2,
//
// whose small-strain limits (H = F - I, eps = sym H) are the two parts of
// linear elasticity, mu |eps|^2 + lambda/2 tr^2 eps (HexElement.h):
//
//   Psi_mu = mu |eps|^2 + O(|H|^3),  Psi_lambda = lambda/2 tr^2 eps + O(|H|^3).
//
// (The terms mu/2 (I_C - 3) - mu (J - 1) alone are mu |eps|^2 - mu/2 tr^2 eps
// + O(|H|^3), a Lame lambda of -mu, which mu/2 (J - 1)^2 cancels.) Psi_mu is
// the stable Neo-Hookean energy itself at Lame lambda 0 (nu = 0), so each
// point that integrates it is a material point of that energy, with what
// makes it stable: a polynomial in F, finite with finite derivatives for
// every F, inverted and degenerate ones included; -mu (J - 1) + mu/2 (J - 1)^2
// falls as J grows up to J = 2, so it pushes an inverted point back towards
// J > 0 by itself; at rest its second variation is 2 mu |sym dH|^2, positive
// but for rotations. (Flory's isochoric/volumetric split, Psi(J^-1/3 F) +
// U(J), is undefined at J <= 0: no use for an inversion-safe model.) Full
// integration sums the two parts at each point: the unsplit energy.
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

// The energies take the displacement gradient H = F - I: for small strains
// I_C - 3 and J - 1 are differences of numbers near 3 and 1, and the energy
// a cancellation between them, which would leave the line search nothing to
// compare near convergence. In H they are sums of small terms.
// J - 1 = tr H + (tr^2 H - tr H^2) / 2 + det H.
double jacobianMinusOne(const Eigen::Matrix3d& H);
// The stresses too, so that the net nodal forces, small differences of
// element forces, keep their digits: cof F = I + tr H I - H^T + cof H.
// mu/2 (I_C - 3) - mu (J - 1) = mu/2 (|H|^2 - tr^2 H + tr H^2) - mu det H,
// with stress mu (F - cof F) = mu (H + H^T - tr H I - cof H); Psi_mu adds
// mu/2 (J - 1)^2, stress mu (J - 1) cof F.
double muEnergy(const Eigen::Matrix3d& H, double mu);
Eigen::Matrix3d muStress(const Eigen::Matrix3d& H, double mu);
// Psi_lambda = lambda/2 (J - 1)^2 and its stress P = lambda (J - 1) cof F.
double lambdaEnergy(const Eigen::Matrix3d& H, double lambda);
Eigen::Matrix3d lambdaStress(const Eigen::Matrix3d& H, double lambda);

// a I + b H_J + c g g^T: d^2 Psi/dF^2 of either part.
struct FHessianForm {
    double a = 0.0, b = 0.0, c = 0.0;
};
inline FHessianForm operator+(const FHessianForm& x, const FHessianForm& y) {
    return {x.a + y.a, x.b + y.b, x.c + y.c};
}
// Of s/2 (J - 1)^2: s ((J - 1) H_J + g g^T).
inline FHessianForm lambdaHessianForm(const Eigen::Matrix3d& F, double lambda) {
    return {0.0, lambda * (F.determinant() - 1.0), lambda};
}
// Of mu/2 (I_C - 3) - mu (J - 1): mu (I - H_J); plus that of mu/2 (J - 1)^2.
inline FHessianForm muHessianForm(const Eigen::Matrix3d& F, double mu) {
    return FHessianForm{mu, -mu, 0.0} + lambdaHessianForm(F, mu);
}

// The 9 x 9 matrix of the form at F, exactly, or with its negative
// eigenvalues set to zero (the nearest positive semi-definite matrix).
Matrix9d fHessian(const Eigen::Matrix3d& F, const FHessianForm& form);
Matrix9d projectedFHessian(const Eigen::Matrix3d& F, const FHessianForm& form);

} // namespace sf
