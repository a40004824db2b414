#include "train/QuantisedVectors.h"

#include <algorithm>
#include <cmath>

namespace sf {
namespace {

template <typename Vector>
QuantisedVectors quantiseAny(const std::vector<Vector>& values) {
    double largest = 0.0;
    for (const Vector& v : values)
        largest = std::max(largest, double(v.cwiseAbs().maxCoeff()));
    QuantisedVectors out;
    out.components.resize(3 * values.size(), 0);
    out.step = float(largest / kQuantisedLevels);
    if (!(out.step > 0.0f) || !std::isfinite(out.step)) {
        out.step = 0.0f;
        return out;
    }
    for (std::size_t i = 0; i < values.size(); ++i)
        for (int k = 0; k < 3; ++k) {
            const double q = std::round(double(values[i][k]) / double(out.step));
            out.components[3 * i + std::size_t(k)] =
                std::int16_t(std::clamp(q, double(-kQuantisedLevels), double(kQuantisedLevels)));
        }
    return out;
}

} // namespace

QuantisedVectors quantise(const std::vector<Eigen::Vector3d>& values) { return quantiseAny(values); }
QuantisedVectors quantise(const std::vector<Eigen::Vector3f>& values) { return quantiseAny(values); }

} // namespace sf
