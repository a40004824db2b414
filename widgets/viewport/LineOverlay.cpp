#include "viewport/LineOverlay.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

namespace sf::widgets {

struct LineOverlay::Parts {
    vtkNew<vtkPolyData> lines;
    vtkNew<vtkPolyDataMapper> mapper;
    vtkNew<vtkActor> actor;
    vtkNew<vtkActor> xray;
    double lineWidth = 1.0;
    int strips = 0;
};

LineOverlay::LineOverlay(vtkRenderer* scene, vtkRenderer* xray, double lineWidth, double xrayOpacity)
    : p(std::make_unique<Parts>()) {
    p->lineWidth = lineWidth;
    p->mapper->SetInputData(p->lines);
    p->mapper->SetScalarModeToUseCellData();
    p->mapper->SetColorModeToDirectScalars();
    for (vtkActor* actor : {p->actor.Get(), p->xray.Get()}) {
        actor->SetMapper(p->mapper);
        actor->PickableOff();
        actor->VisibilityOff();
        // Flat colour: lit lines without normals only get darker.
        actor->GetProperty()->LightingOff();
    }
    p->xray->GetProperty()->SetOpacity(xrayOpacity);
    scene->AddActor(p->actor);
    xray->AddActor(p->xray);
    setPixelRatio(1.0);
}

LineOverlay::~LineOverlay() = default;

void LineOverlay::set(const std::vector<LineStrip>& strips) {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> cells;
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetNumberOfComponents(3);
    p->strips = 0;
    for (const LineStrip& strip : strips) {
        if (strip.points.size() < 2)
            continue;
        cells->InsertNextCell(static_cast<vtkIdType>(strip.points.size()));
        for (const Eigen::Vector3d& x : strip.points)
            cells->InsertCellPoint(points->InsertNextPoint(x.x(), x.y(), x.z()));
        colours->InsertNextTypedTuple(strip.colour.data());
        ++p->strips;
    }
    p->lines->Initialize();
    p->lines->SetPoints(points);
    p->lines->SetLines(cells);
    p->lines->GetCellData()->SetScalars(colours);
    p->actor->SetVisibility(p->strips > 0);
    p->xray->SetVisibility(p->strips > 0);
}

void LineOverlay::clear() { set({}); }

int LineOverlay::stripCount() const { return p->strips; }

void LineOverlay::setPixelRatio(double ratio) {
    for (vtkActor* actor : {p->actor.Get(), p->xray.Get()})
        actor->GetProperty()->SetLineWidth(static_cast<float>(p->lineWidth * ratio));
}

} // namespace sf::widgets
