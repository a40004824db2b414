#pragma once
// The trilinear 8-node hexahedron: shape-function gradients, its quadrature,
// the rest stiffness of isotropic linear elasticity (selective reduced or full
// integration), row-sum lumped mass and the deformation gradient at the
// element centre. Written for a general element given its rest corners; the
// coarse grid's cubes are the special case.
//
// Locking: a trilinear hexahedron cannot bend at constant volume, so with the
// volumetric energy sampled at the 2x2x2 Gauss points (full integration) a
// nearly incompressible element bends far too stiffly (at nu = 0.45 a
// cantilever 2 cells thick deflects 0.76 of Euler-Bernoulli). Selective
// reduced integration (Malkus & Hughes 1978; Hughes, The Finite Element
// Method, ch. 4) splits the energy density of isotropic linear elasticity,
//
//   W(eps) = mu |eps|^2 + lambda/2 tr^2 eps,
//
// and integrates the mu part at the 8 Gauss points and the lambda part, the
// one that grows without bound as nu -> 1/2, once per element with its mean
// dilatation (1/V) integral tr eps dV (the mean B of Hughes 1980's B-bar
// method): one volume constraint per element instead of eight. Malkus and
// Hughes show it equivalent to a mixed method with one constant pressure per
// element. The mu part alone is positive definite but for the rigid motions,
// so the element has no spurious zero-energy (hourglass) mode: its null space
// is the 6 rigid motions, as with full integration.
//
// Not the deviatoric/volumetric split, mu |dev eps|^2 at the points and the
// bulk modulus lambda + 2 mu / 3 with the mean dilatation (B-bar for
// isotropic material), although it is locking-free too and a little closer
// on beams 2 or more cells thick: with one cell through the thickness nothing
// but the parasitic shear then holds the dilatation that bending makes,
// linear through the thickness and zero on average, and a cantilever 10 x 1 x
// 1 cells deflects 1.21 x Euler-Bernoulli at nu = 0.3, 1.35 x at nu = 0.45
// (with mu |eps|^2 at the points: 0.87 x and 0.97 x).
#include "sim/fem/Material.h"

#include <Eigen/Core>
#include <array>

namespace sf {

using HexNodes = Eigen::Matrix<double, 3, 8>;       // corner positions, kHexCorners order
using HexGradients = Eigen::Matrix<double, 3, 8>;   // dN_a/dX, one column per corner
using HexStiffness = Eigen::Matrix<double, 24, 24>; // DOF 3 a + i (corner a, axis i)
using HexVector = Eigen::Matrix<double, 24, 1>;

// The 2x2x2 Gauss points +-1/sqrt(3) in [-1, 1]^3, each of weight 1, in
// kHexCorners order (point a lies towards corner a).
std::array<Eigen::Vector3d, 8> hexGaussPoints();

// Gradients dN_a/dX of the shape functions at the reference point xi in [-1, 1]^3,
// and the Jacobian determinant det(dX/dxi) there.
HexGradients hexShapeGradients(const HexNodes& rest, const Eigen::Vector3d& xi,
                               double* detJ = nullptr);

// How an element integrates its lambda (volumetric) energy (see above): once,
// with the mean dilatation, or at the 8 Gauss points with the rest (locks).
enum class VolumeIntegration { SelectiveReduced, Full };
inline constexpr const char* kVolumeIntegrationNames[] = {"selective_reduced", "full"};
inline constexpr const char* kVolumeIntegrationLabels[] = {"Selective reduced", "Full (locks)"};
inline constexpr ChoiceInfo kVolumeIntegration{
    .key = "volume_integration",
    .label = "Volume integration",
    .tooltip = "Selective reduced: the volumetric (Lame lambda) energy once per element, with "
               "its mean dilatation, so that nearly incompressible material (Poisson ratio near "
               "0.5) does not lock in bending; full: at the 8 Gauss points with the rest "
               "(stiffer, locks).",
    .names = kVolumeIntegrationNames,
    .labels = kVolumeIntegrationLabels,
    .defaultValue = int(VolumeIntegration::SelectiveReduced)};

// The quadrature of one element at rest: shape-function gradients dN/dX and
// weights (det J times the Gauss weight) at the 2x2x2 points, and the mean
// gradient (1/V) integral dN/dX dV with the volume V for the volumetric term.
// The mean dilatation rule equals the one-point rule on parallelepipeds and,
// unlike it, passes the patch test on distorted hexahedra (Flanagan &
// Belytschko 1981). For a voxel grid every element is the same cube, so one
// table serves all.
struct HexQuadrature {
    std::array<HexGradients, 8> gradients;
    std::array<double, 8> weights{};
    HexGradients centreGradients;
    double centreWeight = 0.0; // V
};
HexQuadrature hexQuadrature(const HexNodes& rest);

// The Galerkin stiffness of linear elasticity (Hughes, The Finite Element
// Method, 2.8), node pair (a, b)'s 3 x 3 block with g = dN/dX:
//   full:              sum_gauss w [lambda g_a g_b^T + mu (g_a . g_b I + g_b g_a^T)],
//   selective reduced: sum_gauss w mu (g_a . g_b I + g_b g_a^T) + V lambda gm_a gm_b^T,
// gm the mean gradient. Selective reduced is the coarse model's default.
HexStiffness hexStiffness(const HexNodes& rest, const ElasticMaterial& material,
                          VolumeIntegration integration = VolumeIntegration::SelectiveReduced);

double hexVolume(const HexNodes& rest);

// m_a = rho * integral of N_a: row-sum lumping of the consistent mass; rho V / 8
// per corner for a parallelepiped.
Eigen::Matrix<double, 8, 1> hexLumpedMass(const HexNodes& rest, double density);

// The element's corners from a node-major 3 N vector (x0, y0, z0, x1, ...) of a
// mesh whose element has the corner nodes `nodes`.
inline HexNodes gatherCorners(const Eigen::VectorXd& x, const std::array<int, 8>& nodes) {
    HexNodes corners;
    for (int a = 0; a < 8; ++a)
        corners.col(a) = x.segment<3>(3 * nodes[std::size_t(a)]);
    return corners;
}

// F = sum_a x_a (dN_a/dX)^T with the gradients at the element centre.
inline Eigen::Matrix3d deformationGradient(const HexNodes& deformed,
                                           const HexGradients& centreGradients) {
    return deformed * centreGradients.transpose();
}

} // namespace sf
