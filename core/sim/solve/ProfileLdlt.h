#pragma once
// LDL^T of a symmetric positive definite matrix in envelope (profile, skyline)
// storage: row i of L is stored densely from its first non-zero column to the
// diagonal, where all of the factor's fill lies (George & Liu, "Computer
// Solution of Large Sparse Positive Definite Systems", ch. 4). With a
// bandwidth-reducing ordering (reverse Cuthill-McKee) a slender object's
// envelope is hardly larger than a general sparse factor, and its triangular
// solves are contiguous dot products and axpys, several times faster per entry
// than an indexed sparse solve.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

namespace sf {

class ProfileLdlt {
public:
    // Entries below the diagonal in the envelope of A's lower triangle.
    static long envelopeSize(const Eigen::SparseMatrix<double>& A);

    // Factorises A (both triangles or the lower one; only the lower is read), in
    // double. Returns false if A is not positive definite. With `singleStorage`
    // the factor is then kept, and the solves run, in float: half the memory
    // traffic of the solves, which are bandwidth bound, and 4-wide SIMD. The
    // caller decides when float's rounding (6e-8 relative) is harmless.
    bool factorize(const Eigen::SparseMatrix<double>& A, bool singleStorage = false);
    // x <- A^-1 x. No allocation.
    void solveInPlace(Eigen::VectorXd& x) const;
    long storedEntries() const { return long(rowStart_.empty() ? 0 : rowStart_.back()); }
    bool singleStorage() const { return !Lf_.empty(); }

private:
    void load(const Eigen::SparseMatrix<double>& A);
    template <typename T>
    void solveWith(const std::vector<T>& L, Eigen::Matrix<T, Eigen::Dynamic, 1>& x) const;

    std::vector<int> first_;     // first stored column of each row
    std::vector<int> groups_;    // first rows of runs (<= 3) with one first column, and n
    std::vector<long> rowStart_; // offset of each row in L_
    std::vector<double> L_;      // L(i, first_i .. i-1), row after row
    std::vector<float> Lf_;      // the same in float, if singleStorage
    Eigen::VectorXd D_;
    mutable Eigen::VectorXf xf_; // the right-hand side in float
};

// Reverse Cuthill-McKee order of a graph (adjacency lists), each component
// started at a pseudo-peripheral vertex: order[k] is the k-th vertex.
std::vector<int> reverseCuthillMcKee(const std::vector<std::vector<int>>& adjacency);

} // namespace sf
