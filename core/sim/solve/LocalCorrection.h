#pragma once
// A local exact correction of a stale global Cholesky factor, for CG
// (PreconditionedCg.h) when the contact set has changed since the factor was
// made: the tandem penalty k (1e6 times the elastic stiffness) at the vertices
// that joined or left the contact is what the old factor lacks. An exact
// factor of the Hessian restricted to a region Omega around those vertices
// (a few element layers of overlap), B1 = R^T (R A R^T)^-1 R, is combined
// with the stale global factor B2 symmetrically-multiplicatively (two-level
// Schwarz, Gauss-Seidel order local - global - local):
//
//   M^-1 = B1 + (I - B1 A) B2 (I - A B1),
//
// symmetric positive definite for any SPD B2; its condition number does not
// grow with k, since after the local solve the residual vanishes on Omega and
// the stale factor only errs in the far field's response to the clamped
// vertices. One application: one global solve, two local ones, and two
// products with A's columns on Omega.
#include "sim/solve/CholeskyFactor.h"
#include "sim/solve/HexSparsity.h"

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace sf {

class LocalCorrection {
public:
    LocalCorrection();
    ~LocalCorrection();
    // `dofs`: the region's DOFs in `upper`'s (permuted) order. Builds the
    // local pattern and analyses it.
    void setRegion(const HexSparsity::Matrix& upper, std::vector<int> dofs);
    void clear();
    bool active() const { return factor_ != nullptr; }
    int size() const { return int(dofs_.size()); }
    // The local factor of `upper`'s current values; false if not definite.
    bool factorize(const HexSparsity::Matrix& upper);
    // z = M^-1 r with the stale global factor.
    void apply(const HexSparsity::Matrix& upper, CholeskyFactor& global, const Eigen::VectorXd& r,
               Eigen::VectorXd& z);

private:
    std::vector<int> dofs_;        // local -> global (permuted) DOF, ascending
    HexSparsity::Matrix local_;    // upper triangle of R A R^T
    std::vector<int> localSource_; // local nonzero -> index in upper's values
    // A's columns on Omega (both triangles): row (global), column (local), source.
    std::vector<int> cRow_, cCol_, cSource_;
    std::unique_ptr<CholeskyFactor> factor_;
    Eigen::VectorXd rl_, zl_, s_, w_;
};

} // namespace sf
