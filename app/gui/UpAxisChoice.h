#pragma once
// New from Mesh's question after the file is chosen: keep the up axis the file
// declares (detected on import), or override it.

#include "mesh/UpAxis.h"

#include <optional>

class QWidget;

namespace sf::gui {

struct ImportUpAxisAnswer {
    bool accepted = false;    // false: the user cancelled the import
    std::optional<UpAxis> up; // the override; nullopt: as the file declares
};

ImportUpAxisAnswer askImportUpAxis(QWidget* parent);

} // namespace sf::gui
