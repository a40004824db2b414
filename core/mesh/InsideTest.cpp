#include "mesh/InsideTest.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace sf {
namespace {

// A ray along lattice axis `a`; triangles are projected onto the plane (b, c).
struct RayAxis {
    int a, b, c;
};
constexpr std::array<RayAxis, 3> kRayAxes = {{{0, 1, 2}, {1, 2, 0}, {2, 0, 1}}};

// Per-cell votes, packed in a byte: inside votes count in the low two bits,
// abstentions (odd rows) from bit 2 up; the remaining axes voted "outside".
constexpr unsigned char kInsideVote = 1;
constexpr unsigned char kAbstention = 4;

int signOf(double v) {
    return (v > 0) - (v < 0);
}

// Twice the signed area of (p, q, x) and its sign, the sign never zero for an
// edge of non-zero length: ties are broken as if x were moved by (eps, eps^2)
// (Simulation of Simplicity). The endpoints are put in a canonical order first,
// so the two triangles sharing an edge get exactly opposite values and a ray
// through an edge or a vertex is counted in exactly one triangle.
struct EdgeSide {
    double w;
    int sign;
};

EdgeSide edgeSide(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& x) {
    const bool swap = q.x() < p.x() || (q.x() == p.x() && q.y() < p.y());
    const Eigen::Vector2d& s = swap ? q : p;
    const Eigen::Vector2d& t = swap ? p : q;
    const double w = (t.x() - s.x()) * (x.y() - s.y()) - (t.y() - s.y()) * (x.x() - s.x());
    int sign = signOf(w);
    if (sign == 0) // the eps term's factor is dw/dx, the eps^2 term's dw/dy
        sign = t.y() != s.y() ? signOf(s.y() - t.y()) : signOf(t.x() - s.x());
    return swap ? EdgeSide{-w, -sign} : EdgeSide{w, sign};
}

struct ProjectedTriangle {
    std::array<Eigen::Vector2d, 3> p; // in the (b, c) plane
    std::array<double, 3> a;          // coordinate along the ray
};

// Where the row's line through x crosses the triangle (coordinate along the ray).
std::optional<double> crossing(const ProjectedTriangle& t, const Eigen::Vector2d& x) {
    const EdgeSide e0 = edgeSide(t.p[1], t.p[2], x);
    const EdgeSide e1 = edgeSide(t.p[2], t.p[0], x);
    const EdgeSide e2 = edgeSide(t.p[0], t.p[1], x);
    if (e0.sign == 0 || e0.sign != e1.sign || e1.sign != e2.sign)
        return std::nullopt;
    const double sum = e0.w + e1.w + e2.w; // barycentric weights, unnormalised
    if (sum == 0)
        return t.a[0];
    return (e0.w * t.a[0] + e1.w * t.a[1] + e2.w * t.a[2]) / sum;
}

struct Crossing {
    int row; // j + counts[b] * k
    double t;
    bool operator<(const Crossing& o) const { return row != o.row ? row < o.row : t < o.t; }
};

// Lattice rows (centres at j + 0.5) inside [lo, hi], clamped to [0, n).
std::pair<int, int> rowRange(double lo, double hi, int n) {
    const double first = std::max(0.0, std::ceil(lo - 0.5));
    const double last = std::min(double(n - 1), std::floor(hi - 0.5));
    return {int(first), int(std::max(last, first - 1.0))};
}

std::vector<Crossing> collectCrossings(const std::vector<Eigen::Vector3d>& u,
                                       const std::vector<std::array<int, 3>>& triangles,
                                       const Lattice& lattice, const RayAxis& r) {
    std::vector<Crossing> crossings;
    const int nb = lattice.counts[r.b];
    for (const auto& tri : triangles) {
        ProjectedTriangle t;
        for (int i = 0; i < 3; ++i) {
            t.p[i] = {u[tri[i]][r.b], u[tri[i]][r.c]};
            t.a[i] = u[tri[i]][r.a];
        }
        const Eigen::Vector2d lo = t.p[0].cwiseMin(t.p[1]).cwiseMin(t.p[2]);
        const Eigen::Vector2d hi = t.p[0].cwiseMax(t.p[1]).cwiseMax(t.p[2]);
        const auto [j0, j1] = rowRange(lo.x(), hi.x(), nb);
        const auto [k0, k1] = rowRange(lo.y(), hi.y(), lattice.counts[r.c]);
        for (int k = k0; k <= k1; ++k)
            for (int j = j0; j <= j1; ++j)
                if (const auto a = crossing(t, {j + 0.5, k + 0.5}))
                    crossings.push_back({j + nb * k, *a});
    }
    std::sort(crossings.begin(), crossings.end());
    return crossings;
}

// Each row with an even number of crossings votes "inside" for the cells whose
// centres lie between crossings 2m and 2m+1; a row with an odd number went
// through a hole, and its cells abstain rather than take a wrong parity.
void voteAlongRows(const std::vector<Crossing>& crossings, const Lattice& lattice, const RayAxis& r,
                   std::vector<unsigned char>& votes, int& oddRows) {
    const Eigen::Vector3i stride = lattice.strides();
    const int n = lattice.counts[r.a];
    const int nb = lattice.counts[r.b];
    for (std::size_t first = 0, last = 0; first < crossings.size(); first = last) {
        while (last < crossings.size() && crossings[last].row == crossings[first].row)
            ++last;
        const int row = crossings[first].row;
        const int base = (row % nb) * stride[r.b] + (row / nb) * stride[r.c];
        if ((last - first) % 2 != 0) {
            ++oddRows;
            for (int i = 0; i < n; ++i)
                votes[base + i * stride[r.a]] += kAbstention;
            continue;
        }
        for (std::size_t m = first; m < last; m += 2) {
            const auto [i0, i1] = rowRange(crossings[m].t, crossings[m + 1].t, n);
            for (int i = i0; i <= i1; ++i)
                votes[base + i * stride[r.a]] += kInsideVote;
        }
    }
}

// Ties (one axis each way, one abstaining) go to "inside": the surface is near.
bool insideByVote(unsigned char v) {
    const int in = v & 3;
    const int out = 3 - in - (v >> 2);
    return in > out || (in == out && in > 0);
}

} // namespace

InsideCells classifyCellCentres(const std::vector<Eigen::Vector3d>& latticePositions,
                                const std::vector<std::array<int, 3>>& triangles,
                                const Lattice& lattice) {
    InsideCells result;
    std::vector<unsigned char> votes(std::size_t(lattice.cellCount()), 0);
    for (const RayAxis& r : kRayAxes)
        voteAlongRows(collectCrossings(latticePositions, triangles, lattice, r), lattice, r, votes,
                      result.oddRows);
    result.inside.resize(votes.size());
    for (std::size_t i = 0; i < votes.size(); ++i) {
        result.inside[i] = insideByVote(votes[i]);
        result.insideCount += result.inside[i];
    }
    return result;
}

} // namespace sf
