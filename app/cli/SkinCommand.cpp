// skin PROJECT: builds the skin from the project's imported mesh by a recipe
// (subdivision, edge splitting, decimation, or the imported mesh as is).
#include "CliArgs.h"
#include "Commands.h"
#include "FrameStats.h"
#include "Progress.h"
#include "Report.h"
#include "SkinReport.h"
#include "common/Error.h"
#include "io/ProjectFile.h"
#include "mesh/HausdorffDistance.h"
#include "mesh/MeshStats.h"
#include "mesh/SkinBuilder.h"
#include "project/SkinStage.h"

#include <chrono>
#include <cmath>

namespace sf::cli {
namespace {

constexpr const char* kChooseOne =
    "skin: choose one of --subdivide loop|sqrt3 [--levels N], --edge-length L, "
    "--target-vertices N or --imported";

// A count option: a whole number, not negative.
double wholeNumber(const CliArgs& args, const std::string& name) {
    const double v = args.number(name, 0, -HUGE_VAL, HUGE_VAL);
    if (v < 0 || v != std::floor(v))
        throw InvalidParameter("--" + name, "'" + *args.value(name) + "' is not a whole number");
    return v;
}

SkinRecipe recipeFrom(const CliArgs& args) {
    const int chosen = int(args.value("subdivide").has_value()) +
                       int(args.value("edge-length").has_value()) +
                       int(args.value("target-vertices").has_value()) + int(args.flag("imported"));
    if (chosen != 1)
        throw UsageError{kChooseOne};
    if (args.value("levels") && !args.value("subdivide"))
        throw UsageError{"--levels: only with --subdivide loop|sqrt3"};
    SkinRecipe recipe;
    if (const auto scheme = args.value("subdivide")) {
        if (*scheme != "loop" && *scheme != "sqrt3")
            throw InvalidParameter("--subdivide", "'" + *scheme + "' is neither loop nor sqrt3");
        recipe.method = *scheme == "loop" ? SkinMethod::Loop : SkinMethod::Sqrt3;
        recipe.levels = args.value("levels") ? int(std::min(wholeNumber(args, "levels"), 1e6)) : 1;
    } else if (args.value("edge-length")) {
        recipe.method = SkinMethod::EdgeLength;
        recipe.edgeLength = args.number("edge-length", 0, -HUGE_VAL, HUGE_VAL);
    } else if (args.value("target-vertices")) {
        recipe.method = SkinMethod::Decimate;
        recipe.targetVertices = std::size_t(std::min(wholeNumber(args, "target-vertices"), 1e15));
    }
    return recipe;
}

std::string optionOf(SkinField field, const std::string& projectPath) {
    switch (field) {
    case SkinField::Source:
        return projectPath + ": the imported mesh";
    case SkinField::Method:
        return "--subdivide";
    case SkinField::Levels:
        return "--levels";
    case SkinField::EdgeLength:
        return "--edge-length";
    case SkinField::TargetVertices:
        return "--target-vertices";
    }
    return {};
}

void addRecipeFields(Report& report, const SkinRecipe& recipe) {
    report.set("skin_method", skinMethodName(recipe.method));
    if (recipe.method == SkinMethod::Loop || recipe.method == SkinMethod::Sqrt3)
        report.set("levels", recipe.levels);
    if (recipe.method == SkinMethod::EdgeLength)
        report.set("edge_length", recipe.edgeLength);
    if (recipe.method == SkinMethod::Decimate)
        report.set("target_vertices", qint64(recipe.targetVertices));
}

} // namespace

void addSkinFields(Report& report, const Project& project) {
    addRecipeFields(report, project.skinRecipe);
    report.set("source_vertices", qint64(project.sourceMesh().positions.size()));
    report.set("source_faces", qint64(project.sourceMesh().triangles.size()));
}

int runSkin(const Args& argv) {
    const CliArgs args(argv, {"subdivide", "levels", "edge-length", "target-vertices", "out"},
                       {"imported", "json", "quiet"});
    if (args.positional().size() != 1)
        throw UsageError{
            "skin: expects one project (stampforge-cli skin PROJECT --subdivide loop)"};
    const std::string& path = args.positional()[0];
    const SkinRecipe recipe = recipeFrom(args);
    Project project = loadProject(path);
    const IndexedMesh source = project.sourceMesh(); // a copy: the project's changes below
    // Everything that can be refused is, before any work and before any write.
    if (const auto problem = skinProblem(source, recipe))
        throw InvalidParameter(optionOf(problem->field, path), problem->reason);

    Progress progress("skin", 100, args.flag("quiet") || args.flag("json"));
    const auto start = std::chrono::steady_clock::now();
    const std::optional<IndexedMesh> skin = buildSkin(source, recipe, [&](double fraction) {
        progress.advance(int(100 * fraction));
        return true;
    });
    progress.finish();
    const double buildMs = msSince(start);
    const auto hausdorffStart = std::chrono::steady_clock::now();
    const double hausdorff = hausdorffDistance(source, *skin);
    const double hausdorffMs = msSince(hausdorffStart);
    const MeshStats sourceStats = computeStats(buildSurfaceMesh(source));
    const bool hadGrids = project.coarse || project.accurate;
    setSkinStage(project, withSkin(project, *skin, recipe));
    const std::string out = args.value("out").value_or(path);
    saveProject(project, out);

    const MeshStats stats = computeStats(buildSurfaceMesh(project.skin));
    Report report;
    report.set("project", QString::fromStdString(out));
    addSkinFields(report, project);
    report.set("vertices", qint64(stats.vertices));
    report.set("faces", qint64(stats.faces));
    report.set("components", qint64(stats.components));
    report.set("closed", stats.closed);
    report.set("boundary_edges", qint64(stats.boundaryEdges));
    report.set("mean_edge_length", stats.meanEdgeLength);
    report.set("source_mean_edge_length", sourceStats.meanEdgeLength);
    report.set("hausdorff", hausdorff);
    report.set("hausdorff_relative", hausdorff / sourceStats.bounds.diagonal());
    report.set("grids_removed", hadGrids && !project.coarse && !project.accurate);
    report.set("build_ms", buildMs);
    report.set("hausdorff_ms", hausdorffMs);
    report.print(args.flag("json"));
    return 0;
}

} // namespace sf::cli
