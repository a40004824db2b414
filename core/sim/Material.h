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
    "youngs_modulus",
    "Young's modulus",
    "Pa",
    0.0,
    1e12,
    false,
    true,
    3e4,
    "Stiffness of the coarse object (linear elasticity). Soft tissue: 1e4 to 5e4 Pa."};
inline constexpr ParameterInfo kPoissonRatio{
    "poisson_ratio",
    "Poisson ratio",
    "",
    -0.99,
    0.5,
    true,
    false,
    0.45,
    "Lateral contraction under stretch; must stay below 0.5 (incompressible)."};
inline constexpr ParameterInfo kDensity{
    "density", "Density", "kg/m^3",
    0.0,       1e5,       true,
    true,      1000.0,    "Mass per volume, lumped onto the nodes."};

// Rayleigh damping, zeta(omega) = alpha / (2 omega) + beta omega / 2. With beta =
// 0.01 s element-scale wobble (omega > 1e3 rad/s) is overdamped, while the first
// modes of a hand-sized object (omega ~ 50 rad/s, zeta ~ 0.25) still visibly
// swing; alpha = 0.5 1/s adds a little damping of slow drift.
inline constexpr ParameterInfo kMassDamping{
    "mass_damping",
    "Mass damping (alpha)",
    "1/s",
    0.0,
    1e3,
    true,
    true,
    0.5,
    "Rayleigh damping proportional to mass: damps slow, large motions."};
inline constexpr ParameterInfo kStiffnessDamping{
    "stiffness_damping",
    "Stiffness damping (beta)",
    "s",
    0.0,
    10.0,
    true,
    true,
    0.01,
    "Rayleigh damping proportional to stiffness: damps fast, small wobbles."};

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
