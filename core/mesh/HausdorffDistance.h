#pragma once
// How far a built skin strays from the mesh it was built from: the symmetric
// Hausdorff distance, sampled at the vertices of both meshes and measured exactly
// from each vertex to the other mesh's triangles. Sampling at vertices makes it a
// lower bound of the distance between the surfaces; it is exact whenever the
// farthest point is a vertex (always so for a translated or offset copy).

#include "mesh/IndexedMesh.h"

namespace sf {

// The largest of the distances from each vertex of `a` to the surface of `b`
// and from each vertex of `b` to the surface of `a`. Both need triangles.
double hausdorffDistance(const IndexedMesh& a, const IndexedMesh& b);

// The one-sided part: the largest distance from a vertex of `from` to `to`.
double directedHausdorffDistance(const IndexedMesh& from, const IndexedMesh& to);

} // namespace sf
