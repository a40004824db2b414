// grid PROJECT and simulate PROJECT: building the coarse model and running it
// along a probe trajectory.
#include "AccurateOptions.h"
#include "CliArgs.h"
#include "CoarseOptions.h"
#include "Commands.h"
#include "FrameStats.h"
#include "Progress.h"
#include "Report.h"
#include "TrajectoryChoice.h"

#include "common/Error.h"
#include "io/ProjectFile.h"
#include "mesh/Embedding.h"
#include "sim/contact/ProbeSimulation.h"
#include "sim/fem/Gravity.h"
#include "sim/fem/SupportAgreement.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace sf::cli {
namespace {

// Pieces are the user's to know about: kept silently, they would surprise.
void checkComponents(const GridReport& report, const HexGridOptions& options) {
    if (report.components <= 1)
        return;
    if (!options.keepLargestComponent)
        throw InvalidParameter("grid", "falls apart into " + std::to_string(report.components) +
                                           " pieces; use more cells, or leave out "
                                           "--keep-all-components to keep the largest");
    std::fprintf(stderr, "warning: the grid fell apart into %d pieces; kept the largest\n",
                 report.components);
}

CoarseSetup buildCoarseSetup(const Project& project, const CliArgs& args, GridReport& report) {
    CoarseSetup setup = project.coarse.value_or(CoarseSetup{});
    setup.gridOptions = gridOptionsFrom(args, setup.gridOptions);
    HexGridResult built = buildHexGrid(project.skin, setup.gridOptions);
    report = built.report;
    checkComponents(report, setup.gridOptions);
    if (built.grid.elementCount() != setup.grid.elementCount())
        setup.settings.youngsModuli.clear(); // per-element values belonged to the old grid
    setup.grid = std::move(built.grid);
    setup.supports = supportsFrom(args, setup.supports);
    setup.settings = settingsFrom(args, setup.settings);
    setup.settings.gravity = gravityFor(project.up);
    setup.settings.fixedNodes = heldNodes(setup.grid, setup.supports, setup.grid, project.up);
    setup.settings.validate(setup.grid);
    return setup;
}

} // namespace

int runGrid(const Args& argv) {
    std::set<std::string> options = coarseValueOptions();
    options.merge(accurateGridOptions());
    options.insert("out");
    std::set<std::string> flags = coarseFlags();
    flags.insert({"json", "quiet"});
    const CliArgs args(argv, options, flags);
    if (args.positional().size() != 1)
        throw UsageError{"grid: expects one project (stampforge-cli grid PROJECT [--cells N])"};
    const std::string& path = args.positional()[0];
    Project project = loadProject(path);
    const auto start = std::chrono::steady_clock::now();
    GridReport gridReport;
    CoarseSetup setup = buildCoarseSetup(project, args, gridReport);
    const double gridMs = msSince(start);
    const Embedding embedding = embedPoints(project.skin.positions, setup.grid);
    const AffineErrorReport affine = embeddingAffineError(project.skin.positions, setup.grid, embedding);
    const auto accurateStart = std::chrono::steady_clock::now();
    const AccurateRequest accurateRequest = accurateRequestFrom(args, project, setup);
    const AccurateSetup accurate = buildAccurateSetup(project.skin, project.up, setup, accurateRequest);
    const double accurateGridMs = msSince(accurateStart);
    const int accurateCells = accurate.gridOptions.cellsAlongLongestAxis;
    if (accurateRequest.gridOptions.cellsAlongLongestAxis != accurateCells && !args.flag("quiet"))
        std::fprintf(stderr,
                     "note: the accurate grid nests in the coarse one (%d cells along the longest "
                     "axis): %d accurate cells, %d per coarse cell, rather than %d\n",
                     setup.grid.cellCounts.maxCoeff(), accurateCells,
                     accurateCells / setup.grid.cellCounts.maxCoeff(),
                     accurateRequest.gridOptions.cellsAlongLongestAxis);
    const Embedding accurateEmbedding = embedPoints(project.skin.positions, accurate.grid);
    for (const auto& [grid, e] :
         {std::pair{"coarse", &embedding}, std::pair{"accurate", &accurateEmbedding}})
        if (e->farthestOutside > kFarOutsideCells)
            std::fprintf(stderr,
                         "warning: %d skin vertices lie outside the %s grid, the farthest %.2g "
                         "cells from it; they follow the grid by extrapolation (keep the surface "
                         "cells, or use more cells)\n",
                         e->outsideCount, grid, e->farthestOutside);
    const double mismatch = supportMismatch(embedding, setup.settings.fixedNodes, accurateEmbedding,
                                            accurate.settings.fixedNodes);
    if (const std::string w = supportMismatchWarning(mismatch); !w.empty())
        std::fprintf(stderr, "warning: %s\n", w.c_str());
    project.coarse = setup;
    project.accurate = accurate;
    const std::string out = args.value("out").value_or(path);
    saveProject(project, out);

    Report report;
    report.set("project", QString::fromStdString(out));
    report.set("coarse_elements", setup.grid.elementCount());
    report.set("coarse_nodes", setup.grid.nodeCount());
    // Outside every cell, embedded by extrapolation from the nearest (Embedding.h).
    report.set("unembedded_vertices", embedding.outsideCount);
    report.set("farthest_outside_cells", embedding.farthestOutside);
    report.set("embedding_affine_error", affine.maxRelativeError);
    report.set("cell_size", setup.grid.cellSize);
    report.set("lattice", QJsonArray{gridReport.latticeCounts.x(), gridReport.latticeCounts.y(),
                                     gridReport.latticeCounts.z()});
    report.set("inside_cells", gridReport.insideCells);
    report.set("surface_cells", gridReport.surfaceCells);
    report.set("dropped_cells", gridReport.droppedCells());
    report.set("components", gridReport.components);
    report.set("open_rows", gridReport.oddRows);
    report.set("fixed_nodes", qint64(setup.settings.fixedNodes.size()));
    // Skin vertices held by the supports in one model only (SupportAgreement.h).
    report.set("support_mismatch_relative", mismatch);
    report.set("grid_ms", gridMs);
    report.set("accurate_elements", accurate.grid.elementCount());
    report.set("accurate_nodes", accurate.grid.nodeCount());
    report.set("accurate_cells", accurateCells);
    report.set("accurate_subdivisions", accurateCells / setup.grid.cellCounts.maxCoeff());
    report.set("accurate_cell_size", accurate.grid.cellSize);
    report.set("accurate_unembedded_vertices", accurateEmbedding.outsideCount);
    report.set("accurate_fixed_nodes", qint64(accurate.settings.fixedNodes.size()));
    report.set("shell_elements",
               qint64(std::count_if(accurate.settings.youngsModuli.begin(),
                                    accurate.settings.youngsModuli.end(), [&](double e) {
                                        return e != accurate.settings.material.youngsModulus;
                                    })));
    report.set("accurate_grid_ms", accurateGridMs);
    report.print(args.flag("json"));
    return 0;
}

int runSimulate(const Args& argv) {
    std::set<std::string> options = coarseValueOptions();
    options.insert({"trajectory", "frames", "depth", "radius", "friction", "settle"});
    const CliArgs args(argv, options, {"json", "quiet", "store"});
    if (args.positional().size() != 1)
        throw UsageError{"simulate: expects one project (stampforge-cli simulate PROJECT)"};
    const std::string& path = args.positional()[0];
    Project project = loadProject(path);
    if (!project.coarse)
        throw InvalidParameter(path, "has no coarse grid yet (stampforge-cli grid " + path + ")");
    const CoarseSetup& coarse = *project.coarse;
    const CoarseSettings settings = settingsFrom(args, coarse.settings);
    const double diagonal = project.skin.bounds().diagonal();
    const double givenRadius = radiusOption(args, project.probe.radiusFor(project.skin));
    ContactSettings contact = project.probe.contact;
    contact.friction = args.parameter(kFriction, contact.friction);
    const Trajectory trajectory = chooseTrajectory(project, args, givenRadius, settings.timeStep);
    const double radius = toolRadiusFor(trajectory, args, givenRadius);
    ProbeSimulation sim(coarse.grid, settings, project.skin, radius, contact);

    Progress progress("simulate", trajectory.frameCount(), args.flag("quiet") || args.flag("json"));
    std::vector<double> stepMs, iterations;
    double maxDisplacement = 0.0, maxForce = 0.0;
    ContactSpan contactSpan;
    int firstBad = -1;
    for (int i = 0; i < trajectory.frameCount(); ++i) {
        const ProbeFrame f = sim.advance(trajectory.poses[i]);
        stepMs.push_back(f.milliseconds);
        iterations.push_back(f.step.solverIterations);
        maxDisplacement = std::max(maxDisplacement, f.maxDisplacement);
        maxForce = std::max(maxForce, f.toolForce.norm());
        contactSpan.add(i, f.contactVertices > 0, f.touchedArea);
        if (!f.finite && firstBad < 0)
            firstBad = i;
        progress.advance(i + 1);
    }
    // Then the tool stays where the trajectory left it (clear of the skin) while
    // the object settles: how close to rest it comes says whether it is stable.
    const double settleSeconds = args.number("settle", 1.0, 0.0, 3600.0);
    const int settleFrames = static_cast<int>(std::ceil(settleSeconds / settings.timeStep));
    ProbeFrame last;
    for (int i = 0; i < settleFrames && !trajectory.poses.empty(); ++i)
        last = sim.advance(trajectory.poses.back());
    progress.finish();

    if (args.flag("store")) {
        auto& list = project.trajectories;
        list.erase(std::remove_if(list.begin(), list.end(),
                                  [&](const Trajectory& t) { return t.name == trajectory.name; }),
                   list.end());
        list.push_back(trajectory);
        saveProject(project, path);
    }
    Report report;
    report.set("frames", trajectory.frameCount());
    report.set("trajectory", QString::fromStdString(trajectory.name));
    report.set("up", QString::fromStdString(formatUpAxis(project.up)));
    report.set("coarse_elements", coarse.grid.elementCount());
    report.set("step_ms", median(stepMs));
    report.set("step_max_ms", maximum(stepMs));
    report.set("solver_iterations", median(iterations));
    report.set("solver_tolerance", settings.solverTolerance);
    report.set("max_displacement", maxDisplacement);
    report.set("max_displacement_relative", maxDisplacement / diagonal);
    reportContact(report, contactSpan);
    report.set("max_tool_force", maxForce);
    report.set("tool_radius", radius);
    report.set("settle_s", settleSeconds);
    report.set("rest_displacement_relative", last.maxDisplacement / diagonal);
    report.set("all_finite", firstBad < 0 && last.finite);
    report.print(args.flag("json"));
    if (firstBad >= 0) {
        std::fprintf(stderr, "error: %s: the simulation diverged at frame %d\n", path.c_str(), firstBad);
        return 1;
    }
    return 0;
}

} // namespace sf::cli
