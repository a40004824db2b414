#pragma once
// The generators of probe trajectories, reproducible from their parameters
// and seed: a press at a point of the skin (in along the inward normal to a
// depth, hold, out), a slide (a press that moves along the surface before it
// leaves: the friction bulges), and a grid of presses or slides at points
// spread evenly over a region of the skin (SurfaceSamples).

#include "mesh/IndexedMesh.h"
#include "mesh/SurfaceRegion.h"
#include "mesh/SurfaceSamples.h"
#include "train/PressPoint.h"
#include "train/Trajectory.h"

#include <cstdint>
#include <vector>

namespace sf {

inline constexpr ParameterInfo kGridCount{
    .key = "count",
    .label = "Points",
    .unit = "",
    .minimum = 1,
    .maximum = 10000,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 12,
    .tooltip = "How many presses or slides the grid spreads over the region."};

inline constexpr ParameterInfo kSlideLength{
    .key = "slide_length",
    .label = "Slide length",
    .unit = "tool radii",
    .minimum = 0.0,
    .maximum = 100.0,
    .minimumIncluded = false,
    .maximumIncluded = true,
    .defaultValue = 2.0,
    .tooltip = "How far a generated slide moves along the surface, in tool radii."};

// 3 s at the default 0.01 s step: slow enough that the coarse body is near
// rest on the frames that are solved. On the bumpy capsule (84 coarse
// elements) a press of 0.8 s kept it swinging (kinetic energy 0.5-0.8 of the
// elastic in the median frame) and d held the swing (rms 0.89 of the accurate
// motion, 27% of its energy within two tool radii); at 3 s: 0.12-0.15, 0.37, 58%.
inline constexpr ParameterInfo kGeneratedFrames{
    .key = "frames",
    .label = "Frames",
    .unit = "",
    .minimum = 4,
    .maximum = 1e7,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 300,
    .tooltip = "Frames of each generated trajectory at the coarse time step: slow enough that the "
               "coarse body is near rest on the frames that become examples."};

struct GeneratorSettings {
    GeneratedMove move = GeneratedMove::Press;
    double depthFraction = kPressDepth.defaultValue; // of the thickness under the point, in (0, 1)
    double toolRadius = 0.0;                         // m, > 0
    int frames = 120;                                // per trajectory, >= 4
    double frameSeconds = 0.01;
    double slideLength = kSlideLength.defaultValue; // tool radii
    std::uint64_t seed = 1;
    TrajectoryRole role = TrajectoryRole::Training;
};

// Throws InvalidParameter naming the setting that is out of range.
void validateGeneratorSettings(const GeneratorSettings& settings);

// A press or a slide at `at` (a point on the skin with its outward normal),
// its depth a fraction of the skin's thickness along the inward normal there;
// a slide moves along `slideDirection` (made tangent; any tangent if it has
// none). Named `name`; its source detail says how it was made.
Trajectory moveAt(const IndexedMesh& skin, const SurfacePoint& at, const GeneratorSettings& settings,
                  const Eigen::Vector3d& slideDirection, const std::string& name);

// `count` presses or slides at points spread over the region (named
// "grid-01", "grid-02", ...); each slide in a direction drawn from the seed.
// Throws InvalidParameter if the region holds no skin.
std::vector<Trajectory> gridTrajectories(const IndexedMesh& skin, UpAxis up,
                                         const SurfaceRegion& region, int count,
                                         const GeneratorSettings& settings);

} // namespace sf
