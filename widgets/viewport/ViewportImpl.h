#pragma once
// The viewport's private state, shared by Viewport.cpp (scene, camera, public API) and
// ViewportEvents.cpp (mouse and keys). Nothing outside viewport/ includes it.

#include "viewport/CameraFit.h"
#include "viewport/ColourLegend.h"
#include "viewport/DetailOverlay.h"
#include "viewport/GridOverlay.h"
#include "viewport/LineOverlay.h"
#include "viewport/SkinGeometry.h"
#include "viewport/ToolSphere.h"
#include "viewport/Viewport.h"

#include <QMetaObject>
#include <QPoint>
#include <QRubberBand>
#include <memory>
#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCallbackCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLightKit.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

namespace sf::widgets {

struct Viewport::Impl {
    explicit Impl(Viewport* owner);

    void setUpWindow();
    void setUpScene();
    void setUpXray();
    void setUpAxes();
    void setUpFrameTimeText();
    void observe(unsigned long event);
    static void onWindowEvent(vtkObject* caller, unsigned long event, void* clientData,
                              void* callData);

    void initializeGraphics();
    void releaseGraphics();
    void syncSize();
    void syncAxesCamera();
    void updateFrameTimeText();
    void render();

    void setDirection(const ViewDirection& direction);
    void requestFit();
    void applyPendingFit();
    void prepareCamera();
    ViewFrame viewFrame() const;

    void setEventPosition(const QPointF& position, Qt::KeyboardModifiers modifiers, int repeat = 0);
    void updateSkinActor();

    Viewport* q;
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    vtkNew<vtkGenericRenderWindowInteractor> interactor;
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkLightKit> lights;
    vtkNew<vtkPolyData> skin;
    vtkNew<vtkPolyDataMapper> mapper;
    vtkNew<vtkActor> skinActor;
    SkinTopology skinTopology;
    // Layered over `renderer`, sharing its camera: overlays that show through the skin.
    vtkNew<vtkRenderer> xrayRenderer;
    GridOverlay grid{renderer, xrayRenderer};
    GridOverlay accurateGrid{renderer, xrayRenderer, GridOverlay::kAccurate};
    GridOverlay stiffnessRegions{renderer, xrayRenderer, GridOverlay::kStiffnessRegions};
    bool heatVisible = true; // the View menu's toggle; a heat map set while off stays hidden
    ToolSphere tool{renderer};
    LineOverlay trajectoryPath{renderer, xrayRenderer, 2.5, 0.45};
    LineOverlay pathPreview{renderer, xrayRenderer, 2.0, 0.4};
    LineOverlay glyphs{renderer, xrayRenderer, 2.0, 0.3};
    int glyphCount = 0;
    DetailOverlay detail{renderer, skin, mapper};
    ColourLegend* legend; // the heat map's, a child widget over the scene
    vtkNew<vtkRenderer> axesRenderer;
    vtkNew<vtkAxesActor> axes;
    vtkNew<vtkTextActor> frameTimeText;
    vtkNew<vtkCallbackCommand> windowCallback;
    QMetaObject::Connection contextConnection;

    bool glReady = false;
    bool painting = false;
    bool skinLoaded = false;
    bool skinVisible = true;
    bool fitPending = false;
    // True from a fit until the user moves the camera: while it holds, a resize refits.
    bool fitted = false;
    int wheelRemainder = 0;
    UpAxis up = kDefaultUpAxis; // of the default and the standard views
    Viewport::Interaction interaction = Viewport::Interaction::Camera;
    // The left button is down in Probe or BoxSelect mode (not rotating the camera).
    bool leftToMode = false;
    QPoint bandOrigin;
    std::unique_ptr<QRubberBand> band;
    double lastFrameMs = 0.0;
};

} // namespace sf::widgets
