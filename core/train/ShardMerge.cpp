#include "train/ShardMerge.h"

#include "common/Error.h"
#include "train/TandemTrainer.h"

#include <algorithm>

namespace sf {
namespace {

bool sameRun(const TrainingSet& a, const TrainingSet& b) {
    return a.setupDigest == b.setupDigest && a.every == b.every && a.detailTolerance == b.detailTolerance &&
           a.kineticRatio == b.kineticRatio && a.frameIterations == b.frameIterations && a.skinVertices == b.skinVertices && a.stampSettings == b.stampSettings &&
           a.shardCount == b.shardCount;
}

std::string share(const TrainingSet& set) {
    return std::to_string(set.shardIndex) + "/" + std::to_string(set.shardCount);
}

} // namespace

TrainingSet mergeShards(const Project& project, std::uint64_t setupDigest,
                        const std::vector<std::uint64_t>& trajectoryDigests, const std::vector<TrainingPart>& parts) {
    if (parts.empty())
        throw InvalidParameter("merge", "no part to merge");
    const TrainingSet& first = parts.front().set;
    for (const TrainingPart& part : parts) {
        if (part.set.shardCount < 2)
            throw InvalidParameter(part.name, "is not a part of a sharded training run (train --shard K/N --out PART)");
        if (part.set.setupDigest != setupDigest)
            throw InvalidParameter(part.name, "was trained for another project or another set-up (its set-up "
                                              "digest differs from this project's)");
        if (!sameRun(part.set, first))
            throw InvalidParameter(part.name, "is of another run than " + parts.front().name +
                                                  " (other options or another shard count)");
    }
    const int n = first.shardCount;
    std::vector<const TrainingPart*> byShard(std::size_t(n), nullptr);
    for (const TrainingPart& part : parts) {
        const TrainingPart*& slot = byShard[std::size_t(part.set.shardIndex)];
        if (slot)
            throw InvalidParameter("merge", slot->name + " and " + part.name + " are both shard " + share(part.set));
        slot = &part;
    }
    std::string missing;
    int absent = 0;
    for (int k = 0; k < n; ++k)
        if (!byShard[std::size_t(k)]) {
            if (absent++ < 20)
                missing += (missing.empty() ? "" : ", ") + std::to_string(k);
        }
    if (absent > 0)
        throw InvalidParameter("merge", (absent == 1 ? "shard " + missing + " of " + std::to_string(n) + " is missing"
                                                     : std::to_string(absent) + " shards of " + std::to_string(n) +
                                                           " are missing: " + missing + (absent > 20 ? ", ..." : "")));

    TrainingSet merged = first;
    merged.shardIndex = 0;
    merged.shardCount = 1;
    merged.trajectories.clear();
    std::vector<std::size_t> used(std::size_t(n), 0);
    const std::vector<std::size_t> trainable = trainableTrajectories(project);
    for (std::size_t ordinal = 0; ordinal < trainable.size(); ++ordinal) {
        const Trajectory& t = project.trajectories[trainable[ordinal]];
        const TrainingPart& part = *byShard[ordinal % std::size_t(n)];
        const auto it = std::find_if(part.set.trajectories.begin(), part.set.trajectories.end(),
                                     [&](const TrajectoryTraining& r) { return r.trajectory == t.name; });
        if (it == part.set.trajectories.end())
            throw InvalidParameter(part.name, "has no result for trajectory '" + t.name +
                                                  "' of its share: the shard did not finish (run it again with "
                                                  "--resume), or the project's training trajectories are not those "
                                                  "the run was given");
        if (it->digest != trajectoryDigests[trainable[ordinal]])
            throw InvalidParameter(part.name, "trained trajectory '" + t.name + "' as it was before it changed");
        merged.trajectories.push_back(*it);
        ++used[ordinal % std::size_t(n)];
    }
    for (int k = 0; k < n; ++k)
        if (used[std::size_t(k)] != byShard[std::size_t(k)]->set.trajectories.size())
            throw InvalidParameter(byShard[std::size_t(k)]->name,
                                   "holds results of trajectories that are not its share's in this project");
    return merged;
}

} // namespace sf
