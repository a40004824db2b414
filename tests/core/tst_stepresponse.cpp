// The body's answer to the contact's corrections (StepResponse, through
// CoarseModel::respondToCorrection): the contact vertices end where the
// corrections put them, and the factor kept from one frame to the next (per K
// and row space of the contact vertices' weights) gives what a fresh one
// would, for flat contacts (rank k / 2: their vertices weigh a cell's upper
// and lower corners in one ratio), curved ones (full rank) and a flat one at
// another height (the same K and rank, another row space).
#include "BoxGrid.h"
#include "mesh/Embedding.h"
#include "sim/coarse/CoarseModel.h"

#include <QtTest>
#include <algorithm>
#include <random>

using namespace sf;
using sf::test::boxGrid;
using sf::test::nodesAt;

namespace {

constexpr double kCell = 0.01;

// A grid of 4 x 4 x 2 cells held at its bottom, the contact in the top
// layer's middle 2 x 2 cells, after one step at rest.
struct Body {
    HexGrid grid = boxGrid(4, 4, 2, kCell);
    CoarseSettings settings;
    CoarseModel model;
    Body() : settings(held(grid)), model(grid, settings) { model.step(); }
    static CoarseSettings held(const HexGrid& grid) {
        CoarseSettings s;
        s.fixedNodes = nodesAt(grid, 2, 0.0);
        return s;
    }
};

// Points over the middle 2 x 2 cells of the top layer: a 6 x 6 lattice at
// height z (a flat contact), or scattered through the layer.
std::vector<Eigen::Vector3d> lattice(double z) {
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
            points.emplace_back(kCell * (1.1 + 0.36 * i), kCell * (1.1 + 0.36 * j), z);
    return points;
}
std::vector<Eigen::Vector3d> scattered(int count) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> across(1.05 * kCell, 2.95 * kCell), up(1.05 * kCell, 1.95 * kCell);
    std::vector<Eigen::Vector3d> points;
    for (int n = 0; n < count; ++n) {
        const double x = across(rng), y = across(rng);
        points.emplace_back(x, y, up(rng));
    }
    return points;
}

// Corrections on the free nodes the vertices weigh, as the contact makes them.
Eigen::VectorXd corrections(const Body& body, const Embedding& embedding, const std::vector<int>& vertices) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> push(-1e-4, 1e-4);
    Eigen::VectorXd dx = Eigen::VectorXd::Zero(3 * body.grid.nodeCount());
    for (int v : vertices)
        for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(embedding.weights, v); it; ++it)
            if (std::find(body.settings.fixedNodes.begin(), body.settings.fixedNodes.end(), int(it.col())) ==
                    body.settings.fixedNodes.end() && dx.segment<3>(3 * it.col()).isZero())
                for (int i = 0; i < 3; ++i)
                    dx[3 * it.col() + i] = push(rng);
    return dx;
}

// The largest gap, over the vertices, between where the move and where the
// corrections take them, relative to the largest correction of a vertex.
double vertexMismatch(const Embedding& embedding, const std::vector<int>& vertices,
                      const Eigen::VectorXd& move, const Eigen::VectorXd& dx) {
    double gap = 0.0, size = 0.0;
    for (int v : vertices) {
        Eigen::Vector3d byMove = Eigen::Vector3d::Zero(), byDx = Eigen::Vector3d::Zero();
        for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(embedding.weights, v); it; ++it) {
            byMove += it.value() * move.segment<3>(3 * it.col());
            byDx += it.value() * dx.segment<3>(3 * it.col());
        }
        gap = std::max(gap, (byMove - byDx).norm());
        size = std::max(size, byDx.norm());
    }
    return gap / size;
}

} // namespace

class TestStepResponse : public QObject {
    Q_OBJECT
private slots:
    void keptFactorAnswersAsAFreshOne();
};

void TestStepResponse::keptFactorAnswersAsAFreshOne() {
    // One embedding for all sets (the answer's cache is keyed by vertex
    // indices of one skin): a flat contact at mid-layer, the same with fewer
    // vertices (same K, same row space), a flat one at a quarter of the layer
    // (same K and rank, another row space), a scattered one (full rank).
    std::vector<Eigen::Vector3d> points = lattice(1.5 * kCell);
    const std::vector<Eigen::Vector3d> quarter = lattice(1.25 * kCell), cloud = scattered(40);
    points.insert(points.end(), quarter.begin(), quarter.end());
    points.insert(points.end(), cloud.begin(), cloud.end());
    Body kept;
    const Embedding embedding = embedPoints(points, kept.grid);
    auto range = [](int from, int to, int skip = -1) {
        std::vector<int> v;
        for (int i = from; i < to; ++i)
            if (i != skip)
                v.push_back(i);
        return v;
    };
    // Each set against the factor kept from the ones before: two sets within
    // the factored one and the factored one again (kept, no span test), one
    // around it of a higher rank and one within that of a lower rank (both
    // factored again), then the same K and rank with another span (the span
    // test refuses it) and other ranks.
    const std::vector<std::pair<const char*, std::vector<int>>> sets = {
        {"flat, mid-layer", range(0, 36)},
        {"flat, mid-layer, one vertex fewer", range(0, 36, 14)},
        {"flat, mid-layer, another one fewer", range(0, 36, 20)},
        {"flat, mid-layer, all again", range(0, 36)},
        {"flat, mid-layer and one a quarter up", range(0, 37)},
        {"flat, mid-layer, that one gone", range(0, 36)},
        {"flat, a quarter up", range(36, 72)},
        {"scattered", range(72, 112)},
        {"flat, mid-layer again", range(0, 36)},
    };
    Eigen::VectorXd move(3 * kept.grid.nodeCount()), fresh(3 * kept.grid.nodeCount());
    for (const auto& [name, vertices] : sets) {
        const Eigen::VectorXd dx = corrections(kept, embedding, vertices);
        const auto force = kept.model.respondToCorrection(dx, embedding.weights, vertices, move);
        Body once;
        const auto freshForce = once.model.respondToCorrection(dx, embedding.weights, vertices, fresh);
        QVERIFY2(force && freshForce, name);
        const double mismatch = vertexMismatch(embedding, vertices, move, dx);
        const double apart = (move - fresh).cwiseAbs().maxCoeff() / fresh.cwiseAbs().maxCoeff();
        qInfo("%-36s vertices end %.1e off, kept factor %.1e from a fresh one, force %.1e", name, mismatch, apart, (*force - *freshForce).norm() / freshForce->norm());
        // C_:K is applied in float (1e-7 relative), and two bases of one span
        // round differently: a factor kept for another span is off by O(1).
        QVERIFY2(mismatch < 1e-4, name);
        QVERIFY2(apart < 1e-5, name);
        QVERIFY2((*force - *freshForce).norm() <= 1e-5 * freshForce->norm(), name);
    }
}

QTEST_APPLESS_MAIN(TestStepResponse)
#include "tst_stepresponse.moc"
