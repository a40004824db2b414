#include "io/StageSections.h"

#include "common/Error.h"
#include "io/CborFields.h"
#include "io/GridFields.h"
#include "io/MeshBytes.h"
#include "io/PackedArrays.h"

#include <QCborArray>
#include <QCborMap>
#include <QCborValue>
#include <climits>

namespace sf::io {
namespace {

QCborArray supportsArray(const std::vector<SupportRegion>& supports) {
    QCborArray out;
    for (const SupportRegion& r : supports) {
        if (r.kind == SupportRegion::Kind::Bottom) {
            out.append(QCborMap{{"kind", "bottom"}, {"height", r.height}});
            continue;
        }
        out.append(QCborMap{{"kind", r.kind == SupportRegion::Kind::Box ? "box" : "half_space"},
                            {"a", xyz(r.a)},
                            {"b", xyz(r.b)}});
    }
    return out;
}

std::vector<SupportRegion> readSupports(const FieldReader& s) {
    std::vector<SupportRegion> out;
    for (const FieldReader& r : s.list("supports", "support")) {
        const std::string kind = r.text("kind");
        if (kind != "box" && kind != "half_space" && kind != "bottom")
            r.fail("the kind '" + kind + "' is not 'box', 'half_space' or 'bottom'");
        validated(r, [&] {
            if (kind == "bottom")
                out.push_back(bottomSupport(r.number("height")));
            else
                out.push_back(kind == "box"
                                  ? boxSupport(readVector3(r, "a"), readVector3(r, "b"))
                                  : halfSpaceSupport(readVector3(r, "a"), readVector3(r, "b")));
        });
    }
    return out;
}

QCborMap settingsMap(const CoarseSettings& c) {
    return QCborMap{{"youngs_modulus", c.material.youngsModulus},
                    {"poisson_ratio", c.material.poissonRatio},
                    {"density", c.material.density},
                    {kVolumeIntegration.key,
                     QString::fromStdString(kVolumeIntegration.name(int(c.volumeIntegration)))},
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
    // Files before the coarse element had a choice were fully integrated, and
    // keep behaving as they did (settings are the user's; the panel changes it).
    c.volumeIntegration = VolumeIntegration(s.choice(kVolumeIntegration, int(VolumeIntegration::Full)));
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
    std::vector<double> keyframes;
    for (const Keyframe& k : t.keyframes.keyframes) {
        keyframes.push_back(k.time);
        keyframes.insert(keyframes.end(), k.pose.position.data(), k.pose.position.data() + 3);
        keyframes.insert(keyframes.end(), k.pose.orientation.coeffs().data(),
                         k.pose.orientation.coeffs().data() + 4);
    }
    return QCborMap{{"name", QString::fromStdString(t.name)},
                    {"frame_seconds", t.frameSeconds},
                    {"frame_count", qint64(t.poses.size())},
                    {"poses", packDoubles(poses.data(), poses.size())},
                    {"tool_radius", t.toolRadius},
                    {kTrajectoryRole.key, QString::fromStdString(kTrajectoryRole.name(int(t.role)))},
                    {kTrajectorySource.key, QString::fromStdString(kTrajectorySource.name(int(t.source)))},
                    {"source_detail", QString::fromStdString(t.sourceDetail)},
                    {kInterpolation.key, QString::fromStdString(kInterpolation.name(int(t.keyframes.interpolation)))},
                    {"keyframe_count", qint64(t.keyframes.keyframes.size())},
                    {"keyframes", packDoubles(keyframes.data(), keyframes.size())}};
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
    // Since format 1's first trajectories: the tool, the role and the source
    // (absent: the project's tool, training, a file).
    if (s.has("tool_radius")) {
        t.toolRadius = s.number("tool_radius");
        if (t.toolRadius != 0.0) // 0: the project's
            validated(s, [&] { kToolRadius.check(t.toolRadius); });
    }
    t.role = TrajectoryRole(s.choice(kTrajectoryRole, int(TrajectoryRole::Training)));
    t.source = TrajectorySource(s.choice(kTrajectorySource, int(TrajectorySource::File)));
    if (s.has("source_detail"))
        t.sourceDetail = s.text("source_detail");
    t.keyframes.interpolation = Interpolation(s.choice(kInterpolation, kInterpolation.defaultValue));
    if (s.has("keyframe_count")) {
        const std::uint64_t count = s.count("keyframe_count", INT_MAX / 8);
        const std::vector<double> k = readDoubles(s, "keyframes", 8 * count);
        for (std::size_t i = 0; i < count; ++i) {
            Keyframe frame;
            frame.time = k[8 * i];
            frame.pose.position = Eigen::Vector3d(k.data() + 8 * i + 1);
            frame.pose.orientation.coeffs() = Eigen::Vector4d(k.data() + 8 * i + 4);
            t.keyframes.keyframes.push_back(frame);
        }
        if (count > 0) // a copy: validation normalises the turns, and reopening changes nothing
            validated(s, [&] {
                KeyframeTrack check = t.keyframes;
                validateKeyframes(check);
            });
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
