#pragma once
// "Solve accurate" in the GUI: the accurate model's quasi-static state for one
// coarse state (the probe's current frame, or the object at rest), on a worker
// thread, with progress per Newton iteration and cancellation. The model is kept
// between solves of the same accurate setup, so each solve starts from the last
// (the warm start of the tandem run).

#include "project/Project.h"
#include "sim/accurate/AccurateModel.h"

#include <QFutureWatcher>
#include <QObject>

#include <atomic>
#include <memory>
#include <string>

namespace sf::gui {

// One coarse state: its skin sc and the skin vertices in contact with the tool.
struct CoarseState {
    std::vector<Eigen::Vector3d> skin;
    std::vector<int> contactSet;
};

struct AccurateSolveResult {
    AccurateSolveStats stats;
    std::vector<Eigen::Vector3d> accurateSkin; // sa = Aa xa
    std::vector<Eigen::Vector3d> coarseSkin;   // sc, as given
    std::string error;                         // "WHAT: WHY" when the model could not be built
    bool ok() const { return error.empty(); }
};

class AccurateSolveJob : public QObject {
    Q_OBJECT
public:
    explicit AccurateSolveJob(QObject* parent = nullptr);
    ~AccurateSolveJob() override;

    // Starts solving `project`'s accurate stage for `state`; false if one is running.
    bool start(const Project& project, CoarseState state);
    void cancel();
    bool running() const { return watcher_.isRunning(); }
    // Waits for a running solve (before the window closes).
    void wait();

signals:
    void progressed(int iterations, double relativeResidual);
    void finished(const sf::gui::AccurateSolveResult& result);

private:
    AccurateSolveResult run(AccurateSetup setup, IndexedMesh skin, CoarseState state);

    QFutureWatcher<AccurateSolveResult> watcher_;
    std::atomic<bool> cancel_{false};
    // Touched only by the solving thread, one solve at a time.
    std::unique_ptr<AccurateModel> model_;
    std::optional<AccurateSetup> modelSetup_;
};

} // namespace sf::gui
