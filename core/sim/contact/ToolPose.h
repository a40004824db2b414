#pragma once
// The pose of a tool: where it is and how it is turned (6 DOF), so that later
// tools with an orientation (a capsule tip, a grasper) fit the same trajectories.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sf {

struct ToolPose {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();

    bool operator==(const ToolPose& o) const {
        return position == o.position && orientation.coeffs() == o.orientation.coeffs();
    }
};

} // namespace sf
