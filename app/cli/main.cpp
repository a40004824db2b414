// stampforge-cli: the headless door to everything the GUI does to a project.
// One catch-all here maps failures to the exit statuses of the CLI contract.
#include "CliArgs.h"
#include "Commands.h"

#include "common/Error.h"

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

namespace sf::cli {

const std::vector<Command>& commands() {
    static const std::vector<Command> list = {
        {"info", "import a mesh file and describe it",
         "stampforge-cli info MESH [--json] [--import-timeout S] [--import-memory MIB]", runInfo},
        {"new", "create a project from a mesh",
         "stampforge-cli new PROJECT --mesh MESH [--name NAME] [--up +x|-x|+y|-y|+z|-z]\n"
         "                   [--force] [--json] [--import-timeout S] [--import-memory MIB]",
         runNew},
        {"show", "describe a project", "stampforge-cli show PROJECT [--json]", runShow},
        {"skin", "build the skin from the imported mesh: subdivide, split edges or decimate",
         "stampforge-cli skin PROJECT (--subdivide loop|sqrt3 [--levels N] | --edge-length L |\n"
         "                   --target-vertices N | --imported) [--out PROJECT] [--json] [--quiet]\n"
         "  The skin is always built from the imported mesh, so repeating a command does not\n"
         "  compound. A new skin removes the coarse and accurate grids (rebuild them with grid).",
         runSkin},
        {"grid", "build the coarse and the accurate grid, embeddings, supports and materials",
         "stampforge-cli grid PROJECT [--cells N | --cell-size S] [--no-surface-cells]\n"
         "                   [--drop-weak-connections] [--keep-all-components]\n"
         "                   [--support bottom|bottom:H|box:X0,Y0,Z0,X1,Y1,Z1|plane:PX,PY,PZ,NX,NY,NZ]...\n"
         "                   [--youngs-modulus PA] [--poisson-ratio NU] [--density KG_M3]\n"
         "                   [--mass-damping A] [--stiffness-damping B] [--time-step S]\n"
         "                   [--coarse-volume-integration selective-reduced|full]\n"
         "                   [--gravity on|off] (bottom and gravity follow the project's up axis)\n"
         "                   [--accurate-cells M] [--shell-thickness M] [--shell-stiffness F]\n"
         "                   [--accurate-youngs-modulus PA] [--accurate-poisson-ratio NU]\n"
         "                   [--accurate-density KG_M3] [--volume-integration selective-reduced|full]\n"
         "                   [--newton-tolerance T] [--newton-max-iterations N] [--threads N]\n"
         "                   [--out PROJECT] [--json]",
         runGrid},
        {"trajectory", "add, list or remove the project's probe trajectories",
         "stampforge-cli trajectory PROJECT (--generate press|slide|grid | --keyframes FILE |\n"
         "                   --script FILE.js | --csv FILE | --list | --remove NAME) [--name NAME] [--test]\n"
         "                   [--radius R] [--frames N] [--out PROJECT] [--json]\n"
         "  --generate press|slide: at the skin's highest point along the up axis;\n"
         "  --generate grid: [--count N] presses (or --move slide) spread over\n"
         "                   [--region up|all|box:X0,Y0,Z0,X1,Y1,Z1|facing:NX,NY,NZ,COS] from [--seed S];\n"
         "                   each [--depth F] of the thickness under it, slides [--slide-length L] radii.\n"
         "  --keyframes FILE, --csv FILE: rows t,x,y,z[,qx,qy,qz,qw] (a header row is optional),\n"
         "                   keyframes joined [--interpolation smooth|linear], a tool track linearly,\n"
         "                   sampled at the coarse time step. --test holds them out of training.\n"
         "  --script FILE.js: JavaScript that emits trajectories (docs/scripting.md), interrupted\n"
         "                   after [--time-limit S] seconds (10); an error names its line and column.",
         runTrajectory},
        {"train", "tandem training of the training trajectories in worker threads",
         "stampforge-cli train PROJECT [--threads N] [--every K] [--resume]\n"
         "                   [--detail-tolerance F] [--kinetic-ratio R] [--frame-iterations N]\n"
         "                   [--stamp-radius R] [--stamp-samples N]\n"
         "                   [--shard K/N --out PART] [--out PROJECT] [--json] [--quiet]\n"
         "  Every K-th frame in contact is a candidate; it becomes an example unless its u is\n"
         "  below a fifth of the trajectory's largest, it is like one kept before, or the coarse\n"
         "  body moves (kinetic energy above R times its elastic energy). All of that is judged\n"
         "  on the coarse model, so the accurate model solves the examples only, and each\n"
         "  example's stamp is baked (radius 0: two tool radii; samples 0: from the skin's edge\n"
         "  length). Ctrl-C keeps the finished trajectories; --resume trains only those missing\n"
         "  or made with another set-up, and bakes the stamps again if the stamp settings\n"
         "  changed. A solve that takes more than N Newton iterations (200) fails; 5 failed\n"
         "  solves in a row end the trajectory, keeping its examples. --shard K/N trains only the\n"
         "  training trajectories whose ordinal is K modulo N, into PART (merge folds them in).",
         runTrain},
        {"merge", "fold the parts of a sharded training run into the project",
         "stampforge-cli merge PROJECT PART... [--out PROJECT] [--json]\n"
         "  Every part of one run (train --shard K/N --out PART), each share once, trained for\n"
         "  this project's set-up and trajectories: the result is the one a single run makes.\n"
         "  A missing, duplicated, foreign or corrupt part is refused; the project is unchanged.",
         runMerge},
        {"simulate", "run the coarse model along a probe trajectory",
         "stampforge-cli simulate PROJECT [--trajectory press|slide|NAME|FILE] [--frames N]\n"
         "                   [--depth F] [--radius R] [--friction MU] [--settle S] [--store]\n"
         "                   [material and time-step options of grid] [--json] [--quiet]",
         runSimulate},
        {"accurate", "run the coarse and the accurate model in tandem along a probe trajectory",
         "stampforge-cli accurate PROJECT [--trajectory press|slide|NAME|FILE] [--frames N]\n"
         "                   [--depth F] [--radius R] [--friction MU] [--newton-tolerance T]\n"
         "                   [--newton-max-iterations N] [--tandem-stiffness K]\n"
         "                   [--load-halvings N] [--threads N] [--json] [--quiet]",
         runAccurate},
    };
    return list;
}

namespace {

void printUsage(std::FILE* out) {
    std::fprintf(out, "usage: stampforge-cli COMMAND [ARGS] [OPTIONS]\n\ncommands:\n");
    for (const Command& c : commands())
        std::fprintf(out, "  %-10s %s\n", c.name, c.summary);
    std::fprintf(out, "\n`stampforge-cli COMMAND --help` for a command's options.\n"
                      "Exit status: 0 done, 1 the work failed, 2 bad usage or input.\n");
}

int dispatch(int argc, char** argv) {
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
        printUsage(argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    const std::string name = argv[1];
    for (const Command& c : commands()) {
        if (name != c.name)
            continue;
        Args args(argv + 2, argv + argc);
        for (const std::string& a : args)
            if (a == "--help" || a == "-h") {
                std::printf("%s\n  %s\n", c.usage, c.summary);
                return 0;
            }
        return c.run(args);
    }
    throw UsageError{name + ": unknown command (stampforge-cli --help lists them)"};
}

} // namespace
} // namespace sf::cli

int main(int argc, char** argv) {
    try {
        return sf::cli::dispatch(argc, argv);
    } catch (const sf::cli::UsageError& e) {
        std::fprintf(stderr, "error: %s\n", e.message.c_str());
    } catch (const sf::Error& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: internal: %s\n", e.what());
        return 1;
    }
    return 2;
}
