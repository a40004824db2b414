#pragma once
// The coarse model's material: isotropic linear elasticity (Young's modulus,
// Poisson ratio), density for the lumped mass, and Rayleigh damping C = alpha M +
// beta K. Defaults describe a soft, tissue-like object (method.md: the meniscus).

#include "common/Parameter.h"

#include <Eigen/Core>

namespace sf {

// E = 3e4 Pa sits in the 1e4..5e4 Pa range of soft tissue; nu = 0.45 is nearly
// incompressible without locking the linear hexahedra badly; water's density.
inline constexpr ParameterInfo kYoungsModulus{
    .key = "youngs_modulus",
    .label = "Young's modulus",
    .unit = "Pa",
    .minimum = 0.0,
    .maximum = 1e12,
    .minimumIncluded = false,
    .maximumIncluded = true,
    .defaultValue = 3e4,
    .tooltip = "Stiffness of the coarse object (linear elasticity). Soft tissue: 1e4 to 5e4 Pa."};
inline constexpr ParameterInfo kPoissonRatio{
    .key = "poisson_ratio",
    .label = "Poisson ratio",
    .unit = "",
    .minimum = -0.99,
    .maximum = 0.5,
    .minimumIncluded = true,
    .maximumIncluded = false,
    .defaultValue = 0.45,
    .tooltip = "Lateral contraction under stretch; must stay below 0.5 (incompressible)."};
inline constexpr ParameterInfo kDensity{
    .key = "density",
    .label = "Density",
    .unit = "kg/m^3",
    .minimum = 0.0,
    .maximum = 1e5,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 1000.0,
    .tooltip = "Mass per volume of the object, lumped onto the grid nodes (rho V / 8 per element "
               "corner)."};

// Rayleigh damping, zeta(omega) = alpha / (2 omega) + beta omega / 2. With beta =
// 0.01 s element-scale wobble (omega > 1e3 rad/s) is overdamped, while the first
// modes of a hand-sized object (omega ~ 50 rad/s, zeta ~ 0.25) still visibly
// swing; alpha = 0.5 1/s adds a little damping of slow drift.
inline constexpr ParameterInfo kMassDamping{
    .key = "mass_damping",
    .label = "Mass damping (alpha)",
    .unit = "1/s",
    .minimum = 0.0,
    .maximum = 1e3,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 0.5,
    .tooltip = "Rayleigh damping proportional to mass: damps slow, large motions."};
inline constexpr ParameterInfo kStiffnessDamping{
    .key = "stiffness_damping",
    .label = "Stiffness damping (beta)",
    .unit = "s",
    .minimum = 0.0,
    .maximum = 10.0,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 0.01,
    .tooltip = "Rayleigh damping proportional to stiffness: damps fast, small wobbles."};

struct ElasticMaterial {
    double youngsModulus = kYoungsModulus.defaultValue;
    double poissonRatio = kPoissonRatio.defaultValue;
    double density = kDensity.defaultValue;

    // Throws InvalidParameter naming the first parameter out of range.
    void validate() const;
    // Lame parameters (lambda, mu) of (youngsModulus, poissonRatio).
    Eigen::Vector2d lame() const;
    bool operator==(const ElasticMaterial&) const = default;
};

struct RayleighDamping {
    double alpha = kMassDamping.defaultValue; // C = alpha M + beta K
    double beta = kStiffnessDamping.defaultValue;

    void validate() const;
    bool operator==(const RayleighDamping&) const = default;
};

} // namespace sf
