#include "TrainingTools.h"

#include "ProjectDocument.h"
#include "TrainingEdit.h"

#include "common/Error.h"
#include "io/ProjectSections.h"
#include "io/TrainingDigest.h"
#include "mesh/SurfaceRegion.h"
#include "panels/TrainingPanel.h"
#include "panels/WorkflowPanel.h"
#include "train/ExampleSelection.h"
#include "train/PressPoint.h"
#include "train/Stamp.h"
#include "train/StampBaker.h"
#include "viewport/Viewport.h"

#include <QElapsedTimer>
#include <QLocale>

#include <algorithm>
#include <limits>

namespace sf::gui {
namespace {

using Stage = widgets::WorkflowPanel::Stage;
using State = widgets::WorkflowPanel::State;

QString megabytes(qint64 bytes) {
    return QObject::tr("%1 MB").arg(double(bytes) / 1e6, 0, 'f', 2);
}

} // namespace

TrainingTools::TrainingTools(ProjectDocument* document, widgets::Viewport* viewport, widgets::WorkflowPanel* workflow,
                             widgets::TrainingPanel* training, widgets::StampBrowser* stamps, QObject* parent)
    : QObject(parent), document_(document), viewport_(viewport), workflow_(workflow), training_(training),
      stamps_(stamps), job_(new TrainingJob(this)) {
    connect(training_, &widgets::TrainingPanel::startRequested, this, &TrainingTools::startTraining);
    connect(training_, &widgets::TrainingPanel::cancelRequested, this, &TrainingTools::cancelTraining);
    connect(training_, &widgets::TrainingPanel::discardRequested, this, [this] {
        if (document_->project().training && !job_->running())
            document_->undoStack()->push(new SetTrainingCommand(document_, std::nullopt, tr("Discard trained data")));
    });
    connect(job_, &TrainingJob::progressed, this,
            [this] {
                std::vector<int> done;
                for (int t : rowTrajectory_)
                    done.push_back(job_->framesDone()[std::size_t(t)]);
                training_->showProgress(done, job_->secondsLeft());
                followTraining();
            });
    connect(job_, &TrainingJob::finished, this, &TrainingTools::apply);
    connect(stamps_, &widgets::StampBrowser::stampSelected, this, &TrainingTools::showStamp);
    connect(stamps_, &widgets::StampBrowser::coverageToggled, this, &TrainingTools::showCoverage);
    connect(stamps_, &widgets::StampBrowser::editRequested, this,
            [this](const widgets::StampRef& s, const StampEdit& edit, const QString& what) {
                document_->undoStack()->push(new EditStampCommand(document_, s.trajectory, s.example, edit,
                                                                  tr("Change %1").arg(what)));
            });
    connect(stamps_, &widgets::StampBrowser::rebakeRequested, this, &TrainingTools::rebake);
    connect(stamps_, &widgets::StampBrowser::deleteRequested, this, [this](const widgets::StampRef& s) {
        document_->undoStack()->push(new DeleteExampleCommand(document_, s.trajectory, s.example));
    });
    // Another project: a run for the old one stops, and its result goes with it.
    connect(document_, &ProjectDocument::projectReplaced, this, [this] {
        if (job_->running()) {
            dropResult_ = true;
            job_->cancel();
        }
    });
    for (auto signal : {&ProjectDocument::projectReplaced, &ProjectDocument::trajectoriesChanged,
                        &ProjectDocument::trainingChanged, &ProjectDocument::coarseChanged,
                        &ProjectDocument::accurateChanged, &ProjectDocument::skinChanged})
        connect(document_, signal, this, &TrainingTools::refresh);
    refresh();
}

TrainingTools::~TrainingTools() { shutDown(); }

void TrainingTools::shutDown() {
    shuttingDown_ = true;
    job_->cancel();
    job_->wait();
}

void TrainingTools::refresh() {
    const bool has = document_->hasProject();
    const Project& p = document_->project();
    stamps_->showStamps(has && p.training ? &*p.training : nullptr, p.up);
    if (!job_->running())
        showTrainingRows();
    QString summary;
    if (has && p.training) {
        const TrainingOptions defaults;
        const std::vector<ExampleRef> kept = selectExamples(*p.training, similarityRuleFor(p, defaults));
        summary = tr("%1 examples from %2 trajectories, %3 stamps, %4 in the project.")
                      .arg(kept.size())
                      .arg(p.training->trajectories.size())
                      .arg(stampedExamples(*p.training, kept))
                      .arg(megabytes(io::trainedDataBytes(p)));
        if (io::trainingIsStale(p))
            summary += " " + tr("Stale: the skin, grids, materials or trajectories changed since; "
                                "train again to bring it up to date.");
    } else if (has) {
        summary = tr("Not trained yet.");
    }
    training_->showSummary(summary);
    training_->setDiscardable(has && p.training.has_value());
    training_->setEnabled(has);
    refreshWorkflow();
}

void TrainingTools::refreshWorkflow() {
    const bool has = document_->hasProject();
    const Project& p = document_->project();
    const bool trained = has && p.training && !p.training->trajectories.empty();
    const bool stale = trained && io::trainingIsStale(p);
    workflow_->setState(Stage::Train, !trained ? State::NotStarted : stale ? State::Stale : State::Done,
                        stale ? tr("the set-up or trajectories changed: train again") : QString());
    int stamps = 0;
    if (trained)
        for (const TrajectoryTraining& t : p.training->trajectories)
            stamps += int(t.stamps.size());
    workflow_->setState(Stage::Stamps, stamps == 0 ? State::NotStarted : stale ? State::Stale : State::Done,
                        stamps > 0 ? tr("%1 stamps").arg(stamps) : QString());
}

void TrainingTools::showTrainingRows() {
    const Project& p = document_->project();
    std::vector<QString> names;
    std::vector<int> frames;
    rowTrajectory_.clear();
    for (std::size_t i = 0; i < p.trajectories.size(); ++i)
        if (p.trajectories[i].role == TrajectoryRole::Training) {
            rowTrajectory_.push_back(int(i));
            names.push_back(QString::fromStdString(p.trajectories[i].name));
            frames.push_back(job_->running() && i < job_->frames().size() ? job_->frames()[i]
                                                                           : p.trajectories[i].frameCount());
        }
    training_->showTrajectories(names, frames);
}

void TrainingTools::startTraining() {
    if (!document_->hasProject() || job_->running())
        return;
    const Project& p = document_->project();
    if (!p.coarse || !p.accurate) {
        emit failed(tr("Cannot train"), tr("The project has no accurate grid yet: build the coarse and the "
                                           "accurate grids first (stages 2 and 3)."));
        return;
    }
    if (rowTrajectory_.empty()) {
        emit failed(tr("Cannot train"), tr("The project has no training trajectory: generate some in the "
                                           "Trajectories dock (stage 4)."));
        return;
    }
    trainGeneration_ = document_->generation();
    try {
        job_->start(p, options(), training_->resume());
    } catch (const Error& e) {
        emit failed(tr("Cannot train"), QString::fromStdString(e.what()));
        return;
    }
    showTrainingRows();
    followed_ = -1;
    training_->setRunning(true);
    stamps_->setBakingEnabled(false);
    emit logged(tr("Training started on %n trajectories", "", int(rowTrajectory_.size())));
}

// The panel's settings, and the stamps baked as the project's are (the Stamps
// dock re-bakes them), so that a resumed run does not bake them anew.
TrainingOptions TrainingTools::options() const {
    TrainingOptions o = training_->options();
    const Project& p = document_->project();
    if (p.training)
        o.stamps = p.training->stampSettings;
    return o;
}

void TrainingTools::rebake(const StampSettings& settings) {
    const Project& p = document_->project();
    if (!p.training || job_->running())
        return;
    if (settings == p.training->stampSettings) {
        emit logged(tr("The stamps are already baked with these settings"));
        return;
    }
    QElapsedTimer clock;
    clock.start();
    try {
        checkStampSettings(settings);
        TrainingSet set = *p.training;
        set.stampSettings = settings;
        for (TrajectoryTraining& t : set.trajectories)
            rebakeStamps(p, settings, t);
        int stamps = 0;
        for (const TrajectoryTraining& t : set.trajectories)
            stamps += int(t.stamps.size());
        document_->undoStack()->push(new SetTrainingCommand(document_, std::move(set), tr("Re-bake stamps")));
        emit logged(tr("Re-baked %n stamps in %1 s", "", stamps).arg(double(clock.nsecsElapsed()) * 1e-9, 0, 'f', 2));
    } catch (const Error& e) {
        emit failed(tr("Cannot re-bake the stamps"), QString::fromStdString(e.what()));
    }
}

void TrainingTools::cancelTraining() {
    if (!job_->running())
        return;
    job_->cancel();
    emit logged(tr("Cancelling training: the trajectories already finished are kept"));
}

void TrainingTools::apply(const TrainingJobResult& result) {
    training_->setRunning(false);
    stamps_->setBakingEnabled(true);
    if (followed_ >= 0) {
        followed_ = -1;
        viewport_->setTrajectoryPath({});
        viewport_->setToolSphere(Eigen::Vector3d::Zero(), 0.0, false);
    }
    training_->showFollowed({}, 0, 0);
    if (shuttingDown_)
        return;
    if (dropResult_) {
        dropResult_ = false;
        refresh();
        emit logged(tr("Training stopped: its project was closed"));
        emit trained(false);
        return;
    }
    if (!result.ok()) {
        refresh();
        emit failed(tr("Training failed"), QString::fromStdString(result.error));
        emit trained(false);
        return;
    }
    TrainingSet set = result.run.set;
    if (document_->generation() != trainGeneration_) {
        const Project& p = document_->project();
        set = stillCurrent(std::move(set), p, io::trainingSetupDigest(p, options()), io::trajectoryDigests(p));
        emit logged(tr("The project changed during training: kept the %n trajectories still current", "",
                       int(set.trajectories.size())));
    }
    int examples = 0;
    for (const TrajectoryTraining& t : set.trajectories)
        examples += int(t.examples.size());
    if (document_->project().training != set)
        document_->undoStack()->push(new SetTrainingCommand(
            document_, set, tr("Train (%n examples)", "", examples)));
    emit logged(tr("Training %1 in %2 s: %3 trajectories trained, %4 kept, %5 unfinished")
                    .arg(result.cancelled ? tr("cancelled") : tr("finished"))
                    .arg(result.seconds, 0, 'f', 1)
                    .arg(result.run.trained)
                    .arg(std::count(result.run.reused.begin(), result.run.reused.end(), true))
                    .arg(result.run.unfinished));
    for (const TrajectoryTraining& t : set.trajectories)
        for (const FailedFrame& f : t.failed)
            emit logged(tr("  %1: frame %2 did not converge (residual %3)")
                            .arg(QString::fromStdString(t.trajectory))
                            .arg(f.frame)
                            .arg(f.relativeResidual, 0, 'g', 3));
    refresh();
    training_->showProgress(job_->framesDone().empty() ? std::vector<int>{} : [this] {
        std::vector<int> done;
        for (int t : rowTrajectory_)
            done.push_back(job_->frames()[std::size_t(t)] == 0 ? 0 : job_->framesDone()[std::size_t(t)]);
        return done;
    }(), 0.0);
    emit trained(true);
}

// The coverage map: each skin vertex's distance to the nearest contact point
// of a kept example, in mm (lighter: farther, where the set is thin); and a
// glyph per kept example at its contact point: its chart's frame (tangent,
// bitangent, normal), two tool radii long for the largest detail and in
// proportion for the others (a tenth at least, so that none vanishes).
void TrainingTools::showCoverage(bool shown) {
    const Project& p = document_->project();
    if (!shown || !p.training) {
        if (!stamps_->selected().valid())
            viewport_->clearDetail();
        viewport_->setFrameGlyphs({});
        return;
    }
    const std::vector<ExampleRef> kept = selectExamples(*p.training, similarityRuleFor(p, TrainingOptions{}));
    if (kept.empty()) {
        viewport_->setFrameGlyphs({});
        return;
    }
    std::vector<double> sizes;
    sizes.reserve(kept.size());
    for (const ExampleRef& r : kept) {
        const SparseDetail& detail =
            p.training->trajectories[std::size_t(r.trajectory)].examples[std::size_t(r.example)].detail;
        double m = 0.0;
        for (std::size_t k = 0; k < detail.values.size(); ++k)
            m = std::max(m, double(detail.values[k].norm()));
        sizes.push_back(m);
    }
    const double largestSize = *std::max_element(sizes.begin(), sizes.end());
    const double length = 2.0 * p.probe.radiusFor(p.skin);
    std::vector<widgets::FrameGlyph> glyphs;
    glyphs.reserve(kept.size());
    for (std::size_t k = 0; k < kept.size(); ++k) {
        const TrainingExample& e =
            p.training->trajectories[std::size_t(kept[k].trajectory)].examples[std::size_t(kept[k].example)];
        const ChartFrame f = chartFrame(e.contactPoint, e.contactNormal);
        const double l = length * std::max(0.1, largestSize > 0.0 ? sizes[k] / largestSize : 1.0);
        widgets::FrameGlyph g;
        g.origin = e.contactPoint;
        g.axes.col(0) = l * f.tangent;
        g.axes.col(1) = l * f.bitangent;
        g.axes.col(2) = l * f.normal;
        glyphs.push_back(g);
    }
    viewport_->setFrameGlyphs(glyphs);
    std::vector<double> distance(p.skin.positions.size(), 0.0);
    double largest = 0.0;
    for (std::size_t j = 0; j < distance.size(); ++j) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const ExampleRef& r : kept)
            nearest = std::min(nearest, (p.skin.positions[j] - p.training->trajectories[std::size_t(r.trajectory)]
                                                                   .examples[std::size_t(r.example)].contactPoint)
                                            .norm());
        distance[j] = 1e3 * nearest;
        largest = std::max(largest, distance[j]);
    }
    viewport_->setSkinHeatMap(distance, largest > 0.0 ? largest : 1.0, tr("Distance to a trained contact (mm)"));
}

void TrainingTools::followTraining() {
    if (!training_->followShown())
        return;
    const Project& p = document_->project();
    const std::vector<int>& done = job_->framesDone();
    const std::vector<int>& frames = job_->frames();
    const std::vector<Trajectory>& trajectories = job_->trajectories();
    for (std::size_t t = 0; t < frames.size() && t < done.size() && t < trajectories.size(); ++t) {
        if (frames[t] == 0 || done[t] >= frames[t] || done[t] == 0)
            continue;
        const Trajectory& tr = trajectories[t];
        if (int(t) != followed_) {
            followed_ = int(t);
            std::vector<Eigen::Vector3d> path;
            path.reserve(tr.poses.size());
            for (const ToolPose& pose : tr.poses)
                path.push_back(pose.position);
            viewport_->setTrajectoryPath(path);
        }
        const int frame = std::clamp(job_->framesAt()[t], 0, tr.frameCount() - 1);
        const double radius = tr.toolRadius > 0.0 ? tr.toolRadius : p.probe.radiusFor(p.skin);
        viewport_->setToolSphere(tr.poses[std::size_t(frame)].position, radius, true);
        training_->showFollowed(QString::fromStdString(tr.name), frame + 1, tr.frameCount());
        return;
    }
}

void TrainingTools::showStamp(const widgets::StampRef& stamp) {
    const Project& p = document_->project();
    if (!stamp.valid() && stamps_->coverageShown()) {
        showCoverage(true);
        return;
    }
    if (!stamp.valid() || !p.training || std::size_t(stamp.trajectory) >= p.training->trajectories.size()) {
        viewport_->clearDetail();
        viewport_->setFrameGlyphs({});
        viewport_->setToolSphere(Eigen::Vector3d::Zero(), 0.0, false);
        return;
    }
    const TrajectoryTraining& t = p.training->trajectories[std::size_t(stamp.trajectory)];
    const TrainingExample& e = t.examples[std::size_t(stamp.example)];
    if (int(p.skin.positions.size()) != p.training->skinVertices)
        return; // trained on another skin: nothing to draw it on
    std::vector<double> magnitude(p.skin.positions.size(), 0.0);
    double largest = 0.0;
    for (std::size_t k = 0; k < e.detail.vertices.size(); ++k) {
        const double m = double(e.detail.values[k].norm()) * 1e3;
        magnitude[std::size_t(e.detail.vertices[k])] = m;
        largest = std::max(largest, m);
    }
    viewport_->setSkinHeatMap(magnitude, largest > 0.0 ? largest : 1.0, tr("Example detail |d| (mm)"));
    const auto it = std::find_if(p.trajectories.begin(), p.trajectories.end(),
                                 [&](const Trajectory& tr) { return tr.name == t.trajectory; });
    const double radius = it != p.trajectories.end() && it->toolRadius > 0.0 ? it->toolRadius : p.probe.radiusFor(p.skin);
    viewport_->setToolSphere(e.contactPoint + radius * e.contactNormal.normalized(), radius, true);
    // Its chart: the frame at the contact point and the square the stamp covers.
    const ChartFrame f = chartFrame(e.contactPoint, e.contactNormal);
    const double half = t.stamps.size() > std::size_t(stamp.example) ? t.stamps[std::size_t(stamp.example)].radius
                                                                     : 2.0 * radius;
    widgets::FrameGlyph g;
    g.origin = e.contactPoint;
    g.axes.col(0) = half * f.tangent;
    g.axes.col(1) = half * f.bitangent;
    g.axes.col(2) = half * f.normal;
    g.chartHalfSide = half;
    viewport_->setFrameGlyphs({g});
}

} // namespace sf::gui
