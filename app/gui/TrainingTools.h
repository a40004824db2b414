#pragma once
// The training stages in the window (gui.md stages 5 and 6): tandem training
// on worker threads with progress, cancel and resume, the trajectory being
// trained followed in the viewport (Train), and the stamp browser, its editor
// and the coverage map and glyphs (Stamps). Every change goes through the undo
// stack; a training result that arrives after the project changed keeps only
// what is still current (stillCurrent); the workflow shows each stage done,
// stale or not started. Stage 4 (Paths) is PathTools.

#include "TrainingJob.h"

#include "panels/StampBrowser.h"

#include <QObject>

#include <cstdint>
#include <vector>

namespace sf::widgets {
class TrainingPanel;
class Viewport;
class WorkflowPanel;
} // namespace sf::widgets

namespace sf::gui {

class ProjectDocument;

class TrainingTools : public QObject {
    Q_OBJECT
public:
    TrainingTools(ProjectDocument* document, widgets::Viewport* viewport, widgets::WorkflowPanel* workflow,
                  widgets::TrainingPanel* training, widgets::StampBrowser* stamps, QObject* parent);
    ~TrainingTools() override;

    TrainingJob* job() const { return job_; }

    // The project or one of its stages changed: the panels and the workflow follow.
    void refresh();
    void startTraining();
    // Every stamp baked again with `settings`, edits kept: one undoable edit.
    void rebake(const StampSettings& settings);
    void cancelTraining();
    // Before the window closes: a running training stops, its result is dropped.
    void shutDown();

signals:
    void logged(const QString& line);
    void failed(const QString& title, const QString& message);
    // A training run ended and its result was applied (or it failed: ok false).
    void trained(bool ok);

private:
    TrainingOptions options() const;
    void apply(const TrainingJobResult& result);
    void showTrainingRows();
    void showStamp(const widgets::StampRef& stamp);
    void showCoverage(bool shown);
    // While training: the tool and the path of the first trajectory still being trained.
    void followTraining();
    void refreshWorkflow();

    ProjectDocument* document_;
    widgets::Viewport* viewport_;
    widgets::WorkflowPanel* workflow_;
    widgets::TrainingPanel* training_;
    widgets::StampBrowser* stamps_;
    TrainingJob* job_;
    std::vector<int> rowTrajectory_; // training panel row -> project trajectory
    std::uint64_t trainGeneration_ = 0;
    bool shuttingDown_ = false;
    bool dropResult_ = false; // the project the running job trains was replaced
    int followed_ = -1;       // the trajectory whose path the viewport shows while training
};

} // namespace sf::gui
