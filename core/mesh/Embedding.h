#pragma once
// The skin embedded in a hex grid: each skin vertex is a trilinear combination
// of the 8 nodes of its cell, so the skin follows the grid, skin = A * nodes
// (method.md: Ac for the coarse grid, Aa for the accurate one).

#include "mesh/HexGrid.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstdint>
#include <vector>

namespace sf {

struct Embedding {
    Eigen::SparseMatrix<double, Eigen::RowMajor> weights; // points x nodes, <= 8 per row
    std::vector<int> elementOf;                           // element each point is attached to
    // 1 for a point outside every element: it is attached to the nearest element
    // with its local coordinates clamped to [0,1]^3, so the weights reproduce the
    // nearest point of that element rather than the point itself.
    std::vector<char> clamped;
    int clampedCount = 0;
};

// Throws Error if the grid has no element.
Embedding embedPoints(const std::vector<Eigen::Vector3d>& points, const HexGrid& grid);

// The grid's nodes as rows: embedding.weights * nodeMatrix(grid) are the points.
Eigen::MatrixX3d nodeMatrix(const HexGrid& grid);

struct AffineErrorReport {
    double maxRelativeError = 0.0; // over the embedded points, / the points' bbox diagonal
    int embeddedPoints = 0;
    int clampedPoints = 0; // left out: their weights reproduce another point
};

// Trilinear weights reproduce affine maps exactly: moves the grid's nodes by a
// random affine map (seeded, so repeatable) and measures how far the embedded
// points land from the map applied to the points themselves. Should be ~1e-15.
AffineErrorReport embeddingAffineError(const std::vector<Eigen::Vector3d>& points,
                                       const HexGrid& grid, const Embedding& embedding,
                                       std::uint32_t seed = 1);

} // namespace sf
