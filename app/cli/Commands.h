#pragma once
// The commands of stampforge-cli (docs: ../shared/design/cli.md, README).
// Each returns the exit status: 0 done, 1 the work failed, 2 bad usage or input.
// They throw sf::Error or UsageError for status 2; main() prints and maps them.

#include <string>
#include <vector>

namespace sf::cli {

using Args = std::vector<std::string>;

struct Command {
    const char* name;
    const char* summary;
    const char* usage;  // shown by --help
    int (*run)(const Args& args);
};

int runInfo(const Args& args);
int runNew(const Args& args);
int runShow(const Args& args);
int runGrid(const Args& args);
int runSimulate(const Args& args);
int runAccurate(const Args& args);
int runSkin(const Args& args);
int runTrajectory(const Args& args);
int runTrain(const Args& args);
int runMerge(const Args& args);

const std::vector<Command>& commands();

} // namespace sf::cli
