#include "sim/coarse/PolarDecomposition.h"

#include <Eigen/SVD>
#include <cmath>

namespace sf {

Eigen::Matrix3d polarRotationSvd(const Eigen::Matrix3d& F) {
    if (!F.allFinite())
        return Eigen::Matrix3d::Identity();
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d U = svd.matrixU();
    const Eigen::Matrix3d& V = svd.matrixV();
    if ((U * V.transpose()).determinant() < 0.0)
        U.col(2) = -U.col(2); // singular values are sorted: column 2 is the smallest
    return U * V.transpose();
}

namespace {

// x = H^-1 t for a symmetric 3x3 H by its adjugate; false unless H is positive
// definite (leading minors > 0, Sylvester's criterion) and well conditioned.
bool solveSpd3(const Eigen::Matrix3d& H, const Eigen::Vector3d& t, Eigen::Vector3d& x) {
    const double m2 = H(0, 0) * H(1, 1) - H(0, 1) * H(0, 1);
    const Eigen::Vector3d c0 = H.col(1).cross(H.col(2));
    const double det = H.col(0).dot(c0);
    if (!(H(0, 0) > 0.0 && m2 > 0.0 && det > 1e-12 * H.trace() * H.trace() * H.trace()))
        return false;
    Eigen::Matrix3d adjugate;
    adjugate << c0, H.col(2).cross(H.col(0)), H.col(0).cross(H.col(1));
    x = adjugate.transpose() * t / det;
    return true;
}

// The update w (q <- exp(w) q) that increases tr(R^T F). With G = F R^T,
// tr(exp(w)^T G) ~ tr G + w . t - 0.5 w^T (tr(G) I - sym G) w, t the axial vector
// of G - G^T (= sum_i r_i x f_i). Mueller et al. take w = t / |tr G|, a damped
// gradient step that gains a factor ~3 per iteration; the Newton step
// (tr(G) I - sym G)^-1 t converges quadratically near the solution and is used
// when that matrix is positive definite and the step stays small (the Newton
// step for an angle error theta is tan(theta)).
Eigen::Vector3d rotationUpdate(const Eigen::Matrix3d& G, bool& newton) {
    const Eigen::Vector3d t(G(2, 1) - G(1, 2), G(0, 2) - G(2, 0), G(1, 0) - G(0, 1));
    const double trace = G.trace();
    const Eigen::Matrix3d H = trace * Eigen::Matrix3d::Identity() - 0.5 * (G + G.transpose());
    Eigen::Vector3d w;
    newton = solveSpd3(H, t, w) && w.squaredNorm() < 0.25;
    return newton ? w : Eigen::Vector3d(t / (std::abs(trace) + 1e-9));
}

} // namespace

int extractRotation(const Eigen::Matrix3d& F, Eigen::Quaterniond& q, int maxIterations,
                    double angleTolerance) {
    if (!F.allFinite() || !q.coeffs().allFinite() || q.norm() < 0.5)
        q.setIdentity();
    q.normalize();
    int iteration = 0;
    while (iteration < maxIterations) {
        ++iteration;
        bool newton = false;
        const Eigen::Vector3d omega = rotationUpdate(F * q.toRotationMatrix().transpose(), newton);
        const double angle = omega.norm();
        if (!(angle >= angleTolerance)) // also stops on NaN
            break;
        // exp(w) to first order, normalised: a rotation by 2 atan(|w| / 2) about w,
        // exact to O(|w|^3), which the next iteration corrects.
        const Eigen::Vector3d half = 0.5 * omega;
        q = Eigen::Quaterniond(1.0, half.x(), half.y(), half.z()) * q;
        q.normalize();
        if (newton && angle * angle < angleTolerance)
            break; // quadratic convergence: the error left is ~angle^2
    }
    return iteration;
}

} // namespace sf
