// accurate PROJECT: the coarse and the accurate model in tandem along a probe
// trajectory (method.md, pre-computation steps 1-3), reporting the accurate
// solves and the detail d = sa - sc they give.
#include "AccurateOptions.h"
#include "CliArgs.h"
#include "Commands.h"
#include "FrameStats.h"
#include "Progress.h"
#include "Report.h"
#include "TrajectoryChoice.h"

#include "common/Error.h"
#include "io/ProjectFile.h"
#include "train/TandemSimulation.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace sf::cli {
namespace {

// A frame that did not converge, as its solve left it: how far from the
// tolerance and after how much work, so a user can tell a nearly converged
// frame (raise --newton-max-iterations) from a hopeless one.
struct FailedFrame {
    int frame = 0;
    double relativeResidual = 0.0;
    int newtonIterations = 0;
    double loadFraction = 0.0; // of the frame's change kept
};

struct Totals {
    std::vector<double> solveMs, iterations;
    std::vector<FailedFrame> failed;
    double maxDetail = 0.0, maxConstraintError = 0.0, maxResidual = 0.0;
    ContactSpan contact;
    int maxConstraintVertices = 0;
    bool finite = true;
};

void add(Totals& t, int index, const TandemFrame& f) {
    const AccurateSolveStats& s = f.accurate;
    t.solveMs.push_back(s.milliseconds);
    t.iterations.push_back(s.newtonIterations);
    if (!s.converged)
        t.failed.push_back({index, s.relativeResidual, s.newtonIterations, s.loadFraction});
    t.maxResidual = std::max(t.maxResidual, s.relativeResidual);
    t.maxConstraintError = std::max(t.maxConstraintError, s.maxConstraintErrorRelative);
    t.contact.add(index, !f.contactVertices.empty(), f.coarse.touchedArea);
    t.maxConstraintVertices = std::max(t.maxConstraintVertices, int(f.constraintVertices.size()));
    for (std::size_t i = 0; i < f.sa.size(); ++i) {
        t.finite = t.finite && f.sa[i].allFinite() && f.sc[i].allFinite();
        t.maxDetail = std::max(t.maxDetail, f.detail[i].norm());
    }
    t.finite = t.finite && f.coarse.finite;
}

// stderr lists this many failed frames in full; a long failing run would
// otherwise bury the summary.
constexpr std::size_t kFramesListed = 20;

std::string frameList(const std::vector<FailedFrame>& frames) {
    std::string text;
    for (std::size_t i = 0; i < frames.size() && i < kFramesListed; ++i)
        text += (i ? ", " : "") + std::to_string(frames[i].frame);
    return frames.size() > kFramesListed ? text + ", ..." : text;
}

void reportFailures(const std::string& path, const std::vector<FailedFrame>& frames,
                    int frameCount) {
    std::fprintf(stderr,
                 "error: %s: %zu of %d frames did not converge (frames %s); each kept its last "
                 "converged state\n",
                 path.c_str(), frames.size(), frameCount, frameList(frames).c_str());
    for (std::size_t i = 0; i < frames.size() && i < kFramesListed; ++i)
        std::fprintf(stderr,
                     "  frame %d: relative residual %.3g after %d Newton iteration%s; kept load "
                     "fraction %.3g\n",
                     frames[i].frame, frames[i].relativeResidual, frames[i].newtonIterations,
                     frames[i].newtonIterations == 1 ? "" : "s", frames[i].loadFraction);
    if (frames.size() > kFramesListed)
        std::fprintf(stderr, "  ... and %zu more (all in the JSON report's failed_frame_details)\n",
                     frames.size() - kFramesListed);
}

QJsonArray failedFrameDetails(const std::vector<FailedFrame>& frames) {
    QJsonArray details;
    for (const FailedFrame& f : frames)
        details.append(QJsonObject{{"frame", f.frame},
                                   {"relative_residual", f.relativeResidual},
                                   {"newton_iterations", f.newtonIterations},
                                   {"load_fraction", f.loadFraction}});
    return details;
}

} // namespace

int runAccurate(const Args& argv) {
    std::set<std::string> options = accurateSolverOptions();
    options.insert({"trajectory", "frames", "depth", "radius", "friction"});
    const CliArgs args(argv, options, {"json", "quiet"});
    if (args.positional().size() != 1)
        throw UsageError{"accurate: expects one project (stampforge-cli accurate PROJECT)"};
    const std::string& path = args.positional()[0];
    const Project project = loadProject(path);
    if (!project.coarse || !project.accurate)
        throw InvalidParameter(path, "has no accurate grid yet (stampforge-cli grid " + path + ")");
    const CoarseSetup& coarse = *project.coarse;
    const AccurateSettings settings = solverSettingsFrom(args, project.accurate->settings);
    const double givenRadius = radiusOption(args, project.probe.radiusFor(project.skin));
    ContactSettings contact = project.probe.contact;
    contact.friction = args.parameter(kFriction, contact.friction);
    const Trajectory trajectory =
        chooseTrajectory(project, args, givenRadius, coarse.settings.timeStep);
    const double radius = toolRadiusFor(trajectory, args, givenRadius);
    const TandemConstraint constraint = constraintFrom(args, project.accurate->constraint);
    TandemSimulation tandem(coarse.grid, coarse.settings, project.accurate->grid, settings,
                            project.skin, radius, contact, constraint);

    // The two skins before any load: equal when both embeddings reproduce the
    // skin (Embedding.h), else the difference would be stored as detail.
    std::vector<Eigen::Vector3d> coarseRest, accurateRest;
    tandem.coarse().skinPositions(coarseRest);
    tandem.accurate().skinPositions(accurateRest);
    double restDetail = 0.0;
    for (std::size_t j = 0; j < coarseRest.size(); ++j)
        restDetail = std::max(restDetail, (accurateRest[j] - coarseRest[j]).norm());

    Progress progress("accurate", trajectory.frameCount(), args.flag("quiet") || args.flag("json"));
    Totals totals;
    tandem.run(trajectory, [&](int i, const TandemFrame& f) {
        add(totals, i, f);
        progress.advance(i + 1);
    });
    progress.finish();

    Report report;
    report.set("frames", trajectory.frameCount());
    report.set("trajectory", QString::fromStdString(trajectory.name));
    report.set("up", QString::fromStdString(formatUpAxis(project.up)));
    report.set("accurate_elements", project.accurate->grid.elementCount());
    // The scene's gravity, acting on both models only when both have it.
    report.set("gravity", coarse.settings.gravityEnabled); // TandemSimulation: the accurate's too
    report.set("rest_detail_relative", restDetail / project.skin.bounds().diagonal());
    report.set("threads", tandem.accurate().threadCount());
    report.set("solve_ms", median(totals.solveMs));
    report.set("solve_max_ms", maximum(totals.solveMs));
    double iterationSum = 0.0;
    for (double n : totals.iterations)
        iterationSum += n;
    report.set("newton_iterations", iterationSum);
    report.set("newton_iterations_median", median(totals.iterations));
    report.set("newton_iterations_max", maximum(totals.iterations));
    report.set("newton_tolerance", settings.newtonTolerance);
    report.set("converged_frames", trajectory.frameCount() - int(totals.failed.size()));
    QJsonArray failed;
    for (const FailedFrame& f : totals.failed)
        failed.append(f.frame);
    report.set("failed_frames", failed);
    report.set("failed_frame_details", failedFrameDetails(totals.failed));
    report.set("max_relative_residual", totals.maxResidual);
    reportContact(report, totals.contact);
    report.set("max_constraint_error_cells", totals.maxConstraintError);
    report.set("constraint", regionName(constraint.region));
    report.set("max_constraint_vertices", totals.maxConstraintVertices);
    report.set("max_detail", totals.maxDetail);
    report.set("max_detail_relative", totals.maxDetail / project.skin.bounds().diagonal());
    report.set("all_finite", totals.finite);
    report.print(args.flag("json"));
    if (!totals.failed.empty()) {
        reportFailures(path, totals.failed, trajectory.frameCount());
        return 1;
    }
    return totals.finite ? 0 : 1;
}

} // namespace sf::cli
