#pragma once
// Tandem training (method.md, pre-computation steps 1-4): each training
// trajectory drives the coarse model dynamically; on every k-th frame in
// contact the accurate model solves quasi-statically in tandem, and the frame
// becomes an example unless it adds nothing new (ExampleSelection.h) or the
// coarse body is far from rest. Frames without contact are stepped coarsely
// only. Trajectories train in parallel on worker threads, each in a fresh
// tandem simulation whose accurate solve runs on its worker alone, so the
// results are bit-identical whatever the thread count and whichever
// trajectory finishes first.

#include "common/Parameter.h"
#include "project/Project.h"
#include "train/ExampleSelection.h"
#include "train/TrainingSet.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace sf {

inline constexpr ParameterInfo kTrainEvery{
    .key = "every",
    .label = "Solve every",
    .unit = "frames",
    .minimum = 1,
    .maximum = 1e6,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 1,
    .tooltip = "Every k-th frame in contact is a candidate example; the frames between are "
               "stepped coarsely only. The accurate model solves only the candidates kept."};
inline constexpr ParameterInfo kTrainThreads{
    .key = "threads",
    .label = "Threads",
    .unit = "",
    .minimum = 0,
    .maximum = 256,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 0,
    .tooltip = "Trajectories trained at once, each on its own worker thread; 0: one per core."};
inline constexpr ParameterInfo kDetailTolerance{
    .key = "detail_tolerance",
    .label = "Detail tolerance",
    .unit = "of the diagonal",
    .minimum = 0.0,
    .maximum = 1.0,
    .minimumIncluded = true,
    .maximumIncluded = false,
    .defaultValue = 1e-4,
    .tooltip = "An example keeps the detail of the skin vertices where it exceeds this fraction "
               "of the skin's bounding-box diagonal."};
inline constexpr ParameterInfo kKineticRatio{
    .key = "kinetic_ratio",
    .label = "Most motion",
    .unit = "of the elastic energy",
    .minimum = 0.0,
    .maximum = 1e9,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 0.25,
    .tooltip = "A frame becomes an example only while the coarse body's kinetic energy is at most "
               "this fraction of its elastic energy: the quasi-static accurate model has no "
               "inertia, so the detail of a swinging body would hold the swing. 0: keep all."};

// Normal frames converge in 4-15 Newton iterations (Wuson, bumpy capsule);
// a frame the accurate model cannot follow (a tool that starts inside another
// part of an open mesh) took 13 s of halved load steps each, unbounded.
inline constexpr ParameterInfo kTrainFrameIterations{
    .key = "frame_iterations",
    .label = "Newton budget",
    .unit = "iterations per frame",
    .minimum = 0,
    .maximum = 1e6,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 200,
    .tooltip = "Newton iterations an accurate solve may take in one frame (all its load steps); "
               "past them the frame is reported as failed. 0: no limit."};
// A trajectory stops training after this many failed frames in a row,
// keeping what it has (the accurate model has lost the coarse one).
inline constexpr int kAbandonAfterFailures = 5;

// One share of the training trajectories (TrainingSet::shardIndex).
struct TrainingShard {
    int index = 0, count = 1;
    bool operator==(const TrainingShard&) const = default;
};
inline constexpr int kMaxShards = 100000;

struct TrainingOptions {
    int threads = 0; // 0: one per core
    int every = 1;
    double detailTolerance = kDetailTolerance.defaultValue;
    double kineticRatio = kKineticRatio.defaultValue;
    int frameIterations = int(kTrainFrameIterations.defaultValue);
    SimilarityRule similarity; // contactDistance 0: a tenth of the project's tool radius
    StampSettings stamps;      // not part of the set-up: a change re-bakes, it does not retrain
    TrainingShard shard;       // not part of the set-up either: which trajectories this run trains
    bool operator==(const TrainingOptions&) const = default;
};

// The rule examples are kept by: the options', its contact distance a tenth
// of the project's probe radius unless they set one.
SimilarityRule similarityRuleFor(const Project& project, const TrainingOptions& options);

// Reported from the worker threads (the callback must be thread-safe): job's
// frames done of its frames; finished once its result is in. `trajectory` is
// the job's (TrainingJob::trajectoryIndex).
struct TrainingProgress {
    int job = 0;
    int trajectory = -1;
    // The work done of the trajectory's, in frames: the coarse pass is its first tenth,
    // the accurate solves the rest.
    int frame = 0, frames = 0;
    // The trajectory's frame being worked on: the coarse pass's, then each solve's.
    int poseFrame = 0;
    bool finished = false;
};
using TrainingProgressFn = std::function<void(const TrainingProgress&)>;

struct TrainingJob {
    const Trajectory* trajectory = nullptr;
    std::uint64_t digest = 0; // stored with its result
    int trajectoryIndex = -1; // into the project's trajectories (trainProject sets it)
};

class TandemTrainer {
public:
    // Throws InvalidParameter for a project without both grids or bad options.
    TandemTrainer(const Project& project, const TrainingOptions& options);

    // Trains each job (in parallel); the results in job order, nullopt for
    // those the cancel flag stopped before they finished (within a frame).
    // An error in one trajectory stops the others within a frame and is
    // thrown, naming the trajectory.
    std::vector<std::optional<TrajectoryTraining>> run(const std::vector<TrainingJob>& jobs,
                                                       const TrainingProgressFn& progress,
                                                       const std::atomic<bool>* cancel) const;
    // One trajectory, on the calling thread; `abort` is a second flag that stops it.
    std::optional<TrajectoryTraining> train(const TrainingJob& job, int index,
                                            const TrainingProgressFn& progress,
                                            const std::atomic<bool>* cancel,
                                            const std::atomic<bool>* abort = nullptr) const;

    int threadCount(std::size_t jobs) const;

private:
    const Project& project_;
    TrainingOptions options_;
};

// The project's training trajectories trained into `previous`'s place:
// with `resume`, the results of `previous` whose set-up and trajectory
// digests still match are kept and the other training trajectories trained;
// without, all are trained. A kept result whose stamps were baked with other
// stamp settings, or not at all, is baked again (keeping the stamps' edits). `trajectoryDigests` per project trajectory. A
// cancelled run returns what finished, and for the trajectories it did not
// finish the matching results of `previous` (a later run resumes with the rest).
struct TrainingRun {
    TrainingSet set;
    std::vector<bool> reused; // per trajectory of the set: kept from `previous`
    int trained = 0, unfinished = 0;
    int rebaked = 0; // kept trajectories whose stamps were baked again
};
// Bakes the stamps of `training`'s examples afresh with `settings`, keeping
// the edits of the stamps it had when there was one per example.
void rebakeStamps(const Project& project, const StampSettings& settings, TrajectoryTraining& training);

TrainingRun trainProject(const Project& project, const TrainingOptions& options,
                         std::uint64_t setupDigest, const std::vector<std::uint64_t>& trajectoryDigests,
                         const TrainingSet* previous, bool resume, const TrainingProgressFn& progress,
                         const std::atomic<bool>* cancel);

// The project's trajectories that training trains (training ones with
// poses), by index, in order: a trajectory's ordinal is its place here.
std::vector<std::size_t> trainableTrajectories(const Project& project);

// Whether the trajectory of this ordinal is in `shard`'s share.
inline bool inShard(const TrainingShard& shard, int ordinal) { return ordinal % shard.count == shard.index; }

// The part of `set` still current for a project whose set-up and
// trajectories now have these digests (say, after edits made while it
// trained): nothing if the set-up changed, else the results of the
// trajectories that are still training trajectories of the digest trained.
TrainingSet stillCurrent(TrainingSet set, const Project& project, std::uint64_t setupDigest,
                         const std::vector<std::uint64_t>& trajectoryDigests);

} // namespace sf
