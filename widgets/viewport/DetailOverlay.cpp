#include "viewport/DetailOverlay.h"

#include <algorithm>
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
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>

namespace sf::widgets {

namespace {

constexpr const char* kHeatArray = "detail";

// Blue (none) through white to red (most): reads on the clay skin and in grey print.
void fillCoolWarm(vtkLookupTable* lut) {
    lut->SetNumberOfTableValues(256);
    for (int i = 0; i < 256; ++i) {
        const double t = i / 255.0;
        const double r = t < 0.5 ? 0.23 + 1.54 * t : 1.0 - 0.3 * (t - 0.5);
        const double g = t < 0.5 ? 0.30 + 1.30 * t : 0.95 - 1.8 * (t - 0.5);
        const double b = t < 0.5 ? 0.75 + 0.40 * t : 0.95 - 1.6 * (t - 0.5);
        lut->SetTableValue(i, std::clamp(r, 0.0, 1.0), std::clamp(g, 0.0, 1.0),
                           std::clamp(b, 0.0, 1.0), 1.0);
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
    vtkNew<vtkScalarBarActor> bar;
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
    fillCoolWarm(p->lut);
    p->bar->SetLookupTable(p->lut);
    p->bar->SetNumberOfLabels(3);
    // Far enough from the right edge for the labels and the centred title.
    p->bar->SetWidth(0.1);
    p->bar->SetHeight(0.4);
    p->bar->SetPosition(0.8, 0.05);
    p->bar->UnconstrainedFontSizeOn();
    p->bar->GetTitleTextProperty()->SetFontSize(13);
    p->bar->GetLabelTextProperty()->SetFontSize(12);
    p->bar->GetTitleTextProperty()->ShadowOff();
    p->bar->GetLabelTextProperty()->ShadowOff();
    p->bar->SetLabelFormat("%.2g");
    p->bar->VisibilityOff();
    scene->AddViewProp(p->bar);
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

bool DetailOverlay::setHeatMap(const std::vector<double>& values, double maximum,
                               const std::string& title) {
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
    p->bar->SetTitle(title.c_str());
    p->bar->VisibilityOn();
    return true;
}

void DetailOverlay::clear() {
    p->ghostActor->VisibilityOff();
    p->skinMapper->ScalarVisibilityOff();
    p->skin->GetPointData()->RemoveArray(kHeatArray);
    p->bar->VisibilityOff();
}

bool DetailOverlay::ghostShown() const {
    return p->ghostActor->GetVisibility() != 0;
}

bool DetailOverlay::heatMapShown() const {
    return p->bar->GetVisibility() != 0;
}

} // namespace sf::widgets
