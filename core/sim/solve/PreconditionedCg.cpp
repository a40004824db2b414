#include "sim/solve/PreconditionedCg.h"

namespace sf {

void symmetricProduct(const HexSparsity::Matrix& upper, const Eigen::VectorXd& x,
                      Eigen::VectorXd& y) {
    const int* outer = upper.outerIndexPtr();
    const int* rows = upper.innerIndexPtr();
    const double* values = upper.valuePtr();
    y.setZero();
    for (Eigen::Index j = 0; j < upper.cols(); ++j) {
        const double xj = x[j];
        double yj = 0.0;
        int k = outer[j];
        const int last = outer[j + 1] - 1; // the diagonal closes each column
        for (; k < last; ++k) {
            y[rows[k]] += values[k] * xj;
            yj += values[k] * x[rows[k]];
        }
        y[j] += yj + values[last] * xj;
    }
}

void PreconditionedCg::resize(Eigen::Index n) {
    for (Eigen::VectorXd* v : {&r_, &z_, &p_, &q_})
        v->setZero(n);
}

CgResult PreconditionedCg::solve(const HexSparsity::Matrix& upper, CholeskyFactor& factor,
                                 const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                                 int maxIterations) {
    return solve(
        upper, [&factor](const Eigen::VectorXd& r, Eigen::VectorXd& z) { factor.solve(r, z); }, b,
        x, tolerance, maxIterations);
}

CgResult PreconditionedCg::solve(const HexSparsity::Matrix& upper,
                                 const Preconditioner& preconditioner, const Eigen::VectorXd& b,
                                 Eigen::VectorXd& x, double tolerance, int maxIterations) {
    CgResult result;
    x.setZero();
    r_ = b;
    preconditioner(r_, z_);
    p_ = z_;
    double rz = r_.dot(z_);
    const double goal = tolerance * tolerance * rz;
    while (rz > goal) {
        if (result.iterations >= maxIterations)
            return result;
        symmetricProduct(upper, p_, q_);
        const double curvature = p_.dot(q_);
        if (!(curvature > 0.0)) {
            result.negativeCurvature = true;
            return result;
        }
        const double alpha = rz / curvature;
        x += alpha * p_;
        r_ -= alpha * q_;
        preconditioner(r_, z_);
        const double rzNext = r_.dot(z_);
        p_ = z_ + (rzNext / rz) * p_;
        rz = rzNext;
        ++result.iterations;
    }
    result.converged = true;
    return result;
}

} // namespace sf
