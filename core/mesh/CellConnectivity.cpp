#include "mesh/CellConnectivity.h"

#include <algorithm>
#include <array>

namespace sf {
namespace {

constexpr std::array<std::array<int, 3>, 6> kFaceSteps = {
    {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}}};

// The 20 neighbours that share only an edge (12) or a corner (8) with a cell.
constexpr std::array<std::array<int, 3>, 20> diagonalSteps() {
    std::array<std::array<int, 3>, 20> steps{};
    int n = 0;
    for (int z = -1; z <= 1; ++z)
        for (int y = -1; y <= 1; ++y)
            for (int x = -1; x <= 1; ++x)
                if ((x != 0) + (y != 0) + (z != 0) >= 2)
                    steps[n++] = {x, y, z};
    return steps;
}
constexpr auto kDiagonalSteps = diagonalSteps();

Eigen::Vector3i step(const std::array<int, 3>& s) {
    return {s[0], s[1], s[2]};
}

bool keptAt(const Lattice& lattice, const std::vector<char>& kept, const Eigen::Vector3i& c) {
    return lattice.contains(c) && kept[std::size_t(lattice.index(c))];
}

int faceNeighbours(const Lattice& lattice, const std::vector<char>& kept,
                   const Eigen::Vector3i& c) {
    int n = 0;
    for (const auto& s : kFaceSteps)
        n += keptAt(lattice, kept, c + step(s));
    return n;
}

// Is there a face-connected path from c to c + d through kept cells of their
// common block? Block cells are c moved by d along a subset of d's non-zero
// axes; a bit mask over the axes names each, and face neighbours differ in one bit.
bool connectedInBlock(const Lattice& lattice, const std::vector<char>& kept,
                      const Eigen::Vector3i& c, const Eigen::Vector3i& d) {
    int axes = 0;
    for (int a = 0; a < 3; ++a)
        axes |= (d[a] != 0) << a;
    auto blockCell = [&](int mask) {
        Eigen::Vector3i x = c;
        for (int a = 0; a < 3; ++a)
            x[a] += ((mask >> a) & 1) * d[a];
        return x;
    };
    unsigned reached = 1u;
    std::array<int, 8> stack{};
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const int mask = stack[--top];
        for (int a = 0; a < 3; ++a) {
            const int next = mask ^ (1 << a);
            if (!((axes >> a) & 1) || ((reached >> next) & 1) ||
                !keptAt(lattice, kept, blockCell(next)))
                continue;
            reached |= 1u << next;
            stack[top++] = next;
        }
    }
    return (reached >> axes) & 1u;
}

// Drops one cell of each weak pair around cell i in one sweep; returns the count.
int dropWeakPairsOf(const Lattice& lattice, std::vector<char>& kept, int i) {
    const Eigen::Vector3i c = lattice.cell(i);
    int dropped = 0;
    for (const auto& s : kDiagonalSteps) {
        const Eigen::Vector3i other = c + step(s);
        if (!keptAt(lattice, kept, other) || connectedInBlock(lattice, kept, c, step(s)))
            continue;
        // The weaker of the two goes; on a tie the later one, for determinism.
        const int own = faceNeighbours(lattice, kept, c);
        const int its = faceNeighbours(lattice, kept, other);
        const bool dropSelf = own < its || (own == its && i > lattice.index(other));
        kept[std::size_t(dropSelf ? i : lattice.index(other))] = 0;
        ++dropped;
        if (dropSelf)
            break;
    }
    return dropped;
}

} // namespace

int dropWeakConnections(const Lattice& lattice, std::vector<char>& kept) {
    int dropped = 0;
    // A drop can leave a new weak pair behind (a chain hanging by an edge), so sweep
    // until a sweep drops nothing.
    for (int sweep = 1; sweep > 0;) {
        sweep = 0;
        for (int i = 0; i < int(kept.size()); ++i)
            if (kept[std::size_t(i)])
                sweep += dropWeakPairsOf(lattice, kept, i);
        dropped += sweep;
    }
    return dropped;
}

CellComponents faceComponents(const Lattice& lattice, const std::vector<char>& kept) {
    CellComponents result;
    result.label.assign(kept.size(), -1);
    std::vector<int> stack;
    for (int seed = 0; seed < int(kept.size()); ++seed) {
        if (!kept[std::size_t(seed)] || result.label[std::size_t(seed)] >= 0)
            continue;
        const int id = int(result.sizes.size());
        result.sizes.push_back(0);
        result.label[std::size_t(seed)] = id;
        stack.push_back(seed);
        while (!stack.empty()) {
            const Eigen::Vector3i c = lattice.cell(stack.back());
            stack.pop_back();
            ++result.sizes.back();
            for (const auto& s : kFaceSteps) {
                const Eigen::Vector3i n = c + step(s);
                if (!keptAt(lattice, kept, n) || result.label[std::size_t(lattice.index(n))] >= 0)
                    continue;
                result.label[std::size_t(lattice.index(n))] = id;
                stack.push_back(lattice.index(n));
            }
        }
    }
    return result;
}

int keepLargestComponent(const CellComponents& components, std::vector<char>& kept) {
    if (components.sizes.empty())
        return 0;
    const int largest = int(std::max_element(components.sizes.begin(), components.sizes.end()) -
                            components.sizes.begin());
    int dropped = 0;
    for (std::size_t i = 0; i < kept.size(); ++i)
        if (kept[i] && components.label[i] != largest) {
            kept[i] = 0;
            ++dropped;
        }
    return dropped;
}

} // namespace sf
