#pragma once
// How a project's skin was made, as the fields that skin and show both report:
// skin_method, its setting (levels, edge_length or target_vertices), and the
// imported mesh's counts (source_vertices, source_faces).

#include "Report.h"
#include "project/Project.h"

namespace sf::cli {

void addSkinFields(Report& report, const Project& project);

} // namespace sf::cli
