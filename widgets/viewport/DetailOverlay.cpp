#include "viewport/DetailOverlay.h"

#include "viewport/SequentialColours.h"

#include <vtkActor.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace sf::widgets {

namespace {

constexpr const char* kHeatArray = "detail";

void fillSequential(vtkLookupTable* lut) {
    lut->SetNumberOfTableValues(256);
    for (int i = 0; i < 256; ++i) {
        const auto c = sequentialColour(i / 255.0);
        lut->SetTableValue(i, c[0], c[1], c[2], 1.0);
    }
}

} // namespace

struct DetailOverlay::Parts {
    vtkPolyData* skin;
    vtkPolyDataMapper* skinMapper;
    vtkNew<vtkPolyData> ghost;
    vtkNew<vtkPoints> ghostPoints;
    vtkNew<vtkPolyDataMapper> ghostMapper;
    vtkNew<vtkActor> ghostActor;
    vtkNew<vtkFloatArray> heat;
    vtkNew<vtkLookupTable> lut;
    bool heatShown = false;
};

DetailOverlay::DetailOverlay(vtkRenderer* scene, vtkPolyData* skin, vtkPolyDataMapper* skinMapper)
    : p(std::make_unique<Parts>()) {
    p->skin = skin;
    p->skinMapper = skinMapper;
    p->ghostPoints->SetDataTypeToDouble();
    p->ghost->SetPoints(p->ghostPoints);
    p->ghostMapper->SetInputData(p->ghost);
    p->ghostMapper->ScalarVisibilityOff();
    p->ghostActor->SetMapper(p->ghostMapper);
    vtkProperty* look = p->ghostActor->GetProperty();
    look->SetColor(0.35, 0.85, 0.55); // green: apart from the clay and the blue tool
    look->SetOpacity(0.35);
    look->BackfaceCullingOn();
    p->ghostActor->PickableOff();
    p->ghostActor->VisibilityOff();
    scene->AddActor(p->ghostActor);

    p->heat->SetName(kHeatArray);
    fillSequential(p->lut);
}

DetailOverlay::~DetailOverlay() = default;

bool DetailOverlay::setGhost(const std::vector<Eigen::Vector3d>& positions) {
    if (vtkIdType(positions.size()) != p->skin->GetNumberOfPoints() || positions.empty())
        return false;
    p->ghostPoints->SetNumberOfPoints(vtkIdType(positions.size()));
    for (std::size_t i = 0; i < positions.size(); ++i)
        p->ghostPoints->SetPoint(vtkIdType(i), positions[i].data());
    p->ghostPoints->Modified();
    p->ghost->SetPolys(p->skin->GetPolys()); // the same triangles, shared
    p->ghost->Modified();
    p->ghostActor->VisibilityOn();
    return true;
}

bool DetailOverlay::setHeatMap(const std::vector<double>& values, double maximum) {
    if (vtkIdType(values.size()) != p->skin->GetNumberOfPoints() || values.empty())
        return false;
    p->heat->SetNumberOfTuples(vtkIdType(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i)
        p->heat->SetValue(vtkIdType(i), float(values[i]));
    p->heat->Modified();
    p->skin->GetPointData()->AddArray(p->heat);
    const double top = maximum > 0.0 ? maximum : 1.0;
    p->lut->SetTableRange(0.0, top);
    p->skinMapper->SetLookupTable(p->lut);
    p->skinMapper->SetScalarModeToUsePointFieldData();
    p->skinMapper->SelectColorArray(kHeatArray);
    p->skinMapper->SetScalarRange(0.0, top);
    p->skinMapper->ScalarVisibilityOn();
    p->heatShown = true;
    return true;
}

void DetailOverlay::clear() {
    p->ghostActor->VisibilityOff();
    p->skinMapper->ScalarVisibilityOff();
    p->skin->GetPointData()->RemoveArray(kHeatArray);
    p->heatShown = false;
}

void DetailOverlay::setHeatMapVisible(bool visible) {
    p->skinMapper->SetScalarVisibility(visible && p->heatShown);
}

bool DetailOverlay::ghostShown() const {
    return p->ghostActor->GetVisibility() != 0;
}

bool DetailOverlay::heatMapShown() const {
    return p->heatShown;
}

} // namespace sf::widgets
