#include "sim/fem/HexElement.h"

#include "mesh/HexGrid.h"

#include <Eigen/LU>
#include <array>
#include <cmath>

namespace sf {
namespace {

// The corner's reference coordinates in {-1, +1}^3.
Eigen::Vector3d cornerSign(int a) {
    const auto& c = kHexCorners[static_cast<std::size_t>(a)];
    return {2.0 * c[0] - 1.0, 2.0 * c[1] - 1.0, 2.0 * c[2] - 1.0};
}

double shapeValue(int a, const Eigen::Vector3d& xi) {
    const Eigen::Vector3d s = cornerSign(a);
    return 0.125 * (1.0 + s.x() * xi.x()) * (1.0 + s.y() * xi.y()) * (1.0 + s.z() * xi.z());
}

} // namespace

std::array<Eigen::Vector3d, 8> hexGaussPoints() {
    const double g = 1.0 / std::sqrt(3.0);
    std::array<Eigen::Vector3d, 8> points;
    for (int a = 0; a < 8; ++a)
        points[static_cast<std::size_t>(a)] = g * cornerSign(a);
    return points;
}

HexGradients hexShapeGradients(const HexNodes& rest, const Eigen::Vector3d& xi, double* detJ) {
    Eigen::Matrix<double, 3, 8> dNdxi; // derivatives with respect to xi
    for (int a = 0; a < 8; ++a) {
        const Eigen::Vector3d s = cornerSign(a);
        const Eigen::Vector3d t = Eigen::Vector3d::Ones() + s.cwiseProduct(xi);
        dNdxi.col(a) = 0.125 * Eigen::Vector3d(s.x() * t.y() * t.z(), t.x() * s.y() * t.z(),
                                               t.x() * t.y() * s.z());
    }
    const Eigen::Matrix3d J = rest * dNdxi.transpose(); // dX/dxi
    if (detJ)
        *detJ = J.determinant();
    return J.transpose().inverse() * dNdxi;
}

HexQuadrature hexQuadrature(const HexNodes& rest) {
    HexQuadrature q;
    const std::array<Eigen::Vector3d, 8> points = hexGaussPoints();
    for (std::size_t p = 0; p < 8; ++p) {
        double detJ = 0.0;
        q.gradients[p] = hexShapeGradients(rest, points[p], &detJ);
        q.weights[p] = detJ; // Gauss weight 1
    }
    q.centreWeight = 0.0;
    q.centreGradients.setZero();
    for (std::size_t p = 0; p < 8; ++p) {
        q.centreWeight += q.weights[p];
        q.centreGradients += q.weights[p] * q.gradients[p];
    }
    q.centreGradients /= q.centreWeight;
    return q;
}

HexStiffness hexStiffness(const HexNodes& rest, const ElasticMaterial& material,
                          VolumeIntegration integration) {
    const Eigen::Vector2d lame = material.lame();
    const double lambda = lame[0];
    const double mu = lame[1];
    const bool full = integration == VolumeIntegration::Full;
    const double pointLambda = full ? lambda : 0.0; // selective: lambda at the mean
    const HexQuadrature q = hexQuadrature(rest);
    HexStiffness K = HexStiffness::Zero();
    for (std::size_t p = 0; p < 8; ++p) {
        const HexGradients& g = q.gradients[p];
        for (int a = 0; a < 8; ++a) {
            for (int b = 0; b < 8; ++b) {
                const Eigen::Matrix3d block =
                    pointLambda * g.col(a) * g.col(b).transpose() +
                    mu * (g.col(a).dot(g.col(b)) * Eigen::Matrix3d::Identity() +
                          g.col(b) * g.col(a).transpose());
                K.block<3, 3>(3 * a, 3 * b) += q.weights[p] * block;
            }
        }
    }
    if (!full) {
        const auto gm = Eigen::Map<const HexVector>(q.centreGradients.data());
        K.noalias() += (q.centreWeight * lambda) * gm * gm.transpose();
    }
    return K;
}

double hexVolume(const HexNodes& rest) {
    double volume = 0.0;
    for (const Eigen::Vector3d& xi : hexGaussPoints()) {
        double detJ = 0.0;
        hexShapeGradients(rest, xi, &detJ);
        volume += detJ;
    }
    return volume;
}

Eigen::Matrix<double, 8, 1> hexLumpedMass(const HexNodes& rest, double density) {
    Eigen::Matrix<double, 8, 1> mass = Eigen::Matrix<double, 8, 1>::Zero();
    for (const Eigen::Vector3d& xi : hexGaussPoints()) {
        double detJ = 0.0;
        hexShapeGradients(rest, xi, &detJ);
        for (int a = 0; a < 8; ++a)
            mass[a] += density * shapeValue(a, xi) * detJ;
    }
    return mass;
}

} // namespace sf
