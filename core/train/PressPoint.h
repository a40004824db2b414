#pragma once
// Where a generated press goes when the user does not say: the skin vertex
// highest along the project's up axis, pressed along its inward normal (cli.md),
// with the depth a fraction of the object's thickness there.

#include "common/Parameter.h"
#include "mesh/IndexedMesh.h"
#include "mesh/UpAxis.h"
#include "train/Trajectory.h"

namespace sf {

// 0.2 of the thickness: a firm press that bulges a soft object without
// driving the tool through it.
inline constexpr ParameterInfo kPressDepth{
    .key = "depth",
    .label = "Press depth",
    .unit = "of thickness",
    .minimum = 0.0,
    .maximum = 0.99,
    .minimumIncluded = false,
    .maximumIncluded = true,
    .defaultValue = 0.2,
    .tooltip = "How far the probe presses in, as a fraction of the object's thickness under the "
               "press point."};

struct PressPoint {
    int vertex = -1;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector3d inwardNormal = Eigen::Vector3d::Zero();
    double thickness = 0.0; // distance to the skin's far side along the inward normal
};

// Throws Error for an empty skin.
PressPoint topPressPoint(const IndexedMesh& skin, UpAxis up);

// Distance from `origin` along the unit `direction` to the farthest skin
// crossing (the object's extent along the ray); 0 if the ray misses the skin.
double thicknessAlong(const IndexedMesh& skin, const Eigen::Vector3d& origin,
                      const Eigen::Vector3d& direction);

enum class GeneratedMove { Press, Slide };

// A press (or press-then-slide) at the top press point along `up`. `depthFraction`
// of the thickness, in (0, 1); the slide runs along the skin's longer horizontal
// extent (of the two axes perpendicular to up) for a third of it.
Trajectory generatedTrajectory(const IndexedMesh& skin, UpAxis up, GeneratedMove move,
                               double depthFraction, double toolRadius, int frames);

} // namespace sf
