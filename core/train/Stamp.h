#pragma once
// A stamp Psi[i] (method.md, "Stamping"): the detail of example i resampled
// on a square chart in the tangent plane at its contact point c (reference
// space), in the surface's local frame (two tangents, then the normal), so
// that at run time it can be placed at another contact point and rotated onto
// the deformed skin. Its edits (gain, smoothing, crop, disable) are kept
// beside the baked values and applied on reading, so each is undone by
// setting it back and a re-bake keeps them.

#include "common/Parameter.h"
#include "train/QuantisedVectors.h"

#include <Eigen/Core>

#include <vector>

namespace sf {

inline constexpr ParameterInfo kStampRadius{
    .key = "stamp_radius",
    .label = "Stamp radius",
    .unit = "m",
    .minimum = 0.0,
    .maximum = 1e6,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 0.0,
    .tooltip = "Half the side of a stamp's square chart; 0: two tool radii, the region whose "
               "detail training reports as near the contact."};
inline constexpr ParameterInfo kStampSamples{
    .key = "stamp_samples",
    .label = "Stamp samples",
    .unit = "per side",
    .minimum = 0,
    .maximum = 256,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 0,
    .tooltip = "Samples along each side of a stamp's chart; 0: from the skin's edge length near "
               "the contact point, four samples per edge, 8 to 32 a side."};
// A stamp's radius by default, in tool radii.
inline constexpr double kStampRadii = 2.0;

struct StampSettings {
    double radius = kStampRadius.defaultValue;
    int samples = int(kStampSamples.defaultValue);
    bool operator==(const StampSettings&) const = default;
};

// The chart's axes at a contact point: the outward normal and two tangents.
// The first tangent is the world x axis projected onto the tangent plane (the
// y axis where the normal is within 25 degrees of x), so that the charts of
// nearby contacts have nearly the same frame: random frames tripled the
// replay error near the contact (method.md).
struct ChartFrame {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    Eigen::Vector3d tangent = Eigen::Vector3d::UnitX(), bitangent = Eigen::Vector3d::UnitY(),
                    normal = Eigen::Vector3d::UnitZ();
    // World vector in chart components (tangent, bitangent, normal), and back.
    Eigen::Vector3d toLocal(const Eigen::Vector3d& v) const { return {v.dot(tangent), v.dot(bitangent), v.dot(normal)}; }
    Eigen::Vector3d toWorld(const Eigen::Vector3d& v) const { return v.x() * tangent + v.y() * bitangent + v.z() * normal; }
};
ChartFrame chartFrame(const Eigen::Vector3d& origin, const Eigen::Vector3d& normal);

struct StampEdit {
    double gain = 1.0;       // scales the detail
    int smoothing = 0;       // passes of a smoothing filter over the chart
    double cropRadius = 0.0; // m; 0: the whole chart; else the stamp fades out towards it
    bool enabled = true;     // a disabled stamp is kept but not used
    bool operator==(const StampEdit&) const = default;
};

inline constexpr ParameterInfo kStampGain{
    .key = "gain", .label = "Gain", .unit = "", .minimum = 0.0, .maximum = 100.0,
    .minimumIncluded = true, .maximumIncluded = true, .defaultValue = 1.0,
    .tooltip = "Scales the stamp's detail."};
inline constexpr ParameterInfo kStampSmoothing{
    .key = "smoothing", .label = "Smoothing", .unit = "passes", .minimum = 0, .maximum = 100,
    .minimumIncluded = true, .maximumIncluded = true, .defaultValue = 0,
    .tooltip = "Passes of a 3x3 smoothing filter over the chart."};
inline constexpr ParameterInfo kStampCrop{
    .key = "crop", .label = "Crop radius", .unit = "m", .minimum = 0.0, .maximum = 1e6,
    .minimumIncluded = true, .maximumIncluded = true, .defaultValue = 0.0,
    .tooltip = "The stamp fades out between 80% of this distance from its contact point and this "
               "distance; 0: the whole chart."};

struct Stamp {
    double radius = 0.0; // half the chart's side, m
    int samples = 0;     // per side; the chart's nodes are 2 radius / (samples - 1) apart
    QuantisedVectors values; // samples^2 nodes, row by row from (-radius, -radius), local frame
    StampEdit edit;
    bool operator==(const Stamp&) const = default;

    double spacing() const { return samples > 1 ? 2.0 * radius / (samples - 1) : 0.0; }
};

// The chart's node values with the stamp's edits applied (smoothing, crop,
// gain), local frame, row by row.
std::vector<Eigen::Vector3f> editedValues(const Stamp& stamp);

// Bilinear sample of a chart's node values (row by row, `samples` a side, of
// half side `radius`) at (x, y), metres along the tangents from the contact
// point; zero outside the chart.
Eigen::Vector3f sampleChart(const std::vector<Eigen::Vector3f>& values, int samples, double radius,
                            double x, double y);

} // namespace sf
