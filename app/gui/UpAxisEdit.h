#pragma once
// Changing the project's up axis in the mesh properties, as one undoable edit:
// the axis, and the coarse and accurate stages re-resolved on it (their bottom
// support, fixed nodes and gravity; see core/project/UpAxisChange.h).

#include "project/Project.h"

#include <QUndoCommand>

namespace sf::gui {

class ProjectDocument;

class SetUpAxisCommand : public QUndoCommand {
public:
    // Throws InvalidParameter (a support that holds no node along the new axis)
    // before anything changes.
    SetUpAxisCommand(ProjectDocument* document, UpAxis up);
    void undo() override;
    void redo() override;

private:
    struct Orientation {
        UpAxis up;
        std::optional<CoarseSetup> coarse;
        std::optional<AccurateSetup> accurate;
    };
    void apply(const Orientation& o);

    ProjectDocument* document_;
    Orientation before_, after_;
};

} // namespace sf::gui
