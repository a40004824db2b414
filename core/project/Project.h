#pragma once
// The project: everything the user authored, owned in one place. core/io saves
// and loads it; each stage of the pipeline adds its own section here (coarse grid,
// accurate grid, trajectories, examples, stamps) as the stages arrive.

#include "mesh/IndexedMesh.h"
#include "mesh/MeshRepair.h"

#include <string>

namespace sf {

// Where the skin came from, kept for the user's information only: the project
// is self-contained and never reads the source file again.
struct SkinSource {
    std::string fileName;  // base name of the imported file
    std::string format;    // importer's format id ("obj", "stl", ...)
    RepairReport repair;

    bool operator==(const SkinSource&) const = default;
};

struct Project {
    std::string name;
    IndexedMesh skin;
    SkinSource skinSource;

    bool operator==(const Project&) const = default;
};

} // namespace sf
