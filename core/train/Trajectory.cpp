#include "train/Trajectory.h"

#include "common/Error.h"

#include <algorithm>
#include <cmath>

namespace sf {
namespace {

// Smooth start and stop (zero velocity at both ends): 3t^2 - 2t^3.
double ease(double t) { return t * t * (3.0 - 2.0 * t); }

void appendMove(Trajectory& out, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                int frames) {
    for (int i = 1; i <= frames; ++i) {
        ToolPose pose;
        pose.position = from + (to - from) * ease(double(i) / frames);
        out.poses.push_back(pose);
    }
}

} // namespace

std::string uniqueTrajectoryName(const std::vector<Trajectory>& existing, const std::string& wanted) {
    auto taken = [&](const std::string& name) {
        return std::any_of(existing.begin(), existing.end(),
                           [&](const Trajectory& t) { return t.name == name; });
    };
    if (!taken(wanted))
        return wanted;
    for (int n = 2;; ++n)
        if (const std::string name = wanted + "-" + std::to_string(n); !taken(name))
            return name;
}

Trajectory trajectoryFromTrack(KeyframeTrack track, double frameSeconds, TrajectorySource source) {
    Trajectory t;
    t.frameSeconds = frameSeconds;
    t.poses = sampleKeyframes(track, frameSeconds);
    t.source = source;
    t.sourceDetail = std::to_string(track.keyframes.size()) + " rows";
    if (source == TrajectorySource::Keyframes)
        t.keyframes = std::move(track);
    return t;
}

Trajectory lineTrajectory(const Eigen::Vector3d& from, const Eigen::Vector3d& to, int frames) {
    if (frames < 2)
        throw InvalidParameter("frames", std::to_string(frames) + " is too few: a line needs >= 2");
    Trajectory t;
    t.name = "line";
    t.source = TrajectorySource::Generated;
    for (int i = 0; i < frames; ++i) {
        ToolPose pose;
        pose.position = from + (to - from) * (double(i) / (frames - 1));
        t.poses.push_back(pose);
    }
    return t;
}

void splitPressFrames(PressMove& m, int frames, bool slide) {
    m.framesIn = std::max(1, frames * 4 / 10);
    m.framesHold = std::max(0, frames / 10);
    m.framesSlide = slide ? std::max(1, frames * 3 / 10) : 0;
    m.framesOut = std::max(1, frames - 1 - m.framesIn - m.framesHold - m.framesSlide);
}

Trajectory pressTrajectory(const PressMove& m) {
    if (!(m.inwardNormal.norm() > 0.0) || !m.inwardNormal.allFinite())
        throw InvalidParameter("normal", "the press direction has no length");
    if (!(m.depth >= 0.0) || !(m.toolRadius > 0.0))
        throw InvalidParameter("depth", "the depth must be >= 0 and the tool radius > 0");
    if (m.framesIn < 1 || m.framesOut < 1 || m.framesHold < 0 || m.framesSlide < 0)
        throw InvalidParameter("frames", "each phase of a press needs at least one frame");
    const Eigen::Vector3d n = m.inwardNormal.normalized();
    const double clearance = 0.1 * m.toolRadius;
    const Eigen::Vector3d start = m.surfacePoint - n * (m.toolRadius + clearance);
    const Eigen::Vector3d deepest = m.surfacePoint - n * (m.toolRadius - m.depth);
    Trajectory t;
    t.name = m.slideDistance > 0.0 ? "press-slide" : "press";
    t.source = TrajectorySource::Generated;
    t.toolRadius = m.toolRadius;
    t.poses.push_back(ToolPose{start, Eigen::Quaterniond::Identity()});
    appendMove(t, start, deepest, m.framesIn);
    appendMove(t, deepest, deepest, m.framesHold);
    Eigen::Vector3d end = deepest;
    if (m.slideDistance > 0.0 && m.framesSlide > 0) {
        const Eigen::Vector3d tangent = m.slideDirection - m.slideDirection.dot(n) * n;
        if (!(tangent.norm() > 0.0))
            throw InvalidParameter("slide_direction", "must not be parallel to the normal");
        end = deepest + tangent.normalized() * m.slideDistance;
        appendMove(t, deepest, end, m.framesSlide);
    }
    appendMove(t, end, end - n * (m.depth + clearance), m.framesOut); // back to the start distance
    return t;
}

} // namespace sf
