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
    HexGridOptions gridOptions;
    CoarseSettings settings;
    bool fixBottom = true;
};

struct CoarseResult {
    std::optional<CoarseSetup> setup;
    std::string error; // "WHAT: WHY" when setup is empty
};

// Voxelises, resolves the supports and validates; runs on a worker thread.
CoarseResult buildCoarseSetup(const CoarseRequest& request);

class SetCoarseCommand : public QUndoCommand {
public:
    SetCoarseCommand(ProjectDocument* document, std::optional<CoarseSetup> setup);
    void undo() override;
    void redo() override;

private:
    ProjectDocument* document_;
    std::optional<CoarseSetup> before_, after_;
};

} // namespace sf::gui
