#include "InteractiveProbe.h"

#include "train/PressPoint.h"
#include "viewport/Viewport.h"

#include <cmath>

namespace sf::gui {

InteractiveProbe::InteractiveProbe(widgets::Viewport* viewport, QObject* parent)
    : QObject(parent), viewport_(viewport) {
    thread_.setObjectName("probe worker");
    connect(viewport_, &widgets::Viewport::probePressed, this, &InteractiveProbe::pressed);
    connect(viewport_, &widgets::Viewport::probeDragged, this, &InteractiveProbe::dragged);
    connect(viewport_, &widgets::Viewport::probeReleased, this, &InteractiveProbe::released);
}

InteractiveProbe::~InteractiveProbe() {
    stop();
}

void InteractiveProbe::start(const Project& project) {
    stop();
    if (!project.coarse)
        return;
    scene_ = {project.coarse->grid, project.coarse->settings, project.skin,
              project.probe.radiusFor(project.skin), project.probe.contact};
    restNodes_.resize(3 * scene_.grid.nodeCount());
    for (int i = 0; i < scene_.grid.nodeCount(); ++i)
        restNodes_.segment<3>(3 * i) = scene_.grid.nodes[std::size_t(i)];
    worker_ = new ProbeWorker(scene_);
    worker_->moveToThread(&thread_);
    connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    connect(worker_, &ProbeWorker::frameReady, this, &InteractiveProbe::showFrame);
    connect(worker_, &ProbeWorker::failed, this, [this](const QString& message) {
        stop();
        emit failed(message);
    });
    thread_.start();
    QMetaObject::invokeMethod(worker_, &ProbeWorker::start, Qt::QueuedConnection);
    viewport_->setInteraction(widgets::Viewport::Interaction::Probe);
}

void InteractiveProbe::setRecording(bool on) {
    if (!worker_)
        on = false;
    recording_ = on;
    if (worker_)
        worker_->setRecording(on);
}

ProbeWorker::Recording InteractiveProbe::takeRecording() {
    return worker_ ? worker_->takeRecording() : ProbeWorker::Recording{};
}

void InteractiveProbe::stop() {
    if (!worker_)
        return;
    if (recording_) {
        emit recordingEnded();
        setRecording(false);
    }
    QMetaObject::invokeMethod(worker_, &ProbeWorker::stop, Qt::BlockingQueuedConnection);
    thread_.quit();
    thread_.wait();
    worker_ = nullptr; // deleted by the thread's finished signal
    pressing_ = false;
    viewport_->setInteraction(widgets::Viewport::Interaction::Camera);
    viewport_->updateSkinPositions(scene_.skin.positions);
    viewport_->updateGridNodes(restNodes_);
    viewport_->setToolSphere(Eigen::Vector3d::Zero(), 0.0, false);
    viewport_->clearDetail();
    emit stopped();
}

const InteractiveFrame& InteractiveProbe::shownFrame() const {
    return worker_ ? worker_->frames().readSlot() : noFrame_;
}

// The tool's centre for a press at the anchor, moved by `slide` in the tangent plane.
Eigen::Vector3d InteractiveProbe::pressTarget(const Eigen::Vector3d& slide) const {
    return anchor_ + slide + normal_ * (scene_.toolRadius - depth_);
}

// Touching the skin at the anchor, from outside.
Eigen::Vector3d InteractiveProbe::entryPoint() const {
    return anchor_ + normal_ * scene_.toolRadius;
}

void InteractiveProbe::pressed(const QPoint& pos) {
    if (!worker_)
        return;
    const auto pick = viewport_->pickSkin(pos);
    if (!pick)
        return; // pressed beside the object
    anchor_ = pick->point;
    normal_ = pick->normal;
    viewport_->clearDetail(); // an accurate solve shown belongs to the last press
    // The thickness of the object at rest under the press point, from just outside it.
    const double thickness = thicknessAlong(scene_.skin, anchor_ + 1e-6 * scene_.toolRadius * normal_,
                                            -normal_);
    depth_ = depthFraction_ * (thickness > 0.0 ? thickness : scene_.toolRadius);
    pressing_ = true;
    worker_->setTarget(pressTarget(Eigen::Vector3d::Zero()), entryPoint(), true);
}

void InteractiveProbe::dragged(const QPoint& pos) {
    if (!worker_ || !pressing_)
        return;
    // Where the mouse points on the plane through the anchor facing the camera...
    const widgets::ViewRay ray = viewport_->viewRay(pos);
    const Eigen::Vector3d facing = viewport_->cameraDirection();
    const double along = ray.direction.dot(facing);
    if (std::abs(along) < 1e-9)
        return;
    const Eigen::Vector3d hit = ray.origin + ray.direction * ((anchor_ - ray.origin).dot(facing) / along);
    // ...then only the part in the skin's tangent plane, so the depth stays as pressed.
    Eigen::Vector3d slide = hit - anchor_;
    slide -= normal_ * slide.dot(normal_);
    worker_->setTarget(pressTarget(slide), entryPoint(), true);
}

void InteractiveProbe::released() {
    pressing_ = false;
    viewport_->clearDetail(); // the solve shown was for the press's state, which is going
    if (worker_)
        worker_->setTarget(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), false);
}

void InteractiveProbe::showFrame() {
    if (!worker_)
        return;
    ProbeWorker* worker = worker_;
    worker->frameConsumed();
    if (!worker->frames().take())
        return;
    const InteractiveFrame& frame = worker->frames().readSlot();
    viewport_->updateSkinPositions(frame.skin);
    viewport_->updateGridNodes(frame.nodes);
    viewport_->setToolSphere(frame.toolCentre, scene_.toolRadius, frame.toolActive);
    emit frameShown(frame.probe);
}

} // namespace sf::gui
