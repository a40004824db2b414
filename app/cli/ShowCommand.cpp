// show PROJECT: what a project holds, stage by stage.
#include "CliArgs.h"
#include "Commands.h"
#include "Report.h"
#include "SkinReport.h"

#include "io/ProjectFile.h"
#include "io/TrainingDigest.h"
#include "train/TandemTrainer.h"
#include "mesh/MeshStats.h"

#include <filesystem>

namespace sf::cli {

int runShow(const Args& argv) {
    const CliArgs args(argv, {}, {"json", "quiet"});
    if (args.positional().size() != 1)
        throw UsageError{"show: expects one project file (stampforge-cli show PROJECT)"};
    const std::string& path = args.positional()[0];
    const Project project = loadProject(path);
    const MeshStats stats = computeStats(buildSurfaceMesh(project.skin));
    Report report;
    report.set("project", QString::fromStdString(path));
    report.set("version", qint64(kProjectFormatVersion));
    report.set("name", QString::fromStdString(project.name));
    report.set("file_bytes", qint64(std::filesystem::file_size(path)));
    report.set("source_file", QString::fromStdString(project.skinSource.fileName));
    report.set("source_format", QString::fromStdString(project.skinSource.format));
    report.set("up", QString::fromStdString(formatUpAxis(project.up)));
    addSkinFields(report, project);
    report.set("vertices", qint64(stats.vertices));
    report.set("faces", qint64(stats.faces));
    report.set("components", qint64(stats.components));
    report.set("closed", stats.closed);
    report.set("bbox_min", toJson(stats.bounds.min));
    report.set("bbox_max", toJson(stats.bounds.max));
    report.set("coarse_elements", project.coarse ? project.coarse->grid.elementCount() : 0);
    report.set("coarse_nodes", project.coarse ? project.coarse->grid.nodeCount() : 0);
    report.set("fixed_nodes",
               project.coarse ? qint64(project.coarse->settings.fixedNodes.size()) : 0);
    // The scene's gravity: set with the coarse stage, carried to the accurate one.
    const bool gravity = project.coarse && project.coarse->settings.gravityEnabled;
    report.set("gravity", gravity);
    if (gravity)
        report.set("gravity_vector", toJson(project.coarse->settings.gravity));
    report.set("accurate_elements", project.accurate ? project.accurate->grid.elementCount() : 0);
    report.set("accurate_nodes", project.accurate ? project.accurate->grid.nodeCount() : 0);
    report.set("trajectories", qint64(project.trajectories.size()));
    int test = 0;
    for (const Trajectory& t : project.trajectories)
        test += t.role == TrajectoryRole::Test;
    report.set("test_trajectories", test);
    // Training: the examples kept, and whether what made them has changed since.
    const TrainingOptions defaults;
    const std::vector<ExampleRef> kept =
        project.training ? selectExamples(*project.training, similarityRuleFor(project, defaults))
                         : std::vector<ExampleRef>{};
    report.set("examples", qint64(kept.size()));
    report.set("trained_trajectories", project.training ? qint64(project.training->trajectories.size()) : 0);
    report.set("training_stale", project.training && io::trainingIsStale(project));
    report.set("stamps", project.training ? stampedExamples(*project.training, kept) : 0);
    report.print(args.flag("json"));
    return 0;
}

} // namespace sf::cli
