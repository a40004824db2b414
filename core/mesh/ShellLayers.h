#pragma once
// How deep each element of a grid lies below the object's surface, in cells:
// 0 for an element with a face open to the outside, 1 for its inner neighbours,
// and so on (face steps). A layered material (a stiffer shell over a soft core,
// one cause of the wrinkles and bulges the method captures) is read off it.

#include "mesh/HexGrid.h"

#include <vector>

namespace sf {

std::vector<int> surfaceDepths(const HexGrid& grid);

// Per-element Young's moduli of a shell `thickness` thick (m; the elements whose
// centre lies within it, at least the outermost layer when thickness > 0) that is
// `stiffness` times the core's `coreModulus`. Empty when thickness is 0 or
// stiffness is 1: the material is homogeneous.
std::vector<double> layeredYoungsModuli(const HexGrid& grid, double coreModulus,
                                        double thickness, double stiffness);

} // namespace sf
