#include "mesh/NearestElement.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace sf {
namespace {

double squaredDistanceToCell(const Eigen::Vector3d& u, const Eigen::Vector3i& cell) {
    const Eigen::Vector3d lo = cell.cast<double>();
    return (lo - u).cwiseMax(u - lo - Eigen::Vector3d::Ones()).cwiseMax(0.0).squaredNorm();
}

// Calls visit(cell) for the lattice cells in the cube [c - r, c + r].
template <class Visit>
void forEachCellWithin(const Lattice& lattice, const Eigen::Vector3i& c, int r, Visit&& visit) {
    const Eigen::Vector3i lo = (c.array() - r).max(0);
    const Eigen::Vector3i hi = (c.array() + r).min(lattice.counts.array() - 1);
    for (int z = lo.z(); z <= hi.z(); ++z)
        for (int y = lo.y(); y <= hi.y(); ++y)
            for (int x = lo.x(); x <= hi.x(); ++x)
                visit(Eigen::Vector3i(x, y, z));
}

struct Best {
    int element = -1;
    double distance = std::numeric_limits<double>::infinity(); // squared
    void offer(int e, double d) {
        if (e >= 0 && (d < distance || (d == distance && e < element))) {
            element = e;
            distance = d;
        }
    }
};

} // namespace

NearestElement::NearestElement(const HexGrid& grid, const std::vector<int>& elementAt)
    : grid_(grid), lattice_(latticeOf(grid)), elementAt_(elementAt) {}

int NearestElement::find(const Eigen::Vector3d& u) {
    const int e = searchShells(u);
    return e >= 0 ? e : searchField(u);
}

// Shells of growing Chebyshev radius r around the point's (clamped) cell: every
// cell of shell r + 1 is at least r away, so once the best is within r it is final.
int NearestElement::searchShells(const Eigen::Vector3d& u) const {
    const Eigen::Vector3i home = lattice_.clampedCell(u);
    Best best;
    for (int r = 0; r <= kExactShells; ++r) {
        forEachCellWithin(lattice_, home, r, [&](const Eigen::Vector3i& c) {
            if ((c - home).cwiseAbs().maxCoeff() == r)
                best.offer(elementAt_[std::size_t(lattice_.index(c))], squaredDistanceToCell(u, c));
        });
        if (best.distance <= double(r) * r)
            return best.element;
    }
    return -1;
}

// The field holds the element nearest each cell's centre; the point's own
// nearest is among those recorded for its cell and the 26 around it.
int NearestElement::searchField(const Eigen::Vector3d& u) {
    if (field_.empty())
        buildField();
    Best best;
    forEachCellWithin(lattice_, lattice_.clampedCell(u), 1, [&](const Eigen::Vector3i& c) {
        const int e = field_[std::size_t(lattice_.index(c))];
        best.offer(e, squaredDistanceToCell(u, grid_.cells[std::size_t(e)]));
    });
    return best.element;
}

// A vector distance transform: element labels propagated outward in order of
// distance (Dijkstra over the 26-neighbourhood, each cell taking the closest of
// its neighbours' elements), seeded only from elements with a free neighbour.
// Propagation can miss the true nearest by a hair (measured: a few thousandths of
// a cell, rarely). O(L log L) for L lattice cells.
void NearestElement::buildField() {
    field_ = elementAt_;
    std::vector<float> distance(field_.size(), std::numeric_limits<float>::infinity());
    using Entry = std::pair<float, int>; // squared distance, lattice cell
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    for (int e = 0; e < grid_.elementCount(); ++e) {
        const Eigen::Vector3i& c = grid_.cells[std::size_t(e)];
        const int i = lattice_.index(c);
        distance[std::size_t(i)] = 0.0f;
        bool boundary = false;
        forEachCellWithin(lattice_, c, 1, [&](const Eigen::Vector3i& n) {
            boundary = boundary || elementAt_[std::size_t(lattice_.index(n))] < 0;
        });
        if (boundary)
            queue.push({0.0f, i});
    }
    while (!queue.empty()) {
        const auto [d, i] = queue.top();
        queue.pop();
        if (d > distance[std::size_t(i)])
            continue; // superseded by a closer element
        const int e = field_[std::size_t(i)];
        forEachCellWithin(lattice_, lattice_.cell(i), 1, [&](const Eigen::Vector3i& n) {
            const Eigen::Vector3d centre = n.cast<double>().array() + 0.5;
            const auto dn = float(squaredDistanceToCell(centre, grid_.cells[std::size_t(e)]));
            const auto k = std::size_t(lattice_.index(n));
            if (dn < distance[k]) {
                distance[k] = dn;
                field_[k] = e;
                queue.push({dn, int(k)});
            }
        });
    }
}

} // namespace sf
