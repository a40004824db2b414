// The accurate model against the coarse model (the CoarseModel class itself,
// run to rest) on the same cantilever under the same load: as the load goes to
// zero both are linear elasticity on the same hexahedra, so their displacement
// fields meet, up to how each integrates the hexahedra.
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

// 0.4 m x 0.1 m x 0.1 m in 24 x 6 x 6 cubes, clamped at x = 0, E = 1 MPa,
// nu = 0.3, water's density. At the reference load (earth's gravity, or 15 N
// on the end face) the tip sags about a tenth of the length: well non-linear.
// Six cells through the thickness: on coarser grids the full integration of
// the coarse model's hexahedra is stiffer in bending than the accurate
// model's selective reduced one by more than 2% (below).
constexpr int kCells = 6;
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
Eigen::VectorXd coarseDisplacement(const Cantilever& c, bool gravity, double scale) {
    CoarseSettings s;
    s.material = c.material;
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

// At a small enough load both models are linear elasticity: the coarse one
// with fully integrated hexahedra (HexElement.h), the accurate one with the
// volumetric term at the centre by default. Their difference (ua - uc) / |uc|
// is then the load's part (geometric and material non-linearity, proportional
// to the load) plus the discretisations' (not). Measured, at 1e-2, 1e-3, 1e-4
// of the reference load, its norm over the whole field and [its change from
// one load to the next]:
//   tip load, selective reduced: 1.7799641e-2, 1.7799637e-2, 1.7799637e-2 [8.4e-6, 8.4e-7]
//   gravity,  selective reduced: 1.8660387e-2, 1.8660365e-2, 1.8660364e-2 [8.5e-6, 8.5e-7]
//   tip load, full:              1.475e-5, 1.476e-6, 1.476e-7 [1.33e-5, 1.33e-6]
//   gravity,  full:              1.574e-5, 1.576e-6, 1.576e-7 [1.42e-5, 1.42e-6]
// The selective reduced integration's 1.8% is the grid's, not the load's:
// 15.7% on 8 x 2 x 2 cells, 3.9% on 16 x 4 x 4, 1.8% here (the accurate tip
// sag 1.0174 x the coarse one; the accurate sag changes by 0.3% over those
// grids, the coarse one by 13%: full integration locks in bending). With the
// same discretisation (full) the models agree to 1e-7 at 1e-4 of the load.
void TestAccurateCoarseAgreement::smallLoadsAgree_data() {
    QTest::addColumn<bool>("gravity");
    QTest::addColumn<VolumeIntegration>("integration");
    QTest::addColumn<double>("limit"); // at the smallest load
    QTest::newRow("tip load, selective reduced (default)")
        << false << VolumeIntegration::SelectiveReduced << 0.02;
    QTest::newRow("gravity, selective reduced (default)")
        << true << VolumeIntegration::SelectiveReduced << 0.02;
    QTest::newRow("tip load, full") << false << VolumeIntegration::Full << 1e-5;
    QTest::newRow("gravity, full") << true << VolumeIntegration::Full << 1e-5;
}

void TestAccurateCoarseAgreement::smallLoadsAgree() {
    QFETCH(bool, gravity);
    QFETCH(VolumeIntegration, integration);
    QFETCH(double, limit);
    QCOMPARE(AccurateSettings{}.volumeIntegration, VolumeIntegration::SelectiveReduced);
    const Cantilever c;
    std::vector<Eigen::VectorXd> gaps; // (ua - uc) / |uc|
    QString figures;
    for (double scale : {1e-2, 1e-3, 1e-4}) {
        const Eigen::VectorXd uc = coarseDisplacement(c, gravity, scale);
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
    // The difference converges as the load shrinks, its change a tenth per
    // decade (at most a fifth asked): the load's part goes with the load.
    const double firstChange = (gaps[0] - gaps[1]).norm();
    const double secondChange = (gaps[1] - gaps[2]).norm();
    qInfo("change of the difference: %.3e, then %.3e", firstChange, secondChange);
    QVERIFY2(firstChange > 0.0 && secondChange < 0.2 * firstChange,
             qPrintable(QStringLiteral("%1, %2").arg(firstChange).arg(secondChange)));
    if (integration == VolumeIntegration::Full) // the same discretisation: all of it the load's
        for (std::size_t k = 1; k < gaps.size(); ++k)
            QVERIFY2(gaps[k].norm() < 0.2 * gaps[k - 1].norm(), qPrintable(figures));
    QVERIFY2(gaps.back().norm() < limit, qPrintable(figures));
}

QTEST_APPLESS_MAIN(TestAccurateCoarseAgreement)
#include "tst_accuratecoarseagreement.moc"
