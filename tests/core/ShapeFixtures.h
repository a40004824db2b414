#pragma once
// Skins built in code for the grid and embedding tests: spheres, a torus, unions
// of unit cubes (boxes, an L, separate or edge-touching blocks) and broken ones.

#include "mesh/IndexedMesh.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace sf::test {

// Subdivided icosahedron: 20 * 4^subdivisions triangles.
IndexedMesh icosphere(int subdivisions, double radius = 1.0,
                      const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());
// |x| + |y| + |z| = 1: 8 triangles, vertices on the axes.
IndexedMesh octahedron();
// Latitude-longitude sphere: 2 * segments * (rings - 1) triangles.
IndexedMesh uvSphere(int rings, int segments, double radius = 1.0);
// Around the z axis: tube radius `tube` at distance `ring` from the axis.
IndexedMesh torus(double ring, double tube, int ringSegments, int tubeSegments);
// The boundary of a union of unit cubes at the given integer positions: every
// face between a cube and empty space. Closed; edge-touching cubes are allowed.
IndexedMesh unionOfCubes(const std::vector<Eigen::Vector3i>& cubes);
// All cubes of a block from `lo` to `hi` (inclusive).
std::vector<Eigen::Vector3i> blockOfCubes(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi);
// A unit square sheet (n x n quads), tilted so it is not in a lattice plane.
IndexedMesh openSheet(int n);

// The shapes above by name, for test tables: "sphere" (1280 triangles), "fine sphere"
// (5120), "octahedron", "torus", "cube", "slab" (4x2x1 cubes), "L", "flap" (2x2x2
// cubes and a flat triangle in the plane z = 0), "two boxes" (3^3 and 2^3 cubes
// apart), "sheet", "point" (one degenerate triangle), "bad index", "empty".
IndexedMesh namedShape(const std::string& name);

IndexedMesh withoutTriangles(IndexedMesh mesh, const std::vector<int>& removed);
IndexedMesh scaled(IndexedMesh mesh, double scale, const Eigen::Vector3d& shift);

} // namespace sf::test
