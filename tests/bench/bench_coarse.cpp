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
// elements) as the skin grows from 3.2K to 29K vertices, the tool pressed into
// the top and away from the object: a 2 cm tool (its contact grows with the
// skin), then a tool sized to touch about 100 vertices at every skin size;
// "of it: answer" is what the body's answer to the corrections (StepResponse,
// as ProbeSimulation sets it) adds to the press.
// Usage: bench_coarse [steps [elements [sag]]] (one case only if given), or
// bench_coarse contact [frames] for the contact tables alone, bench_coarse
// contact-sim [presses] for the one in a simulation.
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
#include <string>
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

// The contact alone on a meniscus-sized grid (8 x 5 x 2 cells of 1 cm, 80
// elements) with a box skin of `quads` x `quads` quads a face.
class ContactBench {
public:
    explicit ContactBench(int quads)
        : grid_(test::boxGrid(8, 5, 2, kCell)), size_(8 * kCell, 5 * kCell, 2 * kCell),
          skin_(boxSkin(size_, quads)), settings_(fixedBottom(grid_)), model_(grid_, settings_),
          embedding_(embedPoints(skin_.positions, grid_)),
          contact_(skin_, embedding_, grid_.elements, masses(), fixedFlags()),
          rest_(model_.positions()) {
        // As ProbeSimulation: the corrections spread by the step's system.
        contact_.setResponse([this](const Eigen::VectorXd& dx, const std::vector<int>& vertices,
                                    Eigen::VectorXd& move) {
            const auto start = std::chrono::steady_clock::now();
            auto force = model_.respondToCorrection(dx, embedding_.weights, vertices, move);
            answerUs_ += std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
            return force;
        });
    }

    // The tool of `radius` pressed into the top's centre by 3/8 of its radius
    // (7.5 mm for 2 cm), from the rest state: the contact set's size.
    int touchedBy(double radius) {
        Eigen::VectorXd x = rest_;
        const SphereTool tool = pressed(radius);
        return int(contact_.resolve(x, tool, tool.pose, settings_.timeStep).vertices.size());
    }

    // The smallest radius (to 0.01 mm) whose press touches at least `count`
    // vertices: the same contact at every skin size.
    double radiusTouching(int count) {
        double lo = 1e-4, hi = 0.04;
        while (hi - lo > 1e-5) {
            const double r = 0.5 * (lo + hi);
            (touchedBy(r) >= count ? hi : lo) = r;
        }
        return hi;
    }

    // Prints the median cost of a resolve from rest over `frames`, pressed and away.
    void print(const char* label, double radius, int frames) {
        const SphereTool tool = pressed(radius);
        SphereTool away = tool;
        away.pose.position.z() += 0.1;
        Eigen::VectorXd x = rest_;
        const int touched = touchedBy(radius);
        const double pressUs = medianMicroseconds(frames, [&] {
            x = rest_;
            contact_.resolve(x, tool, tool.pose, settings_.timeStep);
        });
        // The same without the body's answer (StepResponse): what the answer costs.
        const ProbeContact::Response answer = contact_.response();
        contact_.setResponse({});
        const double withoutAnswerUs = medianMicroseconds(frames, [&] {
            x = rest_;
            contact_.resolve(x, tool, tool.pose, settings_.timeStep);
        });
        contact_.setResponse(answer);
        const double awayUs = medianMicroseconds(frames, [&] {
            x = rest_;
            contact_.resolve(x, away, away.pose, settings_.timeStep);
        });
        std::printf("%-12s %6d %7zu %9zu %8d %7.2f %8d %10.2f %10.2f %10.2f\n", label,
                    grid_.elementCount(), skin_.positions.size(), skin_.triangles.size(),
                    contact_.index().clusterCount(), 1e3 * radius, touched, pressUs,
                    pressUs - withoutAnswerUs, awayUs);
    }

    // The contact's cost in a simulation: the tool enters the top's centre,
    // 3/8 of its radius deep after 0.3 s (3 cm/s for the 2 cm tool), holds
    // 0.3 s and leaves, the coarse model stepping and taking the contact's
    // corrections at every frame (as ProbeSimulation does), `presses` times
    // from rest. Prints the median cost of a resolve in contact, with the
    // median number of vertices touched then, and of a step for comparison.
    void printPress(const char* label, double radius, int presses) {
        const double h = settings_.timeStep, depth = 0.375 * radius;
        const int in = int(std::lround(0.3 / h));
        std::vector<double> contactUs, answerUs, stepUs;
        std::vector<double> touched;
        for (int press = 0; press < presses; ++press) {
            model_.reset();
            contact_.reset();
            SphereTool tool = pressed(radius);
            const double top = tool.pose.position.z() + depth; // touching, not in
            ToolPose previous = tool.pose;
            previous.position.z() = top;
            for (int f = 1; f <= 3 * in; ++f) {
                const double into = f <= in ? depth * f / in : f <= 2 * in ? depth : depth * (3 * in - f) / in;
                tool.pose.position.z() = top - into;
                auto start = std::chrono::steady_clock::now();
                model_.step();
                stepUs.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
                x_ = model_.positions();
                answerUs_ = 0.0;
                start = std::chrono::steady_clock::now();
                const ContactState& state = contact_.resolve(x_, tool, previous, h);
                const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
                if (state.inContact()) {
                    contactUs.push_back(us);
                    answerUs.push_back(answerUs_);
                    touched.push_back(double(state.vertices.size()));
                    model_.correctPositions(x_);
                }
                previous = tool.pose;
            }
        }
        std::printf("%-12s %6d %7zu %9zu %8d %7.2f %8.0f %10.2f %13.2f %10.2f\n", label,
                    grid_.elementCount(), skin_.positions.size(), skin_.triangles.size(),
                    contact_.index().clusterCount(), 1e3 * radius, median(touched), median(contactUs),
                    median(answerUs), median(stepUs));
    }

private:
    static constexpr double kCell = 0.01;
    static CoarseSettings fixedBottom(const HexGrid& grid) {
        CoarseSettings settings;
        settings.fixedNodes = test::nodesAt(grid, 2, 0.0);
        return settings;
    }
    std::vector<double> masses() const {
        std::vector<double> mass(std::size_t(grid_.nodeCount()));
        for (int i = 0; i < grid_.nodeCount(); ++i)
            mass[std::size_t(i)] = model_.lumpedMass()[3 * i];
        return mass;
    }
    std::vector<char> fixedFlags() const {
        std::vector<char> fixed(std::size_t(grid_.nodeCount()), 0);
        for (int i : settings_.fixedNodes)
            fixed[std::size_t(i)] = 1;
        return fixed;
    }
    SphereTool pressed(double radius) const {
        SphereTool tool;
        tool.radius = radius;
        tool.pose.position = Eigen::Vector3d(0.5 * size_.x(), 0.5 * size_.y(),
                                             size_.z() + radius - 0.375 * radius);
        return tool;
    }

    HexGrid grid_;
    Eigen::Vector3d size_;
    IndexedMesh skin_;
    CoarseSettings settings_;
    CoarseModel model_;
    Embedding embedding_;
    ProbeContact contact_;
    Eigen::VectorXd rest_, x_;
    double answerUs_ = 0.0; // the time in the body's answer since reset
};

// The contact table: a 2 cm tool at every skin size (its contact grows with
// the skin's resolution), then a tool sized to touch about 100 vertices at
// every skin size (the cost of the same contact on a finer skin).
void runContactInSimulation(int presses);

void runContact(int frames) {
    std::printf("\nContact alone (ProbeContact::resolve, 4 sweeps), median us of %d frames from "
                "rest: the tool pressed 3/8 of its radius into the top's centre (touching the "
                "vertices shown) and away\n", frames);
    std::printf("%-12s %6s %7s %9s %8s %7s %8s %10s %10s %10s\n", "tool", "elems", "skin v",
                "triangles", "clusters", "r mm", "touched", "press us", "of it: answer", "away us");
    for (int quads : {23, 40, 70})
        ContactBench(quads).print("2 cm", 0.02, frames);
    for (int quads : {23, 40, 70}) {
        ContactBench bench(quads);
        bench.print("~100 touched", bench.radiusTouching(100), frames);
    }
    runContactInSimulation(std::max(1, frames / 200));
}

void runContactInSimulation(int presses) {
    std::printf("\nContact in a simulation (ProbeContact::resolve after each coarse step, h = 0.01 "
                "s), median us of the frames in contact over %d presses: in to 3/8 of the radius "
                "in 0.3 s, held 0.3 s, out in 0.3 s\n", presses);
    std::printf("%-12s %6s %7s %9s %8s %7s %8s %10s %13s %10s\n", "tool", "elems", "skin v",
                "triangles", "clusters", "r mm", "touched", "contact us", "of it: answer", "step us");
    for (int quads : {23, 40, 70}) {
        ContactBench bench(quads);
        bench.printPress("~100 touched", bench.radiusTouching(100), presses);
    }
}

} // namespace

int main(int argc, char** argv) {
    if (argc > 1 && std::string(argv[1]) == "contact") {
        runContact(argc > 2 ? std::atoi(argv[2]) : 20000);
        return 0;
    }
    if (argc > 1 && std::string(argv[1]) == "contact-sim") {
        runContactInSimulation(argc > 2 ? std::atoi(argv[2]) : 100);
        return 0;
    }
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
    runContact(20000);
    return 0;
}
