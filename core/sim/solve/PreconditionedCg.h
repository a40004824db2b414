#pragma once
// Conjugate gradients on A x = b, A symmetric given by its upper triangle
// (HexSparsity's matrix), preconditioned by the Cholesky factor of an earlier
// A (modified / inexact Newton: the Hessians of successive Newton iterations
// and of the frames of a trajectory differ little, so the old factor is an
// excellent preconditioner and one solve costs a few triangular solves
// instead of a factorisation). Serial and in a fixed order: bit-identical
// for any thread count. Nothing is allocated once the buffers are sized.
#include "sim/solve/CholeskyFactor.h"
#include "sim/solve/HexSparsity.h"

#include <Eigen/Core>
#include <functional>

namespace sf {

struct CgResult {
    bool converged = false;
    bool negativeCurvature = false; // p^T A p <= 0: A is not positive definite
    int iterations = 0;
};

class PreconditionedCg {
public:
    void resize(Eigen::Index n);
    // From x = 0 until the residual r = b - A x, in the preconditioner's norm
    // (r^T M^-1 r, about the error's energy norm when M ~ A), is `tolerance`
    // of b's, or maxIterations. The plain |r| would be a weak test here: the
    // tandem penalty makes A ~1e6 times stiffer on a few DOFs than elsewhere,
    // and |r| would then let the soft DOFs' error through.
    CgResult solve(const HexSparsity::Matrix& upper, CholeskyFactor& preconditioner,
                   const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                   int maxIterations);
    // The same with any SPD preconditioner z = M^-1 r (LocalCorrection.h).
    using Preconditioner = std::function<void(const Eigen::VectorXd& r, Eigen::VectorXd& z)>;
    CgResult solve(const HexSparsity::Matrix& upper, const Preconditioner& preconditioner,
                   const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                   int maxIterations);

private:
    Eigen::VectorXd r_, z_, p_, q_;
};

// y = A x from A's upper triangle.
void symmetricProduct(const HexSparsity::Matrix& upper, const Eigen::VectorXd& x,
                      Eigen::VectorXd& y);

} // namespace sf
