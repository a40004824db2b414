#pragma once
// New from Mesh's question after the file is chosen: keep the up axis the file
// declares (detected on import), or override it.

#include "mesh/UpAxis.h"

#include <optional>

class QWidget;

namespace sf::gui {

// nullopt: the user cancelled. Otherwise the override, nullopt inside for "as
// the file declares".
std::optional<std::optional<UpAxis>> askImportUpAxis(QWidget* parent);

} // namespace sf::gui
