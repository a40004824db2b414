#pragma once
// How kept lattice cells hang together. Elements of the FEM share forces only
// through shared nodes, so two cells meeting at an edge or a corner make a
// hinge the coarse model cannot hold; face adjacency is what connects.

#include "mesh/Lattice.h"

#include <vector>

namespace sf {

// Drops cells that touch another kept cell only along an edge or at a corner
// (no face-connected path between the two inside their common 2x2x2 block),
// the one with fewer face neighbours of each such pair, until none is left.
// Returns how many cells it dropped.
int dropWeakConnections(const Lattice& lattice, std::vector<char>& kept);

struct CellComponents {
    std::vector<int> label; // per lattice cell: component, or -1 if not kept
    std::vector<int> sizes; // cells per component, numbered in lattice order
};

// Face-connected components of the kept cells.
CellComponents faceComponents(const Lattice& lattice, const std::vector<char>& kept);

// Keeps only the largest component (the first in lattice order on a tie).
// Returns how many cells it dropped.
int keepLargestComponent(const CellComponents& components, std::vector<char>& kept);

} // namespace sf
