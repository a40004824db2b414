#include "AccurateEdit.h"

#include "ProjectDocument.h"

#include "common/Error.h"

#include <QObject>

namespace sf::gui {

AccurateBuildResult buildAccurate(const AccurateBuildRequest& request) {
    AccurateBuildResult result;
    try {
        result.setup =
            buildAccurateSetup(request.skin, request.up, request.coarse, request.request);
        result.warning = supportMismatchWarning(
            supportMismatchOf(request.skin, request.coarse, *result.setup));
    } catch (const Error& e) {
        result.error = e.what();
    }
    return result;
}

SetAccurateCommand::SetAccurateCommand(ProjectDocument* document, std::optional<AccurateSetup> setup)
    : document_(document), before_(document->project().accurate), after_(std::move(setup)) {
    setText(after_ ? QObject::tr("Build accurate grid (%1 elements)").arg(after_->grid.elementCount())
                   : QObject::tr("Remove accurate grid"));
}

void SetAccurateCommand::undo() { document_->setAccurate(before_); }

void SetAccurateCommand::redo() { document_->setAccurate(after_); }

} // namespace sf::gui
