// The accurate model's solve times (not a test; run by hand):
//   bench_accurate [max_elements]
// 1. Warm-started frames: a slab held at its bottom, a patch of its top
//    pulled down through tandem targets a little further each frame (the
//    training loop's pattern). Medians over the frames after the first (they
//    reuse its factor as CG's preconditioner); the first frame, which
//    factorises, is shown apart.
// 2. Cold start: a cube compressed 10% between plates in one step, Newton to
//    a relative residual of 1e-8, at several Poisson ratios.
#include "../core/BoxGrid.h"
#include "mesh/Embedding.h"
#include "sim/accurate/AccurateModel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace sf;
using sf::test::boxGrid;
using sf::test::nodesAt;

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

enum class Contact { Fixed, Growing, Sliding };

const char* caseName(Contact contact) {
    switch (contact) {
    case Contact::Fixed: return "warm frame";
    case Contact::Growing: return "warm frame, growing contact";
    case Contact::Sliding: return "warm frame, sliding contact";
    }
    return "";
}

// Frame f's targets. Fixed: the top's centre disc (radius 0.15 of the width)
// 1% of the thickness deeper each frame. Growing: a paraboloid indenter, the
// same depth at the centre, its contact radius growing with the square root
// of the depth (Hertz) up to 0.3 of the width: vertices join the contact set
// every frame and the old factor lacks their penalty stiffness. Sliding: the
// fixed case's disc, 5% deep, moved along x by half a cell each frame (a
// probe dragged over the skin, as in training): a ring of vertices comes and
// goes each frame.
void frameTargets(const HexGrid& grid, double width, double top, int f, int frames,
                  Contact contact, TandemTargets& targets) {
    const double depth = contact == Contact::Sliding ? 0.05 * top : 0.01 * (f + 1) * top;
    const double radius = contact == Contact::Growing ? 0.3 * width * std::sqrt((f + 1.0) / frames)
                                                      : 0.15 * width;
    const Eigen::Vector2d centre(width / 2 + (contact == Contact::Sliding ? 0.5 * f * grid.cellSize : 0.0),
                                 width / 2);
    targets.vertices.clear();
    targets.positions.clear();
    for (int n : nodesAt(grid, 2, top)) {
        const Eigen::Vector3d& p = grid.nodes[std::size_t(n)];
        const double r = (p.head<2>() - centre).norm();
        if (r >= radius)
            continue;
        const double d = contact == Contact::Growing ? depth * (1.0 - r * r / (radius * radius)) : depth;
        targets.vertices.push_back(n);
        targets.positions.push_back(p - Eigen::Vector3d(0, 0, d));
    }
}

void warmFrames(int nx, int nz, int frames, int threads, Contact contact = Contact::Fixed) {
    const double h = 0.01;
    const HexGrid grid = boxGrid(nx, nx, nz, h);
    AccurateSettings s;
    s.fixedNodes = nodesAt(grid, 2, 0.0);
    s.threads = threads;
    AccurateModel model(grid, s, embedPoints(grid.nodes, grid));
    TandemTargets targets;
    std::vector<double> ms, iterations, factor, factorizations, cg;
    double firstMs = 0.0, firstFactorMs = 0.0;
    for (int f = 0; f < frames; ++f) {
        frameTargets(grid, nx * h, nz * h, f, frames, contact, targets);
        const AccurateSolveStats stats = model.solve(targets);
        if (f == 0) {
            firstMs = stats.milliseconds;
            firstFactorMs = stats.factorMilliseconds / std::max(1, stats.factorizations);
        } else {
            ms.push_back(stats.milliseconds);
            iterations.push_back(stats.newtonIterations);
            factor.push_back(stats.factorMilliseconds / std::max(1, stats.factorizations));
            factorizations.push_back(stats.factorizations);
            cg.push_back(stats.cgIterations);
        }
        if (!stats.converged)
            std::printf("  frame %d did not converge (residual %.1e)\n", f, stats.relativeResidual);
    }
    std::printf("| %s | %d | %d | %d | %.0f | %.0f | %.0f | %.1f | %.1f | %.1f |\n",
                caseName(contact), model.elementCount(),
                3 * model.nodeCount(), threads, median(iterations), median(factorizations),
                median(cg), median(ms), firstMs, firstFactorMs);
}

void coldCompression(int n, double nu) {
    const HexGrid grid = boxGrid(n, n, n, 1.0 / n);
    AccurateSettings s;
    s.material.poissonRatio = nu;
    s.newtonTolerance = 1e-8;
    const std::vector<int> top = nodesAt(grid, 2, 1.0);
    s.fixedNodes = nodesAt(grid, 2, 0.0);
    s.fixedNodes.insert(s.fixedNodes.end(), top.begin(), top.end());
    AccurateModel model(grid, s);
    Eigen::VectorXd x = model.restPositions();
    for (int node : top)
        x[3 * node + 2] -= 0.1;
    model.setPositions(x);
    const AccurateSolveStats stats = model.solve({});
    std::printf("| cold 10%% compression, nu %.3f | %d | %d | %s | %d (%d projected) | %d | %d | %.1f | %.1e |\n",
                nu, model.elementCount(), 3 * model.nodeCount(), stats.converged ? "yes" : "no",
                stats.newtonIterations, stats.projectedIterations, stats.factorizations,
                stats.cgIterations, stats.milliseconds, stats.relativeResidual);
}

} // namespace

int main(int argc, char** argv) {
    const int maxElements = argc > 1 ? std::atoi(argv[1]) : 30000;
    std::printf("| case | elements | DOFs | threads | Newton iterations | factorisations | CG iterations | ms per frame | first frame ms | its ms per factorisation |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    for (int threads : {1, 2})
        warmFrames(12, 6, 8, threads); // 864 elements
    warmFrames(12, 6, 8, 2, Contact::Growing);
    warmFrames(12, 6, 8, 2, Contact::Sliding);
    if (maxElements >= 7000) {
        warmFrames(30, 8, 4, 2); // 7,200
        warmFrames(30, 8, 4, 2, Contact::Growing);
        warmFrames(30, 8, 4, 2, Contact::Sliding);
    }
    if (maxElements >= 28000) {
        // 28,800: a pillow-like slab. Growing contact over 8 frames: the
        // local correction's region grows with every frame since the factor.
        warmFrames(60, 8, 3, 2);
        warmFrames(60, 8, 8, 2, Contact::Growing);
        warmFrames(60, 8, 4, 2, Contact::Sliding);
    }
    std::printf("\n| case | elements | DOFs | converged | Newton iterations | factorisations | CG iterations | ms | relative residual |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    for (double nu : {0.3, 0.45, 0.49})
        coldCompression(8, nu);
    return 0;
}
