#pragma once
// The accurate model's sparse Cholesky factor: CHOLMOD's supernodal LL^T on
// the upper triangle of the assembled matrix (HexSparsity), called through
// its C interface so that the symbolic analysis is done once, the numeric
// factorisation reads our CSC arrays in place, and the solves reuse their
// workspace (cholmod_solve2): nothing is allocated per Newton iteration.
//
// Threads: Debian's CHOLMOD parallelises its supernode scatter with OpenMP
// (4 threads, fixed at its build) and OpenBLAS starts one thread per core;
// on a 2-core machine with our own element threads they fought each other
// (a 3.5K-DOF factor took 37 ms, 16 ms without them; bench_accurate). Both
// are run on the calling thread only: the factor is also deterministic then.
#include "sim/solve/HexSparsity.h"

#include <Eigen/Core>
#include <memory>

namespace sf {

class CholeskyFactor {
public:
    // Analyses the pattern of `upper` (CHOLMOD's own fill-reducing order).
    explicit CholeskyFactor(const HexSparsity::Matrix& upper);
    ~CholeskyFactor();
    CholeskyFactor(const CholeskyFactor&) = delete;
    CholeskyFactor& operator=(const CholeskyFactor&) = delete;

    // Numeric factorisation of a matrix of the analysed pattern; false when
    // it is not positive definite (then valid() is false until the next
    // successful one).
    bool factorize(const HexSparsity::Matrix& upper);
    bool valid() const { return valid_; }
    // x = A^-1 b for the last factorised A; x sized by the caller.
    void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x);
    double nonZeros() const; // of L

private:
    struct State;
    std::unique_ptr<State> state_;
    bool valid_ = false;
};

} // namespace sf
