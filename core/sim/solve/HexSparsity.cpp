#include "sim/solve/HexSparsity.h"

#include "sim/fem/NodeElements.h"

#include <Eigen/OrderingMethods>
#include <algorithm>

namespace sf {

HexSparsity::HexSparsity(const std::vector<std::array<int, 8>>& elements, int nodeCount,
                         const std::vector<char>& fixedDof)
    : elements_(elements), fixedDof_(fixedDof) {
    buildPattern(nodeCount);
    colour(nodeCount);
}

void HexSparsity::buildPattern(int nodeCount) {
    // Node graph and its AMD order, in Eigen's convention (SimplicialCholesky:
    // P = inverse of the AMD permutation, entry (i, j) goes to (P i, P j)).
    std::vector<Eigen::Triplet<double, int>> pairs;
    pairs.reserve(elements_.size() * 64);
    for (const auto& element : elements_)
        for (int a : element)
            for (int b : element)
                pairs.emplace_back(a, b, 1.0);
    Eigen::SparseMatrix<double, Eigen::ColMajor, int> graph(nodeCount, nodeCount);
    graph.setFromTriplets(pairs.begin(), pairs.end());
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse;
    Eigen::AMDOrdering<int>()(graph, inverse);
    const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> order = inverse.inverse();
    nodePosition_.assign(order.indices().data(), order.indices().data() + nodeCount);

    std::vector<Eigen::Triplet<double, int>> entries;
    entries.reserve(std::size_t(graph.nonZeros()) * 6);
    for (int column = 0; column < nodeCount; ++column)
        for (decltype(graph)::InnerIterator it(graph, column); it; ++it) {
            const int pa = nodePosition_[std::size_t(it.row())];
            const int pb = nodePosition_[std::size_t(column)];
            if (pa > pb)
                continue;
            for (int j = 0; j < 3; ++j)
                for (int i = 0; i < (pa == pb ? j + 1 : 3); ++i)
                    entries.emplace_back(3 * pa + i, 3 * pb + j, 0.0);
        }
    matrix_.resize(3 * nodeCount, 3 * nodeCount);
    matrix_.setFromTriplets(entries.begin(), entries.end());
    matrix_.makeCompressed();

    offsets_.assign(elements_.size() * 64, -1);
    for (std::size_t e = 0; e < elements_.size(); ++e)
        for (int a = 0; a < 8; ++a)
            for (int b = 0; b < 8; ++b) {
                const int pa = nodePosition_[std::size_t(elements_[e][std::size_t(a)])];
                const int pb = nodePosition_[std::size_t(elements_[e][std::size_t(b)])];
                if (pa >= pb)
                    continue;
                const int* rows = matrix_.innerIndexPtr() + matrix_.outerIndexPtr()[3 * pb];
                const int* end = matrix_.innerIndexPtr() + matrix_.outerIndexPtr()[3 * pb + 1];
                offset(int(e), a, b) = int(std::lower_bound(rows, end, 3 * pa) - rows);
            }
}

// Greedy, in element order: the smallest colour none of the element's node
// neighbours has. A voxel grid gets the 8 parities of its cells.
void HexSparsity::colour(int nodeCount) {
    const NodeElements elementsOfNode(elements_, nodeCount);
    std::vector<int> colourOf(elements_.size(), -1);
    std::vector<char> taken;
    for (std::size_t e = 0; e < elements_.size(); ++e) {
        taken.assign(colours_.size() + 1, 0);
        for (int n : elements_[e])
            for (int other : elementsOfNode.of(n))
                if (colourOf[std::size_t(other)] >= 0)
                    taken[std::size_t(colourOf[std::size_t(other)])] = 1;
        const int c = int(std::find(taken.begin(), taken.end(), 0) - taken.begin());
        if (c == int(colours_.size()))
            colours_.emplace_back();
        colourOf[e] = c;
        colours_[std::size_t(c)].push_back(int(e));
    }
}

void HexSparsity::setZero() {
    std::fill(matrix_.valuePtr(), matrix_.valuePtr() + matrix_.nonZeros(), 0.0);
}

// (node a, axis i) x (node b, axis j) of element e, in the upper triangle; null
// when it is in the lower one (its transpose is stored) or at a fixed DOF.
double* HexSparsity::entry(int e, int a, int b, int i, int j) {
    const auto& element = elements_[std::size_t(e)];
    const int na = element[std::size_t(a)], nb = element[std::size_t(b)];
    if (fixedDof_[std::size_t(3 * na + i)] || fixedDof_[std::size_t(3 * nb + j)])
        return nullptr;
    const int pa = nodePosition_[std::size_t(na)], pb = nodePosition_[std::size_t(nb)];
    if (pa < pb)
        return matrix_.valuePtr() + matrix_.outerIndexPtr()[3 * pb + j] + offset(e, a, b) + i;
    if (pa == pb && i <= j) // the diagonal block closes its column
        return matrix_.valuePtr() + matrix_.outerIndexPtr()[3 * pb + j + 1] - (j + 1) + i;
    return nullptr;
}

// Node pair by node pair, each 3 x 3 block's columns contiguous in the
// value array (entry() per scalar cost as much as the element Hessian).
void HexSparsity::addElement(int e, const HexStiffness& K) {
    const auto& element = elements_[std::size_t(e)];
    std::array<int, 8> position{};
    std::array<std::array<bool, 3>, 8> free{};
    for (std::size_t a = 0; a < 8; ++a) {
        position[a] = nodePosition_[std::size_t(element[a])];
        for (std::size_t i = 0; i < 3; ++i)
            free[a][i] = !fixedDof_[std::size_t(3 * element[a]) + i];
    }
    double* values = matrix_.valuePtr();
    const int* outer = matrix_.outerIndexPtr();
    for (int b = 0; b < 8; ++b) {
        const int pb = position[std::size_t(b)];
        for (int a = 0; a < 8; ++a) {
            const int pa = position[std::size_t(a)];
            if (pa > pb)
                continue;
            for (int j = 0; j < 3; ++j) {
                if (!free[std::size_t(b)][std::size_t(j)])
                    continue;
                // Above the diagonal block at the pair's offset; the diagonal
                // block closes its column.
                double* column = pa < pb ? values + outer[3 * pb + j] + offset(e, a, b)
                                         : values + outer[3 * pb + j + 1] - (j + 1);
                for (int i = 0; i < (pa < pb ? 3 : j + 1); ++i)
                    if (free[std::size_t(a)][std::size_t(i)])
                        column[i] += K(3 * a + i, 3 * b + j);
            }
        }
    }
}

void HexSparsity::addNodePairScalar(int e, int a, int b, double s) {
    for (int i = 0; i < 3; ++i)
        if (double* value = entry(e, a, b, i, i))
            *value += s;
}

void HexSparsity::setFixedDiagonal() {
    for (std::size_t dof = 0; dof < fixedDof_.size(); ++dof)
        if (fixedDof_[dof]) {
            const int p = permuted(int(dof));
            matrix_.valuePtr()[matrix_.outerIndexPtr()[p + 1] - 1] = 1.0;
        }
}

} // namespace sf
