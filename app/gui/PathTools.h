#pragma once
// Stage 4, Paths, in the window: the trajectory list's edits (remove, training
// or test), the generators with their preview in the viewport, the keyframe
// table, the script editor (run off the GUI thread, errors marked at their
// line), the import of a recorded tool track, and the recording of the
// interactive probe; playback draws the tool and the path. Every change is
// one undoable edit of the project's trajectories; a failed one changes
// nothing.

#include <QFutureWatcher>
#include <QObject>
#include <QPointer>

#include "panels/TrajectoryPanel.h"
#include "script/TrajectoryScript.h"

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace sf::widgets {
class KeyframeDialog;
class ScriptEditor;
class Viewport;
class WorkflowPanel;
} // namespace sf::widgets

namespace sf::gui {

class InteractiveProbe;
class ProjectDocument;

// What a script run gave: its trajectories, or the error (line 0: none given).
struct ScriptOutcome {
    ScriptRun run;
    std::optional<std::string> error;
    int line = 0, column = 0;
};

class PathTools : public QObject {
    Q_OBJECT
public:
    // `probe` is the coarse stage's interactive probe, which recording drives;
    // `startProbe` turns its mode on (as the Tools menu does).
    PathTools(ProjectDocument* document, widgets::Viewport* viewport, widgets::WorkflowPanel* workflow,
              widgets::TrajectoryPanel* panel, InteractiveProbe* probe, std::function<void()> startProbe,
              QObject* parent);
    ~PathTools() override;

    void refresh();
    void generate(const widgets::GenerateRequest& request);
    // The trajectories `request` would add (names made unique); throws Error.
    std::vector<Trajectory> generated(const widgets::GenerateRequest& request) const;
    void preview(const widgets::GenerateRequest& request, bool shown);
    // The keyframe table for trajectory `index`, or a new keyframed trajectory (-1),
    // window-modal; OK applies it to the trajectory of that name (or adds it when the
    // trajectory is no longer there).
    void editKeyframes(int index);
    widgets::KeyframeDialog* keyframeDialog() const;
    void openScriptEditor();
    widgets::ScriptEditor* scriptEditor() const;
    bool scriptRunning() const { return scriptWatcher_.isRunning(); }
    // A tool track CSV as a new trajectory; an error names the file and the line.
    bool importTrack(const QString& path);
    // On: the interactive probe starts (if it is off) and records. Off: each press it
    // recorded becomes a trajectory of the project (one undoable edit).
    void setRecording(bool on);
    // Before the window closes: a running script is cancelled, a recording dropped.
    void shutDown();
    // The selected trajectory's path in the viewport again (after training drew its own).
    void redrawSelectedPath();

signals:
    void logged(const QString& line);
    void failed(const QString& title, const QString& message);
    void scriptFinished(bool ok);
    // A recording was added to the project: `trajectories` of them, one per press.
    void recorded(int trajectories);

private:
    void add(std::vector<Trajectory> added, const QString& text);
    void applyKeyframes();
    void runScript(const QString& source, const QString& fileName, double timeLimitSeconds);
    void scriptDone();
    void finishRecording(bool deferred);
    void showSelectedPath(int index);
    void showFrame(int trajectory, int frame);
    void refreshWorkflow();
    double frameSeconds() const;

    ProjectDocument* document_;
    widgets::Viewport* viewport_;
    widgets::WorkflowPanel* workflow_;
    widgets::TrajectoryPanel* panel_;
    QPointer<InteractiveProbe> probe_; // the coarse stage's: it may go first when the window does
    std::function<void()> startProbe_;
    QPointer<widgets::KeyframeDialog> keyframes_;
    std::optional<std::string> keyframesName_; // the trajectory the table edits; none: a new one
    QPointer<widgets::ScriptEditor> script_;
    QFutureWatcher<ScriptOutcome> scriptWatcher_;
    // What a script ran on: its result is added only if the project still has it.
    struct ScriptInputs {
        std::uint64_t project = 0; // projectSerial
        UpAxis up = kDefaultUpAxis;
        double toolRadius = 0.0, frameSeconds = 0.0;
        std::shared_ptr<const IndexedMesh> skin;
    };
    ScriptInputs scriptInputs_;
    std::shared_ptr<std::atomic<bool>> scriptCancel_ = std::make_shared<std::atomic<bool>>(false);
    std::uint64_t recordingProject_ = 0; // the projectSerial a recording belongs to
};

} // namespace sf::gui
