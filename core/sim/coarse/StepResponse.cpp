#include "sim/coarse/StepResponse.h"

#include "sim/coarse/RestPreconditioner.h"
#include "sim/solve/SimdKernels.h"

#include <algorithm>
#include <cmath>

namespace sf {
namespace {

// The cache's size: at most some 4 million doubles (32 MB) of columns, and
// never fewer than a contact's worth of nodes.
int slotCapacity(int nodeCount) {
    return std::max(64, int(4'000'000 / (9 * std::max(1, nodeCount))));
}

// Directions of W's row space whose squared singular value is below this
// fraction of the largest are dropped: forces there would take the contact
// vertices' forces to cancel almost exactly (and at 0, none can make them).
constexpr double kRankTolerance = 1e-10;

// Two row spaces of the contact vertices' weights are the same when the part
// of one's basis outside the other is below a billionth of it (squared here).
constexpr double kSpanTolerance = 1e-18;

// A rank is clean when what the pivoted factorisation leaves out of G (the
// trace of what remains) is below this fraction of G's trace: the rows span
// their rank's directions and nothing weaker but round-off. Only then is a
// set nested in another of the same rank sure to span the same space (a
// direction just below the rank tolerance would tilt it by up to 1e-5).
constexpr double kCleanRank = 1e-14;

// G = P L L^T P^T for the symmetric positive semi-definite G, stopping at the
// first pivot below `tolerance` times the largest: writes the k x r factor
// P L into `basis` and returns the rank r. Left-looking: a step computes one
// column of the factor from G's column and the columns before it (k r), and
// updates the diagonal, so the whole costs k r^2 / 2 rather than the k^2 r of
// updating all of G at every step. `diagonal`: scratch of size k.
Eigen::Index pivotedCholesky(const Eigen::Ref<const Eigen::MatrixXd>& G,
                             Eigen::Ref<Eigen::MatrixXd> basis, Eigen::Ref<Eigen::VectorXd> diagonal,
                             double tolerance) {
    const Eigen::Index k = G.rows();
    diagonal = G.diagonal();
    const double largest = diagonal.maxCoeff();
    Eigen::Index r = 0;
    for (; r < k; ++r) {
        Eigen::Index p = 0;
        const double pivot = diagonal.maxCoeff(&p);
        if (!(pivot > tolerance * largest))
            break;
        // Column r of L: (G's column p less what the columns before took) over
        // sqrt(pivot); zero at the pivots taken (round-off there, exactly).
        auto l = basis.col(r);
        l = G.col(p);
        if (r > 0)
            l.noalias() -= basis.leftCols(r) * basis.row(p).head(r).transpose();
        l /= std::sqrt(pivot);
        for (Eigen::Index i = 0; i < k; ++i)
            if (diagonal[i] == 0.0)
                l[i] = 0.0;
        l[p] = std::sqrt(pivot);
        diagonal -= l.cwiseAbs2();
        diagonal[p] = 0.0;
        diagonal = diagonal.cwiseMax(0.0);
    }
    return r;
}

// Whether sorted `inner` is a subset of sorted `outer`.
bool nested(const std::vector<int>& inner, const std::vector<int>& outer) {
    return std::includes(outer.begin(), outer.end(), inner.begin(), inner.end());
}

// In-place Cholesky factor S = L L^T (lower triangle); false if S is not
// positive definite. By columns (left-looking), so every access runs down a
// column of the column-major storage.
bool cholesky(Eigen::Ref<Eigen::MatrixXd> S) {
    const Eigen::Index n = S.rows();
    for (Eigen::Index j = 0; j < n; ++j) {
        if (j > 0)
            S.col(j).tail(n - j).noalias() -=
                S.block(j, 0, n - j, j) * S.row(j).head(j).transpose();
        const double d = S(j, j);
        if (!(d > 0.0))
            return false;
        S(j, j) = std::sqrt(d);
        S.col(j).tail(n - j - 1) /= S(j, j);
    }
    return true;
}

// y = S^-1 y with S's Cholesky factor (lower triangle), by columns.
void choleskySolve(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Ref<Eigen::VectorXd> y) {
    const Eigen::Index n = L.rows();
    for (Eigen::Index i = 0; i < n; ++i) { // L z = y
        y[i] /= L(i, i);
        y.tail(n - 1 - i) -= y[i] * L.col(i).tail(n - 1 - i);
    }
    for (Eigen::Index i = n - 1; i >= 0; --i) // L^T y = z
        y[i] = (y[i] - L.col(i).tail(n - 1 - i).dot(y.tail(n - 1 - i))) / L(i, i);
}

// Grows `m` to at least rows x cols, never shrinks it: the frames that follow
// a smaller contact allocate nothing.
void reserve(Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols) {
    if (m.rows() < rows || m.cols() < cols)
        m.resize(std::max(rows, m.rows()), std::max(cols, m.cols()));
}
void reserve(Eigen::VectorXd& v, Eigen::Index size) {
    if (v.size() < size)
        v.resize(size);
}

} // namespace

StepResponse::StepResponse(int nodeCount, const std::vector<bool>& fixed)
    : nodeCount_(nodeCount), fixed_(fixed), slot_(std::size_t(nodeCount), -1),
      unit_(Eigen::VectorXd::Zero(3 * Eigen::Index(nodeCount))),
      column_(3 * Eigen::Index(nodeCount)), nodeMark_(std::size_t(nodeCount), -1),
      nodeWeight_(std::size_t(nodeCount), 0.0),
      combined_(3 * Eigen::Index(nodeCount)) {}

void StepResponse::reset(const std::vector<bool>& fixed) {
    fixed_ = fixed;
    std::fill(slot_.begin(), slot_.end(), -1);
    slots_ = 0;
    vertices_.clear();
    factoredNodes_.clear();
    factoredVertices_.clear();
    factoredRank_ = 0;
    gatheredNodes_.clear();
    rank_ = 0;
}

// An orthonormal basis of Q's span (k x r) into orthonormal_, by modified
// Gram-Schmidt done twice (the second pass takes out what round-off left).
void StepResponse::orthonormalise(const Eigen::Ref<const Eigen::MatrixXd>& Q) {
    reserve(orthonormal_, Q.rows(), Q.cols());
    auto U = orthonormal_.topLeftCorner(Q.rows(), Q.cols());
    U = Q;
    for (Eigen::Index j = 0; j < U.cols(); ++j) {
        for (int pass = 0; pass < 2; ++pass)
            for (Eigen::Index i = 0; i < j; ++i)
                U.col(j) -= U.col(i).dot(U.col(j)) * U.col(i);
        U.col(j).normalize();
    }
}

// Whether B (k x r, of full column rank) spans what orthonormal_ does: the
// part of B outside that span is round-off.
bool StepResponse::sameSpan(const Eigen::Ref<const Eigen::MatrixXd>& B) {
    const auto U = orthonormal_.topLeftCorner(B.rows(), B.cols());
    reserve(overlap_, B.cols(), B.cols());
    auto UtB = overlap_.topLeftCorner(B.cols(), B.cols());
    UtB.noalias() = U.transpose() * B;
    reserve(outside_, B.rows(), B.cols());
    auto R = outside_.topLeftCorner(B.rows(), B.cols());
    R = B;
    R.noalias() -= U * UtB;
    return R.squaredNorm() <= kSpanTolerance * B.squaredNorm();
}

// `node`'s three columns of A0^-1, computed on first use.
void StepResponse::slotOf(const RestPreconditioner& restSystem, int node) {
    int& slot = slot_[std::size_t(node)];
    if (slot >= 0)
        return;
    if (3 * (slots_ + 1) > columns_.cols())
        columns_.conservativeResize(3 * Eigen::Index(nodeCount_),
                                    std::max<Eigen::Index>(24, 2 * columns_.cols()));
    slot = slots_++;
    for (int i = 0; i < 3; ++i) {
        unit_[3 * node + i] = 1.0;
        restSystem.apply(unit_, column_);
        unit_[3 * node + i] = 0.0;
        columns_.col(3 * slot + i) = column_;
    }
}

// K, Q and the factor of Q^T C_KK Q for the contact vertices in sorted_.
void StepResponse::prepare(const RestPreconditioner& restSystem,
                           const Eigen::SparseMatrix<double, Eigen::RowMajor>& weights) {
    vertices_ = sorted_;
    for (int node : nodes_)
        nodeMark_[std::size_t(node)] = -1;
    nodes_.clear();
    // K: the free nodes the contact vertices weigh, with G's diagonal (the
    // squares of their weights) in nodeWeight_.
    for (int v : vertices_)
        for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(weights, v); it; ++it) {
            const auto node = std::size_t(it.col());
            if (fixed_[node])
                continue;
            if (nodeMark_[node] < 0) {
                nodeMark_[node] = 0;
                nodeWeight_[node] = 0.0;
                nodes_.push_back(int(node));
            }
            nodeWeight_[node] += it.value() * it.value();
        }
    // A node whose diagonal is below the rank tolerance is never a pivot of G's
    // factor (pivots only shrink): no force of the contact vertices reaches it
    // but through round-off (a skin on a cell's face weighs the far corners
    // 1e-16), so it is left out of K.
    double heaviest = 0.0;
    for (int node : nodes_)
        heaviest = std::max(heaviest, nodeWeight_[std::size_t(node)]);
    for (int node : nodes_)
        nodeMark_[std::size_t(node)] = -1;
    nodes_.erase(std::remove_if(nodes_.begin(), nodes_.end(),
                                [&](int node) {
                                    return !(nodeWeight_[std::size_t(node)] > kRankTolerance * heaviest);
                                }),
                 nodes_.end());
    std::sort(nodes_.begin(), nodes_.end());
    for (std::size_t i = 0; i < nodes_.size(); ++i)
        nodeMark_[std::size_t(nodes_[i])] = int(i);
    rank_ = 0;
    if (nodes_.empty())
        return;
    const Eigen::Index k = Eigen::Index(nodes_.size());
    const auto fresh = std::count_if(nodes_.begin(), nodes_.end(),
                                     [&](int node) { return slot_[std::size_t(node)] < 0; });
    if (slots_ + fresh > slotCapacity(nodeCount_)) {
        std::fill(slot_.begin(), slot_.end(), -1);
        slots_ = 0;
    }
    for (int node : nodes_)
        slotOf(restSystem, node);
    // G = W^T W over K, then Q = P L from G's pivoted Cholesky factor: a basis
    // of G's range, which is W's row space.
    reserve(gram_, k, k);
    auto G = gram_.topLeftCorner(k, k);
    G.setZero();
    for (int v : vertices_)
        for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator a(weights, v); a; ++a) {
            const int i = nodeMark_[std::size_t(a.col())];
            if (i < 0)
                continue;
            for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator b(weights, v); b; ++b) {
                const int j = nodeMark_[std::size_t(b.col())];
                if (j >= 0)
                    G(i, j) += a.value() * b.value();
            }
        }
    reserve(local_, 3 * k);
    reserve(nu_, 3 * k);
    reserve(rhs_, 3 * k);
    reserve(candidate_, k, k);
    reserve(pivots_, k);
    const Eigen::Index rank =
        pivotedCholesky(G, candidate_.topLeftCorner(k, k), pivots_.head(k), kRankTolerance);
    // Only Q's span matters: nu = Q (Q^T C_KK Q)^-1 Q^T dx_K for any basis Q
    // of it. So the factor serves every set of contact vertices over the same
    // nodes with the same row space: at full rank (Q = I, the usual case on a
    // curved skin once a contact has more vertices than nodes) any set, and on a
    // flat one (whose vertices weigh a cell's upper and lower corners in the
    // same ratio, rank k / 2) the sets that grow and shrink within its cells.
    // A set within the factored one, or around it, spans a space within or
    // around its span; of the same clean rank, it is the same span: a contact
    // that grows or shrinks by a ring of vertices needs no test of its span.
    // Always against the set factored, so that no chain of such steps drifts.
    const bool full = rank == k;
    const bool clean = pivots_.head(k).sum() <= kCleanRank * G.trace();
    const bool nestedInFactored = clean && factoredClean_ &&
                                  (nested(vertices_, factoredVertices_) || nested(factoredVertices_, vertices_));
    if (rank > 0 && rank == factoredRank_ && nodes_ == factoredNodes_ &&
        (full || nestedInFactored || sameSpan(candidate_.topLeftCorner(k, rank)))) {
        rank_ = rank;
        return;
    }
    rank_ = rank;
    reserve(basis_, k, k);
    if (full)
        basis_.topLeftCorner(k, k).setIdentity();
    else
        basis_.topLeftCorner(k, rank) = candidate_.topLeftCorner(k, rank);
    factoredNodes_ = nodes_;
    factoredRank_ = rank;
    factoredVertices_ = vertices_;
    factoredClean_ = clean;
    if (!full)
        orthonormalise(basis_.topLeftCorner(k, rank));
    // C_:K in K's order, contiguous: the frame's move is then one product.
    if (gatheredNodes_ != nodes_) {
        gatheredNodes_ = nodes_;
        if (gathered_.rows() != 3 * Eigen::Index(nodeCount_) || gathered_.cols() < 3 * k)
            gathered_.resize(3 * Eigen::Index(nodeCount_), std::max(3 * k, gathered_.cols()));
        for (Eigen::Index j = 0; j < k; ++j)
            gathered_.middleCols(3 * j, 3) =
                columns_.middleCols(3 * slot_[std::size_t(nodes_[std::size_t(j)])], 3).cast<float>();
    }
    combinedFloat_.resize(3 * Eigen::Index(nodeCount_));
    reserve(system_, 3 * rank_, 3 * rank_);
    auto S = system_.topLeftCorner(3 * rank_, 3 * rank_);
    if (full) {
        for (Eigen::Index j = 0; j < k; ++j) {
            const auto column = columns_.middleCols(3 * slot_[std::size_t(nodes_[std::size_t(j)])], 3);
            for (Eigen::Index i = j; i < k; ++i)
                S.block<3, 3>(3 * i, 3 * j) = column.middleRows(3 * nodes_[std::size_t(i)], 3);
        }
    } else {
        // S = (Q x I3)^T C_KK (Q x I3) by its nine components: with C^ab the
        // k x k matrix of C_KK's (a, b) entries of the nodes' 3 x 3 blocks,
        // S's (a, b) entries of its blocks are Q^T C^ab Q. Two dense products
        // each (simd), instead of a loop over 3 x 3 blocks; and as C^ba =
        // (C^ab)^T, only the six with a >= b.
        const auto Q = basis_.topLeftCorner(k, rank_);
        reserve(component_, k, k);
        reserve(product_, k, rank_);
        reserve(reduced_, rank_, rank_);
        auto Cab = component_.topLeftCorner(k, k);
        auto T = product_.topLeftCorner(k, rank_);
        auto Sab = reduced_.topLeftCorner(rank_, rank_);
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b <= a; ++b) {
                for (Eigen::Index m = 0; m < k; ++m) {
                    const auto column =
                        columns_.col(3 * slot_[std::size_t(nodes_[std::size_t(m)])] + b);
                    for (Eigen::Index i = 0; i < k; ++i)
                        Cab(i, m) = column[3 * nodes_[std::size_t(i)] + a];
                }
                simd::multiply(int(k), int(rank_), int(k), Cab.data(), int(Cab.outerStride()),
                               Q.data(), int(Q.outerStride()), T.data(), int(T.outerStride()));
                simd::multiplyTransposed(int(rank_), int(rank_), int(k), Q.data(),
                                         int(Q.outerStride()), T.data(), int(T.outerStride()),
                                         Sab.data(), int(Sab.outerStride()));
                for (Eigen::Index l = 0; l < rank_; ++l)
                    for (Eigen::Index j = 0; j < rank_; ++j)
                        S(3 * j + a, 3 * l + b) = S(3 * l + b, 3 * j + a) = Sab(j, l);
            }
    }
    if (!cholesky(S)) {
        rank_ = 0;
        factoredRank_ = 0;
        factoredNodes_.clear();
        factoredVertices_.clear();
    }
}

std::optional<Eigen::Vector3d> StepResponse::spread(
    const RestPreconditioner& restSystem, const std::vector<Eigen::Matrix3d>& frames, double h,
    const Eigen::VectorXd& dx, const Eigen::SparseMatrix<double, Eigen::RowMajor>& weights,
    const std::vector<int>& vertices, Eigen::VectorXd& move) {
    sorted_.assign(vertices.begin(), vertices.end());
    std::sort(sorted_.begin(), sorted_.end());
    if (sorted_ != vertices_)
        prepare(restSystem, weights);
    if (rank_ == 0)
        return std::nullopt;
    // The contact's frame: the rotation of its most corrected node.
    std::size_t most = 0;
    for (std::size_t i = 1; i < nodes_.size(); ++i)
        if (dx.segment<3>(3 * nodes_[i]).squaredNorm() > dx.segment<3>(3 * nodes_[most]).squaredNorm())
            most = i;
    const Eigen::Matrix3d& R = frames[std::size_t(nodes_[most])];
    const Eigen::Index k = Eigen::Index(nodes_.size());
    for (Eigen::Index i = 0; i < k; ++i)
        local_.segment<3>(3 * i) = R.transpose() * dx.segment<3>(3 * nodes_[std::size_t(i)]);
    // alpha = S^-1 (Q x I3)^T local, nu = (Q x I3) alpha; Q = I at full rank.
    const auto Q = basis_.topLeftCorner(k, rank_);
    const bool full = rank_ == k;
    auto alpha = rhs_.head(3 * rank_);
    if (full)
        alpha = local_.head(3 * k);
    else
        for (Eigen::Index j = 0; j < rank_; ++j) {
            Eigen::Vector3d sum = Eigen::Vector3d::Zero();
            for (Eigen::Index i = 0; i < k; ++i)
                sum += Q(i, j) * local_.segment<3>(3 * i);
            alpha.segment<3>(3 * j) = sum;
        }
    choleskySolve(system_.topLeftCorner(3 * rank_, 3 * rank_), alpha);
    if (full)
        nu_.head(3 * k) = alpha;
    else
        for (Eigen::Index i = 0; i < k; ++i) {
            Eigen::Vector3d sum = Eigen::Vector3d::Zero();
            for (Eigen::Index j = 0; j < rank_; ++j)
                sum += Q(i, j) * alpha.segment<3>(3 * j);
            nu_.segment<3>(3 * i) = sum;
        }
    // move = R C_:K nu; the force on K, R nu / h^2.
    // C_:K nu as k updates of three columns each (simd: AVX2 where the CPU has it).
    const int rows = 3 * nodeCount_;
    combinedFloat_.setZero();
    for (Eigen::Index j = 0; j < k; ++j) {
        const float* column = gathered_.col(3 * j).data();
        simd::subtractRows(combinedFloat_.data(), rows, column, -float(nu_[3 * j]), column + rows,
                           -float(nu_[3 * j + 1]), column + 2 * rows, -float(nu_[3 * j + 2]));
    }
    combined_ = combinedFloat_.cast<double>();
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    for (Eigen::Index i = 0; i < k; ++i)
        force += nu_.segment<3>(3 * i);
    for (int node = 0; node < nodeCount_; ++node)
        move.segment<3>(3 * node) = R * combined_.segment<3>(3 * node);
    return R * force / (h * h);
}

} // namespace sf
