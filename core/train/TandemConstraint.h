#pragma once
// Which skin vertices tie the accurate skin to the coarse one in a tandem run
// ((Aa xa)_j = (Ac xc)_j, method.md step 3): the touched set (the vertices of
// the skin triangles the tool touches) or the tool's footprint (that set grown
// over the skin by a margin), which keeps the two models together over the
// whole region the tool presses, not only where it touches.

#include "common/Parameter.h"

#include <optional>
#include <string>

namespace sf {

enum class ConstraintRegion { Touched, Footprint };

inline constexpr ParameterInfo kFootprintMargin{
    "footprint_margin",
    "Footprint margin",
    "m",
    0.0,
    1e6,
    true,
    true,
    0.0,
    "How far the tool's footprint reaches over the skin beyond the touched region; 0 picks one "
    "tool radius."};

struct TandemConstraint {
    ConstraintRegion region = ConstraintRegion::Touched;
    double footprintMargin = kFootprintMargin.defaultValue; // 0: one tool radius

    double marginFor(double toolRadius) const {
        return footprintMargin > 0.0 ? footprintMargin : toolRadius;
    }
    bool operator==(const TandemConstraint&) const = default;
};

inline const char* regionName(ConstraintRegion r) {
    return r == ConstraintRegion::Touched ? "touched" : "footprint";
}
inline std::optional<ConstraintRegion> regionNamed(const std::string& name) {
    if (name == "touched")
        return ConstraintRegion::Touched;
    if (name == "footprint")
        return ConstraintRegion::Footprint;
    return std::nullopt;
}

} // namespace sf
