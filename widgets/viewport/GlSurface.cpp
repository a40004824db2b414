#include "viewport/GlSurface.h"

#include <QOpenGLFunctions>

namespace sf::widgets {

QSurfaceFormat vtkSurfaceFormat() {
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 2);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
    format.setRedBufferSize(8);
    format.setGreenBufferSize(8);
    format.setBlueBufferSize(8);
    format.setAlphaBufferSize(8);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    // VTK multisamples in its own framebuffer; the context itself needs none.
    format.setSamples(0);
    return format;
}

// VTK's blit copies alpha, and a renderer's background alpha defaults to 0: a translucent
// widget would blend with what is behind it (VTK's own Qt widget does the same,
// paraview#17159). The gradient happens to write 1, but nothing promises it.
void makeAlphaOpaque(QOpenGLFunctions* gl) {
    GLboolean mask[4];
    GLfloat clear[4];
    gl->glGetBooleanv(GL_COLOR_WRITEMASK, mask);
    gl->glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
    gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    gl->glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    gl->glClear(GL_COLOR_BUFFER_BIT);
    gl->glColorMask(mask[0], mask[1], mask[2], mask[3]);
    gl->glClearColor(clear[0], clear[1], clear[2], clear[3]);
}

} // namespace sf::widgets
