#pragma once
// The OpenGL side of the viewport's bridge to VTK, which needs no VTK: the surface format
// VTK renders in, and the fix-up of the alpha channel its blit leaves behind.

#include <QSurfaceFormat>

class QOpenGLFunctions;

namespace sf::widgets {

// OpenGL 3.2 core with depth and stencil, single-sampled.
QSurfaceFormat vtkSurfaceFormat();

// Sets the alpha of the bound framebuffer to 1, leaving colour and GL state as they were.
void makeAlphaOpaque(QOpenGLFunctions* gl);

} // namespace sf::widgets
