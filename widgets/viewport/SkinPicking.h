#pragma once
// Picking on the skin and projecting onto the view. Positions are the widget's logical pixels
// (Qt's, from the top-left corner); VTK works in display coordinates (device pixels from the
// bottom-left corner), and these functions convert between the two.

#include "viewport/Viewport.h"

#include <Eigen/Core>
#include <QPointF>
#include <optional>
#include <vector>

class vtkActor;
class vtkRenderer;

namespace sf::widgets {

// The nearest point of `skin` (and of nothing else) on the ray through `widgetPos`.
// `cellTriangle` maps the skin's cell ids to the triangles of its IndexedMesh.
std::optional<SurfacePick> pickSurface(vtkRenderer* renderer, vtkActor* skin,
                                       const QPointF& widgetPos, double pixelRatio,
                                       const std::vector<int>& cellTriangle);

// Where `world` appears in the widget; nullopt when it is not in front of the camera.
std::optional<QPointF> projectToWidget(vtkRenderer* renderer, const Eigen::Vector3d& world,
                                       double pixelRatio);

// The line of sight through `widgetPos`, from the near to the far clipping plane.
ViewRay viewRay(vtkRenderer* renderer, const QPointF& widgetPos, double pixelRatio);

} // namespace sf::widgets
