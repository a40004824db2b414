#pragma once
// The element of a hex grid nearest to a point outside all of them: where the
// embedding attaches a skin vertex that no kept cell contains.

#include "mesh/HexGrid.h"
#include "mesh/Lattice.h"

#include <Eigen/Core>
#include <vector>

namespace sf {

class NearestElement {
public:
    // `elementAt`: per lattice cell, its element or -1. Both must outlive this.
    NearestElement(const HexGrid& grid, const std::vector<int>& elementAt);

    // Nearest by the distance from u (lattice coordinates) to the element's box;
    // ties go to the lower element. Exact when an element lies within
    // kExactShells cells; farther away, from a distance field over the lattice,
    // built on first need, which can miss by a few thousandths of a cell.
    int find(const Eigen::Vector3d& u);

    static constexpr int kExactShells = 3;

private:
    int searchShells(const Eigen::Vector3d& u) const;
    int searchField(const Eigen::Vector3d& u);
    void buildField();

    const HexGrid& grid_;
    Lattice lattice_;
    const std::vector<int>& elementAt_;
    std::vector<int> field_; // per lattice cell: the element nearest its centre
};

} // namespace sf
