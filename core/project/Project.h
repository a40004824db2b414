#pragma once
// The project: everything the user authored, owned in one place. core/io saves
// and loads it; each stage of the pipeline adds its own section here (coarse grid,
// accurate grid, trajectories, examples, stamps) as the stages arrive.

#include "mesh/HexGrid.h"
#include "mesh/IndexedMesh.h"
#include "mesh/MeshRepair.h"
#include "mesh/UpAxis.h"
#include "mesh/SkinRecipe.h"
#include "mesh/Voxeliser.h"
#include "sim/accurate/AccurateSettings.h"
#include "sim/coarse/CoarseModel.h"
#include "sim/contact/ProbeContact.h"
#include "sim/fem/Supports.h"
#include "train/TandemConstraint.h"
#include "train/TrainingSet.h"
#include "train/Trajectory.h"

#include <optional>
#include <string>
#include <vector>

namespace sf {

// Where the skin came from, kept for the user's information only: the project
// is self-contained and never reads the source file again.
struct SkinSource {
    std::string fileName;  // base name of the imported file
    std::string format;    // importer's format id ("obj", "stl", ...)
    RepairReport repair;

    bool operator==(const SkinSource&) const = default;
};

// Stage 2: the coarse model. The grid is stored, not rebuilt on opening, so a
// project reopens exactly whatever later voxeliser versions would make of it.
struct CoarseSetup {
    HexGridOptions gridOptions;
    HexGrid grid;
    std::vector<SupportRegion> supports;
    CoarseSettings settings; // material, damping, time step, gravity, resolved fixed nodes

    bool operator==(const CoarseSetup&) const = default;
};

// Stage 3: the accurate model, on a finer grid of the same skin. Its supports are
// the coarse stage's, resolved on this grid (settings.fixedNodes). A layered
// material is kept as authored (a shell of the given thickness at the surface,
// shellStiffness times stiffer than the core) and as the per-element moduli it
// gave (settings.youngsModuli), so that the project reopens exactly.
struct AccurateSetup {
    HexGridOptions gridOptions;
    HexGrid grid;
    double shellThickness = 0.0; // m; 0: homogeneous
    double shellStiffness = 1.0; // shell modulus over the core's
    AccurateSettings settings;
    TandemConstraint constraint; // where its skin follows the coarse one

    bool operator==(const AccurateSetup&) const = default;
};

// The sphere probe of the coarse model's interactive mode and of simulate.
struct ProbeSetup {
    double radius = kToolRadius.defaultValue; // 0: derived from the skin's size
    ContactSettings contact;

    // The radius in use: the stored one, or 8% of the skin's bounding-box diagonal.
    double radiusFor(const IndexedMesh& skin) const {
        return radius > 0.0 ? radius : 0.08 * skin.bounds().diagonal();
    }
    bool operator==(const ProbeSetup&) const = default;
};

struct Project {
    std::string name;
    IndexedMesh skin;
    SkinSource skinSource;
    UpAxis up = kDefaultUpAxis; // of the skin's coordinates: gravity, bottom, press, views
    // How the skin was made from the imported mesh. Unless it is the imported mesh
    // as is, importedMesh keeps that mesh (empty otherwise), so that every recipe
    // starts from it and none compounds on an earlier one.
    SkinRecipe skinRecipe;
    IndexedMesh importedMesh;
    std::optional<CoarseSetup> coarse;
    std::optional<AccurateSetup> accurate;
    ProbeSetup probe;
    std::vector<Trajectory> trajectories;
    // Stage 5: what tandem training kept, per training trajectory.
    std::optional<TrainingSet> training;

    const IndexedMesh& sourceMesh() const {
        return skinRecipe.method == SkinMethod::Imported ? skin : importedMesh;
    }
    bool operator==(const Project&) const = default;
};

} // namespace sf
