#pragma once
// The coarse simulation of the interactive mode, on its own thread: one model
// step per time step of simulated time (real time when the step is cheap enough),
// with the probe moving towards the pose the mouse asks for. Frames go to the GUI
// through a TripleBuffer; the GUI thread never steps the model.

#include "common/TripleBuffer.h"
#include "project/Project.h"
#include "sim/contact/ProbeSimulation.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <mutex>

class QTimer;

namespace sf::gui {

struct InteractiveFrame {
    std::vector<Eigen::Vector3d> skin; // sc = Ac xc
    std::vector<int> contactSet;       // skin vertices in contact with the tool
    Eigen::VectorXd nodes;             // xc
    Eigen::Vector3d toolCentre = Eigen::Vector3d::Zero();
    bool toolActive = false;
    ProbeFrame probe;
    long number = 0;
};

// What the model runs on, copied out of the project when the mode starts.
struct InteractiveScene {
    HexGrid grid;
    CoarseSettings settings;
    IndexedMesh skin;
    double toolRadius = 0.0;
    ContactSettings contact;
};

class ProbeWorker : public QObject {
    Q_OBJECT
public:
    explicit ProbeWorker(InteractiveScene scene);
    ~ProbeWorker() override;

    // Any thread. Where the tool should go, at the tool's top speed; a tool not yet in
    // use appears at `entry` first (touching the skin, say). Inactive parks it away.
    void setTarget(const Eigen::Vector3d& centre, const Eigen::Vector3d& entry, bool active);
    // The consumer side belongs to the GUI thread.
    TripleBuffer<InteractiveFrame>& frames() { return frames_; }
    // The GUI took the frame announced by the last frameReady.
    void frameConsumed() { announced_ = false; }

    // Any thread. While recording, every step with the tool in use keeps its pose: a
    // recording runs at the simulation's rate, whatever the GUI shows. Each press, from
    // the step the tool appears to the last before it is released, is one stroke; the
    // steps between strokes (the tool parked far away) are not kept. takeRecording hands
    // the strokes over and starts afresh.
    void setRecording(bool on);
    struct Recording {
        std::vector<std::vector<ToolPose>> strokes;
        bool truncated = false; // stopped at kMaxRecordedPoses in all
    };
    Recording takeRecording();
    // An hour at 100 steps a second (20 MB): a recording longer than that stops growing.
    static constexpr std::size_t kMaxRecordedPoses = 360'000;

public slots:
    // In the worker thread: builds the model and starts stepping.
    void start();
    void stop();

signals:
    // A new frame is in frames(); not sent again until frameConsumed().
    void frameReady();
    // The model could not be built ("WHAT: WHY").
    void failed(const QString& message);

private:
    void tick();
    ToolPose nextPose();
    bool worthPublishing(const ProbeFrame& frame, bool toolActive);

    InteractiveScene scene_;
    std::unique_ptr<ProbeSimulation> simulation_;
    QTimer* timer_ = nullptr;
    TripleBuffer<InteractiveFrame> frames_;
    std::atomic<bool> announced_{false};

    void record(const ToolPose& pose);

    std::mutex recordMutex_;
    bool recording_ = false;
    bool strokeOpen_ = false; // the last step recorded had the tool in use
    Recording recorded_;
    std::size_t recordedPoses_ = 0;

    std::mutex targetMutex_;
    Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d entry_ = Eigen::Vector3d::Zero();
    bool targetActive_ = false;

    Eigen::Vector3d parked_ = Eigen::Vector3d::Zero(); // far from the object
    Eigen::Vector3d toolCentre_ = Eigen::Vector3d::Zero();
    bool toolActive_ = false;
    double maxToolStep_ = 0.0; // per step, so that a mouse flick does not teleport
    bool lastPublishedAtRest_ = false;
    long frameNumber_ = 0;
};

} // namespace sf::gui
