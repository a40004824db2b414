#include "train/TrajectoryGenerator.h"

#include "common/Error.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <random>

namespace sf {
namespace {

// Any unit vector perpendicular to the unit n.
Eigen::Vector3d anyTangent(const Eigen::Vector3d& n) {
    const Eigen::Vector3d other = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    return n.cross(other).normalized();
}

std::string pointText(const Eigen::Vector3d& p) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.4g, %.4g, %.4g)", p.x(), p.y(), p.z());
    return text;
}

} // namespace

void validateGeneratorSettings(const GeneratorSettings& s) {
    if (!(s.depthFraction > 0.0 && s.depthFraction < 1.0))
        throw InvalidParameter("depth", "must be a fraction of the thickness in (0, 1), not " +
                                            std::to_string(s.depthFraction));
    if (!(s.toolRadius > 0.0) || !std::isfinite(s.toolRadius))
        throw InvalidParameter("radius", "the tool radius must be positive");
    if (s.frames < 4)
        throw InvalidParameter("frames", "a press needs at least 4 frames, not " + std::to_string(s.frames));
    if (!(s.frameSeconds > 0.0) || !std::isfinite(s.frameSeconds))
        throw InvalidParameter("frame_seconds", "the frame time must be positive");
    kSlideLength.check(s.slideLength);
}

Trajectory moveAt(const IndexedMesh& skin, const SurfacePoint& at, const GeneratorSettings& settings,
                  const Eigen::Vector3d& slideDirection, const std::string& name) {
    validateGeneratorSettings(settings);
    if (!(at.normal.norm() > 0.5))
        throw InvalidParameter("point", "the surface point has no normal");
    const Eigen::Vector3d inward = -at.normal.normalized();
    // Start the ray a hair inside, so the point's own triangle does not count.
    const double diagonal = skin.bounds().diagonal();
    double thickness = thicknessAlong(skin, at.position + 1e-9 * diagonal * inward, inward);
    if (!(thickness > 0.0)) // an open or grazed edge: the box's extent along the normal
        thickness = (skin.bounds().max - skin.bounds().min).cwiseProduct(inward).cwiseAbs().sum();
    const bool slide = settings.move == GeneratedMove::Slide;
    PressMove m;
    m.surfacePoint = at.position;
    m.inwardNormal = inward;
    m.toolRadius = settings.toolRadius;
    m.depth = settings.depthFraction * thickness;
    splitPressFrames(m, settings.frames, slide);
    if (slide) {
        Eigen::Vector3d tangent = slideDirection - slideDirection.dot(inward) * inward;
        m.slideDirection = tangent.norm() > 1e-9 ? tangent : anyTangent(inward);
        m.slideDistance = settings.slideLength * settings.toolRadius;
    }
    Trajectory t = pressTrajectory(m);
    t.name = name;
    t.frameSeconds = settings.frameSeconds;
    t.role = settings.role;
    t.sourceDetail = std::string(slide ? "slide" : "press") + " at " + pointText(at.position) +
                     ", depth " + std::to_string(settings.depthFraction) + " of " +
                     std::to_string(thickness) + " m";
    return t;
}

std::vector<Trajectory> gridTrajectories(const IndexedMesh& skin, UpAxis up,
                                         const SurfaceRegion& region, int count,
                                         const GeneratorSettings& settings) {
    validateGeneratorSettings(settings);
    kGridCount.check(count);
    const std::vector<int> triangles = regionTriangles(skin, up, region);
    const std::vector<SurfacePoint> points = spreadPoints(skin, triangles, count, settings.seed);
    if (points.empty())
        throw InvalidParameter("region", "'" + formatSurfaceRegion(region) + "' holds no skin");
    // The slides' directions from their own generator, so that a press grid
    // and a slide grid of one seed press at the same points.
    std::mt19937_64 directions(settings.seed ^ 0x9e3779b97f4a7c15ull);
    std::vector<Trajectory> out;
    const int digits = int(std::to_string(points.size()).size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        std::string index = std::to_string(i + 1);
        index.insert(0, std::size_t(std::max(0, std::max(2, digits) - int(index.size()))), '0');
        const Eigen::Vector3d inward = -points[i].normal;
        const Eigen::Vector3d u = anyTangent(inward), v = inward.cross(u);
        const double angle = 2.0 * M_PI * double(directions() >> 11) * 0x1.0p-53;
        Trajectory t = moveAt(skin, points[i], settings, std::cos(angle) * u + std::sin(angle) * v,
                              "grid-" + index);
        t.sourceDetail = "grid " + index + " of " + std::to_string(points.size()) + " over " +
                         formatSurfaceRegion(region) + ", seed " + std::to_string(settings.seed) +
                         ": " + t.sourceDetail;
        out.push_back(std::move(t));
    }
    return out;
}

} // namespace sf
