// The accurate model against the coarse model (the CoarseModel class itself,
// run to rest) on the same cantilever under the same load: as the load goes to
// zero both are linear elasticity on the same hexahedra with the same
// integration rule (the accurate element at rest is the coarse one,
// tst_neohookean), so their displacement fields meet, for either rule.
#include "BoxGrid.h"
#include "sim/accurate/AccurateModel.h"
#include "sim/coarse/CoarseModel.h"

#include <QtTest>
#include <cmath>
#include <vector>

using namespace sf;
using sf::test::boxGrid;
using sf::test::nodesAt;

Q_DECLARE_METATYPE(sf::VolumeIntegration)

namespace {

// 0.4 m x 0.1 m x 0.1 m in 12 x 3 x 3 cubes, clamped at x = 0, E = 1 MPa,
// nu = 0.3, water's density. At the reference load (earth's gravity, or 15 N
// on the end face) the tip sags about a tenth of the length: well non-linear.
constexpr int kCells = 3;
constexpr double kWidth = 0.1, kLength = 4 * kWidth, kCell = kWidth / kCells;
constexpr double kTipLoad = 15.0; // N

struct Cantilever {
    HexGrid grid = boxGrid(4 * kCells, kCells, kCells, kCell);
    ElasticMaterial material;
    std::vector<int> clamp = nodesAt(grid, 0, 0.0);
    Cantilever() {
        material.youngsModulus = 1e6;
        material.poissonRatio = 0.3;
        material.density = 1000.0;
    }
};

// `total` N along -z on the end face, shared as a bilinear face integrates a
// uniform traction (corner 1, edge 2, interior 4).
Eigen::VectorXd tipLoad(const HexGrid& grid, double total) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * grid.nodeCount());
    auto inner = [](double c) { return c > 1e-9 && c < kWidth - 1e-9 ? 2.0 : 1.0; };
    double weights = 0.0;
    for (int node : nodesAt(grid, 0, kLength)) {
        const Eigen::Vector3d& p = grid.nodes[std::size_t(node)];
        const double w = inner(p.y()) * inner(p.z());
        f[3 * node + 2] = -w;
        weights += w;
    }
    return f * (total / weights);
}

// The coarse model's static state: backward Euler with h = 1 s is Newton on
// the statics (h^2 K >> M), repeated until a step moves the nodes by 1e-9 of
// their displacement (at the smallest load, about where rounding of the
// positions stops it; the comparison needs 1e-7). Never sleeping: at the
// smallest loads every node is slower than the sleep speed from the start.
Eigen::VectorXd coarseDisplacement(const Cantilever& c, bool gravity, double scale,
                                   VolumeIntegration integration) {
    CoarseSettings s;
    s.material = c.material;
    s.volumeIntegration = integration;
    s.fixedNodes = c.clamp;
    s.gravityEnabled = gravity;
    s.gravity *= scale;
    s.sleepSpeed = 0.0;
    s.solverTolerance = 1e-12;
    s.solverMaxIterations = 2000;
    CoarseModel model(c.grid, s);
    if (!gravity)
        model.setExternalForces(tipLoad(c.grid, scale * kTipLoad));
    Eigen::VectorXd last = model.positions();
    for (int step = 0; step < 500; ++step) {
        model.step(1.0);
        const double moved = (model.positions() - last).norm();
        last = model.positions();
        if (moved <= 1e-9 * (last - model.restPositions()).norm())
            return last - model.restPositions();
    }
    return {}; // did not come to rest
}

// The accurate model's static state with its default solver settings.
Eigen::VectorXd accurateDisplacement(const Cantilever& c, bool gravity, double scale,
                                     VolumeIntegration integration) {
    AccurateSettings s;
    s.material = c.material;
    s.volumeIntegration = integration;
    s.fixedNodes = c.clamp;
    s.gravityEnabled = gravity;
    s.gravity *= scale;
    AccurateModel model(c.grid, s);
    if (!gravity)
        model.setExternalForces(tipLoad(c.grid, scale * kTipLoad));
    if (!model.solve({}).converged)
        return {};
    return model.positions() - model.restPositions();
}

} // namespace

class TestAccurateCoarseAgreement : public QObject {
    Q_OBJECT

private slots:
    void smallLoadsAgree_data();
    void smallLoadsAgree();
};

// At a small enough load both models are linear elasticity on one
// discretisation, so their difference (ua - uc) / |uc| is the load's part
// alone (geometric and material non-linearity, and how the co-rotation
// approximates the former), proportional to the load: the strains at the
// reference load reach about 4%, so at 1e-4 of it 4e-6, and the load's part
// of the difference is of that order or below. 1e-5 is asked, and that each
// decade of load takes at least 4/5 of it away. (With the coarse model fully
// integrated and the accurate one selective, the tip sags differ by 3.8% on
// this grid at any load: the grid's part, which no load takes away.)
void TestAccurateCoarseAgreement::smallLoadsAgree_data() {
    QTest::addColumn<bool>("gravity");
    QTest::addColumn<VolumeIntegration>("integration");
    QTest::newRow("tip load, selective reduced (default)")
        << false << VolumeIntegration::SelectiveReduced;
    QTest::newRow("gravity, selective reduced (default)")
        << true << VolumeIntegration::SelectiveReduced;
    QTest::newRow("tip load, full") << false << VolumeIntegration::Full;
    QTest::newRow("gravity, full") << true << VolumeIntegration::Full;
}

void TestAccurateCoarseAgreement::smallLoadsAgree() {
    QFETCH(bool, gravity);
    QFETCH(VolumeIntegration, integration);
    QCOMPARE(AccurateSettings{}.volumeIntegration, VolumeIntegration::SelectiveReduced);
    QCOMPARE(CoarseSettings{}.volumeIntegration, VolumeIntegration::SelectiveReduced);
    const Cantilever c;
    std::vector<Eigen::VectorXd> gaps; // (ua - uc) / |uc|
    QString figures;
    for (double scale : {1e-2, 1e-3, 1e-4}) {
        const Eigen::VectorXd uc = coarseDisplacement(c, gravity, scale, integration);
        const Eigen::VectorXd ua = accurateDisplacement(c, gravity, scale, integration);
        QVERIFY2(uc.size() > 0, "the coarse model did not come to rest");
        QVERIFY2(ua.size() > 0, "the accurate solve did not converge");
        QVERIFY(uc.allFinite() && ua.allFinite());
        // Both bent by the load (an all-zero answer cannot agree by accident).
        QVERIFY(uc.norm() > 0.0 && ua.norm() > 0.0);
        gaps.push_back((ua - uc) / uc.norm());
        const int tip = 3 * (c.grid.nodeCount() - 1) + 2;
        qInfo("load %.0e: tip sag accurate %.6e m, coarse %.6e m (ratio %.5f), field difference "
              "%.7e",
              scale, -ua[tip], -uc[tip], ua[tip] / uc[tip], gaps.back().norm());
        figures += QStringLiteral(" %1").arg(gaps.back().norm());
    }
    // The difference goes with the load: all of it is the load's.
    for (std::size_t k = 1; k < gaps.size(); ++k)
        QVERIFY2(gaps[k].norm() < 0.2 * gaps[k - 1].norm(), qPrintable(figures));
    QVERIFY2(gaps.back().norm() < 1e-5, qPrintable(figures));
}

QTEST_APPLESS_MAIN(TestAccurateCoarseAgreement)
#include "tst_accuratecoarseagreement.moc"
