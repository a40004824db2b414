#pragma once
// The viewport's camera maths, free of VTK so that it reads (and can be checked) as plain
// geometry: the directions of the standard views, and where to put a perspective camera so
// that the skin fills the view.

#include "mesh/UpAxis.h"
#include "viewport/Viewport.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sf::widgets {

struct ViewDirection {
    Eigen::Vector3d towardsCamera; // from the focal point to the camera
    Eigen::Vector3d up;
};

// The views stand the object on the project's up axis. For +Y the front looks down -Z;
// for another axis the same views turned so that +Y goes to `up` (for +Z: the front
// looks along +Y, the right side along -X, as in CAD).
ViewDirection viewDirection(Viewport::StandardView view, UpAxis up);
// Front-right-above, less steep than isometric: shows the front, a side and the top
// while keeping the silhouette readable.
ViewDirection defaultDirection(UpAxis up);

// The camera's orthonormal axes, and the half-extents (as tangents of the half-angles) of
// the part of the view a fit fills.
struct ViewFrame {
    Eigen::Vector3d forward, right, up;
    double tanX = 1.0, tanY = 1.0;
};

// `viewAngle` is vertical and in degrees, as vtkCamera's; `aspect` is width / height.
ViewFrame fitFrame(const Eigen::Vector3d& forward, const Eigen::Vector3d& viewUp, double viewAngle,
                   double aspect);

struct CameraPose {
    Eigen::Vector3d focalPoint, position, up;
};

// The camera looking along `frame.forward` that frames `points` (one per column; `bounds`
// are theirs) as tightly as the frame allows, with their silhouette centred.
CameraPose fitCamera(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
                     const Eigen::AlignedBox3d& bounds, const ViewFrame& frame);

} // namespace sf::widgets
