// info MESH and new PROJECT --mesh MESH: the two commands that import a mesh.
#include "CliArgs.h"
#include "Commands.h"
#include "Report.h"

#include "common/Error.h"
#include "io/ProjectFile.h"
#include "mesh/IsolatedImport.h"
#include "mesh/MeshStats.h"

#include <chrono>
#include <filesystem>

namespace sf::cli {
namespace {

const std::set<std::string> kImportOptions = {"import-timeout", "import-memory"};

ImportLimits importLimits(const CliArgs& args) {
    ImportLimits limits;
    limits.timeoutMs = static_cast<int>(1000 * args.number("import-timeout", 60, 0.1, 3600));
    limits.memoryBytes =
        static_cast<std::size_t>(args.number("import-memory", 8192, 64, 1 << 20)) << 20;
    return limits;
}

void addMeshFields(Report& report, const ImportedMesh& imported, const MeshStats& stats) {
    report.set("format", QString::fromStdString(imported.format));
    report.set("up", QString::fromStdString(formatUpAxis(imported.up)));
    report.set("vertices", qint64(stats.vertices));
    report.set("faces", qint64(stats.faces));
    report.set("components", qint64(stats.components));
    report.set("closed", stats.closed);
    report.set("boundary_edges", qint64(stats.boundaryEdges));
    report.set("bbox_min", toJson(stats.bounds.min));
    report.set("bbox_max", toJson(stats.bounds.max));
    const RepairReport& r = imported.repair;
    report.set("input_vertices", qint64(r.inputVertices));
    report.set("input_triangles", qint64(r.inputTriangles));
    report.set("welded_vertices", qint64(r.weldedVertices));
    report.set("degenerate_triangles", qint64(r.degenerateTriangles));
    report.set("duplicate_triangles", qint64(r.duplicateTriangles));
    report.set("non_manifold_edges", qint64(r.nonManifoldEdges));
    report.set("flipped_edges", qint64(r.flippedEdges));
    report.set("non_manifold_vertices", qint64(r.nonManifoldVertices));
    report.set("split_vertices", qint64(r.splitVertices));
}

// --up, checked before the mesh is imported so that a bad value costs nothing.
std::optional<UpAxis> upOption(const CliArgs& args) {
    const auto text = args.value("up");
    if (!text)
        return std::nullopt;
    const std::optional<UpAxis> up = parseUpAxis(*text);
    if (!up)
        throw InvalidParameter("--up", "'" + *text + "' is not one of +x, -x, +y, -y, +z, -z");
    return up;
}

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

} // namespace

int runInfo(const Args& argv) {
    std::set<std::string> options = kImportOptions;
    const CliArgs args(argv, options, {"json", "quiet"});
    if (args.positional().size() != 1)
        throw UsageError{"info: expects one mesh file (stampforge-cli info MESH)"};
    const std::string& path = args.positional()[0];
    const auto start = std::chrono::steady_clock::now();
    const ImportedMesh imported = importMeshIsolated(path, importLimits(args));
    const MeshStats stats = computeStats(buildSurfaceMesh(imported.mesh));
    Report report;
    report.set("file", QString::fromStdString(path));
    addMeshFields(report, imported, stats);
    report.set("import_ms", millisecondsSince(start));
    report.print(args.flag("json"));
    return 0;
}

int runNew(const Args& argv) {
    std::set<std::string> options = kImportOptions;
    options.insert({"mesh", "name", "up"});
    const CliArgs args(argv, options, {"json", "quiet", "force"});
    if (args.positional().size() != 1 || !args.value("mesh"))
        throw UsageError{"new: expects a project and a mesh (stampforge-cli new PROJECT --mesh MESH)"};
    const std::string& projectPath = args.positional()[0];
    const std::string meshPath = *args.value("mesh");
    if (std::filesystem::exists(projectPath) && !args.flag("force"))
        throw InvalidParameter(projectPath, "already exists (use --force to replace it)");
    const std::optional<UpAxis> up = upOption(args);
    ImportedMesh imported = importMeshIsolated(meshPath, importLimits(args));
    imported.up = up.value_or(imported.up);
    const MeshStats stats = computeStats(buildSurfaceMesh(imported.mesh));
    Project project;
    project.name = args.value("name").value_or(
        std::filesystem::path(projectPath).stem().string());
    project.skin = imported.mesh;
    project.up = imported.up;
    project.skinSource = {std::filesystem::path(meshPath).filename().string(), imported.format,
                          imported.repair};
    saveProject(project, projectPath);
    Report report;
    report.set("project", QString::fromStdString(projectPath));
    report.set("name", QString::fromStdString(project.name));
    addMeshFields(report, imported, stats);
    report.set("file_bytes", qint64(std::filesystem::file_size(projectPath)));
    report.print(args.flag("json"));
    return 0;
}

} // namespace sf::cli
