#pragma once
// Turns raw triangles (as an importer hands them over) into an indexed mesh
// that OpenMesh accepts without ever asserting: vertices welded by position,
// degenerate and duplicate triangles dropped, non-manifold edges and vertices
// split off by duplicating vertices. Every change is counted in the report.

#include "mesh/IndexedMesh.h"

#include <cstddef>

namespace sf {

struct RepairReport {
    std::size_t inputVertices = 0;        // as the importer delivered them
    std::size_t inputTriangles = 0;
    std::size_t weldedVertices = 0;       // vertices merged away by the position weld
    std::size_t degenerateTriangles = 0;  // dropped: a repeated vertex after welding
    std::size_t duplicateTriangles = 0;   // dropped: same three vertices as another
    std::size_t nonManifoldEdges = 0;     // edges with more than two triangles, before repair
    std::size_t flippedEdges = 0;         // edges whose two triangles disagree on orientation
    std::size_t nonManifoldVertices = 0;  // vertices whose triangles form several fans
    std::size_t splitVertices = 0;        // vertex copies made to split the above off

    bool operator==(const RepairReport&) const = default;
};

// Weld tolerance, relative to the bounding-box diagonal.
inline constexpr double kDefaultWeldTolerance = 1e-9;

// `raw` is what the importer delivered: its vertices may repeat positions, its
// triangles may be anything. Non-finite positions are the caller's to reject.
IndexedMesh repairMesh(const IndexedMesh& raw, RepairReport& report,
                       double relativeWeldTolerance = kDefaultWeldTolerance);

} // namespace sf
