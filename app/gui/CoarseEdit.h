#pragma once
// Building the coarse stage from the panel's values, off the GUI thread, and
// applying the result as one undoable edit of the project.

#include "project/Project.h"

#include <QUndoCommand>

#include <optional>
#include <string>

namespace sf::gui {

class ProjectDocument;

struct CoarseRequest {
    IndexedMesh skin;
    UpAxis up = kDefaultUpAxis; // the bottom and gravity follow it
    HexGridOptions gridOptions;
    CoarseSettings settings;
    bool fixBottom = true;
    // What the current coarse stage has that a rebuild keeps: its supports (boxes and
    // planes are in world space, so they carry over to any grid), and the per-element
    // moduli when the new grid has the same elements.
    std::optional<CoarseSetup> previous;
    // The accurate stage, which follows: rebuilt nested in a new grid with every
    // setting kept, or on the same grid with the supports and gravity re-resolved.
    std::optional<AccurateSetup> accurate;
};

struct CoarseResult {
    std::optional<CoarseSetup> setup;
    std::string error;   // "WHAT: WHY" when setup is empty
    std::string warning; // what the user should know about a grid that was built
    std::optional<AccurateSetup> accurate; // the accurate stage after the edit
};

// Voxelises, resolves the supports and validates; runs on a worker thread.
CoarseResult buildCoarseSetup(const CoarseRequest& request);

// The accurate stage on its own grid with `coarse`'s supports and gravity. Throws
// InvalidParameter for a support that holds no node of it.
AccurateSetup followCoarse(AccurateSetup accurate, const CoarseSetup& coarse, UpAxis up);

// The fixed nodes of `setup`'s supports, resolved on its grid for `up`. Throws
// InvalidParameter for a support that holds nothing or one that holds everything.
void resolveSupports(CoarseSetup& setup, UpAxis up);

class SetCoarseCommand : public QUndoCommand {
public:
    // `text` names the edit in the Edit menu; empty: "Build coarse grid (N elements)".
    // The accurate stage keeps its grid, its supports re-resolved on it.
    SetCoarseCommand(ProjectDocument* document, std::optional<CoarseSetup> setup,
                     const QString& text = {});
    // The accurate stage becomes `accurate` (buildCoarseSetup's).
    SetCoarseCommand(ProjectDocument* document, std::optional<CoarseSetup> setup,
                     std::optional<AccurateSetup> accurate);
    void undo() override;
    void redo() override;

private:
    ProjectDocument* document_;
    std::optional<CoarseSetup> before_, after_;
    // The accurate stage's fixed nodes follow the coarse supports.
    std::optional<AccurateSetup> accurateBefore_, accurateAfter_;
};

} // namespace sf::gui
