#pragma once
// A project ready to train, built in code: the skin, a coarse grid of
// `coarseCells` along its longest axis held at its bottom slab, and the
// accurate grid nested in it `nesting` times as fine (twice unless said) with
// the same supports and material (for the trainer's tests, the GUI's training
// tests and bench_train).

#include "project/Project.h"

namespace sf::test {

Project heldProject(IndexedMesh skin, int coarseCells, int nesting = 2);

} // namespace sf::test
