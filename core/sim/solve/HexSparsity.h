#pragma once
// The sparsity of a hexahedral mesh's Hessian, analysed once: the upper
// triangle of the 3N x 3N matrix in a fill-reducing node order (approximate
// minimum degree on the node graph, each node's 3 DOFs kept together), the
// place of every element block in it, and an element colouring.
//
// The order keeps the pattern banded for the assembly's scatter (CHOLMOD
// orders again for its factor, CholeskyFactor.h).
//
// Colours: no two elements of one colour share a node, so the elements of a
// colour can add their blocks in parallel without conflicts, and each matrix
// entry receives its terms in colour order: the sum is the same for any
// number of threads (bit-identical).

#include "sim/fem/HexElement.h"

#include <Eigen/SparseCore>
#include <array>
#include <vector>

namespace sf {

class HexSparsity {
public:
    using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

    // `fixedDof` (3N, 1: Dirichlet) rows and columns stay zero, with 1 on the
    // diagonal.
    HexSparsity(const std::vector<std::array<int, 8>>& elements, int nodeCount,
                const std::vector<char>& fixedDof);

    Matrix& matrix() { return matrix_; }
    const Matrix& matrix() const { return matrix_; }
    int permuted(int dof) const { return 3 * nodePosition_[std::size_t(dof / 3)] + dof % 3; }
    const std::vector<std::vector<int>>& colours() const { return colours_; }

    void setZero();
    // Adds K's upper triangle (in the permuted order) at element e's free DOFs.
    void addElement(int e, const HexStiffness& K);
    // Adds the 3 x 3 block (node a, node b) of element e, scaled: value I3 * s.
    void addNodePairScalar(int e, int a, int b, double s);
    void setFixedDiagonal();

private:
    int& offset(int e, int a, int b) { return offsets_[std::size_t(64 * e + 8 * a + b)]; }
    int offset(int e, int a, int b) const { return offsets_[std::size_t(64 * e + 8 * a + b)]; }
    double* entry(int e, int a, int b, int i, int j);
    void buildPattern(int nodeCount);
    void colour(int nodeCount);

    std::vector<std::array<int, 8>> elements_;
    std::vector<char> fixedDof_;     // by original DOF
    std::vector<int> nodePosition_;  // node -> position in the order
    std::vector<int> offsets_;       // per element 8 x 8: row offset in the column, -1 lower
    std::vector<std::vector<int>> colours_;
    Matrix matrix_;
};

} // namespace sf
