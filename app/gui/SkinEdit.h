#pragma once
// Building a skin from the project's imported mesh off the GUI thread, and
// applying it as one undoable edit: the skin, its recipe and the imported mesh
// kept beside it, with the coarse and accurate grids it invalidates removed (and
// put back by undo).

#include "project/SkinStage.h"

#include <QUndoCommand>
#include <atomic>
#include <functional>
#include <optional>
#include <string>

namespace sf::gui {

class ProjectDocument;

struct SkinBuildResult {
    SkinRecipe recipe;
    std::optional<IndexedMesh> skin;
    std::size_t faces = 0;
    double meanEdgeLength = 0.0;
    double hausdorffRelative = 0.0; // from the source, over its bounding-box diagonal
    std::string error;              // "WHAT: WHY"; empty without a skin: cancelled
};

// Runs on a worker thread; `progress` gets the fraction done (from that thread),
// and a set `cancel` stops the build at its next step.
SkinBuildResult buildSkinResult(const IndexedMesh& source, const SkinRecipe& recipe,
                                const std::atomic<bool>& cancel,
                                const std::function<void(double)>& progress);

class SetSkinCommand : public QUndoCommand {
public:
    SetSkinCommand(ProjectDocument* document, SkinStage after);
    void undo() override;
    void redo() override;

private:
    ProjectDocument* document_;
    SkinStage before_, after_;
    bool staleBefore_, staleAfter_; // whether the grids are waiting for a rebuild
};

} // namespace sf::gui
