#include "sim/coarse/RestPreconditioner.h"

#include "common/Error.h"

#include <Eigen/OrderingMethods>
#include <algorithm>
#include <cmath>

namespace sf {
namespace {

using Permutation = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;

// The kept DOFs' rows and columns of A, renumbered by index (-1: dropped).
Eigen::SparseMatrix<double> restricted(const Eigen::SparseMatrix<double>& A,
                                       const std::vector<int>& index, int n) {
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(std::size_t(A.nonZeros()));
    for (int col = 0; col < A.outerSize(); ++col)
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, col); it; ++it)
            if (index[std::size_t(it.row())] >= 0 && index[std::size_t(col)] >= 0)
                entries.emplace_back(index[std::size_t(it.row())], index[std::size_t(col)],
                                     it.value());
    Eigen::SparseMatrix<double> R(n, n);
    R.setFromTriplets(entries.begin(), entries.end());
    return R;
}

// Row order of the kept DOFs: reverse Cuthill-McKee on the graph of the nodes
// (3 DOFs each), a node's DOFs kept together.
std::vector<int> profileOrder(const Eigen::SparseMatrix<double>& A,
                              const std::vector<bool>& eliminated) {
    const int nodes = int(A.rows()) / 3;
    std::vector<std::vector<int>> adjacency(static_cast<std::size_t>(nodes));
    for (int col = 0; col < A.outerSize(); ++col)
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, col); it; ++it)
            if (it.row() / 3 != col / 3 && !eliminated[std::size_t(it.row())] &&
                !eliminated[std::size_t(col)])
                adjacency[std::size_t(col / 3)].push_back(int(it.row()) / 3);
    for (std::vector<int>& neighbours : adjacency) {
        std::sort(neighbours.begin(), neighbours.end());
        neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
    }
    std::vector<int> slot(A.rows(), -1);
    int n = 0;
    for (int node : reverseCuthillMcKee(adjacency))
        for (int i = 0; i < 3; ++i)
            if (!eliminated[std::size_t(3 * node + i)])
                slot[std::size_t(3 * node + i)] = n++;
    return slot;
}

// Non-zeros below the diagonal of the Cholesky factor of A (lower or full), by
// the elimination tree (Liu 1986; the symbolic pass of Eigen's SimplicialLDLT).
long factorNonZeros(const Eigen::SparseMatrix<double>& A) {
    const int n = int(A.rows());
    std::vector<int> parent(std::size_t(n), -1), tag(std::size_t(n), -1);
    long count = 0;
    const Eigen::SparseMatrix<double> upper = A.triangularView<Eigen::Upper>();
    for (int k = 0; k < n; ++k) {
        tag[std::size_t(k)] = k;
        for (Eigen::SparseMatrix<double>::InnerIterator it(upper, k); it; ++it)
            for (int i = int(it.row()); i < k && tag[std::size_t(i)] != k;
                 i = parent[std::size_t(i)]) {
                if (parent[std::size_t(i)] == -1)
                    parent[std::size_t(i)] = k;
                ++count;
                tag[std::size_t(i)] = k;
            }
    }
    return count;
}

// Row of each kept DOF in Eigen's AMD order (SimplicialCholesky's convention:
// P = ordering^-1, row i goes to P(i)).
std::vector<int> amdOrder(const Eigen::SparseMatrix<double>& A, const std::vector<bool>& eliminated,
                          int n) {
    std::vector<int> kept(eliminated.size(), -1);
    int next = 0;
    for (std::size_t dof = 0; dof < eliminated.size(); ++dof)
        if (!eliminated[dof])
            kept[dof] = next++;
    Permutation Pinv;
    Eigen::AMDOrdering<int>()(restricted(A, kept, n), Pinv);
    const Permutation P = Pinv.inverse();
    std::vector<int> slot(eliminated.size(), -1);
    for (std::size_t dof = 0; dof < kept.size(); ++dof)
        if (kept[dof] >= 0)
            slot[dof] = P.indices()[kept[dof]];
    return slot;
}

// Gershgorin: an upper bound of the largest eigenvalue.
double largestRowSum(const Eigen::SparseMatrix<double>& A) {
    Eigen::VectorXd sums = Eigen::VectorXd::Zero(A.rows());
    for (int col = 0; col < A.outerSize(); ++col)
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, col); it; ++it)
            sums[it.row()] += std::abs(it.value());
    return sums.size() > 0 ? sums.maxCoeff() : 0.0;
}

} // namespace

void RestPreconditioner::factorize(const Eigen::SparseMatrix<double>& A,
                                   const std::vector<bool>& eliminated, double smallestEigenvalue,
                                   Factor factor) {
    factorized_ = false;
    const int n = int(std::count(eliminated.begin(), eliminated.end(), false));
    slot_.assign(eliminated.size(), -1);
    work_.setZero(n);
    if (n == 0) { // everything fixed: nothing to solve
        factorized_ = true;
        return;
    }
    const std::vector<int> amdSlot = amdOrder(A, eliminated, n);
    const std::vector<int> profileSlot = profileOrder(A, eliminated);
    const Eigen::SparseMatrix<double> Aamd = restricted(A, amdSlot, n);
    const Eigen::SparseMatrix<double> Aprofile = restricted(A, profileSlot, n);
    const long envelope = ProfileLdlt::envelopeSize(Aprofile);
    const long sparse = factorNonZeros(Aamd);
    envelope_ = factor == Factor::Automatic ? envelope <= 3 * sparse : factor == Factor::Envelope;
    slot_ = envelope_ ? profileSlot : amdSlot;
    entries_ = envelope_ ? envelope : sparse;
    bool ok = false;
    if (envelope_) {
        ok = profile_.factorize(Aprofile, largestRowSum(Aprofile) < 1e7 * smallestEigenvalue);
    } else {
        sparse_.compute(Aamd);
        ok = sparse_.info() == Eigen::Success;
        sparseDiagonal_ = sparse_.vectorD();
    }
    if (!ok)
        throw Error("coarse model: the rest system is singular (no mass and no fixed nodes?)");
    factorized_ = true;
}

void RestPreconditioner::solveWork() const {
    if (envelope_) {
        profile_.solveInPlace(work_);
    } else if (work_.size() > 0) {
        sparse_.matrixL().solveInPlace(work_);
        work_.array() /= sparseDiagonal_.array();
        sparse_.matrixU().solveInPlace(work_);
    }
}

void RestPreconditioner::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
    for (std::size_t dof = 0; dof < slot_.size(); ++dof)
        if (slot_[dof] >= 0)
            work_[slot_[dof]] = r[Eigen::Index(dof)];
    solveWork();
    for (std::size_t dof = 0; dof < slot_.size(); ++dof)
        z[Eigen::Index(dof)] = slot_[dof] >= 0 ? work_[slot_[dof]] : 0.0;
}

void RestPreconditioner::applyInFrames(const Eigen::VectorXd& r,
                                       const std::vector<Eigen::Matrix3d>& frames,
                                       Eigen::VectorXd& z) const {
    const auto kept = [&](std::size_t node) {
        return slot_[3 * node] >= 0 || slot_[3 * node + 1] >= 0 || slot_[3 * node + 2] >= 0;
    };
    for (std::size_t node = 0; node < frames.size(); ++node) {
        if (!kept(node))
            continue;
        const Eigen::Vector3d local = frames[node].transpose() * r.segment<3>(3 * Eigen::Index(node));
        for (std::size_t i = 0; i < 3; ++i)
            if (slot_[3 * node + i] >= 0)
                work_[slot_[3 * node + i]] = local[Eigen::Index(i)];
    }
    solveWork();
    for (std::size_t node = 0; node < frames.size(); ++node) {
        Eigen::Vector3d local = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < 3; ++i)
            if (slot_[3 * node + i] >= 0)
                local[Eigen::Index(i)] = work_[slot_[3 * node + i]];
        z.segment<3>(3 * Eigen::Index(node)).noalias() = frames[node] * local;
    }
}

} // namespace sf
