#pragma once
// Folding the parts of a sharded training run (train --shard K/N on a Slurm
// job array) into one training set, the same as one run on one machine
// would have made: every part of one run (the same set-up, options and N),
// each share once, each with the results of exactly its share's trajectories
// as the project has them now. Anything else is refused, naming the part.

#include "project/Project.h"

#include <cstdint>
#include <string>
#include <vector>

namespace sf {

struct TrainingPart {
    std::string name; // the part's file, for errors
    TrainingSet set;
};

// `setupDigest`: the project's set-up digest for the parts' options;
// `trajectoryDigests`: per project trajectory. Throws InvalidParameter
// naming the part (or the parts) at fault.
TrainingSet mergeShards(const Project& project, std::uint64_t setupDigest,
                        const std::vector<std::uint64_t>& trajectoryDigests, const std::vector<TrainingPart>& parts);

} // namespace sf
