#pragma once
// The 3D viewport: a QOpenGLWidget hosting a VTK render window (VTK's own Qt
// module is built against Qt 5 on Debian 12, so the bridge is ours). No VTK type
// appears in this header; everything VTK lives in the .cpp files next to it.

#include <QImage>
#include <QOpenGLWidget>
#include <memory>

namespace sf {
struct IndexedMesh;
}

namespace sf::widgets {

class Viewport : public QOpenGLWidget {
    Q_OBJECT
public:
    enum class StandardView { Front, Back, Left, Right, Top, Bottom, Isometric };
    Q_ENUM(StandardView)

    explicit Viewport(QWidget* parent = nullptr);
    ~Viewport() override;

    // Sets the default QSurfaceFormat (OpenGL 3.2 core, what VTK needs) and shares
    // contexts between widgets. Call it in main() before the QApplication exists.
    static void prepareSurfaceFormat();

    // Shows `mesh` as the skin (replacing any previous one) and fits the camera.
    void setSkin(const sf::IndexedMesh& mesh);
    void clearSkin();
    bool hasSkin() const;

    void setSkinVisible(bool visible);
    void setEdgesVisible(bool visible);
    void setAxesVisible(bool visible);
    // A small "12.3 ms" text in the lower-left corner (off by default).
    void setFrameTimeVisible(bool visible);

public slots:
    // Back to the default direction, the whole scene in view.
    void resetCamera();
    // Keeps the direction, zooms so the whole scene is in view.
    void fitView();
    void setStandardView(sf::widgets::Viewport::StandardView view);

signals:
    // Emitted after each rendered frame with its render time.
    void frameRendered(double milliseconds);

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void enterEvent(QEnterEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

} // namespace sf::widgets
