#pragma once
// An independent reference for the linear hexahedron: the stiffness of
// isotropic linear elasticity assembled the textbook way (Hughes, The Finite
// Element Method, 2.8 and ch. 4), from 6 x 24 strain-displacement matrices B
// (Voigt order xx, yy, zz, 2yz, 2xz, 2xy) and the elasticity matrix split
// into its mu and lambda parts,
//
//   D = mu Dmu + lambda Dlambda,  Dmu = diag(2, 2, 2, 1, 1, 1),  Dlambda = m m^T,
//   m = (1, 1, 1, 0, 0, 0)^T,
//
//   full:              K = sum_gauss w B^T D B,
//   selective reduced: K = sum_gauss w B^T (mu Dmu) B + V Bm^T (lambda Dlambda) Bm,
//                      Bm = (1/V) sum_gauss w B, V = sum_gauss w,
//
// with its own trilinear shape functions and 2x2x2 Gauss rule: nothing of
// HexElement.cpp but the corner order.
#include "mesh/HexGrid.h"
#include "sim/fem/HexElement.h"

#include <Eigen/LU>
#include <array>
#include <cmath>

namespace sf::test {

using VoigtB = Eigen::Matrix<double, 6, 24>;

struct GaussB {
    std::array<VoigtB, 8> B;
    std::array<double, 8> weight{};
};

// B and w = det(dX/dxi) at the points (+-1/sqrt 3)^3 of the element with rest corners X.
inline GaussB gaussB(const HexNodes& X) {
    GaussB out;
    const double g = 1.0 / std::sqrt(3.0);
    for (std::size_t p = 0; p < 8; ++p) {
        const auto& c = kHexCorners[p];
        const Eigen::Vector3d xi(g * (2 * c[0] - 1), g * (2 * c[1] - 1), g * (2 * c[2] - 1));
        Eigen::Matrix<double, 8, 3> dNdxi; // N_a = 1/8 prod_i (1 + s_ai xi_i)
        for (std::size_t a = 0; a < 8; ++a) {
            const auto& k = kHexCorners[a];
            const Eigen::Vector3d s(2 * k[0] - 1, 2 * k[1] - 1, 2 * k[2] - 1);
            const Eigen::Vector3d t = Eigen::Vector3d::Ones() + s.cwiseProduct(xi);
            dNdxi.row(Eigen::Index(a)) << s.x() * t.y() * t.z() / 8, t.x() * s.y() * t.z() / 8,
                t.x() * t.y() * s.z() / 8;
        }
        const Eigen::Matrix3d J = X * dNdxi; // dX/dxi
        out.weight[p] = J.determinant();
        const Eigen::Matrix<double, 8, 3> dNdX = dNdxi * J.inverse();
        VoigtB& B = out.B[p];
        B.setZero();
        for (int a = 0; a < 8; ++a) {
            const double x = dNdX(a, 0), y = dNdX(a, 1), z = dNdX(a, 2);
            B(0, 3 * a) = x;
            B(1, 3 * a + 1) = y;
            B(2, 3 * a + 2) = z;
            B(3, 3 * a + 1) = z;
            B(3, 3 * a + 2) = y;
            B(4, 3 * a) = z;
            B(4, 3 * a + 2) = x;
            B(5, 3 * a) = y;
            B(5, 3 * a + 1) = x;
        }
    }
    return out;
}

inline HexStiffness linearHexStiffness(const HexNodes& X, double lambda, double mu,
                                       VolumeIntegration integration) {
    Eigen::Matrix<double, 6, 6> Dmu = Eigen::Matrix<double, 6, 6>::Zero();
    Dmu.diagonal() << 2, 2, 2, 1, 1, 1;
    Eigen::Matrix<double, 6, 1> m;
    m << 1, 1, 1, 0, 0, 0;
    const Eigen::Matrix<double, 6, 6> Dlambda = m * m.transpose();
    const GaussB g = gaussB(X);
    const bool full = integration == VolumeIntegration::Full;
    const Eigen::Matrix<double, 6, 6> pointD = mu * Dmu + (full ? lambda : 0.0) * Dlambda;
    HexStiffness K = HexStiffness::Zero();
    VoigtB Bm = VoigtB::Zero();
    double V = 0.0;
    for (std::size_t p = 0; p < 8; ++p) {
        K += g.weight[p] * g.B[p].transpose() * pointD * g.B[p];
        Bm += g.weight[p] * g.B[p];
        V += g.weight[p];
    }
    if (!full) {
        Bm /= V;
        K += V * Bm.transpose() * (lambda * Dlambda) * Bm;
    }
    return K;
}

// The six rigid motions of the element (translations, small rotations about
// its centroid), as columns.
inline Eigen::Matrix<double, 24, 6> rigidModes(const HexNodes& X) {
    const Eigen::Vector3d centre = X.rowwise().mean();
    Eigen::Matrix<double, 24, 6> R = Eigen::Matrix<double, 24, 6>::Zero();
    for (int a = 0; a < 8; ++a) {
        const Eigen::Vector3d r = X.col(a) - centre;
        for (int i = 0; i < 3; ++i) {
            R(3 * a + i, i) = 1.0;
            R.block<3, 1>(3 * a, 3 + i) = Eigen::Vector3d::Unit(i).cross(r);
        }
    }
    return R;
}

} // namespace sf::test
