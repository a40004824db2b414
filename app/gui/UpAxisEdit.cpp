#include "UpAxisEdit.h"

#include "ProjectDocument.h"

#include "project/UpAxisChange.h"

#include <QObject>

namespace sf::gui {

SetUpAxisCommand::SetUpAxisCommand(ProjectDocument* document, UpAxis up) : document_(document) {
    Project changed = document->project();
    before_ = {changed.up, changed.coarse, changed.accurate};
    changeUpAxis(changed, up);
    after_ = {changed.up, std::move(changed.coarse), std::move(changed.accurate)};
    setText(QObject::tr("Set up axis to %1").arg(QString::fromStdString(formatUpAxis(up))));
}

void SetUpAxisCommand::undo() { apply(before_); }

void SetUpAxisCommand::redo() { apply(after_); }

void SetUpAxisCommand::apply(const Orientation& o) {
    document_->setUpAxis(o.up);
    document_->setAccurate(o.accurate);
    document_->setCoarse(o.coarse);
}

} // namespace sf::gui
