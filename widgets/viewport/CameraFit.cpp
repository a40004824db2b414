#include "viewport/CameraFit.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sf::widgets {

namespace {

// The fraction of the limiting side (usually the shorter) the skin spans after a fit.
constexpr double kFitFill = 0.86;

// The smallest distance from `centre` at which every point projects inside the frame's
// fitted part of the view. Tighter than vtkRenderer::ResetCamera, which fits the bounding
// sphere.
double fitDistance(const Eigen::Ref<const Eigen::Matrix3Xd>& points, const Eigen::Vector3d& centre,
                   double margin, const ViewFrame& frame) {
    double distance = 0.0;
    double behind = 0.0;
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
        const Eigen::Vector3d r = points.col(i) - centre;
        const double depth = r.dot(frame.forward);
        distance = std::max({distance, std::abs(r.dot(frame.right)) / frame.tanX - depth,
                             std::abs(r.dot(frame.up)) / frame.tanY - depth});
        behind = std::max(behind, -depth);
    }
    return std::max(distance, behind + margin);
}

// How far to move the focal point (in its plane) to bring the middle of the projected
// silhouette to the middle of the view.
Eigen::Vector3d silhouetteOffset(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
                                 const Eigen::Vector3d& centre, double distance,
                                 const ViewFrame& frame) {
    const Eigen::Vector3d eye = centre - distance * frame.forward;
    Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
    Eigen::Vector2d high = -low;
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
        const Eigen::Vector3d r = points.col(i) - eye;
        const Eigen::Vector2d screen(r.dot(frame.right), r.dot(frame.up));
        const Eigen::Vector2d projected = screen / std::max(1e-12, r.dot(frame.forward));
        low = low.cwiseMin(projected);
        high = high.cwiseMax(projected);
    }
    const Eigen::Vector2d middle = 0.5 * (low + high) * distance;
    return middle.x() * frame.right + middle.y() * frame.up;
}

// The rotation taking the +Y-up views to `up` (its columns: where x, y, z go).
Eigen::Matrix3d turnFromYUp(UpAxis up) {
    using V = Eigen::Vector3d;
    Eigen::Matrix3d r;
    switch (up) {
    case UpAxis::PlusX: r << V(0, -1, 0), V(1, 0, 0), V(0, 0, 1); break;
    case UpAxis::MinusX: r << V(0, 1, 0), V(-1, 0, 0), V(0, 0, 1); break;
    case UpAxis::PlusY: r.setIdentity(); break;
    case UpAxis::MinusY: r << V(1, 0, 0), V(0, -1, 0), V(0, 0, -1); break;
    case UpAxis::PlusZ: r << V(1, 0, 0), V(0, 0, 1), V(0, -1, 0); break;
    case UpAxis::MinusZ: r << V(1, 0, 0), V(0, 0, -1), V(0, 1, 0); break;
    }
    return r;
}

ViewDirection turned(const ViewDirection& yUp, UpAxis up) {
    const Eigen::Matrix3d r = turnFromYUp(up);
    return {r * yUp.towardsCamera, r * yUp.up};
}

ViewDirection yUpViewDirection(Viewport::StandardView view) {
    using V = Eigen::Vector3d;
    switch (view) {
    case Viewport::StandardView::Front:
        return {V(0, 0, 1), V(0, 1, 0)};
    case Viewport::StandardView::Back:
        return {V(0, 0, -1), V(0, 1, 0)};
    case Viewport::StandardView::Left:
        return {V(-1, 0, 0), V(0, 1, 0)};
    case Viewport::StandardView::Right:
        return {V(1, 0, 0), V(0, 1, 0)};
    case Viewport::StandardView::Top:
        return {V(0, 1, 0), V(0, 0, -1)};
    case Viewport::StandardView::Bottom:
        return {V(0, -1, 0), V(0, 0, 1)};
    case Viewport::StandardView::Isometric:
        break;
    }
    return {V(1, 1, 1).normalized(), V(0, 1, 0)};
}

} // namespace

ViewDirection viewDirection(Viewport::StandardView view, UpAxis up) {
    return turned(yUpViewDirection(view), up);
}

ViewDirection defaultDirection(UpAxis up) {
    const double azimuth = 35.0 * M_PI / 180.0;
    const double elevation = 25.0 * M_PI / 180.0;
    const ViewDirection yUp{Eigen::Vector3d(std::sin(azimuth) * std::cos(elevation),
                                            std::sin(elevation),
                                            std::cos(azimuth) * std::cos(elevation)),
                            Eigen::Vector3d(0, 1, 0)};
    return turned(yUp, up);
}

ViewFrame fitFrame(const Eigen::Vector3d& forward, const Eigen::Vector3d& viewUp, double viewAngle,
                   double aspect) {
    ViewFrame frame;
    frame.forward = forward;
    frame.right = forward.cross(viewUp).normalized();
    frame.up = frame.right.cross(forward);
    frame.tanY = kFitFill * std::tan(0.5 * viewAngle * M_PI / 180.0);
    frame.tanX = frame.tanY * aspect;
    return frame;
}

CameraPose fitCamera(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
                     const Eigen::AlignedBox3d& bounds, const ViewFrame& frame) {
    // Keep every point in front of the camera even for flat or degenerate skins.
    const double margin = 0.05 * std::max(1e-9, bounds.diagonal().norm());
    Eigen::Vector3d centre = bounds.center();
    double distance = fitDistance(points, centre, margin, frame);
    // Perspective makes the near half of the skin look bigger, so the silhouette is not
    // centred on the bounds' centre; a few corrections centre it in the view.
    for (int i = 0; i < 3; ++i) {
        centre += silhouetteOffset(points, centre, distance, frame);
        distance = fitDistance(points, centre, margin, frame);
    }
    return {centre, centre - distance * frame.forward, frame.up};
}

} // namespace sf::widgets
