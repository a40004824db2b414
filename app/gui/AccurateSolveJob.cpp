#include "AccurateSolveJob.h"

#include "common/Error.h"
#include "mesh/Embedding.h"

#include <QtConcurrent>

namespace sf::gui {

AccurateSolveJob::AccurateSolveJob(QObject* parent) : QObject(parent) {
    connect(&watcher_, &QFutureWatcher<AccurateSolveResult>::finished, this,
            [this] { emit finished(watcher_.result()); });
}

AccurateSolveJob::~AccurateSolveJob() {
    cancel();
    wait();
}

bool AccurateSolveJob::start(const Project& project, CoarseState state) {
    if (running() || !project.accurate)
        return false;
    cancel_ = false;
    watcher_.setFuture(QtConcurrent::run([this, setup = *project.accurate, skin = project.skin,
                                          s = std::move(state)]() mutable {
        return run(std::move(setup), std::move(skin), std::move(s));
    }));
    return true;
}

void AccurateSolveJob::cancel() {
    cancel_ = true;
}

void AccurateSolveJob::wait() {
    watcher_.waitForFinished();
}

AccurateSolveResult AccurateSolveJob::run(AccurateSetup setup, IndexedMesh skin, CoarseState state) {
    AccurateSolveResult result;
    try {
        if (!model_ || modelSetup_ != setup) {
            model_ = std::make_unique<AccurateModel>(setup.grid, setup.settings,
                                                     embedPoints(skin.positions, setup.grid));
            modelSetup_ = std::move(setup);
        }
        TandemTargets targets;
        targets.vertices = state.contactSet;
        for (int v : state.contactSet)
            targets.positions.push_back(state.skin[std::size_t(v)]);
        SolveControl control;
        control.cancel = &cancel_;
        control.progress = [this](const SolveProgress& p) {
            QMetaObject::invokeMethod(
                this, [this, p] { emit progressed(p.iteration, p.relativeResidual); },
                Qt::QueuedConnection);
        };
        result.stats = model_->solve(targets, control);
        model_->skinPositions(result.accurateSkin);
        result.coarseSkin = std::move(state.skin);
    } catch (const Error& e) {
        result.error = e.what();
        model_.reset();
        modelSetup_.reset();
    }
    return result;
}

} // namespace sf::gui
