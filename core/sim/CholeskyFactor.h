#pragma once
// The accurate model's sparse Cholesky factor: Eigen's simplicial LL^T on the
// upper triangle of a matrix already in a fill-reducing order (HexSparsity),
// so that factorize() works on the matrix in place: symbolic analysis once,
// numeric factorisation per Newton iteration.
#include "sim/HexSparsity.h"

#include <Eigen/SparseCholesky>

namespace sf {

struct CholeskyFactor
    : Eigen::SimplicialLLT<HexSparsity::Matrix, Eigen::Upper, Eigen::NaturalOrdering<int>> {};

} // namespace sf
