#include "train/Keyframes.h"

#include "common/Error.h"

#include <cmath>
#include <string>

namespace sf {
namespace {

std::string keyframeLabel(std::size_t i) { return "keyframe " + std::to_string(i + 1); }

// The velocity at keyframe i of the Catmull-Rom curve over uneven times: the
// chord of its neighbours over their time apart (one-sided at the ends).
Eigen::Vector3d tangentAt(const std::vector<Keyframe>& k, std::size_t i) {
    const std::size_t before = i == 0 ? 0 : i - 1, after = i + 1 == k.size() ? i : i + 1;
    return (k[after].pose.position - k[before].pose.position) / (k[after].time - k[before].time);
}

ToolPose between(const KeyframeTrack& track, std::size_t i, double t) {
    const std::vector<Keyframe>& k = track.keyframes;
    const Keyframe &a = k[i], &b = k[i + 1];
    const double span = b.time - a.time, u = (t - a.time) / span;
    ToolPose pose;
    pose.orientation = a.pose.orientation.slerp(u, b.pose.orientation);
    if (track.interpolation == Interpolation::Linear) {
        pose.position = a.pose.position + u * (b.pose.position - a.pose.position);
        return pose;
    }
    // Cubic Hermite through a and b with the Catmull-Rom velocities.
    const double u2 = u * u, u3 = u2 * u;
    pose.position = (2 * u3 - 3 * u2 + 1) * a.pose.position + (u3 - 2 * u2 + u) * span * tangentAt(k, i) +
                    (-2 * u3 + 3 * u2) * b.pose.position + (u3 - u2) * span * tangentAt(k, i + 1);
    return pose;
}

} // namespace

void validateKeyframes(KeyframeTrack& track) {
    std::vector<Keyframe>& k = track.keyframes;
    if (k.size() < 2)
        throw InvalidParameter("keyframes", "a path needs at least two keyframes, not " +
                                                std::to_string(k.size()));
    for (std::size_t i = 0; i < k.size(); ++i) {
        if (!std::isfinite(k[i].time) || !k[i].pose.position.allFinite())
            throw InvalidParameter(keyframeLabel(i), "its time and position must be finite numbers");
        if (i > 0 && !(k[i].time > k[i - 1].time))
            throw InvalidParameter(keyframeLabel(i), "its time " + std::to_string(k[i].time) +
                                                         " s is not after the one before (" +
                                                         std::to_string(k[i - 1].time) + " s)");
        const double length = k[i].pose.orientation.norm();
        if (!std::isfinite(length) || !(length > 1e-12))
            throw InvalidParameter(keyframeLabel(i), "its turn (quaternion) has no length");
        k[i].pose.orientation.normalize();
    }
}

std::vector<ToolPose> sampleKeyframes(const KeyframeTrack& track, double frameSeconds) {
    const std::vector<Keyframe>& k = track.keyframes;
    std::vector<ToolPose> poses;
    if (k.size() < 2 || !(frameSeconds > 0.0))
        return poses;
    const double start = k.front().time, end = k.back().time;
    const double span = std::floor((end - start) / frameSeconds + 1e-9);
    if (!(span < kMaxTrajectoryFrames))
        throw InvalidParameter("keyframes", "the path of " + std::to_string(end - start) +
                                                " s would take more than " +
                                                std::to_string(kMaxTrajectoryFrames) + " frames of " +
                                                std::to_string(frameSeconds) + " s");
    const auto frames = static_cast<long long>(span);
    std::size_t segment = 0;
    for (long long f = 0; f <= frames; ++f) {
        const double t = std::min(end, start + double(f) * frameSeconds);
        while (segment + 2 < k.size() && t > k[segment + 1].time)
            ++segment;
        poses.push_back(between(track, segment, t));
    }
    if (end - (start + double(frames) * frameSeconds) > 1e-9 * frameSeconds)
        poses.push_back(k.back().pose);
    return poses;
}

} // namespace sf
