#pragma once
// Points spread evenly over part of a skin, reproducibly from a seed: where a
// grid of generated presses goes. Dense candidates are drawn uniformly by area,
// the first point among them by the seed, and each next one is the candidate
// farthest from the points already chosen (farthest-point sampling), so that
// the nearest-neighbour distances come out nearly equal, as Poisson-disk
// samples of the largest radius that fits `count` would.

#include "mesh/IndexedMesh.h"

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace sf {

struct SurfacePoint {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::Zero(); // outward, unit: the vertex normals interpolated
    int triangle = -1;
};

// `count` points on `triangles` of the skin (fewer only if those have no
// area). The same skin, triangles, count and seed give the same points.
std::vector<SurfacePoint> spreadPoints(const IndexedMesh& skin, const std::vector<int>& triangles,
                                       int count, std::uint64_t seed);

} // namespace sf
