#pragma once
// Gravity of both models: standard gravity pulling along -up.

#include "mesh/UpAxis.h"

#include <Eigen/Core>

namespace sf {

inline constexpr double kStandardGravity = 9.81; // m/s^2

inline Eigen::Vector3d gravityFor(UpAxis up) {
    return -kStandardGravity * upVector(up);
}

} // namespace sf
