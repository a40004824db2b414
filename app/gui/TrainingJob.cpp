#include "TrainingJob.h"

#include "common/Error.h"
#include "io/TrainingDigest.h"

#include <QtConcurrent>

#include <numeric>

namespace sf::gui {

TrainingJob::TrainingJob(QObject* parent) : QObject(parent) {
    poll_.setInterval(100);
    connect(&poll_, &QTimer::timeout, this, &TrainingJob::poll);
    connect(&watcher_, &QFutureWatcher<TrainingJobResult>::finished, this, [this] {
        poll_.stop();
        poll();
        emit finished(watcher_.result());
    });
}

TrainingJob::~TrainingJob() {
    cancel();
    wait();
}

bool TrainingJob::start(const Project& project, const TrainingOptions& options, bool resume) {
    if (running())
        return false;
    cancel_ = false;
    const std::size_t n = project.trajectories.size();
    done_ = std::make_unique<std::atomic<int>[]>(n);
    at_ = std::make_unique<std::atomic<int>[]>(n);
    shown_.assign(n, 0);
    shownAt_.assign(n, 0);
    frames_.assign(n, 0);
    trajectories_ = project.trajectories;
    // What this run will train: with resume, not the trajectories whose results are current.
    const std::uint64_t setup = io::trainingSetupDigest(project, options);
    const std::vector<std::uint64_t> digests = io::trajectoryDigests(project);
    const bool sameSetup = resume && project.training && project.training->setupDigest == setup;
    for (std::size_t i = 0; i < n; ++i) {
        const Trajectory& t = project.trajectories[i];
        bool current = false;
        if (sameSetup)
            for (const TrajectoryTraining& r : project.training->trajectories)
                current |= r.trajectory == t.name && r.digest == digests[i];
        if (t.role == TrajectoryRole::Training && !current)
            frames_[i] = t.frameCount();
    }
    clock_.start();
    poll_.start();
    watcher_.setFuture(QtConcurrent::run([this, project, options, resume, setup, digests] {
        TrainingJobResult result;
        QElapsedTimer clock;
        clock.start();
        try {
            result.setupDigest = setup;
            result.trajectoryDigests = digests;
            const TrainingSet* previous = project.training ? &*project.training : nullptr;
            result.run = trainProject(
                project, options, result.setupDigest, result.trajectoryDigests, previous, resume,
                [this](const TrainingProgress& p) {
                    if (p.trajectory >= 0) {
                        at_[std::size_t(p.trajectory)].store(p.poseFrame, std::memory_order_relaxed);
                        done_[std::size_t(p.trajectory)].store(p.frame, std::memory_order_relaxed);
                    }
                },
                &cancel_);
        } catch (const Error& e) {
            result.error = e.what();
        }
        result.cancelled = cancel_.load();
        result.seconds = double(clock.elapsed()) / 1000.0;
        return result;
    }));
    return true;
}

void TrainingJob::cancel() { cancel_ = true; }

void TrainingJob::wait() { watcher_.waitForFinished(); }

void TrainingJob::poll() {
    bool moved = false;
    for (std::size_t i = 0; i < shown_.size(); ++i) {
        const int d = done_[i].load(std::memory_order_relaxed);
        moved |= d != shown_[i];
        shown_[i] = d;
        shownAt_[i] = at_[i].load(std::memory_order_relaxed);
    }
    if (moved)
        emit progressed();
}

double TrainingJob::secondsLeft() const {
    const double done = std::accumulate(shown_.begin(), shown_.end(), 0.0);
    const double all = std::accumulate(frames_.begin(), frames_.end(), 0.0);
    if (done <= 0.0 || all <= 0.0)
        return -1.0;
    return double(clock_.elapsed()) / 1000.0 * (all - done) / done;
}

} // namespace sf::gui
