#include "train/PressPoint.h"

#include "common/Error.h"
#include "mesh/SurfaceMesh.h"

#include <algorithm>
#include <cmath>

namespace sf {
namespace {

// Moeller-Trumbore: the ray parameter of the hit, or a negative value.
double rayHit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
              const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector3d e1 = b - a, e2 = c - a, p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-300)
        return -1.0;
    const Eigen::Vector3d s = o - a;
    const double u = s.dot(p) / det;
    if (u < 0.0 || u > 1.0)
        return -1.0;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v < 0.0 || u + v > 1.0)
        return -1.0;
    return e2.dot(q) / det;
}

} // namespace

double thicknessAlong(const IndexedMesh& skin, const Eigen::Vector3d& origin,
                      const Eigen::Vector3d& direction) {
    double farthest = 0.0;
    for (const auto& t : skin.triangles) {
        const double s = rayHit(origin, direction, skin.positions[t[0]], skin.positions[t[1]],
                                skin.positions[t[2]]);
        farthest = std::max(farthest, s);
    }
    return farthest;
}

PressPoint topPressPoint(const IndexedMesh& skin, UpAxis up) {
    if (skin.positions.empty() || skin.triangles.empty())
        throw Error("the skin is empty: nothing to press");
    PressPoint p;
    const auto lower = [up](const auto& a, const auto& b) {
        return heightOf(a, up) < heightOf(b, up);
    };
    p.vertex = static_cast<int>(
        std::max_element(skin.positions.begin(), skin.positions.end(), lower) -
        skin.positions.begin());
    p.position = skin.positions[p.vertex];
    const SurfaceMesh mesh = buildSurfaceMesh(skin);
    const auto n = mesh.normal(mesh.vertex_handle(p.vertex));
    p.inwardNormal = -Eigen::Vector3d(n[0], n[1], n[2]);
    if (!(p.inwardNormal.norm() > 0.5)) // an isolated or flat-fan vertex: press straight down
        p.inwardNormal = -upVector(up);
    p.inwardNormal.normalize();
    // Start the ray a hair inside, so the press point's own triangles do not count.
    const double diagonal = skin.bounds().diagonal();
    p.thickness = thicknessAlong(skin, p.position + 1e-9 * diagonal * p.inwardNormal, p.inwardNormal);
    if (!(p.thickness > 0.0)) {
        const int k = upComponent(up);
        p.thickness = skin.bounds().max[k] - skin.bounds().min[k];
    }
    return p;
}

Trajectory generatedTrajectory(const IndexedMesh& skin, UpAxis up, GeneratedMove move,
                               double depthFraction, double toolRadius, int frames) {
    if (!(depthFraction > 0.0 && depthFraction < 1.0))
        throw InvalidParameter("depth", "must be a fraction of the thickness in (0, 1)");
    if (frames < 4)
        throw InvalidParameter("frames", "a press needs at least 4 frames");
    const PressPoint at = topPressPoint(skin, up);
    PressMove m;
    m.surfacePoint = at.position;
    m.inwardNormal = at.inwardNormal;
    m.toolRadius = toolRadius;
    m.depth = depthFraction * at.thickness;
    const bool slide = move == GeneratedMove::Slide;
    splitPressFrames(m, frames, slide);
    if (slide) {
        // Along the longer horizontal side, towards the middle so it stays on the skin.
        const BoundingBox box = skin.bounds();
        const Eigen::Vector3d extent = box.max - box.min;
        const int first = (upComponent(up) + 1) % 3, second = (upComponent(up) + 2) % 3;
        const int axis = extent[first] >= extent[second] ? first : second;
        const double towardsMiddle = 0.5 * (box.min[axis] + box.max[axis]) - at.position[axis];
        m.slideDirection = Eigen::Vector3d::Unit(axis) * (towardsMiddle >= 0.0 ? 1.0 : -1.0);
        m.slideDistance = extent[axis] / 3.0;
    }
    Trajectory t = pressTrajectory(m);
    t.name = slide ? "slide" : "press";
    t.sourceDetail = std::string(slide ? "slide" : "press") + " at the skin's highest point along " +
                     formatUpAxis(up) + ", depth " + std::to_string(depthFraction) + " of its thickness";
    return t;
}

} // namespace sf
