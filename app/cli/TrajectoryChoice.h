#pragma once
// The --trajectory option of the trajectory-taking commands (cli.md): a name
// stored in the project, a trajectory file, or a generated press or slide at
// the default press point.

#include "CliArgs.h"

#include "project/Project.h"

namespace sf::cli {

// `frameSeconds`: the time between poses of a generated trajectory.
// Throws InvalidParameter naming --trajectory when nothing matches.
Trajectory chooseTrajectory(const Project& project, const CliArgs& args, double toolRadius,
                            double frameSeconds);

// --radius R, checked against the tool radius's range; `fallback` without it.
double radiusOption(const CliArgs& args, double fallback);

// The tool's radius for `trajectory`: --radius if given, else the one the
// trajectory was made for, else `fallback` (the project's).
double toolRadiusFor(const Trajectory& trajectory, const CliArgs& args, double fallback);

// A trajectory file: JSON {"name": ..., "frame_seconds": S, "positions": [[x, y, z], ...]}.
Trajectory readTrajectoryFile(const std::string& path);

} // namespace sf::cli
