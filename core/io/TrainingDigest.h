#pragma once
// What a training result was made from, as 64-bit digests, so that a result
// whose inputs changed shows as stale and a resumed run keeps only current
// ones: the set-up (the skin, both grids with their materials and supports,
// the probe, the training options) and each trajectory (its poses, frame time
// and tool). Taken from the project file's own encoding of those sections, so
// every stored field counts; the accurate solver's thread count does not (the
// trainer runs it on one thread per worker).

#include "project/Project.h"
#include "train/TandemTrainer.h"

#include <cstdint>
#include <vector>

namespace sf::io {

std::uint64_t trainingSetupDigest(const Project& project, const TrainingOptions& options);
std::uint64_t trajectoryDigest(const Trajectory& trajectory);
std::vector<std::uint64_t> trajectoryDigests(const Project& project);

// Whether the project's training data was made from another set-up (with the
// options it was trained with) or from trajectories the project no longer has
// as they were. False without training data.
bool trainingIsStale(const Project& project);

} // namespace sf::io
