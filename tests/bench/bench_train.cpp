// Tandem training's throughput (not a test; run by hand):
//   bench_train [meniscus|wedge|all] [trajectories [nesting [coarse cells]]]
// Two scenes at the paper's scales, built in code: "meniscus" (a flattened
// ellipsoid held at its bottom, 6 coarse cells along its length: 82 coarse
// elements and, with the accurate grid nested 2 or 3 times as fine, 472 or
// 1326 accurate ones, 3.1K skin vertices, 40 grid presses) and "wedge" (a
// wedge-shaped block held at its base, 8 coarse cells: 84 coarse and 554
// accurate elements, 9 cells: 153 and 786; 7K skin vertices, 40 slides).
// Nested grids come in whole subdivisions, so the paper's 80 coarse and 900
// accurate elements lie between two of them. Each is trained with 1 and 2 threads (the results must be the
// same bits); the table gives the wall time, accurate frames and kept
// examples per second, the time per stage summed over the trajectories
// (coarse steps, accurate solves, stamp baking), and what the examples and
// stamps take in the project file.
#include "../core/ShapeFixtures.h"
#include "../core/TrainingFixtures.h"
#include "io/ProjectSections.h"
#include "io/TrainingDigest.h"
#include "train/ExampleSelection.h"
#include "train/TandemTrainer.h"
#include "train/TrajectoryGenerator.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

using namespace sf;

namespace {

struct Scene {
    std::string name;
    Project project;
};

// A closed skin of `rings` x `segments` on the unit sphere, scaled per axis.
IndexedMesh ellipsoid(int rings, int segments, const Eigen::Vector3d& radii) {
    IndexedMesh m = test::uvSphere(rings, segments, 1.0);
    for (Eigen::Vector3d& p : m.positions)
        p = p.cwiseProduct(radii);
    return m;
}

// The sphere pushed into a wedge: x kept, the height grows with y.
IndexedMesh wedge(int rings, int segments) {
    IndexedMesh m = test::uvSphere(rings, segments, 1.0);
    for (Eigen::Vector3d& p : m.positions) {
        const Eigen::Vector3d c = p.cwiseMax(-0.999).cwiseMin(0.999);
        p = Eigen::Vector3d(0.04 * c.x(), 0.03 * c.y(), 0.012 * (c.z() + 1.0) * (0.35 + 0.65 * (c.y() + 1.0) / 2.0));
    }
    return m;
}

Project sceneProject(IndexedMesh skin, int coarseCells, int nesting, GeneratedMove move, int trajectories,
                     int frames) {
    Project p = test::heldProject(std::move(skin), coarseCells, nesting);
    GeneratorSettings g;
    g.move = move;
    g.toolRadius = p.probe.radiusFor(p.skin) * 0.5;
    g.depthFraction = 0.15;
    g.frames = frames;
    g.frameSeconds = p.coarse->settings.timeStep;
    std::string why;
    p.trajectories = gridTrajectories(p.skin, UpAxis::PlusZ, *parseSurfaceRegion("up", why), trajectories, g);
    p.probe.radius = g.toolRadius;
    return p;
}

void run(const Scene& scene) {
    const Project& p = scene.project;
    std::printf("\n%s: %d coarse elements, %d accurate, %zu skin vertices, %zu trajectories of %d frames\n",
                scene.name.c_str(), p.coarse->grid.elementCount(), p.accurate->grid.elementCount(),
                p.skin.positions.size(), p.trajectories.size(), p.trajectories.front().frameCount());
    std::printf("%8s %9s %10s %12s %11s %10s %10s %10s %10s %8s %10s\n", "threads", "wall s", "solved", "frames/s",
                "examples", "ex/s", "coarse s", "accur. s", "stamps s", "stamps", "data MB");
    TrainingSet first;
    for (int threads : {1, 2}) {
        TrainingOptions options;
        options.threads = threads;
        const auto start = std::chrono::steady_clock::now();
        const TrainingRun r = trainProject(p, options, io::trainingSetupDigest(p, options), io::trajectoryDigests(p),
                                           nullptr, false, {}, nullptr);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        int solved = 0;
        double coarse = 0, accurate = 0, stamps = 0;
        for (const TrajectoryTraining& t : r.set.trajectories) {
            solved += t.solvedFrames;
            coarse += t.coarseSeconds;
            accurate += t.accurateSeconds;
            stamps += t.stampSeconds;
        }
        const std::vector<ExampleRef> kept = selectExamples(r.set, similarityRuleFor(p, options));
        Project trained = p;
        trained.training = r.set;
        std::printf("%8d %9.2f %10d %12.1f %11zu %10.1f %10.2f %10.2f %10.3f %8d %10.2f\n", threads, wall, solved,
                    solved / wall, kept.size(), double(kept.size()) / wall, coarse, accurate, stamps,
                    stampedExamples(r.set, kept), double(io::trainedDataBytes(trained)) / 1e6);
        if (threads == 1)
            first = r.set;
        else if (!(first == r.set))
            std::printf("  ERROR: 2 threads gave other results than 1\n");
    }
}

} // namespace

int main(int argc, char** argv) {
    const std::string which = argc > 1 ? argv[1] : "all";
    const int count = argc > 2 ? std::atoi(argv[2]) : 40;
    const int nesting = argc > 3 ? std::atoi(argv[3]) : 2;
    const int cells = argc > 4 ? std::atoi(argv[4]) : 0; // 0: the scene's own
    if ((which != "all" && which != "meniscus" && which != "wedge") || count < 1 || nesting < 1 || cells < 0) {
        std::fprintf(stderr, "usage: bench_train [meniscus|wedge|all] [trajectories [nesting [coarse cells]]]\n");
        return 2;
    }
    if (which != "wedge")
        run({"meniscus", sceneProject(ellipsoid(40, 80, {0.02, 0.015, 0.008}), cells > 0 ? cells : 6, nesting, GeneratedMove::Press, count, 150)});
    if (which != "meniscus")
        run({"wedge", sceneProject(wedge(60, 120), cells > 0 ? cells : 8, nesting, GeneratedMove::Slide, count, 150)});
    return 0;
}
