#pragma once
// The trilinear 8-node hexahedron: shape-function gradients, rest stiffness by
// 2x2x2 Gauss quadrature (isotropic linear elasticity), row-sum lumped mass and
// the deformation gradient at the element centre. Written for a general element
// given its rest corners; the coarse grid's cubes are the special case.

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

// K_ab = sum_gauss [lambda g_a g_b^T + mu (g_a . g_b I + g_b g_a^T)] det J, the
// Galerkin stiffness of linear elasticity (Hughes, The Finite Element Method, 2.8).
HexStiffness hexStiffness(const HexNodes& rest, const ElasticMaterial& material);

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
