#pragma once
// A probe trajectory: one tool pose per frame. Stored in the project; generated
// here for the standard moves (a line, a press, a press then a slide). Scripted,
// keyframed and recorded trajectories come with the training stage.

#include "sim/contact/ToolPose.h"

#include <string>
#include <vector>

namespace sf {

struct Trajectory {
    std::string name;
    double frameSeconds = 1.0 / 60.0; // simulated time between two poses
    std::vector<ToolPose> poses;

    int frameCount() const { return static_cast<int>(poses.size()); }
    bool operator==(const Trajectory&) const = default;
};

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

} // namespace sf
