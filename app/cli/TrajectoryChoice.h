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

// A trajectory file: JSON {"name": ..., "frame_seconds": S, "positions": [[x, y, z], ...]}.
Trajectory readTrajectoryFile(const std::string& path);

} // namespace sf::cli
