#include "AccurateTools.h"

#include "ActionHint.h"
#include "InteractiveProbe.h"
#include "ProjectDocument.h"

#include "panels/AccuratePanel.h"
#include "viewport/Viewport.h"

#include <QAction>
#include <QtConcurrent>

#include <algorithm>

namespace sf::gui {
namespace {

// Of the skin's bounding-box diagonal: a smaller |sa - sc| is round-off.
constexpr double kNoDetailFloor = 1e-9;

} // namespace

AccurateTools::AccurateTools(ProjectDocument* document, widgets::Viewport* viewport,
                             widgets::AccuratePanel* panel, InteractiveProbe* probe,
                             QObject* parent)
    : QObject(parent), document_(document), viewport_(viewport), panel_(panel), probe_(probe),
      solve_(new QAction(tr("Solve &Accurate"), this)), job_(new AccurateSolveJob(this)) {
    solve_->setObjectName("solveAccurateAction");
    solve_->setShortcut(Qt::Key_A);
    solve_->setToolTip(tr("Solve the accurate model for the probe's current state (or at rest) "
                          "and show its skin and the detail |sa − sc|"));
    panel_->setSolveAction(solve_);
    connect(solve_, &QAction::triggered, this, &AccurateTools::solve);
    connect(panel_, &widgets::AccuratePanel::buildRequested, this, &AccurateTools::build);
    connect(panel_, &widgets::AccuratePanel::cancelSolveRequested, job_, &AccurateSolveJob::cancel);
    connect(job_, &AccurateSolveJob::progressed, panel_, &widgets::AccuratePanel::showSolveProgress);
    connect(job_, &AccurateSolveJob::finished, this, &AccurateTools::showResult);
    // An edit while a solve runs cancels it: its result would be for another project.
    connect(document_, &ProjectDocument::generationChanged, this, [this] {
        if (job_->running() && document_->generation() != solveGeneration_) {
            job_->cancel();
            emit logged(tr("The project changed: the accurate solve was cancelled"));
        }
    });
    connect(&buildWatcher_, &QFutureWatcher<AccurateBuildResult>::finished, this, [this] {
        panel_->setBusy(false);
        const AccurateBuildResult result = buildWatcher_.result();
        if (document_->generation() != buildGeneration_) {
            refresh();
            emit logged(tr("The accurate grid built was dropped: the project changed meanwhile"));
            emit built(false);
            return;
        }
        if (!result.setup) {
            refresh();
            emit failed(tr("Cannot build the accurate grid"), QString::fromStdString(result.error));
            emit built(false);
            return;
        }
        document_->undoStack()->push(new SetAccurateCommand(document_, result.setup));
        emit logged(tr("Built the accurate grid: %1 elements, %2 nodes, %3 cells along the "
                       "longest axis (a whole number per coarse cell)")
                        .arg(result.setup->grid.elementCount())
                        .arg(result.setup->grid.nodeCount())
                        .arg(result.setup->gridOptions.cellsAlongLongestAxis));
        if (!result.warning.empty())
            emit logged(tr("Warning: %1").arg(QString::fromStdString(result.warning)));
        emit built(true);
    });
    refresh();
}

AccurateTools::~AccurateTools() {
    shutDown();
}

void AccurateTools::shutDown() {
    job_->cancel();
    job_->wait();
    buildWatcher_.waitForFinished();
}

void AccurateTools::refresh() {
    const Project& p = document_->project();
    const bool hasCoarse = document_->hasProject() && p.coarse;
    panel_->setEnabled(hasCoarse);
    panel_->showSetup(hasCoarse && p.accurate ? &*p.accurate : nullptr,
                      hasCoarse ? p.coarse->settings.material : ElasticMaterial{});
    updateSolveAction();
    viewport_->clearDetail();
    if (!job_->running())
        panel_->showSolveIdle({}); // a solve's line belongs to the stage it solved
}

void AccurateTools::build() {
    if (!document_->hasProject() || !document_->project().coarse || buildWatcher_.isRunning())
        return;
    AccurateBuildRequest request{document_->project().skin, document_->project().up,
                                 *document_->project().coarse,
                                 panel_->request(document_->project().accurate
                                                     ? accurateRequestOf(*document_->project().accurate)
                                                     : AccurateRequest{})};
    panel_->setBusy(true);
    buildGeneration_ = document_->generation();
    emit logged(tr("Building the accurate grid (%1 cells along the longest axis) …")
                    .arg(request.request.gridOptions.cellsAlongLongestAxis));
    buildWatcher_.setFuture(QtConcurrent::run(buildAccurate, std::move(request)));
}

void AccurateTools::solve() {
    const Project& p = document_->project();
    if (!document_->hasProject() || !p.accurate)
        return;
    CoarseState state;
    const InteractiveFrame& frame = probe_->shownFrame();
    if (probe_->running() && frame.number > 0) {
        state.skin = frame.skin;
        state.contactSet = frame.contactSet;
    } else {
        state.skin = p.skin.positions; // the object at rest
    }
    if (!job_->start(p, std::move(state)))
        return;
    solveGeneration_ = document_->generation();
    updateSolveAction();
    panel_->showSolveProgress(0, 1.0);
    emit logged(tr("Solving the accurate model (%1 elements, %2 skin vertices in contact) …")
                    .arg(p.accurate->grid.elementCount())
                    .arg(probe_->running() ? frame.contactSet.size() : 0));
}

// Enabled when there is something to solve and no solve running; else it says why.
void AccurateTools::updateSolveAction() {
    const Project& p = document_->project();
    const bool hasCoarse = document_->hasProject() && p.coarse;
    const QString reason =
        job_->running() ? tr("A solve is running")
        : !hasCoarse    ? tr("Needs a coarse grid: Build Coarse Grid in the Coarse Model dock")
                        : tr("Needs an accurate grid: Build Accurate Grid in the Accurate Model dock");
    enableWithReason(solve_, hasCoarse && p.accurate && !job_->running(), reason);
}

void AccurateTools::showResult(const AccurateSolveResult& result) {
    updateSolveAction();
    if (document_->generation() != solveGeneration_) {
        panel_->showSolveIdle({});
        emit logged(tr("The accurate solve's result was dropped: the project changed while it ran"));
        return;
    }
    if (!result.ok()) {
        panel_->showSolveIdle({});
        emit failed(tr("Cannot solve the accurate model"), QString::fromStdString(result.error));
        return;
    }
    const AccurateSolveStats& s = result.stats;
    std::vector<double> detail(result.accurateSkin.size());
    double largest = 0.0;
    for (std::size_t i = 0; i < detail.size() && i < result.coarseSkin.size(); ++i) {
        detail[i] = (result.accurateSkin[i] - result.coarseSkin[i]).norm();
        largest = std::max(largest, detail[i]);
    }
    // Below a billionth of the skin's size the difference is round-off: no
    // detail, not a vivid pattern of noise. A cancelled solve shows nothing; one
    // that did not converge shows its partial state, marked as such.
    const double floor = kNoDetailFloor * document_->project().skin.bounds().diagonal();
    const bool noDetail = !(largest > floor);
    viewport_->clearDetail();
    if (!s.cancelled && !noDetail) {
        viewport_->setGhostSkin(result.accurateSkin);
        viewport_->setSkinHeatMap(detail, largest,
                                  s.converged ? tr("|sa − sc| (m)")
                                              : tr("|sa − sc| (m), not converged: residual %1")
                                                    .arg(s.relativeResidual, 0, 'g', 2));
    }
    const QString outcome = s.cancelled   ? tr("cancelled")
                            : s.converged ? tr("converged")
                                          : tr("not converged (kept %1% of the load)")
                                                .arg(100.0 * s.loadFraction, 0, 'f', 0);
    const QString iterations = s.newtonIterations == 1
                                   ? tr("1 Newton iteration")
                                   : tr("%1 Newton iterations").arg(s.newtonIterations);
    const QString detailText = s.cancelled ? tr("nothing shown")
                               : noDetail  ? tr("no detail")
                                           : tr("max detail %1 m").arg(largest, 0, 'g', 3);
    const QString summary = tr("accurate %1: %2, %3 ms, residual %4, %5")
                                .arg(outcome, iterations)
                                .arg(s.milliseconds, 0, 'f', 0)
                                .arg(s.relativeResidual, 0, 'g', 2)
                                .arg(detailText);
    panel_->showSolveIdle(summary);
    emit logged(summary);
    emit solved(summary);
}

} // namespace sf::gui
