#pragma once
// The accurate model's sparse Cholesky factor: CHOLMOD's supernodal LL^T
// (through Eigen's CholmodSupport) on the upper triangle of the assembled
// matrix (HexSparsity): symbolic analysis once, numeric factorisation per
// Newton iteration. CHOLMOD's own ordering; measured on a 12^3 box (6.6K
// DOFs, reference BLAS): 460 ms, against 790 ms keeping HexSparsity's AMD
// order and 900 ms for Eigen's simplicial LL^T.
#include "sim/HexSparsity.h"

#include <Eigen/CholmodSupport>

namespace sf {

struct CholeskyFactor : Eigen::CholmodSupernodalLLT<HexSparsity::Matrix, Eigen::Upper> {
    CholeskyFactor() {
        // An indefinite exact Hessian is an expected outcome (the solver then
        // projects it), not a message for stderr.
        cholmod().print = 0;
        cholmod().error_handler = nullptr;
    }
};

} // namespace sf
