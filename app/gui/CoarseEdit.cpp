#include "CoarseEdit.h"

#include "ProjectDocument.h"

#include "common/Error.h"

#include <QObject>

namespace sf::gui {

CoarseResult buildCoarseSetup(const CoarseRequest& request) {
    CoarseResult result;
    try {
        CoarseSetup setup;
        setup.gridOptions = request.gridOptions;
        setup.grid = buildHexGrid(request.skin, request.gridOptions).grid;
        if (request.fixBottom)
            setup.supports = {bottomLayerSupport(setup.grid)};
        setup.settings = request.settings;
        setup.settings.fixedNodes =
            fixedNodes(setup.grid.nodes, setup.supports, 1e-6 * setup.grid.cellSize);
        setup.settings.validate(setup.grid);
        result.setup = std::move(setup);
    } catch (const Error& e) {
        result.error = e.what();
    }
    return result;
}

SetCoarseCommand::SetCoarseCommand(ProjectDocument* document, std::optional<CoarseSetup> setup)
    : document_(document), before_(document->project().coarse), after_(std::move(setup)) {
    setText(after_ ? QObject::tr("Build coarse grid (%1 elements)").arg(after_->grid.elementCount())
                   : QObject::tr("Remove coarse grid"));
}

void SetCoarseCommand::undo() { document_->setCoarse(before_); }

void SetCoarseCommand::redo() { document_->setCoarse(after_); }

} // namespace sf::gui
