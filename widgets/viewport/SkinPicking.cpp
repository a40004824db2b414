#include "viewport/SkinPicking.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

namespace sf::widgets {

namespace {

Eigen::Vector3d toEigen(const double* v) {
    return Eigen::Vector3d(v[0], v[1], v[2]);
}

// The window's height in device pixels: where Qt's y and VTK's y meet.
double windowHeight(vtkRenderer* renderer) {
    return renderer->GetRenderWindow()->GetSize()[1];
}

} // namespace

std::optional<SurfacePick> pickSurface(vtkRenderer* renderer, vtkActor* skin,
                                       const QPointF& widgetPos, double pixelRatio,
                                       const std::vector<int>& cellTriangle) {
    const double x = widgetPos.x() * pixelRatio;
    const double y = windowHeight(renderer) - widgetPos.y() * pixelRatio;
    // A picker per pick: creating one costs nothing next to its ray cast over every triangle,
    // and it keeps no state that could go stale when the skin is replaced.
    vtkNew<vtkCellPicker> picker;
    picker->PickFromListOn();
    picker->AddPickList(skin);
    if (picker->Pick(x, y, 0.0, renderer) == 0 || picker->GetActor() != skin)
        return std::nullopt;
    const vtkIdType cell = picker->GetCellId();
    if (cell < 0 || cell >= static_cast<vtkIdType>(cellTriangle.size()))
        return std::nullopt;
    // The pick normal interpolates the skin's vertex normals: the shading the user sees.
    return SurfacePick{toEigen(picker->GetPickPosition()),
                       toEigen(picker->GetPickNormal()).normalized(),
                       cellTriangle[static_cast<std::size_t>(cell)]};
}

std::optional<QPointF> projectToWidget(vtkRenderer* renderer, const Eigen::Vector3d& world,
                                       double pixelRatio) {
    vtkCamera* camera = renderer->GetActiveCamera();
    const Eigen::Vector3d fromEye = world - toEigen(camera->GetPosition());
    if (fromEye.dot(toEigen(camera->GetDirectionOfProjection())) <= 0.0)
        return std::nullopt;
    renderer->SetWorldPoint(world.x(), world.y(), world.z(), 1.0);
    renderer->WorldToDisplay();
    const double* display = renderer->GetDisplayPoint();
    return QPointF(display[0] / pixelRatio, (windowHeight(renderer) - display[1]) / pixelRatio);
}

ViewRay viewRay(vtkRenderer* renderer, const QPointF& widgetPos, double pixelRatio) {
    const double x = widgetPos.x() * pixelRatio;
    const double y = windowHeight(renderer) - widgetPos.y() * pixelRatio;
    auto unproject = [&](double depth) {
        renderer->SetDisplayPoint(x, y, depth);
        renderer->DisplayToWorld();
        const double* w = renderer->GetWorldPoint();
        return Eigen::Vector3d(w[0] / w[3], w[1] / w[3], w[2] / w[3]);
    };
    const Eigen::Vector3d nearPoint = unproject(0.0);
    const Eigen::Vector3d farPoint = unproject(1.0);
    return {nearPoint, (farPoint - nearPoint).normalized()};
}

} // namespace sf::widgets
