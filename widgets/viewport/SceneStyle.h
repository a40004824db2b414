#pragma once
// How the viewport's own scene looks: the background, the skin's material, the orientation
// axes and the frame-time text. Apart from Viewport.cpp, which is about the Qt-VTK bridge and
// the camera; the overlays keep their looks next to their geometry.

class vtkAxesActor;
class vtkProperty;
class vtkRenderer;
class vtkTextProperty;

namespace sf::widgets {

void styleBackground(vtkRenderer* renderer);
void styleSkin(vtkProperty* property);
void styleAxes(vtkAxesActor* axes);
void styleFrameTimeText(vtkTextProperty* text);

} // namespace sf::widgets
