#include "PathTools.h"

#include "InteractiveProbe.h"
#include "ProjectDocument.h"
#include "TrainingEdit.h"

#include "common/Error.h"
#include "io/ToolTrackCsv.h"
#include "mesh/SurfaceRegion.h"
#include "panels/KeyframeDialog.h"
#include "panels/ScriptEditor.h"
#include "panels/WorkflowPanel.h"
#include "train/PressPoint.h"
#include "viewport/Viewport.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <memory>

namespace sf::gui {
namespace {

using Stage = widgets::WorkflowPanel::Stage;
using State = widgets::WorkflowPanel::State;

// Enough points for a smooth line; a long recording is thinned to this many.
constexpr std::size_t kMaxPathPoints = 4000;

std::vector<Eigen::Vector3d> pathPoints(const Trajectory& t) {
    std::vector<Eigen::Vector3d> points;
    const std::size_t n = t.poses.size();
    const std::size_t stride = std::max<std::size_t>(1, (n + kMaxPathPoints - 1) / kMaxPathPoints);
    points.reserve(n / stride + 2);
    for (std::size_t i = 0; i < n; i += stride)
        points.push_back(t.poses[i].position);
    if (n > 0 && (n - 1) % stride != 0)
        points.push_back(t.poses.back().position);
    return points;
}

constexpr const char* kTrackFolderKey = "paths/trackFolder";

// What a preview may build as the fields change (about 60 MB of poses).
constexpr double kMaxPreviewPoses = 1e6;

} // namespace

PathTools::PathTools(ProjectDocument* document, widgets::Viewport* viewport, widgets::WorkflowPanel* workflow,
                     widgets::TrajectoryPanel* panel, InteractiveProbe* probe, std::function<void()> startProbe,
                     QObject* parent)
    : QObject(parent), document_(document), viewport_(viewport), workflow_(workflow), panel_(panel), probe_(probe),
      startProbe_(std::move(startProbe)) {
    connect(panel_, &widgets::TrajectoryPanel::generateRequested, this, &PathTools::generate);
    connect(panel_, &widgets::TrajectoryPanel::previewRequested, this, &PathTools::preview);
    connect(panel_, &widgets::TrajectoryPanel::removeRequested, this, [this](int index) {
        std::vector<Trajectory> list = document_->project().trajectories;
        const QString name = QString::fromStdString(list[std::size_t(index)].name);
        list.erase(list.begin() + index);
        document_->undoStack()->push(new SetTrajectoriesCommand(document_, list, tr("Remove trajectory %1").arg(name)));
    });
    connect(panel_, &widgets::TrajectoryPanel::roleToggled, this, [this](int index) {
        std::vector<Trajectory> list = document_->project().trajectories;
        Trajectory& t = list[std::size_t(index)];
        t.role = t.role == TrajectoryRole::Test ? TrajectoryRole::Training : TrajectoryRole::Test;
        const QString text = t.role == TrajectoryRole::Test ? tr("Hold out %1 for testing") : tr("Train on %1");
        document_->undoStack()->push(
            new SetTrajectoriesCommand(document_, list, text.arg(QString::fromStdString(t.name))));
    });
    connect(panel_, &widgets::TrajectoryPanel::trajectorySelected, this, &PathTools::showSelectedPath);
    connect(panel_, &widgets::TrajectoryPanel::frameShown, this, &PathTools::showFrame);
    connect(panel_, &widgets::TrajectoryPanel::keyframesRequested, this, &PathTools::editKeyframes);
    connect(panel_, &widgets::TrajectoryPanel::scriptRequested, this, &PathTools::openScriptEditor);
    connect(panel_, &widgets::TrajectoryPanel::importRequested, this, [this] {
        QSettings settings;
        const QString path = QFileDialog::getOpenFileName(
            panel_->window(), tr("Import Tool Track"), settings.value(kTrackFolderKey).toString(),
            tr("Tool tracks (*.csv);;All files (*)"));
        if (path.isEmpty())
            return;
        settings.setValue(kTrackFolderKey, QFileInfo(path).path());
        importTrack(path);
    });
    connect(panel_, &widgets::TrajectoryPanel::recordToggled, this, &PathTools::setRecording);
    connect(probe_, &InteractiveProbe::recordingEnded, this, [this] { finishRecording(true); });
    connect(&scriptWatcher_, &QFutureWatcher<ScriptOutcome>::finished, this, &PathTools::scriptDone);
    for (auto signal : {&ProjectDocument::projectReplaced, &ProjectDocument::trajectoriesChanged,
                        &ProjectDocument::coarseChanged, &ProjectDocument::skinChanged})
        connect(document_, signal, this, &PathTools::refresh);
    refresh();
}

// Only the script is ours to stop here: the probe and the panel may be gone already.
PathTools::~PathTools() {
    scriptCancel_->store(true);
    scriptWatcher_.disconnect(this);
    scriptWatcher_.waitForFinished();
}

widgets::KeyframeDialog* PathTools::keyframeDialog() const { return keyframes_; }

widgets::ScriptEditor* PathTools::scriptEditor() const { return script_; }

void PathTools::shutDown() {
    if (probe_ && probe_->recording()) {
        probe_->setRecording(false);
        panel_->setRecording(false);
    }
    // A result arriving after the save question must not change the project.
    scriptCancel_->store(true);
    scriptWatcher_.disconnect(this);
    scriptWatcher_.waitForFinished();
}

void PathTools::redrawSelectedPath() { showSelectedPath(panel_->currentTrajectory()); }

void PathTools::refresh() {
    const bool has = document_->hasProject();
    const Project& p = document_->project();
    panel_->showTrajectories(has ? p.trajectories : std::vector<Trajectory>{});
    panel_->setEnabled(has);
    showSelectedPath(panel_->currentTrajectory());
    if (has && panel_->previewWanted() && viewport_->pathPreviewCount() > 0)
        preview(panel_->request(), true); // the skin or the frame time may have changed
    else if (!has)
        preview({}, false);
    refreshWorkflow();
}

void PathTools::refreshWorkflow() {
    const bool has = document_->hasProject();
    const Project& p = document_->project();
    int training = 0;
    for (const Trajectory& t : p.trajectories)
        training += t.role == TrajectoryRole::Training;
    workflow_->setState(Stage::Paths, has && !p.trajectories.empty() ? State::Done : State::NotStarted,
                        has ? tr("%1 trajectories, %2 for training").arg(p.trajectories.size()).arg(training)
                            : QString());
}

double PathTools::frameSeconds() const {
    const Project& p = document_->project();
    return p.coarse ? p.coarse->settings.timeStep : kTimeStep.defaultValue;
}

std::vector<Trajectory> PathTools::generated(const widgets::GenerateRequest& request) const {
    const Project& p = document_->project();
    GeneratorSettings s;
    s.frameSeconds = frameSeconds();
    s.toolRadius = p.probe.radiusFor(p.skin);
    s.depthFraction = request.depthFraction;
    s.frames = request.frames;
    s.seed = request.seed;
    s.role = request.test ? TrajectoryRole::Test : TrajectoryRole::Training;
    std::vector<Trajectory> added;
    if (request.kind == "grid") {
        std::string why;
        const std::optional<SurfaceRegion> region = parseSurfaceRegion(request.region.toStdString(), why);
        if (!region)
            throw InvalidParameter("region", "'" + request.region.toStdString() + "': " + why);
        s.move = request.gridMove;
        added = gridTrajectories(p.skin, p.up, *region, request.count, s);
    } else {
        validateGeneratorSettings(s);
        Trajectory t = generatedTrajectory(p.skin, p.up,
                                           request.kind == "slide" ? GeneratedMove::Slide : GeneratedMove::Press,
                                           s.depthFraction, s.toolRadius, s.frames);
        t.frameSeconds = s.frameSeconds;
        t.role = s.role;
        t.name = "top-" + t.name;
        added.push_back(std::move(t));
    }
    return added;
}

void PathTools::add(std::vector<Trajectory> added, const QString& text) {
    std::vector<Trajectory> list = document_->project().trajectories;
    for (Trajectory& t : added) {
        t.name = uniqueTrajectoryName(list, t.name);
        list.push_back(std::move(t));
    }
    document_->undoStack()->push(new SetTrajectoriesCommand(document_, list, text));
    emit logged(text);
}

void PathTools::generate(const widgets::GenerateRequest& request) {
    if (!document_->hasProject())
        return;
    try {
        std::vector<Trajectory> added = generated(request);
        const int n = int(added.size());
        add(std::move(added), tr("Generate %n trajectories", "", n));
        // They are in the list now: the preview would only draw them twice.
        viewport_->setPathPreview({});
        panel_->showPreviewNote(tr("Generated. Change a field to preview again."));
    } catch (const Error& e) {
        emit failed(tr("Cannot generate trajectories"), QString::fromStdString(e.what()));
    }
}

void PathTools::preview(const widgets::GenerateRequest& request, bool shown) {
    if (!shown || !document_->hasProject()) {
        viewport_->setPathPreview({});
        panel_->showPreviewNote({});
        return;
    }
    // The preview builds the trajectories on the GUI thread: a request for millions of
    // poses waits for Generate.
    const double poses = double(request.kind == "grid" ? request.count : 1) * double(request.frames);
    if (poses > kMaxPreviewPoses) {
        viewport_->setPathPreview({});
        panel_->showPreviewNote(tr("No preview: %1 poses are too many to preview; Generate still makes them.")
                                    .arg(poses, 0, 'g', 3));
        return;
    }
    try {
        std::vector<std::vector<Eigen::Vector3d>> paths;
        for (const Trajectory& t : generated(request))
            paths.push_back(pathPoints(t));
        viewport_->setPathPreview(paths);
        panel_->showPreviewNote(tr("Preview: %n trajectories, in pink", "", int(paths.size())));
    } catch (const Error& e) {
        viewport_->setPathPreview({});
        panel_->showPreviewNote(tr("No preview: %1").arg(QString::fromStdString(e.what())));
    }
}

void PathTools::showSelectedPath(int index) {
    const Project& p = document_->project();
    if (!document_->hasProject() || index < 0 || std::size_t(index) >= p.trajectories.size()) {
        viewport_->setTrajectoryPath({});
        return;
    }
    viewport_->setTrajectoryPath(pathPoints(p.trajectories[std::size_t(index)]));
}

// Playback: the tool where the trajectory has it in that frame.
void PathTools::showFrame(int trajectory, int frame) {
    const Project& p = document_->project();
    if (trajectory < 0 || std::size_t(trajectory) >= p.trajectories.size())
        return;
    const Trajectory& t = p.trajectories[std::size_t(trajectory)];
    if (frame < 0 || frame >= t.frameCount())
        return;
    const double radius = t.toolRadius > 0.0 ? t.toolRadius : p.probe.radiusFor(p.skin);
    viewport_->setToolSphere(t.poses[std::size_t(frame)].position, radius, true);
}

void PathTools::editKeyframes(int index) {
    if (!document_->hasProject())
        return;
    const Project& p = document_->project();
    if (!keyframes_) {
        keyframes_ = new widgets::KeyframeDialog(panel_->window());
        connect(keyframes_, &QDialog::accepted, this, &PathTools::applyKeyframes);
    }
    const bool existing = index >= 0 && std::size_t(index) < p.trajectories.size() &&
                          p.trajectories[std::size_t(index)].source == TrajectorySource::Keyframes;
    keyframesName_.reset();
    if (existing) {
        keyframesName_ = p.trajectories[std::size_t(index)].name;
        const Trajectory& t = p.trajectories[std::size_t(index)];
        keyframes_->setTrack(t.keyframes, QString::fromStdString(t.name), t.role == TrajectoryRole::Test,
                             t.frameSeconds);
        keyframes_->setWindowTitle(tr("Keyframes of %1").arg(QString::fromStdString(t.name)));
    } else {
        // A press at the top to start from: above the skin, in by a fifth of the
        // thickness, held, and out again.
        KeyframeTrack track;
        try {
            const PressPoint top = topPressPoint(p.skin, p.up);
            const double r = p.probe.radiusFor(p.skin);
            const Eigen::Vector3d outward = -top.inwardNormal;
            const Eigen::Vector3d above = top.position + outward * (1.5 * r);
            const Eigen::Vector3d in = top.position + outward * (r - kPressDepth.defaultValue * top.thickness);
            track.keyframes = {{0.0, {above}}, {1.0, {in}}, {1.5, {in}}, {2.5, {above}}};
        } catch (const Error&) {
            track.keyframes = {{0.0, {}}, {1.0, {}}};
        }
        keyframes_->setTrack(track, QStringLiteral("keyframes"), false, frameSeconds());
        keyframes_->setWindowTitle(tr("New Keyframed Trajectory"));
    }
    keyframes_->open();
}

void PathTools::applyKeyframes() {
    if (!document_->hasProject())
        return;
    std::vector<Trajectory> list = document_->project().trajectories;
    const auto it = !keyframesName_ ? list.end() : std::find_if(list.begin(), list.end(), [&](const Trajectory& t) {
        return t.name == *keyframesName_ && t.source == TrajectorySource::Keyframes;
    });
    const bool edit = it != list.end();
    if (edit && !keyframes_->edited())
        return;
    try {
        Trajectory t = trajectoryFromTrack(keyframes_->track(), edit ? it->frameSeconds : frameSeconds(),
                                           TrajectorySource::Keyframes);
        t.role = keyframes_->test() ? TrajectoryRole::Test : TrajectoryRole::Training;
        if (!edit) {
            t.name = keyframes_->name().toStdString();
            add({std::move(t)}, tr("Add keyframed trajectory %1").arg(keyframes_->name()));
            return;
        }
        t.toolRadius = it->toolRadius;
        std::vector<Trajectory> others = list;
        others.erase(others.begin() + (it - list.begin()));
        t.name = uniqueTrajectoryName(others, keyframes_->name().toStdString());
        if (t == *it)
            return;
        *it = std::move(t);
        document_->undoStack()->push(new SetTrajectoriesCommand(
            document_, list, tr("Edit keyframes of %1").arg(QString::fromStdString(it->name))));
    } catch (const Error& e) {
        emit failed(tr("Cannot use the keyframes"), QString::fromStdString(e.what()));
    }
}

void PathTools::openScriptEditor() {
    if (!script_) {
        script_ = new widgets::ScriptEditor(panel_->window());
        connect(script_, &widgets::ScriptEditor::runRequested, this, &PathTools::runScript);
    }
    script_->show();
    script_->raise();
    script_->activateWindow();
}

// On a worker thread: the script may run up to its time limit, and the window
// must not freeze meanwhile. The engine is made and used there only.
void PathTools::runScript(const QString& source, const QString& fileName, double timeLimitSeconds) {
    if (scriptWatcher_.isRunning())
        return;
    if (!document_->hasProject()) {
        script_->showError(0, 0, tr("There is no project to add trajectories to: open or create one first."));
        return;
    }
    const Project& p = document_->project();
    scriptInputs_ = {document_->projectSerial(), p.up, p.probe.radiusFor(p.skin), frameSeconds(),
                     std::make_shared<const IndexedMesh>(p.skin)};
    ScriptSetting setting;
    setting.up = scriptInputs_.up;
    setting.toolRadius = scriptInputs_.toolRadius;
    setting.frameSeconds = scriptInputs_.frameSeconds;
    setting.timeLimitSeconds = timeLimitSeconds;
    scriptCancel_->store(false);
    const std::string name = QFileInfo(fileName).fileName().toStdString();
    script_->setRunning(true);
    scriptWatcher_.setFuture(QtConcurrent::run(
        [skin = scriptInputs_.skin, cancel = scriptCancel_, setting, text = source.toStdString(), name]() mutable {
            ScriptOutcome outcome;
            setting.skin = skin.get();
            setting.cancel = cancel.get();
            try {
                outcome.run = runTrajectoryScript(text, name, setting);
                for (Trajectory& t : outcome.run.trajectories)
                    t.sourceDetail = name;
            } catch (const ScriptError& e) {
                outcome.error = e.what();
                outcome.line = e.line();
                outcome.column = e.column();
            } catch (const Error& e) {
                outcome.error = e.what();
            }
            return outcome;
        }));
}

void PathTools::scriptDone() {
    ScriptOutcome outcome = scriptWatcher_.result();
    if (script_)
        script_->setRunning(false);
    // The trajectories depend on the skin, the up axis, the tool and the frame time:
    // other edits meanwhile do not matter, a change of those (or another project) does.
    const Project& p = document_->project();
    const ScriptInputs& in = scriptInputs_;
    const bool current = document_->hasProject() && document_->projectSerial() == in.project && p.up == in.up &&
                         p.probe.radiusFor(p.skin) == in.toolRadius && frameSeconds() == in.frameSeconds &&
                         p.skin == *in.skin;
    if (!outcome.error && !current)
        outcome.error = tr("The skin, the up axis, the tool or the time step changed while the script ran; "
                           "nothing was added. Run it again.")
                            .toStdString();
    if (outcome.error) {
        if (script_)
            script_->showError(outcome.line, outcome.column, QString::fromStdString(*outcome.error));
        emit logged(tr("Script: %1").arg(QString::fromStdString(*outcome.error)));
        emit scriptFinished(false);
        return;
    }
    QStringList log;
    for (const std::string& line : outcome.run.log)
        log << QString::fromStdString(line);
    const int n = int(outcome.run.trajectories.size());
    add(std::move(outcome.run.trajectories), tr("Add %n scripted trajectories", "", n));
    if (script_)
        script_->showResult(log, tr("Added %n trajectories (Edit > Undo takes them out).", "", n));
    emit scriptFinished(true);
}

bool PathTools::importTrack(const QString& path) {
    if (!document_->hasProject())
        return false;
    try {
        KeyframeTrack track = readToolTrackCsv(path.toStdString(), Interpolation::Linear);
        Trajectory t = trajectoryFromTrack(std::move(track), frameSeconds(), TrajectorySource::Imported);
        t.name = QFileInfo(path).completeBaseName().toStdString();
        t.sourceDetail = QFileInfo(path).fileName().toStdString() + ", " + t.sourceDetail;
        add({std::move(t)}, tr("Import tool track %1").arg(QFileInfo(path).fileName()));
        return true;
    } catch (const Error& e) {
        emit failed(tr("Cannot import the tool track"), QString::fromStdString(e.what()));
        return false;
    }
}

void PathTools::setRecording(bool on) {
    if (!on) {
        finishRecording(false);
        return;
    }
    if (!probe_)
        return;
    if (!probe_->running() && startProbe_)
        startProbe_();
    if (!probe_->running()) {
        panel_->setRecording(false);
        emit failed(tr("Cannot record the probe"),
                    tr("The interactive probe needs the coarse grid: build it first (stage 2)."));
        return;
    }
    probe_->setRecording(true);
    recordingProject_ = document_->projectSerial();
    panel_->setRecording(true);
    emit logged(tr("Recording the probe: press on the skin and drag; Stop Recording keeps it as a trajectory"));
}

// The recording is taken at once (the probe may be stopping). The user's Stop
// adds it at once too; when the probe stops by itself it is added a moment
// later, since that can happen inside an undo (of a grid edit), and an edit
// pushed from within an undo would corrupt the stack.
void PathTools::finishRecording(bool deferred) {
    if (!probe_ || !probe_->recording())
        return;
    probe_->setRecording(false);
    ProbeWorker::Recording recording = probe_->takeRecording();
    panel_->setRecording(false);
    const double step = probe_->stepSeconds();
    const double radius = probe_->toolRadius();
    auto keep = [this, recording = std::move(recording), step, radius] {
        if (recordingProject_ != document_->projectSerial() || !document_->hasProject()) {
            emit logged(tr("The recording was dropped: its project was closed"));
            return;
        }
        std::vector<Trajectory> added;
        int frames = 0;
        for (const std::vector<ToolPose>& stroke : recording.strokes) {
            if (stroke.size() < 2)
                continue;
            Trajectory t;
            t.name = "recorded";
            t.frameSeconds = step;
            t.toolRadius = radius;
            t.poses = stroke;
            t.source = TrajectorySource::Recorded;
            t.sourceDetail = tr("%1 s of the interactive probe").arg(t.seconds(), 0, 'f', 1).toStdString();
            frames += t.frameCount();
            added.push_back(std::move(t));
        }
        if (recording.truncated)
            emit logged(tr("The recording stopped growing at %1 steps").arg(ProbeWorker::kMaxRecordedPoses));
        if (added.empty()) {
            emit logged(tr("Nothing was recorded: press on the skin while recording"));
            return;
        }
        const int n = int(added.size());
        add(std::move(added), tr("Record %n trajectories (%1 frames)", "", n).arg(frames));
        emit recorded(n);
    };
    if (deferred)
        QTimer::singleShot(0, this, std::move(keep));
    else
        keep();
}

} // namespace sf::gui
