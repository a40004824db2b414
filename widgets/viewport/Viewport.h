#pragma once
// The 3D viewport: a QOpenGLWidget hosting a VTK render window (VTK's own Qt
// module is built against Qt 5 on Debian 12, so the bridge is ours). No VTK type
// appears in this header; everything VTK lives in the .cpp files next to it.

#include "mesh/UpAxis.h"

#include <Eigen/Core>
#include <QImage>
#include <QOpenGLWidget>
#include <QPoint>
#include <QPointF>
#include <QRect>
#include <memory>
#include <optional>
#include <vector>

namespace sf {
struct HexGrid;
struct IndexedMesh;
} // namespace sf

namespace sf::widgets {

class ColourLegend;

// A point picked on the skin.
struct SurfacePick {
    Eigen::Vector3d point;  // world coordinates
    Eigen::Vector3d normal; // unit; the smooth (shading) normal there
    int triangle = -1;      // index into the triangles of the mesh given to setSkin
};

// The line of sight through a point of the widget.
struct ViewRay {
    Eigen::Vector3d origin;    // on the near clipping plane
    Eigen::Vector3d direction; // unit, away from the camera
};

// A tangent frame drawn at a point: the columns of `axes` (tangent, bitangent,
// normal) are the three lines as drawn, lengths included. With `chartHalfSide`
// above 0, a stamp's chart too: the square of that half side in the plane of
// the first two axes.
struct FrameGlyph {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
    double chartHalfSide = 0.0;
};

class Viewport : public QOpenGLWidget {
    Q_OBJECT
public:
    enum class StandardView { Front, Back, Left, Right, Top, Bottom, Isometric };
    Q_ENUM(StandardView)
    // What the left mouse button does. Camera: rotate (middle pans, right and the wheel
    // zoom, in every mode). Probe: press, drag and release drive the probe (Alt+left still
    // rotates). BoxSelect: drag a rectangle, reported by boxSelected.
    enum class Interaction { Camera, Probe, BoxSelect };
    Q_ENUM(Interaction)

    explicit Viewport(QWidget* parent = nullptr);
    ~Viewport() override;

    // Sets the default QSurfaceFormat (OpenGL 3.2 core, what VTK needs) and shares
    // contexts between widgets. Call it in main() before the QApplication exists.
    static void prepareSurfaceFormat();

    // The up axis of the default and the standard views (+Z until set). A change
    // resets the camera to the default view.
    void setUpAxis(sf::UpAxis up);
    sf::UpAxis upAxis() const;

    // Shows `mesh` as the skin (replacing any previous one) and fits the camera.
    void setSkin(const sf::IndexedMesh& mesh);
    void clearSkin();
    bool hasSkin() const;

    // The skin's vertices moved (one position per vertex of the mesh given to setSkin; other
    // sizes are ignored). The per-frame path: it writes into the arrays already drawn,
    // recomputes the normals there, and allocates nothing. The camera stays.
    void updateSkinPositions(const std::vector<Eigen::Vector3d>& positions);

    // The coarse grid as a wireframe of its cells' edges over the skin, with `fixedNodes`
    // (node indices) as dots; the parts hidden by the skin show through it faintly. Replaces
    // any previous grid; the camera stays.
    void setGrid(const sf::HexGrid& grid, const std::vector<int>& fixedNodes);
    void clearGrid();
    // Whether a grid with cells is set, shown or not.
    bool hasGrid() const;
    void setGridVisible(bool visible);
    // Moves the grid's nodes: x, y, z per node, in node order (other sizes are ignored). Like
    // updateSkinPositions, it allocates nothing.
    void updateGridNodes(const Eigen::VectorXd& positions);
    void setFixedNodesVisible(bool visible);
    // The grid's `nodes` (say, a support's) as larger yellow dots; empty: none.
    void highlightGridNodes(const std::vector<int>& nodes);
    int highlightedGridNodes() const;
    // The elements of `grid` (the coarse one) with a modulus of their own, outlined in
    // magenta; they move with the grid (updateGridNodes) and go with setGrid and clearGrid.
    void setStiffnessRegions(const sf::HexGrid& grid, const std::vector<int>& elements);
    void setStiffnessRegionsVisible(bool visible);
    bool stiffnessRegionsShown() const;
    // The accurate grid's cells at rest, thin and faint over the coarse grid.
    void setAccurateGrid(const sf::HexGrid& grid);
    void clearAccurateGrid();
    void setAccurateGridVisible(bool visible);
    bool accurateGridShown() const;

    // The probe, drawn as a translucent sphere (hidden when `radius` is not positive).
    void setToolSphere(const Eigen::Vector3d& centre, double radius, bool visible);

    // Probe paths as lines through the tool's centres, showing faintly through the skin:
    // the selected (or the training) trajectory's, and a generator's preview of the paths
    // it would add (pink, one line each). Empty: none. Cleared by clearSkin.
    void setTrajectoryPath(const std::vector<Eigen::Vector3d>& centres);
    void setPathPreview(const std::vector<std::vector<Eigen::Vector3d>>& paths);
    bool trajectoryPathShown() const;
    int pathPreviewCount() const;
    // The coverage glyphs: one tangent frame per example (tangent red, bitangent green,
    // normal blue). Empty: none. Cleared by clearSkin.
    void setFrameGlyphs(const std::vector<FrameGlyph>& glyphs);
    int frameGlyphCount() const;

    // The accurate skin sa as a translucent ghost over the skin (one position per skin vertex;
    // other sizes are ignored), and a heat map of one value per skin vertex (0 to `maximum`,
    // the sequential map) with its legend titled `title` (a ColourLegend over the scene).
    // Cleared by clearDetail and by setSkin.
    void setGhostSkin(const std::vector<Eigen::Vector3d>& positions);
    void setSkinHeatMap(const std::vector<double>& values, double maximum, const QString& title);
    void clearDetail();
    bool ghostSkinShown() const;
    bool heatMapShown() const;
    // The View menu's toggle: the heat map and its legend hidden, not cleared.
    void setHeatMapVisible(bool visible);
    const ColourLegend* legend() const;

    // The skin under `widgetPos` (logical pixels), or nullopt where no skin shows.
    std::optional<SurfacePick> pickSkin(const QPoint& widgetPos) const;
    // Where `world` appears, in logical pixels (the pixel QPoint(x, y) spans [x, x + 1) and
    // [y, y + 1)); nullopt when it is not in front of the camera.
    std::optional<QPointF> projectToWidget(const Eigen::Vector3d& world) const;
    // The line of sight through `widgetPos` (logical pixels) with the current camera.
    ViewRay viewRay(const QPointF& widgetPos) const;
    // Unit vector from the camera into the scene.
    Eigen::Vector3d cameraDirection() const;

    void setInteraction(Interaction mode);
    Interaction interaction() const;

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
    // Probe mode: the left button went down, moved while down, came up (logical pixels).
    void probePressed(const QPoint& widgetPos);
    void probeDragged(const QPoint& widgetPos);
    void probeReleased();
    // BoxSelect mode: the rectangle dragged (normalised, logical pixels) and the keys held
    // when the button came up (Shift adds, Ctrl removes, by the caller's convention).
    void boxSelected(const QRect& rect, Qt::KeyboardModifiers modifiers);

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
