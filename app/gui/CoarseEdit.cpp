#include "CoarseEdit.h"

#include "ProjectDocument.h"

#include "common/Error.h"
#include "project/AccurateStage.h"
#include "sim/fem/Gravity.h"

#include <QObject>

namespace sf::gui {

CoarseResult buildCoarseSetup(const CoarseRequest& request) {
    CoarseResult result;
    try {
        CoarseSetup setup;
        setup.gridOptions = request.gridOptions;
        HexGridResult built = buildHexGrid(request.skin, request.gridOptions);
        if (built.report.components > 1)
            result.warning = "the grid fell apart into " + std::to_string(built.report.components) +
                             " pieces; the largest was kept (use more cells to keep them joined)";
        setup.grid = std::move(built.grid);
        // The bottom slab is the check box's to set; every other support is kept.
        if (request.fixBottom)
            setup.supports.push_back(bottomSupport());
        if (request.previous)
            for (const SupportRegion& r : request.previous->supports)
                if (r.kind != SupportRegion::Kind::Bottom)
                    setup.supports.push_back(r);
        setup.settings = request.settings;
        setup.settings.gravity = gravityFor(request.up);
        if (request.previous && request.previous->grid == setup.grid)
            setup.settings.youngsModuli = request.previous->settings.youngsModuli;
        resolveSupports(setup, request.up);
        setup.settings.validate(setup.grid);
        result.setup = std::move(setup);
    } catch (const Error& e) {
        result.error = e.what();
        return result;
    }
    if (request.accurate) {
        try {
            result.accurate = request.previous && request.previous->grid == result.setup->grid
                                  ? followCoarse(*request.accurate, *result.setup, request.up)
                                  : buildAccurateSetup(request.skin, request.up, *result.setup,
                                                       accurateRequestOf(*request.accurate));
            const std::string mismatch = supportMismatchWarning(
                supportMismatchOf(request.skin, *result.setup, *result.accurate));
            if (!mismatch.empty())
                result.warning += (result.warning.empty() ? "" : "; ") + mismatch;
        } catch (const Error& e) {
            result.warning += (result.warning.empty() ? "" : "; ") +
                              std::string("the accurate grid was removed (") + e.what() +
                              "); build it again in the Accurate panel";
        }
    }
    return result;
}

AccurateSetup followCoarse(AccurateSetup accurate, const CoarseSetup& coarse, UpAxis up) {
    accurate.settings.fixedNodes = heldNodes(accurate.grid, coarse.supports, coarse.grid, up);
    accurate.settings.gravityEnabled = coarse.settings.gravityEnabled;
    accurate.settings.validate(accurate.grid);
    return accurate;
}

void resolveSupports(CoarseSetup& setup, UpAxis up) {
    setup.settings.fixedNodes = heldNodes(setup.grid, setup.supports, setup.grid, up);
}

SetCoarseCommand::SetCoarseCommand(ProjectDocument* document, std::optional<CoarseSetup> setup,
                                   const QString& text)
    : document_(document), before_(document->project().coarse), after_(std::move(setup)),
      accurateBefore_(document->project().accurate), accurateAfter_(accurateBefore_) {
    if (accurateAfter_ && after_) {
        try {
            accurateAfter_ = followCoarse(*accurateAfter_, *after_, document->project().up);
        } catch (const Error&) {
            // A support too small for the finer grid: its fixed nodes stay as they were.
        }
    }
    if (!text.isEmpty())
        setText(text);
    else
        setText(after_ ? QObject::tr("Build coarse grid (%1 elements)")
                             .arg(after_->grid.elementCount())
                       : QObject::tr("Remove coarse grid"));
}

SetCoarseCommand::SetCoarseCommand(ProjectDocument* document, std::optional<CoarseSetup> setup,
                                   std::optional<AccurateSetup> accurate)
    : SetCoarseCommand(document, std::move(setup)) {
    accurateAfter_ = std::move(accurate);
}

void SetCoarseCommand::undo() {
    if (accurateBefore_ != accurateAfter_)
        document_->setAccurate(accurateBefore_);
    document_->setCoarse(before_);
}

void SetCoarseCommand::redo() {
    if (accurateBefore_ != accurateAfter_)
        document_->setAccurate(accurateAfter_);
    document_->setCoarse(after_);
}

} // namespace sf::gui
