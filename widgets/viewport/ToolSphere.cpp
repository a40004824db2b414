#include "viewport/ToolSphere.h"

#include <cmath>
#include <numbers>
#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace sf::widgets {

namespace {

// Enough facets for a smooth silhouette at the sizes a probe is drawn.
constexpr int kRings = 24;
constexpr int kSegments = 48;

// A latitude-longitude unit sphere with its normals (vtkSphereSource would need the
// FiltersSources module for this alone). Each ring has kSegments + 1 points, the last
// repeating the first, so that no triangle wraps around.
void writeUnitSphere(vtkPolyData* sphere) {
    vtkNew<vtkPoints> points;
    vtkNew<vtkFloatArray> normals;
    normals->SetNumberOfComponents(3);
    for (int r = 0; r <= kRings; ++r) {
        const double polar = std::numbers::pi * r / kRings;
        for (int s = 0; s <= kSegments; ++s) {
            const double azimuth = 2.0 * std::numbers::pi * s / kSegments;
            const double n[3] = {std::sin(polar) * std::cos(azimuth), std::cos(polar),
                                 std::sin(polar) * std::sin(azimuth)};
            points->InsertNextPoint(n);
            normals->InsertNextTuple(n);
        }
    }
    vtkNew<vtkCellArray> triangles;
    auto id = [](int r, int s) { return static_cast<vtkIdType>(r * (kSegments + 1) + s); };
    for (int r = 0; r < kRings; ++r)
        for (int s = 0; s < kSegments; ++s) {
            // Counter-clockwise seen from outside, so that back-face culling keeps the front.
            const vtkIdType a = id(r, s), b = id(r + 1, s), c = id(r + 1, s + 1), d = id(r, s + 1);
            const vtkIdType first[3] = {a, d, c}, second[3] = {a, c, b};
            triangles->InsertNextCell(3, first);
            triangles->InsertNextCell(3, second);
        }
    sphere->SetPoints(points);
    sphere->SetPolys(triangles);
    sphere->GetPointData()->SetNormals(normals);
}

} // namespace

struct ToolSphere::Parts {
    vtkNew<vtkPolyData> sphere;
    vtkNew<vtkPolyDataMapper> mapper;
    vtkNew<vtkActor> actor;
};

ToolSphere::ToolSphere(vtkRenderer* scene) : p(std::make_unique<Parts>()) {
    writeUnitSphere(p->sphere);
    p->mapper->SetInputData(p->sphere);
    p->actor->SetMapper(p->mapper);
    vtkProperty* property = p->actor->GetProperty();
    // A bright steel blue: blended half with the clay, it must still read as blue, not grey.
    property->SetColor(0.30, 0.58, 0.98);
    property->SetOpacity(0.5);
    property->SetSpecular(0.4);
    property->SetSpecularPower(40.0);
    property->SetInterpolationToPhong();
    // Translucent without depth peeling: drawing only the near half keeps the far half from
    // blending over it in whatever order the triangles come.
    property->BackfaceCullingOn();
    p->actor->PickableOff();
    p->actor->VisibilityOff();
    scene->AddActor(p->actor);
}

ToolSphere::~ToolSphere() = default;

void ToolSphere::set(const Eigen::Vector3d& centre, double radius, bool visible) {
    p->actor->SetPosition(centre.x(), centre.y(), centre.z());
    p->actor->SetScale(radius > 0.0 ? radius : 1.0);
    p->actor->SetVisibility(visible && radius > 0.0);
}

} // namespace sf::widgets
