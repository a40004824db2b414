#pragma once
// A probe trajectory: one tool pose per frame, the tool's radius, and whether
// it trains or is held out for the evaluation. Stored in the project. Every
// source makes the same data: the generators (a line, a press, a press then a
// slide here; presses and slides spread over a region in
// TrajectoryGenerator.h), keyframes (Keyframes.h, kept with the trajectory
// so that they can be edited again), imported tool tracks and recordings.

#include "common/Parameter.h"
#include "sim/contact/ToolPose.h"
#include "train/Keyframes.h"

#include <string>
#include <vector>

namespace sf {

// Training trajectories are trained on; test ones never are (the evaluation's
// held-out set).
enum class TrajectoryRole { Training, Test };
inline constexpr const char* kTrajectoryRoleNames[] = {"training", "test"};
inline constexpr const char* kTrajectoryRoleLabels[] = {"Training", "Test"};
inline constexpr ChoiceInfo kTrajectoryRole{
    .key = "role",
    .label = "Role",
    .tooltip = "Training trajectories are trained on; test trajectories are held out for the "
               "evaluation and never trained on.",
    .names = kTrajectoryRoleNames,
    .labels = kTrajectoryRoleLabels,
    .defaultValue = int(TrajectoryRole::Training)};

// Where a trajectory came from. Only keyframed ones are made again from what
// the trajectory keeps (its keyframes); the others keep their poses only.
enum class TrajectorySource { Generated, Keyframes, Imported, Recorded, Script, File };
inline constexpr const char* kTrajectorySourceNames[] = {"generated", "keyframes", "imported",
                                                         "recorded",  "script",    "file"};
inline constexpr const char* kTrajectorySourceLabels[] = {"Generated", "Keyframes", "Imported",
                                                          "Recorded",  "Script",    "File"};
inline constexpr ChoiceInfo kTrajectorySource{
    .key = "source",
    .label = "Source",
    .tooltip = "How the trajectory was made: a generator, keyframes, an imported tool track, a "
               "recording of the interactive probe, a script, or a trajectory file.",
    .names = kTrajectorySourceNames,
    .labels = kTrajectorySourceLabels,
    .defaultValue = int(TrajectorySource::File)};

struct Trajectory {
    std::string name;
    double frameSeconds = 1.0 / 60.0; // simulated time between two poses
    std::vector<ToolPose> poses;
    double toolRadius = 0.0; // m; 0: the project's probe radius
    TrajectoryRole role = TrajectoryRole::Training;
    TrajectorySource source = TrajectorySource::File;
    std::string sourceDetail; // for the user: the generator's parameters, the file's name
    KeyframeTrack keyframes;  // for TrajectorySource::Keyframes: what the poses are sampled from

    int frameCount() const { return static_cast<int>(poses.size()); }
    double seconds() const { return poses.empty() ? 0.0 : frameSeconds * (frameCount() - 1); }
    bool operator==(const Trajectory&) const = default;
};

// A name for a new trajectory that no trajectory in `existing` has: `wanted`,
// or `wanted-2`, `wanted-3`, ...
std::string uniqueTrajectoryName(const std::vector<Trajectory>& existing, const std::string& wanted);

// The poses of a keyframe track sampled at `frameSeconds` (sampleKeyframes).
// `source` is Keyframes (the track is kept, to be edited again) or Imported (a
// recorded tool track: only its poses are kept). The track must be valid.
Trajectory trajectoryFromTrack(KeyframeTrack track, double frameSeconds, TrajectorySource source);

// From `from` to `to` in `frames` poses, at constant speed (frames >= 2).
Trajectory lineTrajectory(const Eigen::Vector3d& from, const Eigen::Vector3d& to, int frames);

struct PressMove {
    Eigen::Vector3d surfacePoint;  // where the tool touches the skin
    Eigen::Vector3d inwardNormal;  // into the object (normalised here)
    double toolRadius = 0.0;       // the tool starts just clear of the surface
    double depth = 0.0;            // how far the tool's tip goes past the surface
    int framesIn = 60;
    int framesHold = 30;
    int framesOut = 60;
    // Slide after the hold (press then slide): direction (made tangent), distance.
    Eigen::Vector3d slideDirection = Eigen::Vector3d::Zero();
    double slideDistance = 0.0;
    int framesSlide = 0;
};

// In along the inward normal to `depth`, hold, (slide,) and out again. The tool's
// centre starts one radius plus a clearance outside the surface.
Trajectory pressTrajectory(const PressMove& move);

// Splits `frames` (>= 4) over the phases of a generated move: in 40%, hold
// 10%, slide 30% (a slide only), out the rest.
void splitPressFrames(PressMove& move, int frames, bool slide);

} // namespace sf
