#pragma once
// Probe trajectories written as JavaScript (Qt's QJSEngine), for paths the
// generators do not make. The script sees a small API (docs/scripting.md):
//   radius, frameTime, up                  the tool radius (m), the frame time (s), the up vector
//   top()                                  the skin's highest point along up: {position, normal}
//   sample(region, count, seed)            points spread over a region ("up", "all", "box:...", "facing:...")
//   press(point, depth, seconds)           in along the inward normal to depth (of the thickness), hold, out
//   slide(point, depth, length, seconds)   a press that moves `length` tool radii along the surface
//   moveTo([x, y, z], seconds)             the tool's centre in a straight line
//   wait(seconds)                          the tool held where it is
//   emit(name[, {test: true}])             the path so far becomes a trajectory; the next starts empty
//   log(text)
// A script error or a bad argument is reported with the script's name, line
// and column, and no trajectory of that run is kept; a script that runs
// longer than the time limit, or is cancelled, is interrupted from a watchdog thread.

#include "common/Error.h"
#include "mesh/IndexedMesh.h"
#include "mesh/UpAxis.h"
#include "train/Trajectory.h"

#include <atomic>
#include <string>
#include <vector>

namespace sf {

// "FILE:LINE:COLUMN: what" (the column where the engine gives one, else the
// first character of the line's statement); "FILE: what" for an interrupted
// script, whose line the engine does not give (line 0).
class ScriptError : public Error {
public:
    ScriptError(const std::string& file, int line, int column, const std::string& what);
    int line() const { return line_; }
    int column() const { return column_; }

private:
    int line_, column_;
};

struct ScriptSetting {
    const IndexedMesh* skin = nullptr;
    UpAxis up = kDefaultUpAxis;
    double toolRadius = 0.0; // m, > 0
    double frameSeconds = 0.01;
    double timeLimitSeconds = 10.0;
    // Set from another thread to stop the script early ("FILE: cancelled").
    const std::atomic<bool>* cancel = nullptr;
};

struct ScriptRun {
    std::vector<Trajectory> trajectories; // in the order emitted, names as given
    std::vector<std::string> log;
};

// Runs `source` (named `fileName` in errors). Throws ScriptError.
ScriptRun runTrajectoryScript(const std::string& source, const std::string& fileName, const ScriptSetting& setting);

} // namespace sf
