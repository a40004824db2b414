// Coarse-model step time during a dynamic motion: a cantilever (clamped at
// x = 0) released from rest under gravity and shaken sideways by a tip load of
// its own weight, sin(2 pi t / 0.5 s), per grid size. Prints elements, nodes,
// free DOFs, Young's modulus, the median and max step time, the median and max
// CG iterations (sleep disabled), and the set-up (first step, with the
// factorisation of the rest system). "med ms" is wall time (StepStats), "cpu ms"
// the thread's CPU time. Usage: bench_coarse [steps]
#include "../core/BoxGrid.h"
#include "sim/CoarseModel.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

using namespace sf;

namespace {

struct Case {
    int length, width, height; // cells along x (clamped at x = 0), y, z
};

// This thread's CPU time: on a shared machine the wall clock also counts the
// time other processes ran.
double threadMilliseconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

template <typename T> T median(std::vector<T> values) {
    std::nth_element(values.begin(), values.begin() + long(values.size() / 2), values.end());
    return values[values.size() / 2];
}

// Young's modulus that sags the beam's tip by `sag` of its length under its own
// weight (Euler-Bernoulli: w = q L^4 / (8 E I)).
double modulusForSag(const Case& c, double cell, double density, double sag) {
    const double L = c.length * cell, b = c.width * cell, t = c.height * cell;
    const double q = density * 9.81 * b * t;
    const double I = b * t * t * t / 12.0;
    return q * L * L * L / (8.0 * I * sag);
}

void run(const Case& c, double sag, int steps) {
    const double cell = 0.01;
    const HexGrid grid = test::boxGrid(c.length, c.width, c.height, cell);
    CoarseSettings settings;
    settings.material.youngsModulus = modulusForSag(c, cell, settings.material.density, sag);
    settings.gravityEnabled = true;
    settings.sleepSpeed = 0.0;
    settings.fixedNodes = test::nodesAt(grid, 0, 0.0);
    CoarseModel model(grid, settings);
    const std::vector<int> tip = test::nodesAt(grid, 0, c.length * cell);
    const double weight = model.lumpedMass().sum() / 3.0 * 9.81;
    Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * grid.nodeCount());
    const auto shake = [&](int step) {
        const double t = step * settings.timeStep;
        for (int node : tip)
            f[3 * node + 1] = weight / double(tip.size()) * std::sin(2.0 * M_PI * t / 0.5);
        model.setExternalForces(f);
    };
    const auto start = std::chrono::steady_clock::now();
    model.step(); // factorises the rest system
    const double setup =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::vector<double> ms, cpu;
    std::vector<int> iterations;
    for (int s = 0; s < steps; ++s) {
        shake(s + 1);
        const double cpu0 = threadMilliseconds();
        const StepStats stats = model.step();
        cpu.push_back(threadMilliseconds() - cpu0);
        ms.push_back(stats.milliseconds);
        iterations.push_back(stats.solverIterations);
    }
    const int dofs = 3 * (grid.nodeCount() - int(settings.fixedNodes.size()));
    std::printf("%6d %6d %6d %5.0e %8.3f %8.3f %8.3f %5d %5d %9.1f\n", grid.elementCount(),
                grid.nodeCount(), dofs, settings.material.youngsModulus, median(ms),
                *std::max_element(ms.begin(), ms.end()), median(cpu), median(iterations),
                *std::max_element(iterations.begin(), iterations.end()), setup);
}

} // namespace

int main(int argc, char** argv) {
    const int steps = argc > 1 ? std::atoi(argv[1]) : 300;
    const std::vector<Case> cases = {{5, 4, 4}, {8, 4, 4}, {39, 7, 7}, {39, 9, 9}, {80, 10, 10}};
    std::printf("Cantilever under gravity, shaken at the tip; h = %g s, tolerance %g, %d steps\n",
                kTimeStep.defaultValue, kSolverTolerance.defaultValue, steps);
    for (double sag : {0.1, 0.5}) {
        std::printf("\nE chosen for a static tip sag under gravity of %g x length\n", sag);
        std::printf("%6s %6s %6s %5s %8s %8s %8s %5s %5s %9s\n", "elems", "nodes", "DOFs", "E",
                    "med ms", "max ms", "cpu ms", "itMed", "itMax", "setup ms");
        for (const Case& c : cases)
            run(c, sag, steps);
    }
    return 0;
}
