#include "sim/fem/Material.h"

namespace sf {

void ElasticMaterial::validate() const {
    kYoungsModulus.check(youngsModulus);
    kPoissonRatio.check(poissonRatio);
    kDensity.check(density);
}

Eigen::Vector2d ElasticMaterial::lame() const {
    const double E = youngsModulus;
    const double nu = poissonRatio;
    return {E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), E / (2.0 * (1.0 + nu))};
}

void RayleighDamping::validate() const {
    kMassDamping.check(alpha);
    kStiffnessDamping.check(beta);
}

} // namespace sf
