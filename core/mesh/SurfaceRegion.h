#pragma once
// A region of the skin that the user picks for generated presses: the part
// facing up (the default), all of it, the part inside a box, or the part
// facing a direction. Written as text for the CLI and the project:
// "up", "all", "box:X0,Y0,Z0,X1,Y1,Z1", "facing:NX,NY,NZ,COS".

#include "mesh/IndexedMesh.h"
#include "mesh/UpAxis.h"

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sf {

struct SurfaceRegion {
    enum class Kind { Up, All, Box, Facing } kind = Kind::Up;
    BoundingBox box;                                   // Box: the triangles whose centroid is inside
    Eigen::Vector3d direction = Eigen::Vector3d::UnitZ(); // Facing: unit
    double cosine = 0.7; // Up, Facing: outward normal . direction >= cosine
    bool operator==(const SurfaceRegion& o) const {
        return kind == o.kind && box.min == o.box.min && box.max == o.box.max &&
               direction == o.direction && cosine == o.cosine;
    }
};

// Reads the text form; nullopt with the reason in `why` for anything else.
std::optional<SurfaceRegion> parseSurfaceRegion(std::string_view text, std::string& why);
std::string formatSurfaceRegion(const SurfaceRegion& region);

// Whether a point of the skin with that outward normal is in the region (a
// triangle is by its centroid and normal).
bool regionContains(const SurfaceRegion& region, UpAxis up, const Eigen::Vector3d& point,
                    const Eigen::Vector3d& outwardNormal);

// The skin's triangles in the region, `up` saying where up is for Kind::Up.
std::vector<int> regionTriangles(const IndexedMesh& skin, UpAxis up, const SurfaceRegion& region);

} // namespace sf
