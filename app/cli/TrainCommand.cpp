// train PROJECT: tandem training of the project's training trajectories in
// worker threads (method.md, pre-computation), progress on stderr, the
// examples stored in the project. Ctrl-C stops within a frame and keeps every
// finished trajectory; `--resume` then trains only what is missing or stale.
#include "CliArgs.h"
#include "Commands.h"
#include "FrameStats.h"
#include "Progress.h"
#include "Report.h"
#include "common/Error.h"
#include "io/ProjectFile.h"
#include "io/ProjectSections.h"
#include "io/TrainingDigest.h"
#include "train/TandemTrainer.h"

#include <algorithm>
#include <atomic>
#include <climits>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <mutex>

namespace sf::cli {
namespace {

std::atomic<bool> gInterrupted{false};
extern "C" void onInterrupt(int) { gInterrupted = true; }

// "K/N" as a share: 0 <= K < N.
TrainingShard shardNamed(const std::string& text) {
    const auto slash = text.find('/');
    TrainingShard shard{-1, 0};
    try {
        std::size_t used = 0;
        if (slash != std::string::npos && slash > 0) {
            shard.index = std::stoi(text.substr(0, slash), &used);
            if (used != slash)
                shard.index = -1;
            shard.count = std::stoi(text.substr(slash + 1), &used);
            if (used != text.size() - slash - 1)
                shard.count = 0;
        }
    } catch (const std::exception&) {
        shard = {-1, 0};
    }
    if (shard.count < 1 || shard.count > kMaxShards || shard.index < 0 || shard.index >= shard.count)
        throw InvalidParameter("--shard", "'" + text + "' is not K/N with 0 <= K < N <= " + std::to_string(kMaxShards));
    return shard;
}

QJsonObject describe(const TrajectoryTraining& t, int kept, bool reused) {
    QJsonArray failed;
    for (const FailedFrame& f : t.failed)
        failed.append(QJsonObject{{"frame", f.frame}, {"relative_residual", f.relativeResidual}});
    std::vector<double> motion;
    for (const TrainingExample& e : t.examples)
        motion.push_back(e.elasticEnergy > 0.0 ? e.kineticEnergy / e.elasticEnergy : 0.0);
    return QJsonObject{{"name", QString::fromStdString(t.trajectory)},
                       {"frames", t.frames},
                       {"contact_frames", t.contactFrames},
                       {"solved_frames", t.solvedFrames},
                       {"examples", kept},
                       {"skipped_similar", t.skippedSimilar},
                       {"skipped_moving", t.skippedMoving},
                       {"skipped_small", t.skippedSmall},
                       {"failed_frames", failed},
                       {"near_share", t.split.nearShare()},
                       {"detail_over_motion", t.split.detailOverMotion()},
                       {"kinetic_over_elastic_median", median(motion)},
                       {"kinetic_over_elastic_max", maximum(motion)},
                       {"abandoned_at", t.abandonedAt},
                       {"reused", reused}};
}

} // namespace

int runTrain(const Args& argv) {
    const CliArgs args(argv, {"threads", "every", "detail-tolerance", "kinetic-ratio", "stamp-radius", "stamp-samples", "frame-iterations", "shard",
                        "out"},
                       {"resume", "json", "quiet"});
    if (args.positional().size() != 1)
        throw UsageError{"train: expects one project (stampforge-cli train PROJECT)"};
    const std::string& path = args.positional()[0];
    Project project = loadProject(path);
    if (!project.coarse || !project.accurate)
        throw InvalidParameter(path, "has no accurate grid yet (stampforge-cli grid " + path + ")");
    TrainingOptions options;
    options.threads = args.wholeParameter(kTrainThreads, int(kTrainThreads.defaultValue));
    options.every = args.wholeParameter(kTrainEvery, int(kTrainEvery.defaultValue));
    options.detailTolerance = args.parameter(kDetailTolerance, options.detailTolerance);
    options.kineticRatio = args.parameter(kKineticRatio, options.kineticRatio);
    options.frameIterations = args.wholeParameter(kTrainFrameIterations, options.frameIterations);
    options.stamps.radius = args.parameter(kStampRadius, options.stamps.radius);
    options.stamps.samples = args.wholeParameter(kStampSamples, options.stamps.samples);
    if (const auto shard = args.value("shard")) {
        options.shard = shardNamed(*shard);
        if (!args.value("out") || *args.value("out") == path)
            throw UsageError{"train: --shard K/N writes a part of the run: give it its own file with --out PART"};
    }
    const std::size_t training = trainableTrajectories(project).size();
    if (training == 0)
        throw InvalidParameter(path, "has no training trajectory (stampforge-cli trajectory " + path +
                                         " --generate grid)");
    const std::uint64_t setup = io::trainingSetupDigest(project, options);
    const std::vector<std::uint64_t> digests = io::trajectoryDigests(project);
    const TrainingSet* previous = project.training ? &*project.training : nullptr;

    // Progress: the frames of every trajectory to train, summed.
    const bool quiet = args.flag("quiet") || args.flag("json");
    qint64 totalFrames = 0; // an upper bound with --resume: the kept ones are not trained again
    const std::vector<std::size_t> trainable = trainableTrajectories(project);
    for (std::size_t o = 0; o < trainable.size(); ++o)
        totalFrames += inShard(options.shard, int(o)) ? project.trajectories[trainable[o]].frameCount() : 0;
    Progress progress("train", int(std::min<qint64>(totalFrames, INT_MAX)), quiet);
    std::mutex progressMutex;
    std::vector<int> done(project.trajectories.size(), 0);
    int doneTotal = 0;
    auto onProgress = [&](const TrainingProgress& p) {
        std::lock_guard<std::mutex> lock(progressMutex);
        doneTotal += p.frame - done[std::size_t(p.job)];
        done[std::size_t(p.job)] = p.frame;
        progress.advance(doneTotal);
    };
    gInterrupted = false;
    auto* before = std::signal(SIGINT, onInterrupt);
    const auto start = std::chrono::steady_clock::now();
    TrainingRun run;
    try {
        run = trainProject(project, options, setup, digests, previous, args.flag("resume"), onProgress,
                           &gInterrupted);
    } catch (...) {
        std::signal(SIGINT, before);
        throw;
    }
    std::signal(SIGINT, before);
    progress.finish();
    const double seconds = msSince(start) / 1000.0;
    project.training = run.set;
    const std::string out = args.value("out").value_or(path);
    saveProject(project, out);

    const std::vector<ExampleRef> kept = selectExamples(run.set, similarityRuleFor(project, options));
    std::vector<int> keptPer(run.set.trajectories.size(), 0);
    for (const ExampleRef& r : kept)
        ++keptPer[std::size_t(r.trajectory)];
    int raw = 0, skipped = 0, failedFrames = 0;
    DetailSplit split;
    QJsonArray list;
    for (std::size_t t = 0; t < run.set.trajectories.size(); ++t) {
        const TrajectoryTraining& r = run.set.trajectories[t];
        raw += int(r.examples.size());
        skipped += r.skippedSimilar + r.skippedMoving + r.skippedSmall;
        failedFrames += int(r.failed.size());
        split += r.split;
        list.append(describe(r, keptPer[t], run.reused[t]));
    }
    skipped += raw - int(kept.size());
    Report report;
    report.set("project", QString::fromStdString(out));
    report.set("examples", qint64(kept.size()));
    report.set("skipped", skipped);
    report.set("stamps", qint64(stampedExamples(run.set, kept)));
    report.set("data_bytes", qint64(io::trainedDataBytes(project)));
    report.set("train_s", seconds);
    report.set("threads", TandemTrainer(project, options).threadCount(std::size_t(std::max(1, run.trained + run.unfinished))));
    report.set("trained_trajectories", run.trained);
    report.set("reused_trajectories", qint64(std::count(run.reused.begin(), run.reused.end(), true)));
    report.set("unfinished_trajectories", run.unfinished);
    report.set("rebaked_trajectories", run.rebaked);
    if (options.shard.count > 1)
        report.set("shard", QString::fromStdString(std::to_string(options.shard.index) + "/" +
                                                   std::to_string(options.shard.count)));
    report.set("failed_frames", failedFrames);
    report.set("near_share", split.nearShare());
    report.set("detail_over_motion", split.detailOverMotion());
    report.set("trajectories", list);
    report.print(args.flag("json"));
    if (run.unfinished > 0) {
        std::fprintf(stderr, "error: %s: interrupted; %d trajectories kept, %d unfinished (train --resume "
                             "trains them)\n", path.c_str(), int(run.set.trajectories.size()), run.unfinished);
        return 1;
    }
    return 0;
}

} // namespace sf::cli
