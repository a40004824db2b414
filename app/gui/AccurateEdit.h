#pragma once
// Building the accurate stage from the panel's values, off the GUI thread, and
// applying it as one undoable edit of the project.

#include "project/AccurateStage.h"

#include <QUndoCommand>

#include <optional>
#include <string>

namespace sf::gui {

class ProjectDocument;

struct AccurateBuildRequest {
    IndexedMesh skin;
    UpAxis up = kDefaultUpAxis;
    CoarseSetup coarse;
    AccurateRequest request;
};

struct AccurateBuildResult {
    std::optional<AccurateSetup> setup;
    std::string error;   // "WHAT: WHY" when setup is empty
    std::string warning; // e.g. supports that hold different parts of the skin
};

// Runs on a worker thread.
AccurateBuildResult buildAccurate(const AccurateBuildRequest& request);

class SetAccurateCommand : public QUndoCommand {
public:
    SetAccurateCommand(ProjectDocument* document, std::optional<AccurateSetup> setup);
    void undo() override;
    void redo() override;

private:
    ProjectDocument* document_;
    std::optional<AccurateSetup> before_, after_;
};

} // namespace sf::gui
