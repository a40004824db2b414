#include "train/TandemTrainer.h"

#include "common/Error.h"
#include "train/StampBaker.h"
#include "train/TandemSimulation.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

namespace sf {
namespace {

// Energy within this many tool radii of c counts as near the contact.
constexpr double kNearRadii = 2.0;

bool cancelled(const std::atomic<bool>* a, const std::atomic<bool>* b) {
    return (a && a->load()) || (b && b->load());
}

double toolRadiusOf(const Project& project, const Trajectory& trajectory) {
    return trajectory.toolRadius > 0.0 ? trajectory.toolRadius : project.probe.radiusFor(project.skin);
}

} // namespace

SimilarityRule similarityRuleFor(const Project& project, const TrainingOptions& options) {
    SimilarityRule rule = options.similarity;
    if (!(rule.contactDistance > 0.0))
        rule.contactDistance = 0.1 * project.probe.radiusFor(project.skin);
    return rule;
}

TandemTrainer::TandemTrainer(const Project& project, const TrainingOptions& options)
    : project_(project), options_(options) {
    if (!project.coarse || !project.accurate)
        throw InvalidParameter("project", "has no accurate grid yet: build the grids first");
    kTrainThreads.check(options.threads);
    kTrainEvery.check(options.every);
    kDetailTolerance.check(options.detailTolerance);
    kKineticRatio.check(options.kineticRatio);
    kTrainFrameIterations.check(options.frameIterations);
    if (options.shard.count < 1 || options.shard.count > kMaxShards || options.shard.index < 0 ||
        options.shard.index >= options.shard.count)
        throw InvalidParameter("shard", std::to_string(options.shard.index) + "/" + std::to_string(options.shard.count) +
                                            " is not a share: K/N needs 0 <= K < N <= " + std::to_string(kMaxShards));
    checkStampSettings(options.stamps);
}

void rebakeStamps(const Project& project, const StampSettings& settings, TrajectoryTraining& training) {
    const auto it = std::find_if(project.trajectories.begin(), project.trajectories.end(),
                                 [&](const Trajectory& t) { return t.name == training.trajectory; });
    if (it == project.trajectories.end())
        throw InvalidParameter("trajectory", "'" + training.trajectory + "' is not in the project");
    const StampBaker baker(project.skin, settings, toolRadiusOf(project, *it));
    std::vector<Stamp> stamps;
    for (std::size_t i = 0; i < training.examples.size(); ++i) {
        stamps.push_back(baker.bake(training.examples[i]));
        if (training.stamps.size() == training.examples.size())
            stamps.back().edit = training.stamps[i].edit;
    }
    training.stamps = std::move(stamps);
}

int TandemTrainer::threadCount(std::size_t jobs) const {
    const int cores = std::max(1, int(std::thread::hardware_concurrency()));
    const int wanted = options_.threads > 0 ? options_.threads : cores;
    return std::max(1, std::min(wanted, int(jobs)));
}

std::optional<TrajectoryTraining> TandemTrainer::train(const TrainingJob& job, int index,
                                                       const TrainingProgressFn& progress,
                                                       const std::atomic<bool>* cancel,
                                                       const std::atomic<bool>* abort) const {
    const auto start = std::chrono::steady_clock::now();
    const Trajectory& trajectory = *job.trajectory;
    const CoarseSetup& coarse = *project_.coarse;
    AccurateSettings accurate = project_.accurate->settings;
    accurate.threads = 1; // the workers are the parallelism: one thread each, the same sums
    const double radius = toolRadiusOf(project_, trajectory);
    TandemSimulation tandem(coarse.grid, coarse.settings, project_.accurate->grid, accurate,
                            project_.skin, radius, project_.probe.contact, project_.accurate->constraint);
    const SimilarityRule similarity = similarityRuleFor(project_, options_);
    const StampBaker baker(project_.skin, options_.stamps, radius);
    const std::vector<Eigen::Vector3d>& rest = project_.skin.positions;
    const double tolerance = options_.detailTolerance * project_.skin.bounds().diagonal();
    const Eigen::VectorXd& x0 = tandem.coarse().model().restPositions();
    SolveControl control;
    control.cancel = cancel;
    control.iterationBudget = options_.frameIterations;

    TrajectoryTraining out;
    out.trajectory = trajectory.name;
    out.digest = job.digest;
    out.frames = trajectory.frameCount();
    const int frames = trajectory.frameCount();
    // The bar: the first pass is the first tenth of a trajectory's work, the second the rest.
    const auto report = [&](double share, int poseFrame) {
        if (progress)
            progress({index, job.trajectoryIndex, std::min(frames, int(share * frames)), frames, poseFrame, false});
    };
    // What a frame is to training: a contact frame on the `every` schedule is a
    // candidate, or left out when the coarse body is not near rest.
    enum class Kind { Passed, Moving, Candidate };
    int inContact = 0;
    const auto kindOf = [&](const ProbeSimulation& coarseNow) {
        if (coarseNow.contact().vertices.empty() || inContact++ % options_.every != 0)
            return Kind::Passed;
        const CoarseModel& model = coarseNow.model();
        return options_.kineticRatio > 0.0 && model.kineticEnergy() > options_.kineticRatio * model.elasticEnergy()
                   ? Kind::Moving
                   : Kind::Candidate;
    };

    // Whether a state becomes an example is decided on the coarse state alone (its
    // size against the trajectory's largest, its likeness to one kept before), and
    // the accurate model is quasi-static (its equilibrium depends on the held skin
    // only, not on the frames before): so only the kept states are solved, each
    // from the last one solved. Pass 1 steps a coarse model alone along the
    // trajectory for the candidates' largest |u|; pass 2 steps the tandem the same
    // way (the same states: the coarse model is deterministic) and solves the
    // candidates it keeps. Stepping twice costs a coarse run and keeps nothing per
    // frame, however long the trajectory.
    double largest = 0.0;
    {
        ProbeSimulation scout(coarse.grid, coarse.settings, project_.skin, radius, project_.probe.contact);
        for (int f = 0; f < frames; ++f) {
            if (cancelled(cancel, abort))
                return std::nullopt;
            const auto tick = std::chrono::steady_clock::now();
            scout.advance(trajectory.poses[std::size_t(f)]);
            out.coarseSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - tick).count();
            report(0.1 * (f + 1) / frames, f);
            out.contactFrames += !scout.contact().vertices.empty();
            if (kindOf(scout) == Kind::Candidate)
                largest = std::max(largest, (scout.model().positions() - x0).norm());
        }
    }

    inContact = 0;
    int failedInRow = 0;
    for (int f = 0; f < frames; ++f) {
        if (cancelled(cancel, abort))
            return std::nullopt;
        auto tick = std::chrono::steady_clock::now();
        const TandemFrame& frame = tandem.advanceCoarse(trajectory.poses[std::size_t(f)]);
        out.coarseSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - tick).count();
        report(0.1 + 0.9 * (f + 1) / frames, f);
        const Kind kind = kindOf(tandem.coarse());
        out.skippedMoving += kind == Kind::Moving;
        if (kind != Kind::Candidate)
            continue;
        const CoarseModel& model = tandem.coarse().model();
        TrainingExample example;
        example.frame = f;
        example.kineticEnergy = model.kineticEnergy();
        example.elasticEnergy = model.elasticEnergy();
        example.u = model.positions() - x0;
        example.contactPoint = frame.coarse.contactPoint;
        example.contactNormal = frame.coarse.contactNormal;
        if (example.u.norm() < similarity.smallestShare * largest) {
            ++out.skippedSmall;
            continue;
        }
        if (std::any_of(out.examples.begin(), out.examples.end(),
                        [&](const TrainingExample& kept) { return similarStates(kept, example, similarity); })) {
            ++out.skippedSimilar;
            continue;
        }
        tick = std::chrono::steady_clock::now();
        tandem.solveAccurate(control);
        out.accurateSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - tick).count();
        if (frame.accurate.cancelled)
            return std::nullopt;
        if (!frame.accurate.converged) {
            out.failed.push_back({f, frame.accurate.relativeResidual});
            if (++failedInRow == kAbandonAfterFailures) {
                out.abandonedAt = f;
                break;
            }
            continue;
        }
        failedInRow = 0;
        ++out.solvedFrames;
        const Eigen::Vector3d& c = example.contactPoint;
        for (std::size_t j = 0; j < rest.size(); ++j) {
            const double d2 = frame.detail[j].squaredNorm();
            ((rest[j] - c).norm() <= kNearRadii * radius ? out.split.nearEnergy : out.split.farEnergy) += d2;
            out.split.detailSquares += d2;
            out.split.motionSquares += (frame.sa[j] - rest[j]).squaredNorm();
        }
        std::vector<Eigen::Vector3d> kept;
        for (std::size_t j = 0; j < rest.size(); ++j)
            if (frame.detail[j].norm() > tolerance) {
                example.detail.vertices.push_back(int(j));
                kept.push_back(frame.detail[j]);
            }
        example.detail.values = quantise(kept);
        tick = std::chrono::steady_clock::now();
        // Baked from the stored (quantised) detail, so that a re-bake gives the same stamp.
        out.stamps.push_back(baker.bake(example));
        out.stampSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - tick).count();
        out.examples.push_back(std::move(example));
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (progress)
        progress({index, job.trajectoryIndex, frames, frames, std::max(0, frames - 1), true});
    return out;
}

std::vector<std::optional<TrajectoryTraining>> TandemTrainer::run(const std::vector<TrainingJob>& jobs,
                                                                  const TrainingProgressFn& progress,
                                                                  const std::atomic<bool>* cancel) const {
    std::vector<std::optional<TrajectoryTraining>> results(jobs.size());
    std::atomic<int> next{0};
    std::atomic<bool> abort{false};
    std::exception_ptr error;
    std::mutex errorMutex;
    auto work = [&] {
        for (int i = next++; i < int(jobs.size()); i = next++) {
            if (cancelled(cancel, &abort))
                return;
            try {
                results[std::size_t(i)] = train(jobs[std::size_t(i)], i, progress, cancel, &abort);
            } catch (const std::exception& e) {
                std::lock_guard<std::mutex> lock(errorMutex);
                if (!error)
                    error = std::make_exception_ptr(
                        Error("trajectory '" + jobs[std::size_t(i)].trajectory->name + "': " + e.what()));
                abort = true;
                return;
            }
        }
    };
    const int threads = threadCount(jobs.size());
    std::vector<std::thread> workers;
    for (int t = 1; t < threads; ++t)
        workers.emplace_back(work);
    work();
    for (std::thread& w : workers)
        w.join();
    if (error)
        std::rethrow_exception(error);
    return results;
}

TrainingRun trainProject(const Project& project, const TrainingOptions& options,
                         std::uint64_t setupDigest, const std::vector<std::uint64_t>& trajectoryDigests,
                         const TrainingSet* previous, bool resume, const TrainingProgressFn& progress,
                         const std::atomic<bool>* cancel) {
    if (trajectoryDigests.size() != project.trajectories.size())
        throw InvalidParameter("trajectories", "one digest per trajectory is needed");
    const TandemTrainer trainer(project, options);
    const bool sameSetup = previous && previous->setupDigest == setupDigest;
    std::vector<std::optional<TrajectoryTraining>> matching; // per slot: previous's current result
    TrainingRun run;
    run.set.setupDigest = setupDigest;
    run.set.every = options.every;
    run.set.detailTolerance = options.detailTolerance;
    run.set.kineticRatio = options.kineticRatio;
    run.set.frameIterations = options.frameIterations;
    run.set.skinVertices = int(project.skin.positions.size());
    run.set.stampSettings = options.stamps;
    run.set.shardIndex = options.shard.index;
    run.set.shardCount = options.shard.count;
    const bool sameStamps = previous && previous->stampSettings == options.stamps;
    std::vector<TrainingJob> jobs;
    std::vector<std::optional<TrajectoryTraining>> slots; // per training trajectory, in order
    std::vector<bool> slotReused;
    std::vector<int> jobSlot;
    const std::vector<std::size_t> trainable = trainableTrajectories(project);
    for (std::size_t ordinal = 0; ordinal < trainable.size(); ++ordinal) {
        if (!inShard(options.shard, int(ordinal)))
            continue;
        const std::size_t t = trainable[ordinal];
        const Trajectory& trajectory = project.trajectories[t];
        std::optional<TrajectoryTraining> match;
        if (sameSetup)
            for (const TrajectoryTraining& r : previous->trajectories)
                if (r.trajectory == trajectory.name && r.digest == trajectoryDigests[t])
                    match = r;
        std::optional<TrajectoryTraining> done = resume ? match : std::nullopt;
        matching.push_back(std::move(match));
        if (!done) {
            jobSlot.push_back(int(slots.size()));
            jobs.push_back({&trajectory, trajectoryDigests[t], int(t)});
        }
        slotReused.push_back(done.has_value());
        slots.push_back(std::move(done));
    }
    std::vector<std::optional<TrajectoryTraining>> results = trainer.run(jobs, progress, cancel);
    for (std::size_t j = 0; j < jobs.size(); ++j) {
        const auto slot = std::size_t(jobSlot[j]);
        if (results[j]) {
            ++run.trained;
            slots[slot] = std::move(results[j]);
        } else if (matching[slot]) { // not finished again: the result it had stands
            slots[slot] = std::move(matching[slot]);
            slotReused[slot] = true;
        } else {
            ++run.unfinished;
        }
    }
    for (std::size_t i = 0; i < slots.size(); ++i)
        if (slots[i]) {
            if (slotReused[i] && (!sameStamps || slots[i]->stamps.size() != slots[i]->examples.size())) {
                rebakeStamps(project, options.stamps, *slots[i]);
                ++run.rebaked;
            }
            run.set.trajectories.push_back(std::move(*slots[i]));
            run.reused.push_back(slotReused[i]);
        }
    return run;
}

std::vector<std::size_t> trainableTrajectories(const Project& project) {
    std::vector<std::size_t> out;
    for (std::size_t t = 0; t < project.trajectories.size(); ++t)
        if (project.trajectories[t].role == TrajectoryRole::Training && !project.trajectories[t].poses.empty())
            out.push_back(t);
    return out;
}

TrainingSet stillCurrent(TrainingSet set, const Project& project, std::uint64_t setupDigest,
                         const std::vector<std::uint64_t>& trajectoryDigests) {
    if (set.setupDigest != setupDigest) {
        set.trajectories.clear();
        return set;
    }
    std::vector<TrajectoryTraining> kept;
    for (TrajectoryTraining& r : set.trajectories)
        for (std::size_t t = 0; t < project.trajectories.size(); ++t)
            if (project.trajectories[t].name == r.trajectory && project.trajectories[t].role == TrajectoryRole::Training &&
                trajectoryDigests[t] == r.digest) {
                kept.push_back(std::move(r));
                break;
            }
    set.trajectories = std::move(kept);
    return set;
}

} // namespace sf
