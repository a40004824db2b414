#pragma once
// The skin as VTK draws it: polydata built from an IndexedMesh, and the views of it the
// camera fit reads. VTK types are only forward-declared, so that no header of widgets/
// includes a VTK header.

#include <Eigen/Core>
#include <Eigen/Geometry>

class vtkPolyData;

namespace sf {
struct IndexedMesh;
}

namespace sf::widgets {

// Replaces `skin` with the mesh's points, its valid triangles and smooth vertex normals.
// Point ids stay the mesh's vertex indices.
void writeSkinGeometry(const IndexedMesh& mesh, vtkPolyData* skin);

// The points of a skin written by writeSkinGeometry, one per column, without a copy.
Eigen::Map<const Eigen::Matrix3Xd> skinPositions(vtkPolyData* skin);
// The bounds of all the skin's points, as VTK computes (and caches) them.
Eigen::AlignedBox3d skinBounds(vtkPolyData* skin);

} // namespace sf::widgets
