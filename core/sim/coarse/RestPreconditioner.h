#pragma once
// The preconditioner of the coarse model's conjugate gradients: an LDL^T factor
// of the REST system A0 = (1 + h alpha) M + (h beta + h^2) K0, computed once per
// time step size, material or set of fixed nodes. The co-rotated system only
// rotates K0 element by element, so A0^-1 (applied in the nodes' rotated frames
// by CoarseModel) is close to its inverse and CG converges in a few iterations.
//
// Two factors, picked by size: the envelope factor (ProfileLdlt) in reverse
// Cuthill-McKee order, fastest for slender objects, or Eigen's sparse LDL^T in
// AMD order when the envelope would be more than 3 times larger (compact
// objects). The permutation is folded into the gather/scatter, so that apply()
// allocates nothing (Eigen's own permuted solve allocates a mask).

#include "sim/solve/ProfileLdlt.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <vector>

namespace sf {

class RestPreconditioner {
public:
    enum class Factor { Automatic, Envelope, Sparse };

    // Factorises A (3 N x 3 N, node-major DOFs, both triangles) restricted to the
    // DOFs with eliminated[dof] == false. Throws Error if A is singular there.
    // `smallestEigenvalue` is a lower bound of A's spectrum (the mass term's
    // (1 + h alpha) min m, as K0 is positive semi-definite), 0 if unknown: when
    // the resulting condition bound (Gershgorin over it, some 10 times the true
    // condition number here) is below 1e7, the envelope factor is stored in float.
    // L D L^T stays positive definite whatever the rounding (D > 0 is kept in
    // double); at that condition it costs no extra CG iterations (measured on the
    // benchmark's beams). `factor` forces one of the two factors (for tests).
    void factorize(const Eigen::SparseMatrix<double>& A, const std::vector<bool>& eliminated,
                   double smallestEigenvalue = 0.0, Factor factor = Factor::Automatic);
    bool factorized() const { return factorized_; }

    // z = A0^-1 r on the kept DOFs; z = 0 on the eliminated ones. Both of size
    // 3 N; z may be r itself.
    void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const;
    // z = B A0^-1 B^T r with B = diag(frames), one rotation per node: the rest
    // system seen in the nodes' rotated frames. The rotations are folded into
    // the gather and scatter, so this costs no more passes than apply().
    void applyInFrames(const Eigen::VectorXd& r, const std::vector<Eigen::Matrix3d>& frames,
                       Eigen::VectorXd& z) const;

    // Entries of the factor below the diagonal, and whether it is the envelope one.
    long factorEntries() const { return entries_; }
    bool usesEnvelope() const { return envelope_; }
    bool usesFloat() const { return envelope_ && profile_.singleStorage(); }

private:
    void solveWork() const;

    ProfileLdlt profile_;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>>
        sparse_;
    Eigen::VectorXd sparseDiagonal_; // sparse_.vectorD(), kept: it returns a copy
    std::vector<int> slot_; // DOF -> row of the permuted system, -1 if eliminated
    mutable Eigen::VectorXd work_;
    long entries_ = 0;
    bool envelope_ = false;
    bool factorized_ = false;
};

} // namespace sf
