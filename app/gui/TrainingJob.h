#pragma once
// Tandem training in the GUI: trainProject on a worker thread (which spreads
// the trajectories over its own pool), its progress per trajectory polled ten
// times a second, cancel within a frame. The result carries the digests it
// was trained for, so that the window keeps only what is still current when
// it arrives (TrainingTools).

#include "project/Project.h"
#include "train/TandemTrainer.h"

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QObject>
#include <QTimer>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

namespace sf::gui {

struct TrainingJobResult {
    TrainingRun run;
    std::uint64_t setupDigest = 0;
    std::vector<std::uint64_t> trajectoryDigests; // per project trajectory, when it started
    double seconds = 0.0;
    bool cancelled = false;
    std::string error; // "trajectory 'NAME': why" when training failed
    bool ok() const { return error.empty(); }
};

class TrainingJob : public QObject {
    Q_OBJECT
public:
    explicit TrainingJob(QObject* parent = nullptr);
    ~TrainingJob() override;

    // Starts training `project`'s training trajectories; false if a run is on.
    // With `resume`, current results are kept and only the rest trained.
    bool start(const Project& project, const TrainingOptions& options, bool resume);
    void cancel();
    bool running() const { return watcher_.isRunning(); }
    void wait();

    // Per project trajectory: its work done so far in this run, in frames (the coarse
    // pass is the first tenth: TrainingProgress), and its frames.
    const std::vector<int>& framesDone() const { return shown_; }
    const std::vector<int>& frames() const { return frames_; }
    // Per project trajectory: the frame being worked on (stepped, then solved).
    const std::vector<int>& framesAt() const { return shownAt_; }
    // The project's trajectories when the run started (the project may change meanwhile).
    const std::vector<Trajectory>& trajectories() const { return trajectories_; }
    // The estimated seconds left (negative until there is a rate to go by).
    double secondsLeft() const;

signals:
    void progressed();
    void finished(const sf::gui::TrainingJobResult& result);

private:
    void poll();

    QFutureWatcher<TrainingJobResult> watcher_;
    std::atomic<bool> cancel_{false};
    std::unique_ptr<std::atomic<int>[]> done_, at_; // written by the workers
    std::vector<int> shown_, shownAt_, frames_;
    std::vector<Trajectory> trajectories_;
    QTimer poll_;
    QElapsedTimer clock_;
};

} // namespace sf::gui
