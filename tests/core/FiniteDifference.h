#pragma once
// Central finite differences for the derivative tests: the gradient of a
// scalar function and the Jacobian of a vector function, step h per coordinate.
#include <Eigen/Core>
#include <functional>

namespace sf::test {

inline Eigen::VectorXd finiteDifferenceGradient(
    const std::function<double(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& x, double h) {
    Eigen::VectorXd g(x.size());
    Eigen::VectorXd y = x;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
        y[i] = x[i] + h;
        const double plus = f(y);
        y[i] = x[i] - h;
        const double minus = f(y);
        y[i] = x[i];
        g[i] = (plus - minus) / (2.0 * h);
    }
    return g;
}

inline Eigen::MatrixXd finiteDifferenceJacobian(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& x,
    double h) {
    Eigen::MatrixXd J(f(x).size(), x.size());
    Eigen::VectorXd y = x;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
        y[i] = x[i] + h;
        const Eigen::VectorXd plus = f(y);
        y[i] = x[i] - h;
        const Eigen::VectorXd minus = f(y);
        y[i] = x[i];
        J.col(i) = (plus - minus) / (2.0 * h);
    }
    return J;
}

// |a - b| / |b|, the error measure of every derivative check.
inline double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    return (a - b).norm() / b.norm();
}

} // namespace sf::test
