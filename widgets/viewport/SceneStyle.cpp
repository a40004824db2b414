#include "viewport/SceneStyle.h"

#include <vtkAxesActor.h>
#include <vtkCaptionActor2D.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

namespace sf::widgets {

void styleBackground(vtkRenderer* renderer) {
    renderer->GradientBackgroundOn();
    renderer->SetBackground(0.11, 0.13, 0.17);  // bottom
    renderer->SetBackground2(0.38, 0.43, 0.50); // top
}

void styleSkin(vtkProperty* property) {
    property->SetColor(0.80, 0.73, 0.64); // warm clay
    property->SetAmbient(0.08);
    property->SetDiffuse(0.85);
    property->SetSpecular(0.25);
    property->SetSpecularPower(30.0);
    property->SetInterpolationToPhong();
    property->SetEdgeColor(0.22, 0.19, 0.17);
    property->EdgeVisibilityOff();
}

void styleAxes(vtkAxesActor* axes) {
    axes->SetShaftTypeToCylinder();
    axes->SetCylinderRadius(0.04);
    axes->SetConeRadius(0.5);
    axes->SetNormalizedLabelPosition(1.25, 1.25, 1.25);
    for (vtkCaptionActor2D* caption :
         {axes->GetXAxisCaptionActor2D(), axes->GetYAxisCaptionActor2D(),
          axes->GetZAxisCaptionActor2D()}) {
        caption->GetCaptionTextProperty()->ShadowOff();
        caption->GetCaptionTextProperty()->ItalicOff();
    }
}

void styleFrameTimeText(vtkTextProperty* text) {
    text->SetVerticalJustificationToTop();
    text->SetColor(0.85, 0.88, 0.92);
    text->SetFontSize(13);
}

} // namespace sf::widgets
