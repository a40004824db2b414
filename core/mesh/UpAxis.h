#pragma once
// Which way is up in the skin's coordinates: one of the six axis directions.
// Gravity pulls along -up, "the bottom" is the lowest along up, the generated
// press comes down from the highest point along up, and the viewer's default
// and standard views stand the object on it.

#include <Eigen/Core>

#include <optional>
#include <string>
#include <string_view>

namespace sf {

enum class UpAxis { PlusX, MinusX, PlusY, MinusY, PlusZ, MinusZ };

// What a mesh file without a declared up axis (and an old project) means.
inline constexpr UpAxis kDefaultUpAxis = UpAxis::PlusZ;

// 0, 1 or 2: the coordinate that up runs along.
int upComponent(UpAxis up);
// +1 or -1: whether up is that coordinate's positive direction.
double upSign(UpAxis up);
// The unit vector pointing up.
Eigen::Vector3d upVector(UpAxis up);
UpAxis upAxisAlong(int component, bool positive);
// How high `p` is: its coordinate along up.
double heightOf(const Eigen::Vector3d& p, UpAxis up);

// "+x", "-y", ... as the CLI, the JSON and the project file spell it.
std::string formatUpAxis(UpAxis up);
// Reads "+x", "-y", ... (either case); nullopt for anything else.
std::optional<UpAxis> parseUpAxis(std::string_view text);

} // namespace sf
