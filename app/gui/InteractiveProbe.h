#pragma once
// The coarse model's interactive mode, GUI side: the user presses on the skin and
// drags; the probe goes in along the inward normal there, to a depth that is a
// fraction of the object's thickness, and slides in the tangent plane as the mouse
// moves. The model runs on a ProbeWorker's thread; each finished frame moves the
// viewport's skin, grid and tool sphere. The project is never changed.

#include "ProbeWorker.h"

#include <QObject>
#include <QThread>

#include <Eigen/Core>

namespace sf::widgets {
class Viewport;
}

namespace sf::gui {

class InteractiveProbe : public QObject {
    Q_OBJECT
public:
    explicit InteractiveProbe(widgets::Viewport* viewport, QObject* parent = nullptr);
    ~InteractiveProbe() override;

    // Starts on `project`'s coarse stage (it must have one) and takes the left mouse button.
    void start(const Project& project);
    // Stops the model, gives the left button back to the camera, shows the skin at rest.
    void stop();
    bool running() const { return worker_ != nullptr; }

    // Press depth as a fraction of the object's thickness under the press point.
    void setDepthFraction(double fraction) { depthFraction_ = fraction; }
    // The frame shown last (number 0: none yet).
    const InteractiveFrame& shownFrame() const;
    // Records the tool's poses at every step (ProbeWorker::setRecording) while the mode
    // runs; takeRecording hands them over. Stopping the mode ends a recording (recordingEnded
    // is sent first, while the recording can still be taken).
    void setRecording(bool on);
    bool recording() const { return recording_; }
    ProbeWorker::Recording takeRecording();
    double stepSeconds() const { return scene_.settings.timeStep; }
    double toolRadius() const { return scene_.toolRadius; }

    // The thread the model steps on (for tests: never the GUI thread).
    const QThread* workerThread() const { return &thread_; }

signals:
    void frameShown(const sf::ProbeFrame& frame);
    void stopped(); // the probe mode ended: what it showed is gone
    void recordingEnded(); // the mode stops while recording: take the recording now
    void failed(const QString& message);

private:
    void pressed(const QPoint& pos);
    void dragged(const QPoint& pos);
    void released();
    void showFrame();
    Eigen::Vector3d pressTarget(const Eigen::Vector3d& slide) const;
    Eigen::Vector3d entryPoint() const;

    widgets::Viewport* viewport_;
    QThread thread_;
    ProbeWorker* worker_ = nullptr;
    InteractiveScene scene_;
    Eigen::VectorXd restNodes_;
    double depthFraction_ = 0.3;
    InteractiveFrame noFrame_;

    bool pressing_ = false;
    bool recording_ = false;
    Eigen::Vector3d anchor_ = Eigen::Vector3d::Zero(); // picked skin point
    Eigen::Vector3d normal_ = Eigen::Vector3d::Zero(); // outward there
    double depth_ = 0.0;
};

} // namespace sf::gui
