#include "TrajectoryChoice.h"

#include "common/Error.h"
#include "train/PressPoint.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace sf::cli {

Trajectory readTrajectoryFile(const std::string& path) {
    QFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::ReadOnly))
        throw InvalidParameter(path, "cannot open: " + file.errorString().toStdString());
    QJsonParseError parse;
    const QJsonObject o = QJsonDocument::fromJson(file.readAll(), &parse).object();
    if (parse.error != QJsonParseError::NoError)
        throw InvalidParameter(path, "not a trajectory file (JSON error: " +
                                         parse.errorString().toStdString() + ")");
    Trajectory t;
    t.name = o.value("name").toString(QFileInfo(file).completeBaseName()).toStdString();
    t.frameSeconds = o.value("frame_seconds").toDouble(t.frameSeconds);
    if (!(t.frameSeconds > 0.0))
        throw InvalidParameter(path, "frame_seconds must be positive");
    const QJsonArray positions = o.value("positions").toArray();
    for (qsizetype i = 0; i < positions.size(); ++i) {
        const QJsonArray p = positions[i].toArray();
        ToolPose pose;
        pose.position = {p.at(0).toDouble(NAN), p.at(1).toDouble(NAN), p.at(2).toDouble(NAN)};
        if (p.size() != 3 || !pose.position.allFinite())
            throw InvalidParameter(path, "position " + std::to_string(i) +
                                             " is not three finite numbers");
        t.poses.push_back(pose);
    }
    if (t.poses.empty())
        throw InvalidParameter(path, "holds no positions");
    return t;
}

double radiusOption(const CliArgs& args, double fallback) {
    const double r = args.number("radius", fallback, -HUGE_VAL, HUGE_VAL);
    ParameterInfo option = kToolRadius;
    option.key = "--radius";
    option.check(r);
    return r;
}

double toolRadiusFor(const Trajectory& trajectory, const CliArgs& args, double fallback) {
    if (args.value("radius"))
        return fallback;
    return trajectory.toolRadius > 0.0 ? trajectory.toolRadius : fallback;
}

Trajectory chooseTrajectory(const Project& project, const CliArgs& args, double toolRadius,
                            double frameSeconds) {
    const std::string choice = args.value("trajectory").value_or("press");
    const int frames = static_cast<int>(args.number("frames", 120, 4, 1e7));
    const double depth = args.parameter(kPressDepth, kPressDepth.defaultValue);
    if (choice == "press" || choice == "slide") {
        Trajectory t =
            generatedTrajectory(project.skin, project.up,
                                choice == "press" ? GeneratedMove::Press : GeneratedMove::Slide,
                                depth, toolRadius, frames);
        t.frameSeconds = frameSeconds;
        return t;
    }
    for (const Trajectory& t : project.trajectories)
        if (t.name == choice)
            return t;
    if (QFileInfo::exists(QString::fromStdString(choice)))
        return readTrajectoryFile(choice);
    throw InvalidParameter("--trajectory", "'" + choice +
                                               "' is neither press, slide, a trajectory of the "
                                               "project nor a file");
}

} // namespace sf::cli
