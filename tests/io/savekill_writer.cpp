// Saves a large project again and again for tst_savekill, which kills it at
// random moments. Generation G is named "gen-G", has G as its repair report's
// input triangle count, and is generation 0 moved by G along z, so a reader can
// tell a whole generation from a mixture of two.
//
// Usage: savekill_writer PATH FIRST_GENERATION [COUNT]
// Prints "begin G" before and "done G" after each save, flushed at once, so the
// test knows which generations may be on disk when the kill lands.

#include "common/Error.h"
#include "io/ProjectFile.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace {

// 125K triangles: one save takes tens of milliseconds on a slow machine.
constexpr int kGridSize = 250;

sf::Project generationZero() {
    sf::Project p;
    for (int j = 0; j <= kGridSize; ++j) {
        for (int i = 0; i <= kGridSize; ++i)
            p.skin.positions.emplace_back(i * 0.01, j * 0.01, 0.05 * std::sin(i * 0.3 + j * 0.2));
    }
    for (int j = 0; j < kGridSize; ++j) {
        for (int i = 0; i < kGridSize; ++i) {
            const int v = j * (kGridSize + 1) + i;
            p.skin.triangles.push_back({v, v + 1, v + kGridSize + 2});
            p.skin.triangles.push_back({v, v + kGridSize + 2, v + kGridSize + 1});
        }
    }
    p.skinSource = {"savekill.obj", "obj", {}};
    return p;
}

sf::Project generation(const sf::Project& zero, long g) {
    sf::Project p = zero;
    p.name = "gen-" + std::to_string(g);
    p.skinSource.repair.inputTriangles = std::size_t(g);
    for (Eigen::Vector3d& x : p.skin.positions)
        x.z() += double(g);
    return p;
}

void report(const char* event, long g) {
    std::printf("%s %ld\n", event, g);
    std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 3 || argc > 4) {
        std::fprintf(stderr, "usage: savekill_writer PATH FIRST_GENERATION [COUNT]\n");
        return 2;
    }
    const std::string path = argv[1];
    const long first = std::stol(argv[2]);
    const long count = argc == 4 ? std::stol(argv[3]) : std::numeric_limits<long>::max() - first;
    try {
        const sf::Project zero = generationZero();
        for (long g = first; g < first + count; ++g) {
            report("begin", g);
            sf::saveProject(generation(zero, g), path);
            report("done", g);
        }
    } catch (const sf::Error& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
    return 0;
}
