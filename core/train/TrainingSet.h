#pragma once
// What tandem training keeps (method.md, pre-computation step 4): per kept
// frame an example, the coarse displacement u = xc - xc(0), the detail
// d = sa - sc on the skin (sparse: the vertices where it exceeds a tolerance),
// the contact point c on the reference skin, its normal, and where it came
// from; and per example its stamp (Stamp.h). Results are kept per training trajectory, with a digest of what made
// them, so that a cancelled run resumes with the trajectories it did not
// finish and a changed set-up shows as stale.

#include "train/QuantisedVectors.h"
#include "train/Stamp.h"

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace sf {

struct SparseDetail {
    std::vector<int> vertices; // sorted skin vertex indices
    QuantisedVectors values;   // d at those vertices
    bool operator==(const SparseDetail&) const = default;
};

struct TrainingExample {
    int frame = 0;      // of its trajectory
    Eigen::VectorXd u;  // 3 Nc
    SparseDetail detail;
    Eigen::Vector3d contactPoint = Eigen::Vector3d::Zero();  // c, reference space, on the skin
    Eigen::Vector3d contactNormal = Eigen::Vector3d::Zero(); // outward, reference space
    double kineticEnergy = 0.0; // of the coarse model in that frame, J
    double elasticEnergy = 0.0; // ... and its elastic energy
    bool operator==(const TrainingExample& o) const {
        return frame == o.frame && u == o.u && detail == o.detail && contactPoint == o.contactPoint &&
               contactNormal == o.contactNormal && kineticEnergy == o.kineticEnergy &&
               elasticEnergy == o.elasticEnergy;
    }
};

// Where d lies: its energy (sum |d_j|^2) within two tool radii of c and
// beyond, and rms |d| against the rms of the accurate skin's own motion, over
// a trajectory's solved frames.
struct DetailSplit {
    double nearEnergy = 0.0, farEnergy = 0.0; // m^2, summed over the solved frames
    double detailSquares = 0.0, motionSquares = 0.0; // sum |d|^2 and sum |sa - s|^2
    double nearShare() const {
        const double all = nearEnergy + farEnergy;
        return all > 0.0 ? nearEnergy / all : 0.0;
    }
    double detailOverMotion() const { return motionSquares > 0.0 ? std::sqrt(detailSquares / motionSquares) : 0.0; }
    DetailSplit& operator+=(const DetailSplit& o) {
        nearEnergy += o.nearEnergy;
        farEnergy += o.farEnergy;
        detailSquares += o.detailSquares;
        motionSquares += o.motionSquares;
        return *this;
    }
    bool operator==(const DetailSplit&) const = default;
};

struct FailedFrame {
    int frame = 0;
    double relativeResidual = 0.0;
    bool operator==(const FailedFrame&) const = default;
};

struct TrajectoryTraining {
    std::string trajectory;    // its name
    std::uint64_t digest = 0;  // of the trajectory and the set-up it was trained with
    std::vector<TrainingExample> examples; // kept frames, in frame order
    std::vector<Stamp> stamps;             // one per example, once baked
    // Each contact frame on the `every` schedule is one of: skipped (moving, small or
    // similar, all judged on the coarse state before any accurate solve), solved (and
    // kept as an example), or failed (its solve did not converge); training stops at
    // abandonedAt.
    int frames = 0, contactFrames = 0, solvedFrames = 0;
    int skippedSimilar = 0; // frames like an example kept before them
    int skippedMoving = 0;  // frames whose coarse model was far from rest
    int skippedSmall = 0;   // frames whose |u| was well below the trajectory's largest
    std::vector<FailedFrame> failed;
    int abandonedAt = -1; // the frame after which it stopped: kAbandonAfterFailures failed in a row
    DetailSplit split;
    // Wall times (not compared, not saved: they vary): in all, and of its
    // stages, the coarse steps, the accurate solves and the stamp baking.
    double seconds = 0.0, coarseSeconds = 0.0, accurateSeconds = 0.0, stampSeconds = 0.0;
    bool operator==(const TrajectoryTraining& o) const {
        return trajectory == o.trajectory && digest == o.digest && examples == o.examples &&
               stamps == o.stamps && frames == o.frames && contactFrames == o.contactFrames && solvedFrames == o.solvedFrames &&
               skippedSimilar == o.skippedSimilar && skippedMoving == o.skippedMoving && skippedSmall == o.skippedSmall &&
               failed == o.failed && abandonedAt == o.abandonedAt && split == o.split;
    }
};

struct TrainingSet {
    std::uint64_t setupDigest = 0; // of the skin, grids, materials, supports, probe and the options below
    // The options it was trained with (TrainingOptions): the digest's part.
    int every = 1;
    double detailTolerance = 0.0, kineticRatio = 0.0;
    int frameIterations = 0; // the Newton budget per frame; 0: none (files of before it)
    int skinVertices = 0; // of the skin then: the details' indices are below it
    StampSettings stampSettings; // the stamps were baked with (a re-bake needs no training)
    // A part of a sharded run (train --shard K/N) holds the results of the
    // training trajectories whose ordinal among them, in project order, is K
    // modulo N; a whole set is part 0 of 1.
    int shardIndex = 0, shardCount = 1;
    std::vector<TrajectoryTraining> trajectories; // in the project's order of training trajectories
    bool operator==(const TrainingSet&) const = default;
};

} // namespace sf
