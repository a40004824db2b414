#include "viewport/Viewport.h"

#include "mesh/HexGrid.h"
#include "mesh/IndexedMesh.h"
#include "viewport/GlSurface.h"
#include "viewport/SceneStyle.h"
#include "viewport/SkinPicking.h"
#include "viewport/ViewportImpl.h"

#include <Eigen/Core>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkOpenGLState.h>
#include <vtkProperty.h>
#include <vtkRendererCollection.h>
#include <vtkTextProperty.h>

namespace sf::widgets {

namespace {

// The side of the orientation axes' corner, in logical pixels.
constexpr double kAxesSide = 120.0;

Eigen::Vector3d toEigen(const double* v) {
    return Eigen::Vector3d(v[0], v[1], v[2]);
}

} // namespace


Viewport::Impl::Impl(Viewport* owner) : q(owner) {
    setUpWindow();
    setUpScene();
    setUpXray();
    setUpAxes();
    setUpFrameTimeText();
    setDirection(defaultDirection(up));
}

void Viewport::Impl::setUpWindow() {
    // The context is Qt's; VTK renders into its own framebuffer and blits the result
    // into whatever framebuffer is bound, which inside paintGL is the widget's.
    window->SetOwnContext(false);
    window->SetFrameBlitModeToBlitToCurrent();
    window->SetReadyForRendering(false);
    window->SetMultiSamples(4);
    window->SetNumberOfLayers(3);
    windowCallback->SetClientData(this);
    windowCallback->SetCallback(&Impl::onWindowEvent);
    observe(vtkCommand::WindowMakeCurrentEvent);
    observe(vtkCommand::WindowIsCurrentEvent);
    observe(vtkCommand::WindowFrameEvent);

    interactor->SetRenderWindow(window);
    interactor->SetInteractorStyle(style);
    // Renders happen only in paintGL; the style's Render() calls become no-ops.
    interactor->EnableRenderOff();
    interactor->Initialize();
}

void Viewport::Impl::observe(unsigned long event) {
    window->AddObserver(event, windowCallback);
}

void Viewport::Impl::onWindowEvent(vtkObject*, unsigned long event, void* clientData,
                                   void* callData) {
    auto* self = static_cast<Impl*>(clientData);
    switch (event) {
    case vtkCommand::WindowMakeCurrentEvent:
        // QOpenGLWidget::makeCurrent also binds the widget's framebuffer. VTK asks for
        // the context in the middle of a render, with its own framebuffer bound and cached
        // in vtkOpenGLState; rebinding then would make VTK attach its textures to ours.
        if (QOpenGLContext::currentContext() != self->q->context())
            self->q->makeCurrent();
        break;
    case vtkCommand::WindowIsCurrentEvent: {
        QOpenGLContext* context = self->q->context();
        *static_cast<bool*>(callData) =
            context != nullptr && QOpenGLContext::currentContext() == context;
        break;
    }
    case vtkCommand::WindowFrameEvent:
        // A render VTK started on its own reached the screen only if Qt repaints.
        if (!self->painting)
            self->q->update();
        break;
    default:
        break;
    }
}

void Viewport::Impl::setUpScene() {
    styleBackground(renderer);
    lights->SetKeyLightIntensity(0.85);
    lights->AddLightsToRenderer(renderer);
    window->AddRenderer(renderer);

    mapper->SetInputData(skin);
    mapper->ScalarVisibilityOff();
    skinActor->SetMapper(mapper);
    styleSkin(skinActor->GetProperty());
}

void Viewport::Impl::setUpXray() {
    // Its own depth buffer: what it draws is never hidden by the scene.
    xrayRenderer->SetLayer(1);
    xrayRenderer->InteractiveOff();
    xrayRenderer->SetActiveCamera(renderer->GetActiveCamera());
    window->AddRenderer(xrayRenderer);
}

void Viewport::Impl::setUpAxes() {
    // A second, non-interactive renderer in the lower-left corner whose camera copies the
    // main camera's orientation (vtkOrientationMarkerWidget would need InteractionWidgets).
    axesRenderer->SetLayer(2);
    axesRenderer->InteractiveOff();
    axesRenderer->AddActor(axes);
    styleAxes(axes);
    window->AddRenderer(axesRenderer);
}

void Viewport::Impl::setUpFrameTimeText() {
    frameTimeText->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    frameTimeText->SetPosition(0.01, 0.98);
    styleFrameTimeText(frameTimeText->GetTextProperty());
    frameTimeText->VisibilityOff();
    renderer->AddViewProp(frameTimeText);
}

// Done in the first paintGL rather than in initializeGL: there the widget's framebuffer
// exists and is bound, the state VTK will render in from then on.
void Viewport::Impl::initializeGraphics() {
    if (glReady)
        return;
    window->SetReadyForRendering(true);
    window->InitializeFromCurrentContext();
    glReady = true;
}

void Viewport::Impl::releaseGraphics() {
    if (!glReady)
        return;
    q->makeCurrent();
    window->Finalize();
    window->SetReadyForRendering(false);
    glReady = false;
}

void Viewport::Impl::syncSize() {
    const qreal ratio = q->devicePixelRatioF();
    const int w = std::max(1, static_cast<int>(std::lround(q->width() * ratio)));
    const int h = std::max(1, static_cast<int>(std::lround(q->height() * ratio)));
    const int* size = window->GetSize();
    if (size[0] == w && size[1] == h)
        return;
    window->SetSize(w, h);
    interactor->SetSize(w, h);
    fitPending = fitPending || (fitted && skinLoaded);
    frameTimeText->GetTextProperty()->SetFontSize(static_cast<int>(13 * ratio));
    for (GridOverlay* overlay : {&grid, &accurateGrid, &stiffnessRegions})
        overlay->setPixelRatio(ratio);
    for (LineOverlay* overlay : {&trajectoryPath, &pathPreview, &glyphs})
        overlay->setPixelRatio(ratio);
    // A square corner of fixed size in logical pixels, whatever the window's size.
    const double side = kAxesSide * ratio;
    axesRenderer->SetViewport(0.0, 0.0, std::min(1.0, side / w), std::min(1.0, side / h));
}

void Viewport::Impl::syncAxesCamera() {
    vtkCamera* camera = renderer->GetActiveCamera();
    vtkCamera* axesCamera = axesRenderer->GetActiveCamera();
    const Eigen::Vector3d towardsCamera = -toEigen(camera->GetDirectionOfProjection());
    const Eigen::Vector3d position = 5.0 * towardsCamera;
    axesCamera->SetFocalPoint(0.0, 0.0, 0.0);
    axesCamera->SetPosition(position.data());
    axesCamera->SetViewUp(camera->GetViewUp());
    axesRenderer->ResetCameraClippingRange();
}

void Viewport::Impl::updateFrameTimeText() {
    if (!frameTimeText->GetVisibility())
        return;
    char text[32];
    std::snprintf(text, sizeof text, "%.1f ms", lastFrameMs);
    frameTimeText->SetInput(text);
}

void Viewport::Impl::render() {
    // Qt changes GL state behind VTK's cache between frames; re-read it, and give Qt its
    // state back afterwards.
    vtkOpenGLState* state = window->GetState();
    state->Reset();
    state->Push();
    state->vtkglDepthFunc(GL_LEQUAL);
    painting = true;
    window->Render();
    painting = false;
    state->Pop();
    makeAlphaOpaque(q->context()->functions());
}

void Viewport::Impl::setDirection(const ViewDirection& direction) {
    vtkCamera* camera = renderer->GetActiveCamera();
    const Eigen::Vector3d focal = toEigen(camera->GetFocalPoint());
    const Eigen::Vector3d position = focal + camera->GetDistance() * direction.towardsCamera;
    camera->SetPosition(position.data());
    camera->SetViewUp(direction.up.data());
    camera->OrthogonalizeViewUp();
    requestFit();
}

// The fit needs the aspect ratio of the window as it will be drawn, which is known for
// sure only in paintGL (setSkin typically runs before the widget is shown or laid out).
void Viewport::Impl::requestFit() {
    fitPending = skinLoaded;
    q->update();
}

void Viewport::Impl::applyPendingFit() {
    if (!fitPending)
        return;
    fitPending = false;
    fitted = true;
    // Everything shown is framed: the skin and the grids drawn with it.
    Eigen::Matrix3Xd points = skinPositions(skin);
    Eigen::AlignedBox3d bounds = skinBounds(skin);
    for (const GridOverlay* overlay : {&grid, &accurateGrid})
        if (overlay->shown()) {
            const Eigen::Matrix3Xd nodes = overlay->nodePositions();
            Eigen::Matrix3Xd both(3, points.cols() + nodes.cols());
            both << points, nodes;
            points.swap(both);
            for (Eigen::Index i = 0; i < nodes.cols(); ++i)
                bounds.extend(nodes.col(i));
        }
    const CameraPose pose = fitCamera(points, bounds, viewFrame());
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetFocalPoint(pose.focalPoint.data());
    camera->SetPosition(pose.position.data());
    camera->SetViewUp(pose.up.data());
    renderer->ResetCameraClippingRange();
}

// The camera as the next frame will draw with: picks and projections must agree with it.
void Viewport::Impl::prepareCamera() {
    syncSize();
    applyPendingFit();
    // Overlays and a moving skin can leave the range a fit set; picks cast between its planes.
    renderer->ResetCameraClippingRange();
}

ViewFrame Viewport::Impl::viewFrame() const {
    vtkCamera* camera = renderer->GetActiveCamera();
    const int* size = window->GetSize();
    const double aspect = static_cast<double>(size[0]) / std::max(1, size[1]);
    return fitFrame(toEigen(camera->GetDirectionOfProjection()), toEigen(camera->GetViewUp()),
                    camera->GetViewAngle(), aspect);
}

void Viewport::Impl::setEventPosition(const QPointF& position, Qt::KeyboardModifiers modifiers,
                                      int repeat) {
    const QPointF p = position * q->devicePixelRatioF();
    interactor->SetAltKey(modifiers.testFlag(Qt::AltModifier) ? 1 : 0);
    interactor->SetEventInformationFlipY(static_cast<int>(std::lround(p.x())),
                                         static_cast<int>(std::lround(p.y())),
                                         modifiers.testFlag(Qt::ControlModifier) ? 1 : 0,
                                         modifiers.testFlag(Qt::ShiftModifier) ? 1 : 0, 0, repeat);
}

void Viewport::Impl::updateSkinActor() {
    skinActor->SetVisibility(skinLoaded && skinVisible);
}

// ---------------------------------------------------------------------------------------

Viewport::Viewport(QWidget* parent) : QOpenGLWidget(parent), d(std::make_unique<Impl>(this)) {
    d->legend = new ColourLegend(this);
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(false);
    setMinimumSize(64, 64);
}

Viewport::~Viewport() {
    disconnect(d->contextConnection);
    // VTK's GL objects must go while their context is current.
    makeCurrent();
    d->releaseGraphics();
    // The window's own destructor must not call back into this half-destroyed widget.
    d->window->RemoveAllObservers();
    d.reset();
    doneCurrent();
}

void Viewport::prepareSurfaceFormat() {
    QSurfaceFormat::setDefaultFormat(vtkSurfaceFormat());
    QCoreApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
}

void Viewport::setSkin(const IndexedMesh& mesh) {
    if (mesh.empty()) {
        clearSkin();
        return;
    }
    d->detail.clear();
    d->legend->hide();
    d->skinTopology = writeSkinGeometry(mesh, d->skin);
    if (!d->renderer->HasViewProp(d->skinActor))
        d->renderer->AddActor(d->skinActor);
    d->skinLoaded = true;
    d->updateSkinActor();
    d->requestFit();
}

void Viewport::setGhostSkin(const std::vector<Eigen::Vector3d>& positions) {
    if (d->detail.setGhost(positions))
        update();
}

void Viewport::setSkinHeatMap(const std::vector<double>& values, double maximum,
                              const QString& title) {
    if (!d->detail.setHeatMap(values, maximum))
        return;
    d->detail.setHeatMapVisible(d->heatVisible);
    d->legend->showRange(maximum, title);
    d->legend->setVisible(d->heatVisible);
    update();
}

void Viewport::clearDetail() {
    d->detail.clear();
    d->legend->hide();
    update();
}

bool Viewport::ghostSkinShown() const {
    return d->detail.ghostShown();
}

bool Viewport::heatMapShown() const {
    return d->detail.heatMapShown();
}

const ColourLegend* Viewport::legend() const {
    return d->legend;
}

void Viewport::clearSkin() {
    d->detail.clear();
    for (LineOverlay* overlay : {&d->trajectoryPath, &d->pathPreview, &d->glyphs})
        overlay->clear();
    d->glyphCount = 0;
    d->legend->hide();
    d->renderer->RemoveActor(d->skinActor);
    d->skin->Initialize();
    d->skinTopology = {};
    d->skinLoaded = false;
    d->fitPending = false;
    update();
}

bool Viewport::hasSkin() const {
    return d->skinLoaded;
}

void Viewport::updateSkinPositions(const std::vector<Eigen::Vector3d>& positions) {
    if (d->skinLoaded && moveSkinPoints(positions, d->skin, d->skinTopology))
        update();
}

void Viewport::setGrid(const HexGrid& grid, const std::vector<int>& fixedNodes) {
    d->grid.set(grid, fixedNodes);
    d->stiffnessRegions.clear(); // they were cells of the grid replaced
    update();
}

void Viewport::clearGrid() {
    d->grid.clear();
    d->stiffnessRegions.clear();
    update();
}

bool Viewport::hasGrid() const {
    return d->grid.loaded();
}

void Viewport::setGridVisible(bool visible) {
    d->grid.setVisible(visible);
    update();
}

void Viewport::updateGridNodes(const Eigen::VectorXd& positions) {
    d->stiffnessRegions.moveNodes(positions); // the same nodes
    if (d->grid.moveNodes(positions))
        update();
}

void Viewport::highlightGridNodes(const std::vector<int>& nodes) {
    d->grid.highlightNodes(nodes);
    update();
}

int Viewport::highlightedGridNodes() const {
    return d->grid.highlightedCount();
}

void Viewport::setFixedNodesVisible(bool visible) {
    d->grid.setFixedNodesVisible(visible);
    update();
}

void Viewport::setAccurateGrid(const HexGrid& grid) {
    d->accurateGrid.set(grid, {});
    update();
}

void Viewport::clearAccurateGrid() {
    d->accurateGrid.clear();
    update();
}

void Viewport::setAccurateGridVisible(bool visible) {
    d->accurateGrid.setVisible(visible);
    update();
}

bool Viewport::accurateGridShown() const {
    return d->accurateGrid.shown();
}

// The regions' cells over all of the grid's nodes, so that they move with it.
void Viewport::setStiffnessRegions(const HexGrid& grid, const std::vector<int>& elements) {
    HexGrid cells = grid;
    cells.elements.clear();
    for (int e : elements)
        if (e >= 0 && e < grid.elementCount())
            cells.elements.push_back(grid.elements[std::size_t(e)]);
    if (cells.elements.empty())
        d->stiffnessRegions.clear();
    else
        d->stiffnessRegions.set(cells, {});
    update();
}

void Viewport::setStiffnessRegionsVisible(bool visible) {
    d->stiffnessRegions.setVisible(visible);
    update();
}

bool Viewport::stiffnessRegionsShown() const {
    return d->stiffnessRegions.shown();
}

void Viewport::setHeatMapVisible(bool visible) {
    d->heatVisible = visible;
    d->detail.setHeatMapVisible(visible);
    d->legend->setVisible(visible && d->detail.heatMapShown());
    update();
}

namespace {

// A warm yellow for the path the tool follows, pink for the paths a generator
// would add: apart from the cyan grid, the orange supports, the blue tool and the clay.
constexpr std::array<unsigned char, 3> kPathColour{255, 214, 64};
constexpr std::array<unsigned char, 3> kPreviewColour{255, 90, 170};
constexpr std::array<unsigned char, 3> kChartColour{235, 235, 235};
constexpr std::array<std::array<unsigned char, 3>, 3> kAxisColours{{{235, 70, 60}, {80, 200, 90}, {70, 130, 255}}};

} // namespace

void Viewport::setTrajectoryPath(const std::vector<Eigen::Vector3d>& centres) {
    d->trajectoryPath.set({LineStrip{centres, kPathColour}});
    update();
}

void Viewport::setPathPreview(const std::vector<std::vector<Eigen::Vector3d>>& paths) {
    std::vector<LineStrip> strips;
    strips.reserve(paths.size());
    for (const std::vector<Eigen::Vector3d>& path : paths)
        strips.push_back({path, kPreviewColour});
    d->pathPreview.set(strips);
    update();
}

bool Viewport::trajectoryPathShown() const { return d->trajectoryPath.stripCount() > 0; }

int Viewport::pathPreviewCount() const { return d->pathPreview.stripCount(); }

void Viewport::setFrameGlyphs(const std::vector<FrameGlyph>& glyphs) {
    std::vector<LineStrip> strips;
    strips.reserve(3 * glyphs.size());
    for (const FrameGlyph& g : glyphs) {
        for (int axis = 0; axis < 3; ++axis)
            strips.push_back({{g.origin, g.origin + g.axes.col(axis)}, kAxisColours[std::size_t(axis)]});
        if (g.chartHalfSide > 0.0) {
            const Eigen::Vector3d u = g.chartHalfSide * g.axes.col(0).normalized();
            const Eigen::Vector3d v = g.chartHalfSide * g.axes.col(1).normalized();
            strips.push_back({{g.origin - u - v, g.origin + u - v, g.origin + u + v, g.origin - u + v, g.origin - u - v},
                              kChartColour});
        }
    }
    d->glyphs.set(strips);
    d->glyphCount = int(glyphs.size());
    update();
}

int Viewport::frameGlyphCount() const { return d->glyphCount; }

void Viewport::setToolSphere(const Eigen::Vector3d& centre, double radius, bool visible) {
    d->tool.set(centre, radius, visible);
    update();
}

std::optional<SurfacePick> Viewport::pickSkin(const QPoint& widgetPos) const {
    if (!d->skinLoaded || !d->skinVisible)
        return std::nullopt;
    d->prepareCamera();
    // Through the middle of the pixel.
    return pickSurface(d->renderer, d->skinActor, QPointF(widgetPos) + QPointF(0.5, 0.5),
                       devicePixelRatioF(), d->skinTopology.cellTriangle);
}

std::optional<QPointF> Viewport::projectToWidget(const Eigen::Vector3d& world) const {
    d->prepareCamera();
    return sf::widgets::projectToWidget(d->renderer, world, devicePixelRatioF());
}

ViewRay Viewport::viewRay(const QPointF& widgetPos) const {
    d->prepareCamera();
    return sf::widgets::viewRay(d->renderer, widgetPos, devicePixelRatioF());
}

Eigen::Vector3d Viewport::cameraDirection() const {
    return toEigen(d->renderer->GetActiveCamera()->GetDirectionOfProjection()).normalized();
}

void Viewport::setInteraction(Interaction mode) {
    if (d->leftToMode && mode != d->interaction && d->interaction == Interaction::Probe)
        emit probeReleased();
    d->leftToMode = false;
    if (d->band)
        d->band->hide();
    d->interaction = mode;
    setCursor(mode == Interaction::Camera ? Qt::ArrowCursor : Qt::CrossCursor);
}

Viewport::Interaction Viewport::interaction() const {
    return d->interaction;
}

void Viewport::setSkinVisible(bool visible) {
    d->skinVisible = visible;
    d->updateSkinActor();
    update();
}

void Viewport::setEdgesVisible(bool visible) {
    d->skinActor->GetProperty()->SetEdgeVisibility(visible);
    update();
}

void Viewport::setAxesVisible(bool visible) {
    d->axes->SetVisibility(visible);
    update();
}

void Viewport::setFrameTimeVisible(bool visible) {
    d->frameTimeText->SetVisibility(visible);
    update();
}

void Viewport::resetCamera() {
    vtkCamera* camera = d->renderer->GetActiveCamera();
    camera->SetViewAngle(30.0);
    d->setDirection(defaultDirection(d->up));
}

void Viewport::setUpAxis(UpAxis up) {
    if (up == d->up)
        return;
    d->up = up;
    resetCamera();
}

UpAxis Viewport::upAxis() const {
    return d->up;
}

void Viewport::fitView() {
    d->requestFit();
}

void Viewport::setStandardView(StandardView view) {
    d->setDirection(viewDirection(view, d->up));
}

void Viewport::initializeGL() {
    // The context goes away when the widget moves to another top-level window; VTK's
    // resources must be released with it, and initializeGL runs again on the new one.
    disconnect(d->contextConnection);
    d->contextConnection = connect(
        context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] { d->releaseGraphics(); },
        Qt::DirectConnection);
}

void Viewport::resizeGL(int, int) {
    d->syncSize();
    d->legend->place();
}

void Viewport::paintGL() {
    d->syncSize();
    d->initializeGraphics();
    d->prepareCamera();
    d->syncAxesCamera();
    d->updateFrameTimeText();
    QElapsedTimer timer;
    timer.start();
    d->render();
    d->lastFrameMs = static_cast<double>(timer.nsecsElapsed()) / 1.0e6;
    emit frameRendered(d->lastFrameMs);
}

} // namespace sf::widgets
