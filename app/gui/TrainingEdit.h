#pragma once
// The training stages' edits of the project, each one undoable: the
// trajectories (generated, removed, marked training or test) and the trained
// data (a training run's result, a stamp's edit, an example deleted).

#include "project/Project.h"

#include <QString>
#include <QUndoCommand>

#include <optional>
#include <vector>

namespace sf::gui {

class ProjectDocument;

class SetTrajectoriesCommand : public QUndoCommand {
public:
    SetTrajectoriesCommand(ProjectDocument* document, std::vector<Trajectory> trajectories, const QString& text);
    void undo() override;
    void redo() override;

private:
    ProjectDocument* document_;
    std::vector<Trajectory> before_, after_;
};

class SetTrainingCommand : public QUndoCommand {
public:
    SetTrainingCommand(ProjectDocument* document, std::optional<TrainingSet> training, const QString& text);
    void undo() override;
    void redo() override;

private:
    ProjectDocument* document_;
    std::optional<TrainingSet> before_, after_;
};

// One stamp's edits (gain, smoothing, crop, enabled): only the edit is kept,
// not the data set.
class EditStampCommand : public QUndoCommand {
public:
    EditStampCommand(ProjectDocument* document, int trajectory, int example, const StampEdit& edit,
                     const QString& text);
    void undo() override;
    void redo() override;

private:
    ProjectDocument* document_;
    int trajectory_, example_;
    StampEdit before_, after_;
};

// Deletes one example and its stamp.
class DeleteExampleCommand : public QUndoCommand {
public:
    DeleteExampleCommand(ProjectDocument* document, int trajectory, int example);
    void undo() override;
    void redo() override;

private:
    ProjectDocument* document_;
    int trajectory_, example_;
    TrainingExample value_;
    std::optional<Stamp> stamp_;
};

} // namespace sf::gui
