#pragma once
// Whether the coarse and the accurate model hold the same part of the skin. A
// skin vertex is held by a model when its embedding rests on that model's fixed
// nodes only (it cannot move). Where one model holds a vertex and the other lets
// it move, the tandem trainer would store the other's motion there as detail.

#include "mesh/Embedding.h"

#include <vector>

namespace sf {

// A vertex whose weights on free nodes sum (in absolute value) to at most this
// is held: it moves by at most this fraction of the free nodes' motion.
inline constexpr double kHeldFreeWeight = 1e-6;

// Above this fraction of the skin's vertices, the tandem trainer refuses the
// set-up; any mismatch at all is reported by the grid build as a warning. The
// room is for vertices lying on a support's boundary, or outside both grids.
inline constexpr double kSupportMismatchLimit = 0.01;

// 1 for each embedded point held by `fixedNodes`.
std::vector<char> heldPoints(const Embedding& embedding, const std::vector<int>& fixedNodes);

// The fraction of the points held in one model but not in the other (0: the
// supports agree). Both embeddings are of the same points (else Error).
double supportMismatch(const Embedding& coarse, const std::vector<int>& coarseFixed,
                       const Embedding& accurate, const std::vector<int>& accurateFixed);

} // namespace sf
