#include "sim/accurate/StableNeoHookean.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <array>
#include <cmath>

namespace sf {
namespace {

Eigen::Matrix3d crossMatrix(const Eigen::Vector3d& v) {
    Eigen::Matrix3d m;
    m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return m;
}

// The 9 orthonormal eigen-matrices shared by I, H_J and g g^T (Smith et al.,
// Sec. 4.3): three scalings U e_i e_i^T V^T (a 3-dimensional invariant
// subspace, mixed by H_J and g g^T), three twists and three flips
// U (e_i e_j^T -+ e_j e_i^T) V^T / sqrt 2 (true eigenvectors).
struct FEigenBasis {
    std::array<Vector9d, 3> scaling;
    std::array<Vector9d, 6> twistsAndFlips;
};

FEigenBasis eigenBasis(const Eigen::Matrix3d& F) {
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Matrix3d& U = svd.matrixU();
    const Eigen::Matrix3d& V = svd.matrixV();
    FEigenBasis basis;
    for (int i = 0; i < 3; ++i)
        basis.scaling[std::size_t(i)] = vec(U.col(i) * V.col(i).transpose());
    const double r = std::sqrt(0.5);
    constexpr std::array<std::array<int, 2>, 3> pairs{{{0, 1}, {1, 2}, {0, 2}}};
    for (std::size_t p = 0; p < 3; ++p) {
        const Eigen::Matrix3d ij = U.col(pairs[p][0]) * V.col(pairs[p][1]).transpose();
        const Eigen::Matrix3d ji = U.col(pairs[p][1]) * V.col(pairs[p][0]).transpose();
        basis.twistsAndFlips[2 * p] = r * vec(ij - ji);
        basis.twistsAndFlips[2 * p + 1] = r * vec(ij + ji);
    }
    return basis;
}

} // namespace

Eigen::Matrix3d cofactor(const Eigen::Matrix3d& F) {
    Eigen::Matrix3d c;
    c.col(0) = F.col(1).cross(F.col(2));
    c.col(1) = F.col(2).cross(F.col(0));
    c.col(2) = F.col(0).cross(F.col(1));
    return c;
}

Matrix9d jacobianHessian(const Eigen::Matrix3d& F) {
    const Eigen::Matrix3d f0 = crossMatrix(F.col(0));
    const Eigen::Matrix3d f1 = crossMatrix(F.col(1));
    const Eigen::Matrix3d f2 = crossMatrix(F.col(2));
    Matrix9d H = Matrix9d::Zero();
    H.block<3, 3>(0, 3) = -f2;
    H.block<3, 3>(0, 6) = f1;
    H.block<3, 3>(3, 0) = f2;
    H.block<3, 3>(3, 6) = -f0;
    H.block<3, 3>(6, 0) = -f1;
    H.block<3, 3>(6, 3) = f0;
    return H;
}

double jacobianMinusOne(const Eigen::Matrix3d& H) {
    const double t = H.trace();
    return t + 0.5 * (t * t - (H * H).trace()) + H.determinant();
}

double muEnergy(const Eigen::Matrix3d& H, double mu) {
    const double t = H.trace();
    const double strain = jacobianMinusOne(H);
    return 0.5 * mu * (H.squaredNorm() - t * t + (H * H).trace() + strain * strain) -
           mu * H.determinant();
}

Eigen::Matrix3d muStress(const Eigen::Matrix3d& H, double mu) {
    Eigen::Matrix3d P = H + H.transpose() - cofactor(H);
    P.diagonal().array() -= H.trace();
    return mu * P + lambdaStress(H, mu);
}

double lambdaEnergy(const Eigen::Matrix3d& H, double lambda) {
    const double strain = jacobianMinusOne(H);
    return 0.5 * lambda * strain * strain;
}

Eigen::Matrix3d lambdaStress(const Eigen::Matrix3d& H, double lambda) {
    return lambda * jacobianMinusOne(H) * cofactor(Eigen::Matrix3d::Identity() + H);
}

Matrix9d fHessian(const Eigen::Matrix3d& F, const FHessianForm& form) {
    const Vector9d g = vec(cofactor(F));
    Matrix9d H = form.b * jacobianHessian(F) + form.c * g * g.transpose();
    H.diagonal().array() += form.a;
    return H;
}

Matrix9d projectedFHessian(const Eigen::Matrix3d& F, const FHessianForm& form) {
    const Matrix9d H = fHessian(F, form);
    const FEigenBasis basis = eigenBasis(F);
    std::array<double, 6> offDiagonal{};
    bool definite = true;
    for (std::size_t q = 0; q < 6; ++q) {
        offDiagonal[q] = basis.twistsAndFlips[q].dot(H * basis.twistsAndFlips[q]);
        definite = definite && offDiagonal[q] >= 0.0;
    }
    Eigen::Matrix<double, 9, 3> D;
    for (int i = 0; i < 3; ++i)
        D.col(i) = basis.scaling[std::size_t(i)];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> scaling;
    scaling.computeDirect(D.transpose() * H * D);
    definite = definite && scaling.eigenvalues().minCoeff() >= 0.0;
    if (definite)
        return H; // exact: keeps Newton quadratic wherever no clamp is needed
    Matrix9d P = Matrix9d::Zero();
    for (std::size_t q = 0; q < 6; ++q)
        if (offDiagonal[q] > 0.0)
            P += offDiagonal[q] * basis.twistsAndFlips[q] * basis.twistsAndFlips[q].transpose();
    for (int m = 0; m < 3; ++m) {
        const double value = scaling.eigenvalues()[m];
        if (value > 0.0) {
            const Vector9d w = D * scaling.eigenvectors().col(m);
            P += value * w * w.transpose();
        }
    }
    return P;
}

} // namespace sf
