#pragma once
// Turning a project to another up axis after the fact (the mesh properties'
// edit): the coarse grid's "bottom" support moves to the new bottom, both
// models' fixed nodes are resolved again and gravity turns with it. Boxes and
// planes the user placed stay where they are.

#include "project/Project.h"

namespace sf {

// Throws InvalidParameter (a support holding no node) and leaves `project` as
// it was.
void changeUpAxis(Project& project, UpAxis up);

} // namespace sf
