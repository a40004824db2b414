#pragma once
// Euler's elastica for a cantilever under a dead end load: the reference for
// large deflections of a slender beam (inextensible, shear-rigid, plane
// sections, linear moment-curvature M = EI theta'). With s the arc length over
// the length L and theta the slope, a load P perpendicular to the undeformed
// axis at s = 1 and the clamp at s = 0:
//
//   theta'' = -alpha cos theta,  theta(0) = 0,  theta'(1) = 0,  alpha = P L^2 / EI,
//
// solved by shooting on theta'(0) (bisection, classical Runge-Kutta in s).
// The tip moves by (integral of cos theta ds - 1, integral of sin theta ds)
// L. For small alpha the deflection is alpha / 3 L (Euler-Bernoulli); at
// alpha = 1, 0.3017 L (Bisshopp & Drucker 1945).
#include <Eigen/Core>
#include <cmath>

namespace sf::test {

struct ElasticaTip {
    double along = 0.0;  // displacement along the undeformed axis, / L (negative)
    double across = 0.0; // along the load, / L
};

inline ElasticaTip elasticaTip(double alpha) {
    constexpr int steps = 2000;
    // State (theta, theta', x, y) over s in [0, 1] from theta'(0) = curvature.
    const auto shoot = [alpha](double curvature) {
        Eigen::Vector4d y(0.0, curvature, 0.0, 0.0);
        const auto rate = [alpha](const Eigen::Vector4d& z) {
            return Eigen::Vector4d(z[1], -alpha * std::cos(z[0]), std::cos(z[0]), std::sin(z[0]));
        };
        const double h = 1.0 / steps;
        for (int i = 0; i < steps; ++i) {
            const Eigen::Vector4d k1 = rate(y);
            const Eigen::Vector4d k2 = rate(y + 0.5 * h * k1);
            const Eigen::Vector4d k3 = rate(y + 0.5 * h * k2);
            const Eigen::Vector4d k4 = rate(y + h * k3);
            y += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
        return y;
    };
    // theta'(1) = theta'(0) - alpha integral cos theta: negative at theta'(0) =
    // 0, not negative at theta'(0) = alpha (|cos| <= 1), and it rises with
    // theta'(0) on the way: bisect.
    double low = 0.0, high = alpha;
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (low + high);
        (shoot(mid)[1] < 0.0 ? low : high) = mid;
    }
    const Eigen::Vector4d end = shoot(0.5 * (low + high));
    return {end[2] - 1.0, end[3]};
}

} // namespace sf::test
