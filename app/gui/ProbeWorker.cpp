#include "ProbeWorker.h"

#include "common/Error.h"

#include <QTimer>

#include <algorithm>
#include <cmath>

namespace sf::gui {
namespace {

// The tool's top speed, in object diagonals per second: brisk for a hand, and within
// what the contact handles without tunnelling (tst_probestress runs 10 m/s).
constexpr double kToolSpeed = 2.0;

} // namespace

ProbeWorker::ProbeWorker(InteractiveScene scene) : scene_(std::move(scene)) {}

ProbeWorker::~ProbeWorker() = default;

void ProbeWorker::setTarget(const Eigen::Vector3d& centre, const Eigen::Vector3d& entry,
                            bool active) {
    std::lock_guard lock(targetMutex_);
    target_ = centre;
    entry_ = entry;
    targetActive_ = active;
}

void ProbeWorker::start() {
    try {
        simulation_ = std::make_unique<ProbeSimulation>(scene_.grid, scene_.settings, scene_.skin,
                                                        scene_.toolRadius, scene_.contact);
    } catch (const Error& e) {
        emit failed(QString::fromUtf8(e.what()));
        return;
    }
    const BoundingBox bounds = scene_.skin.bounds();
    const double diagonal = bounds.diagonal();
    const Eigen::Vector3d centre = 0.5 * (bounds.min + bounds.max);
    parked_ = centre + Eigen::Vector3d(0, 0, 10.0 * diagonal + 10.0 * scene_.toolRadius);
    toolCentre_ = parked_;
    const double h = scene_.settings.timeStep;
    maxToolStep_ = kToolSpeed * diagonal * h;
    frames_.forEachSlot([&](InteractiveFrame& f) {
        f.skin.resize(scene_.skin.positions.size());
        f.contactSet.reserve(scene_.skin.positions.size()); // never more than every vertex
        f.nodes.resize(3 * scene_.grid.nodeCount());
    });
    timer_ = new QTimer(this);
    timer_->setTimerType(Qt::PreciseTimer);
    timer_->setInterval(std::max(1, int(std::lround(h * 1000.0))));
    connect(timer_, &QTimer::timeout, this, &ProbeWorker::tick);
    timer_->start();
}

void ProbeWorker::stop() {
    if (timer_)
        timer_->stop();
    simulation_.reset();
}

void ProbeWorker::setRecording(bool on) {
    std::lock_guard lock(recordMutex_);
    if (on && !recording_) {
        recorded_ = {};
        recordedPoses_ = 0;
        strokeOpen_ = false;
    }
    recording_ = on;
}

ProbeWorker::Recording ProbeWorker::takeRecording() {
    std::lock_guard lock(recordMutex_);
    Recording out = std::move(recorded_);
    recorded_ = {};
    recordedPoses_ = 0;
    strokeOpen_ = false;
    return out;
}

void ProbeWorker::record(const ToolPose& pose) {
    std::lock_guard lock(recordMutex_);
    if (!recording_ || !toolActive_) {
        strokeOpen_ = false; // parked: the next press starts a stroke of its own
        return;
    }
    if (recordedPoses_ >= kMaxRecordedPoses) {
        recorded_.truncated = true;
        return;
    }
    if (!strokeOpen_) {
        recorded_.strokes.emplace_back();
        // A minute at 100 steps a second before the first reallocation: the step
        // rarely grows the buffer.
        recorded_.strokes.back().reserve(6000);
        strokeOpen_ = true;
    }
    recorded_.strokes.back().push_back(pose);
    ++recordedPoses_;
}

ToolPose ProbeWorker::nextPose() {
    Eigen::Vector3d target, entry;
    bool active;
    {
        std::lock_guard lock(targetMutex_);
        target = target_;
        entry = entry_;
        active = targetActive_;
    }
    if (!active) {
        toolCentre_ = parked_; // a released tool leaves at once
    } else {
        if (!toolActive_)
            toolCentre_ = entry; // then goes in at its top speed
        const Eigen::Vector3d move = target - toolCentre_;
        const double length = move.norm();
        toolCentre_ += length > maxToolStep_ ? move * (maxToolStep_ / length) : move;
    }
    toolActive_ = active;
    ToolPose pose;
    pose.position = toolCentre_;
    return pose;
}

// A sleeping model with the tool away looks like the frame before: skip it.
bool ProbeWorker::worthPublishing(const ProbeFrame& frame, bool toolActive) {
    const bool atRest = frame.step.asleep && !toolActive && frame.contactVertices == 0;
    const bool worth = !(atRest && lastPublishedAtRest_);
    if (worth)
        lastPublishedAtRest_ = atRest;
    return worth;
}

void ProbeWorker::tick() {
    if (!simulation_)
        return;
    const ToolPose pose = nextPose();
    record(pose);
    const ProbeFrame probe = simulation_->advance(pose);
    if (!worthPublishing(probe, toolActive_))
        return;
    InteractiveFrame& frame = frames_.writeSlot();
    simulation_->skinPositions(frame.skin);
    frame.nodes = simulation_->model().positions(); // same size: no allocation
    const std::vector<int>& contact = simulation_->contact().vertices;
    frame.contactSet.assign(contact.begin(), contact.end()); // within its capacity
    frame.toolCentre = toolCentre_;
    frame.toolActive = toolActive_;
    frame.probe = probe;
    frame.number = ++frameNumber_;
    frames_.publish();
    if (!announced_.exchange(true))
        emit frameReady();
}

} // namespace sf::gui
