// trajectory PROJECT: adds probe trajectories to the project (generated,
// keyframed, scripted or imported from a tool track), lists or removes them.
#include "CliArgs.h"
#include "Commands.h"
#include "Report.h"
#include "TrajectoryChoice.h"
#include "common/Error.h"
#include "io/ProjectFile.h"
#include "io/ToolTrackCsv.h"
#include "script/TrajectoryScript.h"
#include "train/TrajectoryGenerator.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

namespace sf::cli {
namespace {

constexpr const char* kChooseOne =
    "trajectory: choose one of --generate press|slide|grid, --keyframes FILE, --script FILE.js, "
    "--csv FILE, --list or --remove NAME";

QJsonObject describe(const Trajectory& t) {
    QJsonObject o;
    o.insert("name", QString::fromStdString(t.name));
    o.insert("role", QString::fromStdString(kTrajectoryRole.name(int(t.role))));
    o.insert("source", QString::fromStdString(kTrajectorySource.name(int(t.source))));
    o.insert("source_detail", QString::fromStdString(t.sourceDetail));
    o.insert("frames", t.frameCount());
    o.insert("seconds", t.seconds());
    o.insert("tool_radius", t.toolRadius);
    return o;
}

void addCounts(Report& report, const Project& project) {
    int test = 0;
    for (const Trajectory& t : project.trajectories)
        test += t.role == TrajectoryRole::Test;
    report.set("trajectories", qint64(project.trajectories.size()));
    report.set("training_trajectories", qint64(project.trajectories.size()) - test);
    report.set("test_trajectories", test);
}

GeneratedMove moveNamed(const std::string& option, const std::string& text) {
    if (text == "press")
        return GeneratedMove::Press;
    if (text == "slide")
        return GeneratedMove::Slide;
    throw InvalidParameter(option, "'" + text + "' is neither press nor slide");
}

std::uint64_t seedOf(const CliArgs& args) {
    const double seed = args.number("seed", 1, 0, 9007199254740991.0); // 2^53 - 1
    if (seed != std::floor(seed))
        throw InvalidParameter("--seed", "'" + *args.value("seed") + "' is not a whole number");
    return std::uint64_t(seed);
}

std::vector<Trajectory> generated(const Project& project, const CliArgs& args, GeneratorSettings s) {
    const std::string kind = *args.value("generate");
    if (kind == "grid") {
        std::string why;
        const std::string regionText = args.value("region").value_or("up");
        const std::optional<SurfaceRegion> region = parseSurfaceRegion(regionText, why);
        if (!region)
            throw InvalidParameter("--region", "'" + regionText + "': " + why);
        s.move = moveNamed("--move", args.value("move").value_or("press"));
        const int count = args.wholeParameter(kGridCount, int(kGridCount.defaultValue));
        std::vector<Trajectory> grid = gridTrajectories(project.skin, project.up, *region, count, s);
        if (const auto prefix = args.value("name"))
            for (Trajectory& t : grid)
                t.name = *prefix + t.name.substr(4); // "grid-07" -> "NAME-07"
        return grid;
    }
    if (args.value("region") || args.value("count") || args.value("move"))
        throw UsageError{"trajectory: --region, --count and --move are for --generate grid"};
    Trajectory t = generatedTrajectory(project.skin, project.up, moveNamed("--generate", kind),
                                       s.depthFraction, s.toolRadius, s.frames);
    t.frameSeconds = s.frameSeconds;
    t.role = s.role;
    // Not "press" or "slide": --trajectory press|slide generates anew.
    t.name = args.value("name").value_or("top-" + t.name);
    return {t};
}

Trajectory fromTrack(const CliArgs& args, double frameSeconds, double toolRadius, TrajectoryRole role) {
    const bool keyframed = args.value("keyframes").has_value();
    const std::string file = keyframed ? *args.value("keyframes") : *args.value("csv");
    const int interpolation =
        keyframed ? args.choice(kInterpolation, kInterpolation.defaultValue) : int(Interpolation::Linear);
    if (!keyframed && args.value("interpolation"))
        throw UsageError{"trajectory: --interpolation is for --keyframes (a tool track is resampled linearly)"};
    Trajectory t = trajectoryFromTrack(readToolTrackCsv(file, Interpolation(interpolation)), frameSeconds,
                                       keyframed ? TrajectorySource::Keyframes : TrajectorySource::Imported);
    t.name = args.value("name").value_or(QFileInfo(QString::fromStdString(file)).completeBaseName().toStdString());
    t.toolRadius = toolRadius;
    t.role = role;
    t.sourceDetail = QFileInfo(QString::fromStdString(file)).fileName().toStdString() + ", " + t.sourceDetail;
    return t;
}

// The trajectories a script emits (TrajectoryScript.h); --test holds them all out.
std::vector<Trajectory> scripted(const Project& project, const CliArgs& args, const GeneratorSettings& s) {
    const std::string file = *args.value("script");
    QFile in(QString::fromStdString(file));
    if (!in.open(QIODevice::ReadOnly))
        throw InvalidParameter(file, "cannot be read: " + in.errorString().toStdString());
    ScriptSetting setting;
    setting.skin = &project.skin;
    setting.up = project.up;
    setting.toolRadius = s.toolRadius;
    setting.frameSeconds = s.frameSeconds;
    setting.timeLimitSeconds = args.number("time-limit", setting.timeLimitSeconds, 0.01, 3600);
    const std::string base = QFileInfo(QString::fromStdString(file)).fileName().toStdString();
    // QJSEngine needs an application object; the CLI's other commands do not.
    static int argc = 1;
    static char name[] = "stampforge-cli";
    static char* argv[] = {name, nullptr};
    std::unique_ptr<QCoreApplication> app;
    if (!QCoreApplication::instance())
        app = std::make_unique<QCoreApplication>(argc, argv);
    ScriptRun run = runTrajectoryScript(QString::fromUtf8(in.readAll()).toStdString(), base, setting);
    for (const std::string& line : run.log)
        std::fprintf(stderr, "%s: %s\n", base.c_str(), line.c_str());
    for (Trajectory& t : run.trajectories) {
        t.sourceDetail = base;
        if (args.flag("test"))
            t.role = TrajectoryRole::Test;
    }
    return std::move(run.trajectories);
}

} // namespace

int runTrajectory(const Args& argv) {
    const CliArgs args(argv,
                       {"generate", "count", "depth", "seed", "name", "region", "radius", "frames",
                        "move", "slide-length", "keyframes", "csv", "script", "time-limit", "interpolation", "remove",
                        "out"},
                       {"test", "list", "json", "quiet"});
    if (args.positional().size() != 1)
        throw UsageError{"trajectory: expects one project (stampforge-cli trajectory PROJECT --generate press)"};
    const int chosen = int(args.value("generate").has_value()) + int(args.value("keyframes").has_value()) +
                       int(args.value("csv").has_value()) + int(args.value("script").has_value()) + int(args.flag("list")) +
                       int(args.value("remove").has_value());
    if (chosen != 1)
        throw UsageError{kChooseOne};
    if (!args.value("generate"))
        for (const char* option : {"depth", "seed", "count", "region", "move", "slide-length"})
            if (args.value(option))
                throw UsageError{std::string("trajectory: --") + option + " is for --generate"};
    if (const auto name = args.value("name"); name && (*name == "press" || *name == "slide" || name->empty()))
        throw InvalidParameter("--name", "'" + *name + "' cannot name a trajectory: --trajectory " +
                                             (name->empty() ? "needs a name" : *name + " generates one anew"));
    const std::string& path = args.positional()[0];
    Project project = loadProject(path);
    Report report;
    if (args.flag("list")) {
        QJsonArray list;
        for (const Trajectory& t : project.trajectories)
            list.append(describe(t));
        addCounts(report, project);
        report.set("list", list);
        report.print(args.flag("json"));
        return 0;
    }
    if (const auto name = args.value("remove")) {
        auto& list = project.trajectories;
        const auto it = std::find_if(list.begin(), list.end(), [&](const Trajectory& t) { return t.name == *name; });
        if (it == list.end())
            throw InvalidParameter("--remove", "the project has no trajectory '" + *name + "'");
        list.erase(it);
    } else {
        GeneratorSettings s;
        s.frameSeconds = project.coarse ? project.coarse->settings.timeStep : kTimeStep.defaultValue;
        s.toolRadius = radiusOption(args, project.probe.radiusFor(project.skin));
        s.depthFraction = args.parameter(kPressDepth, kPressDepth.defaultValue);
        s.frames = args.wholeParameter(kGeneratedFrames, int(kGeneratedFrames.defaultValue));
        s.slideLength = args.parameter(kSlideLength, kSlideLength.defaultValue);
        s.seed = seedOf(args);
        s.role = args.flag("test") ? TrajectoryRole::Test : TrajectoryRole::Training;
        if (args.value("time-limit") && !args.value("script"))
            throw UsageError{"trajectory: --time-limit is for --script"};
        std::vector<Trajectory> added =
            args.value("generate") ? generated(project, args, s)
            : args.value("script") ? scripted(project, args, s)
                                   : std::vector<Trajectory>{fromTrack(args, s.frameSeconds, s.toolRadius, s.role)};
        QJsonArray names;
        qint64 frames = 0;
        for (const Trajectory& t : added) // a name from a file too
            if (t.name.empty() || t.name == "press" || t.name == "slide")
                throw InvalidParameter("--name", "'" + t.name + "' cannot name a trajectory (--trajectory " +
                                                     (t.name.empty() ? "needs a name" : t.name + " generates one anew") +
                                                     "): choose one with --name");
        for (Trajectory& t : added) {
            t.name = uniqueTrajectoryName(project.trajectories, t.name);
            names.append(QString::fromStdString(t.name));
            frames += t.frameCount();
            project.trajectories.push_back(std::move(t));
        }
        report.set("added", names);
        report.set("frames", frames);
    }
    const std::string out = args.value("out").value_or(path);
    saveProject(project, out);
    report.set("project", QString::fromStdString(out));
    addCounts(report, project);
    report.print(args.flag("json"));
    return 0;
}

} // namespace sf::cli
