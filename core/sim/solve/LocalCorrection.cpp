#include "sim/solve/LocalCorrection.h"

#include <algorithm>

namespace sf {

LocalCorrection::LocalCorrection() = default;
LocalCorrection::~LocalCorrection() = default;

void LocalCorrection::clear() {
    factor_.reset();
    dofs_.clear();
}

void LocalCorrection::setRegion(const HexSparsity::Matrix& upper, std::vector<int> dofs) {
    std::sort(dofs.begin(), dofs.end());
    dofs.erase(std::unique(dofs.begin(), dofs.end()), dofs.end());
    dofs_ = std::move(dofs);
    const int n = int(upper.cols()), m = int(dofs_.size());
    std::vector<int> localOf(std::size_t(n), -1);
    for (int i = 0; i < m; ++i)
        localOf[std::size_t(dofs_[std::size_t(i)])] = i;
    const int* outer = upper.outerIndexPtr();
    const int* rows = upper.innerIndexPtr();
    // Local upper triangle: columns in ascending local order keep rows ascending.
    std::vector<int> localOuter(std::size_t(m + 1), 0), localRows;
    localSource_.clear();
    for (int lj = 0; lj < m; ++lj) {
        const int j = dofs_[std::size_t(lj)];
        for (int k = outer[j]; k < outer[j + 1]; ++k) {
            const int li = localOf[std::size_t(rows[k])];
            if (li >= 0) {
                localRows.push_back(li);
                localSource_.push_back(k);
            }
        }
        localOuter[std::size_t(lj + 1)] = int(localRows.size());
    }
    local_.resize(m, m);
    local_.resizeNonZeros(Eigen::Index(localRows.size()));
    std::copy(localOuter.begin(), localOuter.end(), local_.outerIndexPtr());
    std::copy(localRows.begin(), localRows.end(), local_.innerIndexPtr());
    std::fill(local_.valuePtr(), local_.valuePtr() + localRows.size(), 0.0);
    for (int lj = 0; lj < m; ++lj) // a valid pattern for the analysis: diagonal last
        local_.valuePtr()[localOuter[std::size_t(lj + 1)] - 1] = 1.0;
    cRow_.clear();
    cCol_.clear();
    cSource_.clear();
    for (int j = 0; j < n; ++j)
        for (int k = outer[j]; k < outer[j + 1]; ++k) {
            const int i = rows[k];
            if (localOf[std::size_t(j)] >= 0) { // A(i, j), j in Omega
                cRow_.push_back(i);
                cCol_.push_back(localOf[std::size_t(j)]);
                cSource_.push_back(k);
            }
            if (i != j && localOf[std::size_t(i)] >= 0) { // A(j, i), i in Omega
                cRow_.push_back(j);
                cCol_.push_back(localOf[std::size_t(i)]);
                cSource_.push_back(k);
            }
        }
    factor_ = std::make_unique<CholeskyFactor>(local_);
    rl_.setZero(m);
    zl_.setZero(m);
    s_.setZero(n);
    w_.setZero(n);
}

bool LocalCorrection::factorize(const HexSparsity::Matrix& upper) {
    const double* values = upper.valuePtr();
    double* local = local_.valuePtr();
    for (std::size_t k = 0; k < localSource_.size(); ++k)
        local[k] = values[localSource_[k]];
    return factor_->factorize(local_);
}

void LocalCorrection::apply(const HexSparsity::Matrix& upper, CholeskyFactor& global,
                            const Eigen::VectorXd& r, Eigen::VectorXd& z) {
    const double* values = upper.valuePtr();
    const int m = int(dofs_.size());
    const std::size_t nc = cRow_.size();
    // z1 = B1 r
    for (int i = 0; i < m; ++i)
        rl_[i] = r[dofs_[std::size_t(i)]];
    factor_->solve(rl_, zl_);
    // s = r - A z1
    s_ = r;
    for (std::size_t k = 0; k < nc; ++k)
        s_[cRow_[k]] -= values[cSource_[k]] * zl_[cCol_[k]];
    // z = z1 + B2 s
    global.solve(s_, z);
    for (int i = 0; i < m; ++i)
        z[dofs_[std::size_t(i)]] += zl_[i];
    // z += B1 (r - A z)
    for (int i = 0; i < m; ++i)
        rl_[i] = r[dofs_[std::size_t(i)]];
    for (std::size_t k = 0; k < nc; ++k)
        rl_[cCol_[k]] -= values[cSource_[k]] * z[cRow_[k]];
    factor_->solve(rl_, zl_);
    for (int i = 0; i < m; ++i)
        z[dofs_[std::size_t(i)]] += zl_[i];
}

} // namespace sf
