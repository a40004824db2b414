#pragma once
// The open project as the GUI sees it: the core Project, the file it lives in,
// the undo stack that every edit goes through, and whether it needs saving.

#include "project/Project.h"
#include "project/SkinStage.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <cstdint>

namespace sf::gui {

class ProjectDocument : public QObject {
    Q_OBJECT
public:
    explicit ProjectDocument(QObject* parent = nullptr);

    const Project& project() const { return project_; }
    bool hasProject() const { return hasProject_; }
    // The .sfproj path, empty for a project not yet saved.
    const QString& filePath() const { return filePath_; }
    QString displayName() const;
    bool isModified() const;
    QUndoStack* undoStack() { return &undoStack_; }
    // Bumped by every change of the project's content (an edit, an undo, a
    // replacement): a job records the generation it started from, and its
    // result applies only while the project is still in it.
    std::uint64_t generation() const { return generation_; }
    // Which project this is: it moves on when one is opened, created or closed (before
    // projectReplaced is sent), not when the project is edited.
    std::uint64_t projectSerial() const { return projectSerial_; }

    // Replaces the document. `path` empty means "never saved" (modified).
    void reset(Project project, const QString& path);
    void close();
    // Throws sf::Error naming the file; the document is unchanged on failure.
    void open(const QString& path);
    void saveAs(const QString& path);
    // Through SetCoarseCommand / SetAccurateCommand / SetUpAxisCommand only, so that
    // they can be undone.
    void setUpAxis(UpAxis up);
    void setCoarse(std::optional<CoarseSetup> coarse);
    void setAccurate(std::optional<AccurateSetup> accurate);
    // Through SetSkinCommand only. `gridsStale`: the grids were removed by a skin edit
    // and wait for a rebuild (the workflow shows those stages as stale).
    void setSkinStage(SkinStage stage, bool gridsStale);
    // Through SetTrajectoriesCommand / SetTrainingCommand only (TrainingEdit.h).
    void setTrajectories(std::vector<Trajectory> trajectories);
    void setTraining(std::optional<TrainingSet> training);
    // Through EditStampCommand / DeleteExampleCommand only: example `example` of
    // trained trajectory `trajectory` (indices into the training set).
    void setStampEdit(int trajectory, int example, const StampEdit& edit);
    void removeExample(int trajectory, int example);
    void insertExample(int trajectory, int example, TrainingExample value, std::optional<Stamp> stamp);
    bool gridsStale() const { return gridsStale_; }

signals:
    // The project was replaced (opened, created, closed).
    void projectReplaced();
    // Modified state, file path or name changed.
    void stateChanged();
    // The coarse stage was built, changed or removed.
    void coarseChanged();
    // The accurate stage was built, changed or removed.
    void accurateChanged();
    // The project's up axis changed.
    void upAxisChanged();
    // The skin was replaced by a skin edit (its grids with it).
    void skinChanged();
    // The trajectories were added, removed or changed.
    void trajectoriesChanged();
    // The trained examples or their stamps changed (a training run, a stamp edit).
    void trainingChanged();
    // After any of the above: the generation moved on.
    void generationChanged();

private:
    Project project_;
    bool hasProject_ = false;
    bool neverSaved_ = false;
    bool gridsStale_ = false;
    QString filePath_;
    QUndoStack undoStack_;
    std::uint64_t generation_ = 0;
    std::uint64_t projectSerial_ = 0;
    void bumpGeneration();
};

} // namespace sf::gui
