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
    // The keyframe table for trajectory `index`, or a new keyframed trajectory (-1).
    // Not modal: the window stays usable; OK applies it.
    void editKeyframes(int index);
    widgets::KeyframeDialog* keyframeDialog() const;
    void openScriptEditor();
    widgets::ScriptEditor* scriptEditor() const;
    bool scriptRunning() const { return scriptWatcher_.isRunning(); }
    // A tool track CSV as a new trajectory; an error names the file and the line.
    bool importTrack(const QString& path);
    // On: the interactive probe starts (if it is off) and records. Off: what it recorded
    // becomes a trajectory of the project (an undoable edit).
    void setRecording(bool on);
    // Before the window closes: a running script ends, a recording is dropped.
    void shutDown();

signals:
    void logged(const QString& line);
    void failed(const QString& title, const QString& message);
    void scriptFinished(bool ok);

private:
    void add(std::vector<Trajectory> added, const QString& text);
    void applyKeyframes();
    void runScript(const QString& source, const QString& fileName, double timeLimitSeconds);
    void scriptDone();
    void finishRecording();
    void showSelectedPath(int index);
    void showFrame(int trajectory, int frame);
    void refreshWorkflow();
    double frameSeconds() const;

    ProjectDocument* document_;
    widgets::Viewport* viewport_;
    widgets::WorkflowPanel* workflow_;
    widgets::TrajectoryPanel* panel_;
    InteractiveProbe* probe_;
    std::function<void()> startProbe_;
    QPointer<widgets::KeyframeDialog> keyframes_;
    int keyframesIndex_ = -1; // the trajectory the table edits; -1: a new one
    QPointer<widgets::ScriptEditor> script_;
    QFutureWatcher<ScriptOutcome> scriptWatcher_;
    std::uint64_t scriptGeneration_ = 0;
    std::uint64_t recordingProject_ = 0; // the projectSerial a recording belongs to
};

} // namespace sf::gui
