#include "mesh/SurfaceSamples.h"

#include "mesh/OutwardNormals.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace sf {
namespace {

// Candidates per point wanted: enough that the farthest candidate is close to
// the farthest point of the surface (the spread is then within a few percent
// of the best), few enough that choosing stays linear in them.
constexpr int kCandidatesPerPoint = 64;
constexpr int kMinCandidates = 4096, kMaxCandidates = 400000;

// A uniform number in [0, 1) from the generator's bits: std::mt19937_64 is the
// same everywhere, the standard's distributions are not.
double uniform(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

} // namespace

std::vector<SurfacePoint> spreadPoints(const IndexedMesh& skin, const std::vector<int>& triangles,
                                       int count, std::uint64_t seed) {
    std::vector<SurfacePoint> chosen;
    if (count <= 0 || triangles.empty())
        return chosen;
    std::vector<double> cumulative;
    cumulative.reserve(triangles.size());
    double total = 0.0;
    for (int t : triangles) {
        const auto& tri = skin.triangles[std::size_t(t)];
        total += 0.5 * (skin.positions[tri[1]] - skin.positions[tri[0]])
                           .cross(skin.positions[tri[2]] - skin.positions[tri[0]])
                           .norm();
        cumulative.push_back(total);
    }
    if (!(total > 0.0))
        return chosen;
    const std::vector<Eigen::Vector3d> vertexNormals = outwardVertexNormals(skin);
    const std::vector<Eigen::Vector3d> faceNormals = outwardTriangleNormals(skin);
    std::mt19937_64 rng(seed);
    const int candidateCount =
        std::clamp(kCandidatesPerPoint * count, kMinCandidates, kMaxCandidates);
    std::vector<SurfacePoint> candidates(static_cast<std::size_t>(candidateCount));
    for (SurfacePoint& c : candidates) {
        const double pick = uniform(rng) * total;
        const std::size_t k = std::min<std::size_t>(
            triangles.size() - 1,
            std::size_t(std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin()));
        c.triangle = triangles[k];
        const auto& tri = skin.triangles[std::size_t(c.triangle)];
        // Uniform in the triangle: barycentric (1 - sqrt u, sqrt u (1 - v), sqrt u v).
        const double root = std::sqrt(uniform(rng)), v = uniform(rng);
        const Eigen::Vector3d w(1.0 - root, root * (1.0 - v), root * v);
        c.position = w[0] * skin.positions[tri[0]] + w[1] * skin.positions[tri[1]] +
                     w[2] * skin.positions[tri[2]];
        const Eigen::Vector3d n = w[0] * vertexNormals[tri[0]] + w[1] * vertexNormals[tri[1]] +
                                  w[2] * vertexNormals[tri[2]];
        c.normal = n.norm() > 1e-12 ? Eigen::Vector3d(n.normalized()) : faceNormals[std::size_t(c.triangle)];
    }
    // Farthest-point sampling: the first at random, then always the candidate
    // farthest from every point chosen so far.
    std::vector<double> distance2(candidates.size(), std::numeric_limits<double>::infinity());
    std::size_t next = std::size_t(uniform(rng) * double(candidates.size()));
    for (int n = 0; n < count; ++n) {
        chosen.push_back(candidates[next]);
        const Eigen::Vector3d p = candidates[next].position;
        std::size_t farthest = 0;
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            distance2[i] = std::min(distance2[i], (candidates[i].position - p).squaredNorm());
            if (distance2[i] > distance2[farthest])
                farthest = i;
        }
        next = farthest;
    }
    return chosen;
}

} // namespace sf
