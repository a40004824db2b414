// Coarse-model step time during a dynamic motion: a cantilever (clamped at
// x = 0) released from rest under gravity and shaken sideways by a tip load of
// its own weight, sin(2 pi t / 0.5 s), per grid size. Prints elements, nodes,
// free DOFs, Young's modulus, the median and max step time, the median and max
// CG iterations (sleep disabled), and the set-up (first step, with the
// factorisation of the rest system). "med ms" is wall time (StepStats), "cpu ms"
// the thread's CPU time. Then the cost of a frame at rest: a sleeping model's
// step, and a ProbeSimulation frame with the tool away from the sleeping
// object (its quiet-frame reuse on and off). Last, the cost of the probe's
// contact alone (ProbeContact::resolve) on a meniscus-sized grid (80 coarse
// elements) as the skin grows from 3.2K to 29K vertices: the tool pressed into
// the top over the same area, and away from the object.
// Usage: bench_coarse [steps [elements [sag]]] (one case only if given).
#include "../core/BoxGrid.h"
#include "mesh/MeshRepair.h"
#include "sim/coarse/CoarseModel.h"
#include "sim/contact/ProbeContact.h"
#include "sim/contact/ProbeSimulation.h"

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

// The box's surface, n x n quads a face, welded: the skin of a ProbeSimulation.
IndexedMesh boxSkin(const Eigen::Vector3d& size, int n) {
    IndexedMesh soup;
    const auto quad = [&](const Eigen::Vector3d& o, const Eigen::Vector3d& u,
                          const Eigen::Vector3d& v) {
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                const Eigen::Vector3d p = o + u * i / n + v * j / n;
                const int b = int(soup.positions.size());
                soup.positions.insert(soup.positions.end(),
                                      {p, p + u / n, p + u / n + v / n, p + v / n});
                soup.triangles.push_back({b, b + 1, b + 2});
                soup.triangles.push_back({b, b + 2, b + 3});
            }
    };
    const Eigen::Vector3d x(size.x(), 0, 0), y(0, size.y(), 0), z(0, 0, size.z()), o = 1e-4 * size;
    const Eigen::Vector3d inner = size - 2 * o;
    const Eigen::Vector3d xi(inner.x(), 0, 0), yi(0, inner.y(), 0), zi(0, 0, inner.z());
    quad(o, yi, xi);
    quad(o + zi, xi, yi);
    quad(o, xi, zi);
    quad(o + yi, zi, xi);
    quad(o, zi, yi);
    quad(o + xi, yi, zi);
    RepairReport report;
    return repairMesh(soup, report);
}

// Median microseconds of `frame()` over `count` calls.
template <typename Frame> double medianMicroseconds(int count, Frame frame) {
    std::vector<double> us;
    for (int i = 0; i < count; ++i) {
        const auto start = std::chrono::steady_clock::now();
        frame();
        us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() -
                                                               start).count());
    }
    return median(us);
}

// A model at rest (no gravity, no load) falls asleep within sleep_frames steps.
void runAtRest(const Case& c, int frames) {
    const double cell = 0.01;
    const HexGrid grid = test::boxGrid(c.length, c.width, c.height, cell);
    CoarseSettings settings;
    settings.fixedNodes = test::nodesAt(grid, 0, 0.0);
    CoarseModel model(grid, settings);
    for (int s = 0; s < 2 * settings.sleepFrames; ++s)
        model.step();
    const double sleeping = medianMicroseconds(frames, [&] { model.step(); });
    const Eigen::Vector3d size(c.length * cell, c.width * cell, c.height * cell);
    const IndexedMesh skin = boxSkin(size, 24);
    double probe[2] = {0.0, 0.0};
    bool asleep = model.asleep(), reused = true;
    for (int reuse = 0; reuse < 2; ++reuse) {
        ProbeSimulation simulation(grid, settings, skin, 0.25 * size.minCoeff());
        simulation.setReuseQuietFrames(reuse == 1);
        ToolPose away;
        away.position = Eigen::Vector3d(0.5 * size.x(), 0.5 * size.y(), 3.0 * size.z());
        for (int s = 0; s < 2 * settings.sleepFrames; ++s)
            simulation.advance(away);
        asleep = asleep && simulation.model().asleep();
        probe[reuse] = medianMicroseconds(frames, [&] {
            reused = simulation.advance(away).reused == (reuse == 1) && reused;
        });
    }
    std::printf("%6d %6d %7zu %12.3f %14.2f %14.2f %s\n", grid.elementCount(), grid.nodeCount(),
                skin.positions.size(), sleeping, probe[1], probe[0],
                asleep && reused ? "" : "(not asleep!)");
}

// The contact alone: one resolve from the rest state, pressed and away.
void runContact(int quads) {
    const double cell = 0.01;
    const HexGrid grid = test::boxGrid(8, 5, 2, cell); // 80 elements, like the meniscus
    const Eigen::Vector3d size(8 * cell, 5 * cell, 2 * cell);
    const IndexedMesh skin = boxSkin(size, quads);
    CoarseSettings settings;
    settings.fixedNodes = test::nodesAt(grid, 2, 0.0);
    const CoarseModel model(grid, settings);
    std::vector<double> mass(std::size_t(grid.nodeCount()));
    std::vector<char> fixed(std::size_t(grid.nodeCount()), 0);
    for (int i = 0; i < grid.nodeCount(); ++i)
        mass[std::size_t(i)] = model.lumpedMass()[3 * i];
    for (int i : settings.fixedNodes)
        fixed[std::size_t(i)] = 1;
    const Embedding embedding = embedPoints(skin.positions, grid);
    ProbeContact contact(skin, embedding, grid.elements, mass, fixed);
    // Radius 2 cm, 7.5 mm deep at the top's centre: a disc of about 1.6 cm.
    SphereTool pressed;
    pressed.radius = 0.02;
    pressed.pose.position = Eigen::Vector3d(0.5 * size.x(), 0.5 * size.y(), size.z() + 0.02 - 0.0075);
    SphereTool away = pressed;
    away.pose.position.z() += 0.1;
    const Eigen::VectorXd rest = model.positions();
    Eigen::VectorXd x = rest;
    int touched = 0;
    const double pressUs = medianMicroseconds(20000, [&] {
        x = rest;
        touched = int(contact.resolve(x, pressed, pressed.pose, settings.timeStep).vertices.size());
    });
    const double awayUs = medianMicroseconds(20000, [&] {
        x = rest;
        contact.resolve(x, away, away.pose, settings.timeStep);
    });
    std::printf("%6d %7zu %9zu %8d %8d %10.2f %10.2f\n", grid.elementCount(), skin.positions.size(),
                skin.triangles.size(), contact.index().clusterCount(), touched, pressUs, awayUs);
}

} // namespace

int main(int argc, char** argv) {
    const int steps = argc > 1 ? std::atoi(argv[1]) : 300;
    const int only = argc > 2 ? std::atoi(argv[2]) : 0; // a case's element count, 0: all
    const double onlySag = argc > 3 ? std::atof(argv[3]) : 0.0;
    const std::vector<Case> cases = {{5, 4, 4}, {8, 4, 4}, {39, 7, 7}, {39, 9, 9}, {80, 10, 10}};
    std::printf("Cantilever under gravity, shaken at the tip; h = %g s, tolerance %g, %d steps\n",
                kTimeStep.defaultValue, kSolverTolerance.defaultValue, steps);
    for (double sag : {0.1, 0.5}) {
        std::printf("\nE chosen for a static tip sag under gravity of %g x length\n", sag);
        std::printf("%6s %6s %6s %5s %8s %8s %8s %5s %5s %9s\n", "elems", "nodes", "DOFs", "E",
                    "med ms", "max ms", "cpu ms", "itMed", "itMax", "setup ms");
        for (const Case& c : cases)
            if ((only == 0 || only == c.length * c.width * c.height) &&
                (onlySag == 0.0 || onlySag == sag))
                run(c, sag, steps);
    }
    std::printf("\nAt rest, asleep, median us per frame: the model's step; a ProbeSimulation frame "
                "with the tool away, reusing the last frame (as shipped) and computing it\n");
    std::printf("%6s %6s %7s %12s %14s %14s\n", "elems", "nodes", "skin v", "step us",
                "probe us", "probe full us");
    for (const Case& c : cases)
        if (only == 0 || only == c.length * c.width * c.height)
            runAtRest(c, 20 * steps);
    std::printf("\nContact alone (ProbeContact::resolve, 4 sweeps), median us: the tool pressed "
                "into the top (touching the vertices shown) and away\n");
    std::printf("%6s %7s %9s %8s %8s %10s %10s\n", "elems", "skin v", "triangles", "clusters",
                "touched", "press us", "away us");
    for (int quads : {23, 40, 70})
        runContact(quads);
    return 0;
}
