#pragma once
// Which way is out: mesh repair makes the winding consistent within each
// component of the skin, not outward, so the outward side of a triangle comes
// from the sign of its component's signed volume.

#include "mesh/IndexedMesh.h"

#include <Eigen/Core>
#include <vector>

namespace sf {

// +1 for a triangle whose winding's normal points out of its component, -1
// for one wound the other way.
std::vector<double> outwardSigns(const IndexedMesh& skin);

// Per triangle, its unit outward normal (zero for a degenerate triangle).
std::vector<Eigen::Vector3d> outwardTriangleNormals(const IndexedMesh& skin);

// Per vertex, the unit area-weighted mean of its triangles' outward normals
// (zero for a vertex without triangles, or whose normals cancel).
std::vector<Eigen::Vector3d> outwardVertexNormals(const IndexedMesh& skin);

} // namespace sf
