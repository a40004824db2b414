#include "sim/accurate/NeoHookeanHex.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>

namespace sf {
namespace {

// out.gradient += w B^T vec(P), B the map vec(x) -> vec(F) = vec(x G^T):
// dE/dx_ia = sum_j P_ij G_ja.
void addGradient(const Eigen::Matrix3d& P, const HexGradients& G, double w, HexVector& gradient) {
    Eigen::Map<HexNodes>(gradient.data()) += w * P * G;
}

// out += w B^T A B, with B(3 j + i, 3 a + i) = G(j, a) applied as loops over its
// three non-zeros per column (a dense 9 x 24 product would cost three times more).
// Column c of B^T (A B), read as a 3 x 8 matrix (axis, node), is the 9-vector
// (A B)_c read as a 3 x 3 matrix times G: fixed-size, contiguous, vectorised
// (row updates of the column-major K were strided and took 28% of a solve).
void addHessian(const Matrix9d& A, const HexGradients& G, double w, HexStiffness& K) {
    Eigen::Matrix<double, 9, 24> AB;
    for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i)
            AB.col(3 * a + i) =
                w * (A.col(i) * G(0, a) + A.col(3 + i) * G(1, a) + A.col(6 + i) * G(2, a));
    for (int c = 0; c < 24; ++c)
        Eigen::Map<Eigen::Matrix<double, 3, 8>>(K.col(c).data()).noalias() +=
            Eigen::Map<const Eigen::Matrix3d>(AB.col(c).data()) * G;
}

// The exact w B^T (a I + b H_J + c g g^T) B without the 9 x 9 matrix: with
// d^2 J / dF_ij dF_kl = e_ikm e_jln F_mn, node pair (p, q)'s 3 x 3 block is
//   a (G_p . G_q) I3 - b [F (G_p x G_q)]_x + c (C G)_p (C G)_q^T,  C = cof F.
// The first two terms are a scalar and a vector per node pair: they are
// summed over the quadrature points and expanded into K once per element
// (expanding per point cost a quarter of a warm frame).
struct PairTerms {
    Eigen::Matrix<double, 8, 8> scalar = Eigen::Matrix<double, 8, 8>::Zero();
    std::array<Eigen::Vector3d, 28> twist; // pairs p < q, q-major

    PairTerms() {
        for (Eigen::Vector3d& v : twist)
            v.setZero();
    }
};

void addFormHessian(const Eigen::Matrix3d& F, const FHessianForm& form, const HexGradients& G,
                    double w, PairTerms& terms, HexStiffness& K) {
    terms.scalar.noalias() += (w * form.a) * (G.transpose() * G);
    if (form.b != 0.0) {
        const Eigen::Matrix3d bF = w * form.b * F;
        for (int q = 1, k = 0; q < 8; ++q)
            for (int p = 0; p < q; ++p, ++k)
                terms.twist[std::size_t(k)].noalias() += bF * G.col(p).cross(G.col(q));
    }
    if (form.c != 0.0) {
        const Eigen::Matrix<double, 3, 8> CG = cofactor(F) * G;
        const auto g = Eigen::Map<const HexVector>(CG.data());
        K.noalias() += (w * form.c) * g * g.transpose();
    }
}

void expand(const PairTerms& terms, HexStiffness& K) {
    for (int q = 0, k = 0; q < 8; ++q) {
        for (int p = 0; p < q; ++p, ++k) {
            const Eigen::Vector3d& v = terms.twist[std::size_t(k)];
            Eigen::Matrix3d block;
            block << terms.scalar(p, q), v.z(), -v.y(), //
                -v.z(), terms.scalar(p, q), v.x(),      //
                v.y(), -v.x(), terms.scalar(p, q);
            K.block<3, 3>(3 * p, 3 * q) += block;
            K.block<3, 3>(3 * q, 3 * p) += block.transpose();
        }
        K.block<3, 3>(3 * q, 3 * q).diagonal().array() += terms.scalar(q, q);
    }
}

void addPointHessian(const Eigen::Matrix3d& F, const FHessianForm& form, bool project,
                     const HexGradients& G, double w, PairTerms& terms, HexStiffness& K) {
    if (project)
        addHessian(projectedFHessian(F, form), G, w, K);
    else
        addFormHessian(F, form, G, w, terms, K);
}

} // namespace

double hexEnergy(const HexNodes& u, const HexQuadrature& q, const HexMaterialPoint& m,
                 VolumeIntegration integration, double* minDetF) {
    const bool full = integration == VolumeIntegration::Full;
    double energy = 0.0;
    double minJ = std::numeric_limits<double>::infinity();
    for (std::size_t p = 0; p < 8; ++p) {
        const Eigen::Matrix3d H = u * q.gradients[p].transpose();
        energy += q.weights[p] * muEnergy(H, m.mu);
        if (full)
            energy += q.weights[p] * lambdaEnergy(H, m.lambda);
        minJ = std::min(minJ, 1.0 + jacobianMinusOne(H));
    }
    if (!full) {
        const Eigen::Matrix3d H = u * q.centreGradients.transpose();
        energy += q.centreWeight * lambdaEnergy(H, m.lambda);
        minJ = std::min(minJ, 1.0 + jacobianMinusOne(H));
    }
    if (minDetF)
        *minDetF = minJ;
    return energy;
}

void hexDerivatives(const HexNodes& u, const HexQuadrature& q, const HexMaterialPoint& m,
                    VolumeIntegration integration, bool projectHessian, HexDerivatives& out) {
    const bool full = integration == VolumeIntegration::Full;
    out.gradient.setZero();
    out.hessian.setZero();
    out.energy = hexEnergy(u, q, m, integration, &out.minDetF);
    PairTerms terms;
    for (std::size_t p = 0; p < 8; ++p) {
        const Eigen::Matrix3d H = u * q.gradients[p].transpose();
        const Eigen::Matrix3d F = Eigen::Matrix3d::Identity() + H;
        Eigen::Matrix3d P = muStress(H, m.mu);
        FHessianForm form = muHessianForm(F, m.mu);
        if (full) {
            P += lambdaStress(H, m.lambda);
            form = form + lambdaHessianForm(F, m.lambda);
        }
        addGradient(P, q.gradients[p], q.weights[p], out.gradient);
        addPointHessian(F, form, projectHessian, q.gradients[p], q.weights[p], terms, out.hessian);
    }
    if (!full) {
        const Eigen::Matrix3d H = u * q.centreGradients.transpose();
        const Eigen::Matrix3d F = Eigen::Matrix3d::Identity() + H;
        addGradient(lambdaStress(H, m.lambda), q.centreGradients, q.centreWeight, out.gradient);
        addPointHessian(F, lambdaHessianForm(F, m.lambda), projectHessian, q.centreGradients,
                        q.centreWeight, terms, out.hessian);
    }
    if (!projectHessian)
        expand(terms, out.hessian);
}

} // namespace sf
