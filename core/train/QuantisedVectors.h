#pragma once
// Detail and stamp values kept as 16-bit integers times one step per array
// (method.md: stamps and sparse details stored compactly). The step is the
// largest component's magnitude over 32767, so every value is within half a
// step, 1.5e-5 of the largest, of what was quantised, at a quarter of a
// double's size. What training keeps is the quantised array itself, so a
// saved and reopened project holds the same integers and decodes bit for bit.

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace sf {

inline constexpr int kQuantisedLevels = 32767;

struct QuantisedVectors {
    float step = 0.0f;                     // of one integer unit; 0 for all-zero values
    std::vector<std::int16_t> components;  // x, y, z per vector

    std::size_t size() const { return components.size() / 3; }
    bool empty() const { return components.empty(); }
    Eigen::Vector3f operator[](std::size_t i) const {
        return step * Eigen::Vector3f(float(components[3 * i]), float(components[3 * i + 1]),
                                      float(components[3 * i + 2]));
    }
    bool operator==(const QuantisedVectors&) const = default;
};

QuantisedVectors quantise(const std::vector<Eigen::Vector3d>& values);
QuantisedVectors quantise(const std::vector<Eigen::Vector3f>& values);

} // namespace sf
