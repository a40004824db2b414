#pragma once
// How the coarse body answers the contact's position corrections, as its own
// backward-Euler step would: the corrections spread to the whole grid through
// the step's system matrix A, not only to the nodes under the touched points.
//
// Why: a correction that moves only the nodes under the contact, weighted by
// their masses, is what an explicit step would make of the contact impulse.
// The implicit step answers a force with h^2 A^-1 f instead, so the next step
// undoes the mass-weighted correction wherever A couples the contact to the
// rest of the body, and a held tool comes to rest in a state that is not an
// elastic equilibrium (the stiffness forces of that undoing stay in the body)
// with a tool force m dx / h^2 that is a fraction of the true one.
//
// The move: with C = A^-1, the contact vertices V (the skin vertices of the
// touched triangles, weights W over the free nodes K of their elements), and
// the corrections dx_K, the move is y = C_{:K} nu with nu = Q alpha, Q a basis
// of W's row space, and alpha such that the contact vertices end where the
// corrections put them: Q^T (C_KK nu - dx_K) = 0. So the touched points stay on
// the tool, the rest of the grid follows as the step's system would have it,
// and the force that makes the move, A y / h^2 = E_K nu / h^2, is one that
// forces at the contact vertices can exert (W^T times them). A held tool then
// rests in the equilibrium of the elastic forces with forces at the contact
// vertices: the state the accurate model's tandem constraint on those
// vertices reproduces (tst_tandem), with the tool force that holds it.
//
// A is taken as the rest system A0 in the contact's rotated frame R (the
// rotation of its most corrected node), R A0 R^T: the coarse CG's own
// preconditioner (RestPreconditioner). A0^-1's columns are cached per node, and
// Q and the factor of Q^T C_KK Q while K and W's row space stay the same, so a
// frame whose contact vertices span what the last one's did costs two small
// products.

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <optional>
#include <vector>

namespace sf {

class RestPreconditioner;

class StepResponse {
public:
    StepResponse(int nodeCount, const std::vector<bool>& fixed);

    // Forget the cached columns (A0 was factorised again, or the fixed nodes changed).
    void reset(const std::vector<bool>& fixed);

    // `dx`: the corrections (3 N), non-zero only at free nodes of the contact
    // vertices' elements; `vertices`: the contact vertices, rows of `weights`
    // (the skin's embedding); `frames`: the nodes' rotations; `h`: the step.
    // Writes the whole grid's move into `move` (3 N) and returns the sum of
    // the nodal forces that make it (the contact force on the body); nothing,
    // and `move` untouched, if no vertex has a free node. Allocates only when
    // the contact vertices change.
    std::optional<Eigen::Vector3d> spread(const RestPreconditioner& restSystem,
                                          const std::vector<Eigen::Matrix3d>& frames, double h,
                                          const Eigen::VectorXd& dx,
                                          const Eigen::SparseMatrix<double, Eigen::RowMajor>& weights,
                                          const std::vector<int>& vertices, Eigen::VectorXd& move);

private:
    void slotOf(const RestPreconditioner& restSystem, int node);
    void prepare(const RestPreconditioner& restSystem,
                 const Eigen::SparseMatrix<double, Eigen::RowMajor>& weights);
    void orthonormalise(const Eigen::Ref<const Eigen::MatrixXd>& Q);
    bool sameSpan(const Eigen::Ref<const Eigen::MatrixXd>& B);

    int nodeCount_;
    std::vector<bool> fixed_;
    std::vector<int> slot_;       // node -> its columns' slot in columns_, -1 if none
    Eigen::MatrixXd columns_;     // 3 N x 3 slots: A0^-1 e_(3 node + i)
    int slots_ = 0;               // in use
    Eigen::VectorXd unit_, column_;
    // For the contact vertices of the last frame (sorted): their free nodes K,
    // Q (k x rank) and the Cholesky factor of S = (Q x I3)^T C_KK (Q x I3), in
    // buffers that only grow.
    std::vector<int> vertices_, sorted_, nodes_;
    std::vector<int> nodeMark_; // node -> position in nodes_, -1 if not in it
    std::vector<double> nodeWeight_; // node -> the sum of its squared weights over the vertices
    Eigen::Index rank_ = 0;     // 0: no response
    std::vector<int> factoredNodes_;    // the K, rank and a set of contact vertices
    Eigen::Index factoredRank_ = 0;     // (sorted) whose span system_ factors
    std::vector<int> factoredVertices_;
    bool factoredClean_ = false;        // its rank clean (see kCleanRank)
    Eigen::MatrixXd gram_, candidate_, basis_, system_; // G, its factor, the Q factored, S
    Eigen::MatrixXd orthonormal_, overlap_, outside_;   // Q's span orthonormal; sameSpan's parts
    Eigen::MatrixXd component_, product_, reduced_; // S's parts: C^ab, C^ab Q, Q^T C^ab Q
    // C_:K, contiguous (3 N x 3 k), in float: the frame's one pass over it is
    // memory bound (0.5 MB at 40 nodes of a 160-node grid in double), and its
    // columns come from a factor that is itself float where well conditioned.
    Eigen::MatrixXf gathered_;
    std::vector<int> gatheredNodes_; // the K of gathered_
    Eigen::VectorXf combinedFloat_;
    Eigen::VectorXd local_, rhs_, nu_, combined_, pivots_; // pivots_: G's diagonal as it is factored
};

} // namespace sf
