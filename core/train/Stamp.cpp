#include "train/Stamp.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace sf {

ChartFrame chartFrame(const Eigen::Vector3d& origin, const Eigen::Vector3d& normal) {
    ChartFrame frame;
    frame.origin = origin;
    const double length = normal.norm();
    frame.normal = length > 0.0 ? Eigen::Vector3d(normal / length) : Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d axis =
        std::abs(frame.normal.x()) > std::cos(25.0 * M_PI / 180.0) ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
    frame.tangent = (axis - axis.dot(frame.normal) * frame.normal).normalized();
    frame.bitangent = frame.normal.cross(frame.tangent);
    return frame;
}

std::vector<Eigen::Vector3f> editedValues(const Stamp& stamp) {
    const int n = stamp.samples;
    std::vector<Eigen::Vector3f> values(stamp.values.size());
    for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = stamp.values[i];
    if (n < 2 || int(values.size()) != n * n)
        return values;
    // Smoothing: each pass a separable [1 2 1]/4 filter, the edge nodes
    // mirrored so that a pass keeps a constant chart constant.
    std::vector<Eigen::Vector3f> pass(values.size());
    auto at = [n](int i, int j) { return std::size_t(std::clamp(j, 0, n - 1) * n + std::clamp(i, 0, n - 1)); };
    for (int s = 0; s < stamp.edit.smoothing; ++s) {
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                pass[at(i, j)] = 0.25f * (values[at(i - 1, j)] + 2.0f * values[at(i, j)] + values[at(i + 1, j)]);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                values[at(i, j)] = 0.25f * (pass[at(i, j - 1)] + 2.0f * pass[at(i, j)] + pass[at(i, j + 1)]);
    }
    const double h = stamp.spacing(), crop = stamp.edit.cropRadius;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            double weight = stamp.edit.gain;
            if (crop > 0.0) {
                const double r = std::hypot(-stamp.radius + i * h, -stamp.radius + j * h);
                const double t = std::clamp((crop - r) / (0.2 * crop), 0.0, 1.0);
                weight *= t * t * (3.0 - 2.0 * t); // smoothstep: 1 within 0.8 crop, 0 beyond crop
            }
            values[at(i, j)] *= float(weight);
        }
    return values;
}

Eigen::Vector3f sampleChart(const std::vector<Eigen::Vector3f>& values, int samples, double radius,
                            double x, double y) {
    if (samples < 2 || !(radius > 0.0))
        return Eigen::Vector3f::Zero();
    const double h = 2.0 * radius / (samples - 1);
    const double gx = (x + radius) / h, gy = (y + radius) / h;
    if (!(gx >= 0.0 && gy >= 0.0 && gx <= samples - 1 && gy <= samples - 1))
        return Eigen::Vector3f::Zero();
    const int i = std::min(int(gx), samples - 2), j = std::min(int(gy), samples - 2);
    const float fx = float(gx - i), fy = float(gy - j);
    const std::size_t k = std::size_t(j * samples + i), n = std::size_t(samples);
    return (1.0f - fy) * ((1.0f - fx) * values[k] + fx * values[k + 1]) +
           fy * ((1.0f - fx) * values[k + n] + fx * values[k + n + 1]);
}

} // namespace sf
