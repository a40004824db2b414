#include "SkinEdit.h"

#include "ProjectDocument.h"
#include "common/Error.h"
#include "mesh/HausdorffDistance.h"
#include "mesh/MeshStats.h"
#include "mesh/SkinBuilder.h"

#include <QObject>

namespace sf::gui {

SkinBuildResult buildSkinResult(const IndexedMesh& source, const SkinRecipe& recipe,
                                const std::atomic<bool>& cancel,
                                const std::function<void(double)>& progress) {
    SkinBuildResult result;
    result.recipe = recipe;
    try {
        result.skin = buildSkin(source, recipe, [&](double fraction) {
            progress(fraction);
            return !cancel.load();
        });
        if (!result.skin || cancel.load()) {
            result.skin.reset();
            return result;
        }
        const MeshStats stats = computeStats(buildSurfaceMesh(*result.skin));
        result.faces = stats.faces;
        result.meanEdgeLength = stats.meanEdgeLength;
        result.hausdorffRelative =
            hausdorffDistance(source, *result.skin) / source.bounds().diagonal();
    } catch (const Error& e) {
        result.skin.reset();
        result.error = e.what();
    }
    return result;
}

SetSkinCommand::SetSkinCommand(ProjectDocument* document, SkinStage after)
    : document_(document), before_(skinStageOf(document->project())), after_(std::move(after)),
      staleBefore_(document->gridsStale()),
      staleAfter_(staleBefore_ || (before_.coarse && !after_.coarse) ||
                  (before_.accurate && !after_.accurate)) {
    setText(QObject::tr("Skin: %1 (%2 vertices)")
                .arg(QString::fromStdString(describe(after_.recipe)))
                .arg(after_.skin.positions.size()));
}

void SetSkinCommand::undo() {
    document_->setSkinStage(before_, staleBefore_);
}

void SetSkinCommand::redo() {
    document_->setSkinStage(after_, staleAfter_);
}

} // namespace sf::gui
