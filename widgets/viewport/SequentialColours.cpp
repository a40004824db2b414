#include "viewport/SequentialColours.h"

#include <algorithm>
#include <cmath>

namespace sf::widgets {
namespace {

// Viridis at t = 0, 1/8, ..., 1 (matplotlib's table, every 32nd entry, and
// its last), linear in between: close to the full map, and as the lightness of
// these points rises, so does that of every colour between them.
constexpr std::array<std::array<double, 3>, 9> kViridis{{
    {0.267004, 0.004874, 0.329415},
    {0.282623, 0.140926, 0.457517},
    {0.253935, 0.265254, 0.529983},
    {0.206756, 0.371758, 0.553117},
    {0.163625, 0.471133, 0.558148},
    {0.127568, 0.566949, 0.550556},
    {0.134692, 0.658636, 0.517649},
    {0.266941, 0.748751, 0.440573},
    {0.993248, 0.906157, 0.143936},
}};

} // namespace

std::array<double, 3> sequentialColour(double t) {
    const double x = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * (kViridis.size() - 1);
    const std::size_t i = std::min(std::size_t(x), kViridis.size() - 2);
    const double f = x - double(i);
    std::array<double, 3> c{};
    for (std::size_t k = 0; k < 3; ++k)
        c[k] = (1.0 - f) * kViridis[i][k] + f * kViridis[i + 1][k];
    return c;
}

} // namespace sf::widgets
