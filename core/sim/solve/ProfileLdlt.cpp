#include "sim/solve/ProfileLdlt.h"

#include "sim/solve/SimdKernels.h"

#include <algorithm>
#include <cmath>

namespace sf {
namespace {

std::vector<int> firstColumns(const Eigen::SparseMatrix<double>& A) {
    std::vector<int> first(std::size_t(A.rows()));
    for (int i = 0; i < A.rows(); ++i)
        first[std::size_t(i)] = i;
    for (int col = 0; col < A.outerSize(); ++col)
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, col); it; ++it)
            if (it.row() > col)
                first[std::size_t(it.row())] = std::min(first[std::size_t(it.row())], col);
    return first;
}

double dot(const double* a, const double* b, int n) {
    return Eigen::Map<const Eigen::VectorXd>(a, n).dot(Eigen::Map<const Eigen::VectorXd>(b, n));
}

float dot(const float* a, const float* b, int n) {
    return simd::dot(a, b, n);
}

// y -= x0 r0 + x1 r1 + x2 r2 over n entries (r1, r2 null: fewer rows).
void subtractRows(double* y, int n, const double* r0, double x0, const double* r1, double x1,
                  const double* r2, double x2) {
    using Map = Eigen::Map<const Eigen::VectorXd>;
    Eigen::Map<Eigen::VectorXd> shared(y, n);
    if (r2)
        shared -= x0 * Map(r0, n) + x1 * Map(r1, n) + x2 * Map(r2, n);
    else if (r1)
        shared -= x0 * Map(r0, n) + x1 * Map(r1, n);
    else
        shared -= x0 * Map(r0, n);
}

void subtractRows(float* y, int n, const float* r0, float x0, const float* r1, float x1,
                  const float* r2, float x2) {
    simd::subtractRows(y, n, r0, x0, r1, x1, r2, x2);
}

} // namespace

long ProfileLdlt::envelopeSize(const Eigen::SparseMatrix<double>& A) {
    const std::vector<int> first = firstColumns(A);
    long size = 0;
    for (std::size_t i = 0; i < first.size(); ++i)
        size += long(i) - first[i];
    return size;
}

// The envelope of A's lower triangle, with A's values in it.
void ProfileLdlt::load(const Eigen::SparseMatrix<double>& A) {
    const int n = int(A.rows());
    first_ = firstColumns(A);
    rowStart_.assign(std::size_t(n) + 1, 0);
    for (int i = 0; i < n; ++i)
        rowStart_[std::size_t(i) + 1] = rowStart_[std::size_t(i)] + (i - first_[std::size_t(i)]);
    L_.assign(std::size_t(rowStart_.back()), 0.0);
    D_.setZero(n);
    for (int col = 0; col < A.outerSize(); ++col)
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, col); it; ++it) {
            const int row = int(it.row());
            if (row > col)
                L_[std::size_t(rowStart_[std::size_t(row)] + col - first_[std::size_t(row)])] =
                    it.value();
            else if (row == col)
                D_[row] = it.value();
        }
    groups_.clear();
    for (int i = 0; i < n; ++i)
        if (groups_.empty() || i - groups_.back() == 3 ||
            first_[std::size_t(i)] != first_[std::size_t(groups_.back())])
            groups_.push_back(i);
    groups_.push_back(n);
}

// Row-oriented Crout: g_ij = a_ij - sum_k g_ik l_jk (g_ik = l_ik d_k), then
// l_ij = g_ij / d_j and d_i = a_ii - sum_j g_ij l_ij; all fill stays in the
// envelope. O(n b^2 / 2) for a bandwidth b.
bool ProfileLdlt::factorize(const Eigen::SparseMatrix<double>& A, bool singleStorage) {
    Lf_.clear();
    load(A);
    for (int i = 0; i < int(D_.size()); ++i) {
        const int fi = first_[std::size_t(i)];
        double* Li = L_.data() + rowStart_[std::size_t(i)] - fi; // Li[j], j >= fi
        for (int j = fi; j < i; ++j) {
            const int k0 = std::max(fi, first_[std::size_t(j)]);
            const double* Lj = L_.data() + rowStart_[std::size_t(j)] - first_[std::size_t(j)];
            Li[j] -= dot(Li + k0, Lj + k0, j - k0);
        }
        double d = D_[i];
        const double scale = std::abs(d);
        for (int j = fi; j < i; ++j) {
            const double l = Li[j] / D_[j];
            d -= l * Li[j];
            Li[j] = l;
        }
        if (!(d > 1e-14 * scale))
            return false;
        D_[i] = d;
    }
    if (singleStorage) {
        Lf_.assign(L_.begin(), L_.end());
        std::vector<double>().swap(L_);
        xf_.setZero(D_.size());
    }
    return true;
}

template <typename T>
void ProfileLdlt::solveWith(const std::vector<T>& L, Eigen::Matrix<T, Eigen::Dynamic, 1>& x) const {
    const auto row = [&](int r) { return L.data() + rowStart_[std::size_t(r)]; };
    // L y = b, by groups of up to 3 rows with one first column (a node's DOFs):
    // the dot products over their shared columns, then their small triangle.
    for (std::size_t g = 0; g + 1 < groups_.size(); ++g) {
        const int r0 = groups_[g], r1 = groups_[g + 1], f = first_[std::size_t(r0)];
        for (int r = r0; r < r1; ++r)
            x[r] -= dot(row(r), x.data() + f, r0 - f);
        for (int r = r0 + 1; r < r1; ++r)
            for (int c = r0; c < r; ++c)
                x[r] -= row(r)[c - f] * x[c];
    }
    x.array() /= D_.array().template cast<T>();
    // L^T x = y by the same groups: their shared columns in one pass over x.
    for (std::size_t g = groups_.size() - 1; g-- > 0;) {
        const int r0 = groups_[g], r1 = groups_[g + 1], f = first_[std::size_t(r0)];
        for (int r = r1 - 1; r > r0; --r)
            for (int c = r0; c < r; ++c)
                x[c] -= row(r)[c - f] * x[r];
        const int rows = r1 - r0;
        subtractRows(x.data() + f, r0 - f, row(r0), x[r0], rows > 1 ? row(r0 + 1) : nullptr,
                     rows > 1 ? x[r0 + 1] : T(0), rows > 2 ? row(r0 + 2) : nullptr,
                     rows > 2 ? x[r0 + 2] : T(0));
    }
}

void ProfileLdlt::solveInPlace(Eigen::VectorXd& x) const {
    if (Lf_.empty()) {
        solveWith(L_, x);
        return;
    }
    xf_ = x.cast<float>();
    solveWith(Lf_, xf_);
    x = xf_.cast<double>();
}

namespace {

// Breadth-first levels from `root` within the unvisited vertices; returns the
// vertices in visiting order (neighbours by increasing degree: Cuthill-McKee).
std::vector<int> breadthFirst(const std::vector<std::vector<int>>& adjacency, int root,
                              const std::vector<bool>& done, std::vector<int>& level) {
    std::vector<int> order{root};
    level[std::size_t(root)] = 0;
    for (std::size_t head = 0; head < order.size(); ++head) {
        const int v = order[head];
        std::vector<int> next;
        for (int w : adjacency[std::size_t(v)])
            if (!done[std::size_t(w)] && level[std::size_t(w)] < 0) {
                level[std::size_t(w)] = level[std::size_t(v)] + 1;
                next.push_back(w);
            }
        std::sort(next.begin(), next.end(), [&](int a, int b) {
            return adjacency[std::size_t(a)].size() < adjacency[std::size_t(b)].size();
        });
        order.insert(order.end(), next.begin(), next.end());
    }
    return order;
}

// George & Liu's pseudo-peripheral vertex: restart from a vertex of least
// degree in the last level until the eccentricity stops growing.
int peripheralVertex(const std::vector<std::vector<int>>& adjacency, int start,
                     const std::vector<bool>& done) {
    int root = start;
    int depth = -1;
    for (int round = 0; round < 8; ++round) {
        std::vector<int> level(adjacency.size(), -1);
        const std::vector<int> order = breadthFirst(adjacency, root, done, level);
        const int last = level[std::size_t(order.back())];
        if (last <= depth)
            break;
        depth = last;
        int best = order.back();
        for (int v : order)
            if (level[std::size_t(v)] == last &&
                adjacency[std::size_t(v)].size() < adjacency[std::size_t(best)].size())
                best = v;
        root = best;
    }
    return root;
}

} // namespace

std::vector<int> reverseCuthillMcKee(const std::vector<std::vector<int>>& adjacency) {
    std::vector<bool> done(adjacency.size(), false);
    std::vector<int> order;
    order.reserve(adjacency.size());
    for (std::size_t start = 0; start < adjacency.size(); ++start) {
        if (done[start])
            continue;
        std::vector<int> level(adjacency.size(), -1);
        const int root = peripheralVertex(adjacency, int(start), done);
        for (int v : breadthFirst(adjacency, root, done, level)) {
            done[std::size_t(v)] = true;
            order.push_back(v);
        }
    }
    std::reverse(order.begin(), order.end());
    return order;
}

} // namespace sf
