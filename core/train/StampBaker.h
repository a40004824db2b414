#pragma once
// Bakes an example's stamp (method.md, "Stamping"): the skin near the contact
// point is projected orthogonally onto the tangent plane there, and the
// detail, linear over each projected triangle, is sampled at the chart's
// nodes. Only the skin near c belongs to the chart: a vertex whose outward
// normal is more than 60 degrees from the chart's, or that lies more than the
// radius off the plane or outside the square, is left out with its
// triangles, so the far side of a thin or slender object is never stamped.
// Nodes that no triangle covers are filled smoothly (harmonic from the
// covered ones).

#include "mesh/IndexedMesh.h"
#include "train/Stamp.h"
#include "train/TrainingSet.h"

#include <Eigen/Core>

#include <vector>

namespace sf {

// The least cosine between a vertex's normal and the chart's for it to belong.
inline constexpr double kChartNormalAgreement = 0.5;

// Throws InvalidParameter for stamp settings out of range (a radius below 0,
// samples outside [0, 256] or 1).
void checkStampSettings(const StampSettings& settings);

class StampBaker {
public:
    // `toolRadius` gives the default radius (settings.radius 0).
    StampBaker(const IndexedMesh& skin, const StampSettings& settings, double toolRadius);

    double radius() const { return radius_; }
    // The samples a side for a chart at `frame`: the settings', or four per
    // mean edge length of the skin's triangles within the chart, in [8, 32].
    int samplesAt(const ChartFrame& frame) const;
    // The skin vertices that belong to a chart at `frame` of half side `radius`.
    std::vector<bool> chartVertices(const ChartFrame& frame, double radius) const;

    Stamp bake(const TrainingExample& example) const;
    // Bakes a detail given at every skin vertex (world frame): `bake`'s work,
    // for callers that hold the dense detail.
    Stamp bake(const Eigen::Vector3d& contactPoint, const Eigen::Vector3d& contactNormal,
               const std::vector<Eigen::Vector3d>& detail) const;

private:
    const IndexedMesh& skin_;
    std::vector<Eigen::Vector3d> normals_; // outward, per vertex
    StampSettings settings_;
    double radius_;
};

} // namespace sf
