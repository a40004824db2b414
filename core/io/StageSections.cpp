#include "io/StageSections.h"

#include "common/Error.h"
#include "io/CborFields.h"
#include "io/MeshBytes.h"
#include "io/PackedArrays.h"

#include <QCborArray>
#include <QCborMap>
#include <QCborValue>
#include <climits>

namespace sf::io {
namespace {

Eigen::Vector3d readVector3(const FieldReader& section, const char* key) {
    const FieldReader v = section.map(key, "vector '" + std::string(key) + "'");
    return {v.number("x"), v.number("y"), v.number("z")};
}

QCborMap xyz(const Eigen::Vector3d& v) {
    return QCborMap{{"x", v.x()}, {"y", v.y()}, {"z", v.z()}};
}

void write(QCborStreamWriter& out, const QCborMap& map) { QCborValue(map).toCbor(out); }

// A stage's own validation, reported as a malformed section.
template <typename F> void validated(const FieldReader& section, F&& check) {
    try {
        check();
    } catch (const InvalidParameter& e) {
        section.fail(e.what());
    }
}

QCborMap gridOptionsMap(const HexGridOptions& o) {
    return QCborMap{{"cells_along_longest_axis", o.cellsAlongLongestAxis},
                    {"cell_size", o.cellSize},
                    {"keep_surface_cells", o.keepSurfaceCells},
                    {"drop_weak_connections", o.dropWeakConnections},
                    {"keep_largest_component", o.keepLargestComponent}};
}

HexGridOptions readGridOptions(const FieldReader& s) {
    HexGridOptions o;
    o.cellsAlongLongestAxis = int(s.count("cells_along_longest_axis", 1000000));
    o.cellSize = s.number("cell_size");
    o.keepSurfaceCells = s.flag("keep_surface_cells", true);
    o.dropWeakConnections = s.flag("drop_weak_connections", false);
    o.keepLargestComponent = s.flag("keep_largest_component", true);
    return o;
}

QCborMap gridMap(const HexGrid& g) {
    std::vector<int> cells, elements;
    for (const Eigen::Vector3i& c : g.cells)
        cells.insert(cells.end(), c.data(), c.data() + 3);
    for (const auto& e : g.elements)
        elements.insert(elements.end(), e.begin(), e.end());
    return QCborMap{{"origin", xyz(g.origin)},
                    {"cell_size", g.cellSize},
                    {"cell_counts", QCborMap{{"x", g.cellCounts.x()},
                                             {"y", g.cellCounts.y()},
                                             {"z", g.cellCounts.z()}}},
                    {"element_count", qint64(g.elements.size())},
                    {"node_count", qint64(g.nodes.size())},
                    {"cells", packInts(cells.data(), cells.size())},
                    {"elements", packInts(elements.data(), elements.size())},
                    {"nodes", packPositions(g.nodes)}};
}

HexGrid readGrid(const FieldReader& s) {
    HexGrid g;
    g.origin = readVector3(s, "origin");
    g.cellSize = s.number("cell_size");
    if (!(g.cellSize > 0.0))
        s.fail("the field 'cell_size' must be positive");
    const FieldReader counts = s.map("cell_counts", "map 'cell_counts'");
    for (int k = 0; k < 3; ++k)
        g.cellCounts[k] = int(counts.count(QString(QChar('x' + k)), 1 << 20));
    const std::uint64_t elements = s.count("element_count", INT_MAX / 8);
    const std::uint64_t nodes = s.count("node_count", INT_MAX / 3);
    const std::vector<int> cells = readInts(s, "cells", 3 * elements, 0, INT_MAX);
    const std::vector<int> corners = readInts(s, "elements", 8 * elements, 0, int(nodes) - 1);
    g.nodes = unpackPositions(s.bytes("nodes", nodes * kPositionBytes), s);
    for (std::size_t e = 0; e < elements; ++e) {
        g.cells.emplace_back(cells[3 * e], cells[3 * e + 1], cells[3 * e + 2]);
        if ((g.cells.back().array() >= g.cellCounts.array()).any())
            s.fail("element " + std::to_string(e) + " lies outside the lattice");
        std::array<int, 8> element;
        std::copy_n(corners.begin() + 8 * e, 8, element.begin());
        g.elements.push_back(element);
    }
    return g;
}

QCborArray supportsArray(const std::vector<SupportRegion>& supports) {
    QCborArray out;
    for (const SupportRegion& r : supports)
        out.append(QCborMap{{"kind", r.kind == SupportRegion::Kind::Box ? "box" : "half_space"},
                            {"a", xyz(r.a)},
                            {"b", xyz(r.b)}});
    return out;
}

std::vector<SupportRegion> readSupports(const FieldReader& s) {
    std::vector<SupportRegion> out;
    for (const FieldReader& r : s.list("supports", "support")) {
        const std::string kind = r.text("kind");
        if (kind != "box" && kind != "half_space")
            r.fail("the kind '" + kind + "' is neither 'box' nor 'half_space'");
        validated(r, [&] {
            out.push_back(kind == "box" ? boxSupport(readVector3(r, "a"), readVector3(r, "b"))
                                        : halfSpaceSupport(readVector3(r, "a"), readVector3(r, "b")));
        });
    }
    return out;
}

QCborMap settingsMap(const CoarseSettings& c) {
    return QCborMap{{"youngs_modulus", c.material.youngsModulus},
                    {"poisson_ratio", c.material.poissonRatio},
                    {"density", c.material.density},
                    {"mass_damping", c.damping.alpha},
                    {"stiffness_damping", c.damping.beta},
                    {"time_step", c.timeStep},
                    {"gravity_enabled", c.gravityEnabled},
                    {"gravity", xyz(c.gravity)},
                    {"fixed_node_count", qint64(c.fixedNodes.size())},
                    {"fixed_nodes", packInts(c.fixedNodes.data(), c.fixedNodes.size())},
                    {"element_youngs_moduli_count", qint64(c.youngsModuli.size())},
                    {"element_youngs_moduli", packDoubles(c.youngsModuli.data(), c.youngsModuli.size())},
                    {"solver_tolerance", c.solverTolerance},
                    {"solver_max_iterations", c.solverMaxIterations},
                    {"sleep_speed", c.sleepSpeed},
                    {"sleep_frames", c.sleepFrames}};
}

CoarseSettings readSettings(const FieldReader& s, const HexGrid& grid) {
    CoarseSettings c;
    c.material.youngsModulus = s.number("youngs_modulus");
    c.material.poissonRatio = s.number("poisson_ratio");
    c.material.density = s.number("density");
    c.damping.alpha = s.number("mass_damping");
    c.damping.beta = s.number("stiffness_damping");
    c.timeStep = s.number("time_step");
    c.gravityEnabled = s.flag("gravity_enabled", false);
    c.gravity = readVector3(s, "gravity");
    const int lastNode = grid.nodeCount() - 1;
    c.fixedNodes = readInts(s, "fixed_nodes", s.count("fixed_node_count", INT_MAX / 4), 0, lastNode);
    c.youngsModuli = readDoubles(s, "element_youngs_moduli",
                                 s.count("element_youngs_moduli_count", INT_MAX / 8));
    c.solverTolerance = s.number("solver_tolerance");
    c.solverMaxIterations = int(s.count("solver_max_iterations", INT_MAX));
    c.sleepSpeed = s.number("sleep_speed");
    c.sleepFrames = int(s.count("sleep_frames", INT_MAX));
    validated(s, [&] { c.validate(grid); });
    return c;
}

QCborMap trajectoryMap(const Trajectory& t) {
    std::vector<double> poses;
    for (const ToolPose& p : t.poses) {
        poses.insert(poses.end(), p.position.data(), p.position.data() + 3);
        poses.insert(poses.end(), p.orientation.coeffs().data(), p.orientation.coeffs().data() + 4);
    }
    return QCborMap{{"name", QString::fromStdString(t.name)},
                    {"frame_seconds", t.frameSeconds},
                    {"frame_count", qint64(t.poses.size())},
                    {"poses", packDoubles(poses.data(), poses.size())}};
}

Trajectory readTrajectory(const FieldReader& s) {
    Trajectory t;
    t.name = s.text("name");
    t.frameSeconds = s.number("frame_seconds");
    if (!(t.frameSeconds > 0.0))
        s.fail("the field 'frame_seconds' must be positive");
    const std::uint64_t frames = s.count("frame_count", INT_MAX / 7);
    const std::vector<double> poses = readDoubles(s, "poses", 7 * frames);
    for (std::size_t i = 0; i < frames; ++i) {
        ToolPose p;
        p.position = Eigen::Vector3d(poses.data() + 7 * i);
        p.orientation.coeffs() = Eigen::Vector4d(poses.data() + 7 * i + 3); // x, y, z, w
        t.poses.push_back(p);
    }
    return t;
}

} // namespace

bool hasCoarse(const Project& project) { return project.coarse.has_value(); }

void encodeCoarse(QCborStreamWriter& out, const Project& project) {
    const CoarseSetup& c = *project.coarse;
    write(out, QCborMap{{"grid_options", gridOptionsMap(c.gridOptions)},
                        {"grid", gridMap(c.grid)},
                        {"supports", supportsArray(c.supports)},
                        {"settings", settingsMap(c.settings)}});
}

void decodeCoarse(const FieldReader& section, Project& project) {
    CoarseSetup c;
    c.gridOptions = readGridOptions(section.map("grid_options", "section 'coarse', map 'grid_options'"));
    c.grid = readGrid(section.map("grid", "section 'coarse', map 'grid'"));
    c.supports = readSupports(section);
    c.settings = readSettings(section.map("settings", "section 'coarse', map 'settings'"), c.grid);
    project.coarse = std::move(c);
}

void encodeProbe(QCborStreamWriter& out, const Project& project) {
    const ProbeSetup& p = project.probe;
    write(out, QCborMap{{"radius", p.radius},
                        {"friction", p.contact.friction},
                        {"iterations", p.contact.iterations}});
}

void decodeProbe(const FieldReader& section, Project& project) {
    ProbeSetup& p = project.probe;
    p.radius = section.number("radius");
    p.contact.friction = section.number("friction");
    p.contact.iterations = int(section.count("iterations", 1000));
    validated(section, [&] {
        kToolRadius.check(p.radius == 0.0 ? 1.0 : p.radius);
        kFriction.check(p.contact.friction);
    });
}

void encodeTrajectories(QCborStreamWriter& out, const Project& project) {
    QCborArray list;
    for (const Trajectory& t : project.trajectories)
        list.append(trajectoryMap(t));
    write(out, QCborMap{{"list", list}});
}

void decodeTrajectories(const FieldReader& section, Project& project) {
    for (const FieldReader& t : section.list("list", "trajectory"))
        project.trajectories.push_back(readTrajectory(t));
}

} // namespace sf::io
