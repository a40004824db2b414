#pragma once
// The skin as VTK draws it: polydata built from an IndexedMesh, and the views of it the
// camera fit reads. VTK types are only forward-declared, so that no header of widgets/
// includes a VTK header.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

class vtkPolyData;

namespace sf {
struct IndexedMesh;
}

namespace sf::widgets {

// What moving the skin's points needs besides the polydata: its triangles in cell order and
// scratch space for the normals, both sized once per skin so that a move allocates nothing.
struct SkinTopology {
    std::vector<std::array<int, 3>> triangles; // the mesh's valid triangles, one per cell
    std::vector<int> cellTriangle;             // each cell's index in IndexedMesh::triangles
    std::vector<Eigen::Vector3d> normalSums;   // one per point
};

// Replaces `skin` with the mesh's points, its valid triangles and smooth vertex normals.
// Point ids stay the mesh's vertex indices; cell ids map to triangles through the result.
SkinTopology writeSkinGeometry(const IndexedMesh& mesh, vtkPolyData* skin);

// Moves the points of a skin written by writeSkinGeometry and recomputes its normals, both in
// the arrays it already has. False (and nothing changes) if the point count differs.
bool moveSkinPoints(const std::vector<Eigen::Vector3d>& positions, vtkPolyData* skin,
                    SkinTopology& topology);

// The points of a skin written by writeSkinGeometry, one per column, without a copy.
Eigen::Map<const Eigen::Matrix3Xd> skinPositions(vtkPolyData* skin);
// The bounds of all the skin's points, as VTK computes (and caches) them.
Eigen::AlignedBox3d skinBounds(vtkPolyData* skin);

} // namespace sf::widgets
