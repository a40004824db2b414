#pragma once
// Keyframed probe paths: timed tool poses joined linearly or smoothly
// (Catmull-Rom, through every keyframe with a continuous velocity), sampled at
// the simulation's frame time. Also the resampling of an imported tool track,
// which is a keyframe track joined linearly.

#include "common/Parameter.h"
#include "sim/contact/ToolPose.h"

#include <vector>

namespace sf {

struct Keyframe {
    double time = 0.0; // s
    ToolPose pose;
    bool operator==(const Keyframe&) const = default;
};

enum class Interpolation { Linear, Smooth };
inline constexpr const char* kInterpolationNames[] = {"linear", "smooth"};
inline constexpr const char* kInterpolationLabels[] = {"Linear", "Smooth (Catmull-Rom)"};
inline constexpr ChoiceInfo kInterpolation{
    .key = "interpolation",
    .label = "Interpolation",
    .tooltip = "Linear: straight from keyframe to keyframe, turning at each; smooth: a "
               "Catmull-Rom curve through every keyframe, without a kink.",
    .names = kInterpolationNames,
    .labels = kInterpolationLabels,
    .defaultValue = int(Interpolation::Smooth)};

struct KeyframeTrack {
    std::vector<Keyframe> keyframes; // times strictly increasing
    Interpolation interpolation = Interpolation::Smooth;
    bool operator==(const KeyframeTrack&) const = default;
};

// Throws InvalidParameter naming the keyframe (1-based) for fewer than two
// keyframes, a time that does not increase, or a position or turn that is
// not finite (a turn must have a length; it is normalised).
void validateKeyframes(KeyframeTrack& track);

// The most frames a sampled path may have.
inline constexpr long long kMaxTrajectoryFrames = 10'000'000;

// The poses at t0, t0 + h, ... up to the last keyframe's time (and the last
// keyframe itself if the span is not a whole number of frames: it ends
// where the track ends). Turns are slerped. The track must be valid; throws
// InvalidParameter for more than kMaxTrajectoryFrames frames.
std::vector<ToolPose> sampleKeyframes(const KeyframeTrack& track, double frameSeconds);

} // namespace sf
