#include "TrainingEdit.h"

#include "ProjectDocument.h"

#include <QObject>

namespace sf::gui {

SetTrajectoriesCommand::SetTrajectoriesCommand(ProjectDocument* document, std::vector<Trajectory> trajectories,
                                               const QString& text)
    : document_(document), before_(document->project().trajectories), after_(std::move(trajectories)) {
    setText(text);
}

void SetTrajectoriesCommand::undo() { document_->setTrajectories(before_); }

void SetTrajectoriesCommand::redo() { document_->setTrajectories(after_); }

SetTrainingCommand::SetTrainingCommand(ProjectDocument* document, std::optional<TrainingSet> training,
                                       const QString& text)
    : document_(document), before_(document->project().training), after_(std::move(training)) {
    setText(text);
}

void SetTrainingCommand::undo() { document_->setTraining(before_); }

void SetTrainingCommand::redo() { document_->setTraining(after_); }

EditStampCommand::EditStampCommand(ProjectDocument* document, int trajectory, int example, const StampEdit& edit,
                                   const QString& text)
    : document_(document), trajectory_(trajectory), example_(example),
      before_(document->project().training->trajectories[std::size_t(trajectory)].stamps[std::size_t(example)].edit),
      after_(edit) {
    setText(text);
}

void EditStampCommand::undo() { document_->setStampEdit(trajectory_, example_, before_); }

void EditStampCommand::redo() { document_->setStampEdit(trajectory_, example_, after_); }

DeleteExampleCommand::DeleteExampleCommand(ProjectDocument* document, int trajectory, int example)
    : document_(document), trajectory_(trajectory), example_(example) {
    const TrajectoryTraining& t = document->project().training->trajectories[std::size_t(trajectory)];
    value_ = t.examples[std::size_t(example)];
    if (std::size_t(example) < t.stamps.size())
        stamp_ = t.stamps[std::size_t(example)];
    setText(QObject::tr("Delete example (%1, frame %2)").arg(QString::fromStdString(t.trajectory)).arg(value_.frame));
}

void DeleteExampleCommand::undo() { document_->insertExample(trajectory_, example_, value_, stamp_); }

void DeleteExampleCommand::redo() { document_->removeExample(trajectory_, example_); }

} // namespace sf::gui
