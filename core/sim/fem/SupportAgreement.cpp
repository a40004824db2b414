#include "sim/fem/SupportAgreement.h"

#include "common/Error.h"

#include <cmath>

namespace sf {

std::vector<char> heldPoints(const Embedding& embedding, const std::vector<int>& fixedNodes) {
    const auto& w = embedding.weights;
    std::vector<char> fixed(std::size_t(w.cols()), 0);
    for (int n : fixedNodes)
        fixed[std::size_t(n)] = 1;
    std::vector<char> held(std::size_t(w.rows()), 0);
    for (int j = 0; j < w.rows(); ++j) {
        double free = 0.0;
        for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(w, j); it; ++it)
            if (!fixed[std::size_t(it.col())])
                free += std::abs(it.value());
        held[std::size_t(j)] = free <= kHeldFreeWeight;
    }
    return held;
}

double supportMismatch(const Embedding& coarse, const std::vector<int>& coarseFixed,
                       const Embedding& accurate, const std::vector<int>& accurateFixed) {
    const std::vector<char> a = heldPoints(coarse, coarseFixed);
    const std::vector<char> b = heldPoints(accurate, accurateFixed);
    if (a.size() != b.size())
        throw Error("support agreement: the two embeddings are of different points");
    if (a.empty())
        return 0.0;
    std::size_t differ = 0;
    for (std::size_t j = 0; j < a.size(); ++j)
        differ += a[j] != b[j];
    return double(differ) / double(a.size());
}

} // namespace sf
