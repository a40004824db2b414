// Locking: nearly incompressible material on trilinear hexahedra. A block
// compressed between two plates keeps its volume, bulges and carries the same
// force on a grid twice as fine; Cook's membrane (a mapped, non-cube mesh)
// reaches the reference tip displacement and, at nu = 0.4999, does not
// collapse the way fully integrated hexahedra do. A cantilever bent by a
// third of its length meets Euler's elastica on 4 and 2 cells through the
// thickness, and one cell thick is not softer than Euler-Bernoulli.
#include "BoxGrid.h"
#include "Elastica.h"
#include "sim/accurate/AccurateModel.h"

#include <QtTest>
#include <cmath>

using namespace sf;
using sf::test::boxGrid;
using sf::test::elasticaTip;
using sf::test::nodesAt;

Q_DECLARE_METATYPE(sf::VolumeIntegration)

namespace {

struct Compression {
    double volumeChange = 0.0; // relative
    double bulge = 0.0;        // of the mid-height side, relative to the width
    double force = 0.0;        // on the top plate
    bool converged = false;
};

// A unit block, n cells a side, bonded to two plates; the top one moves down
// by 20%. The interior starts from the uniform compression.
Compression compressBlock(int n, double nu, VolumeIntegration integration) {
    const HexGrid grid = boxGrid(n, n, n, 1.0 / n);
    AccurateSettings s;
    s.material.youngsModulus = 1e4;
    s.material.poissonRatio = nu;
    s.volumeIntegration = integration;
    const std::vector<int> top = nodesAt(grid, 2, 1.0);
    s.fixedNodes = nodesAt(grid, 2, 0.0);
    s.fixedNodes.insert(s.fixedNodes.end(), top.begin(), top.end());
    AccurateModel model(grid, s);
    Eigen::VectorXd x = model.restPositions();
    for (Eigen::Index i = 2; i < x.size(); i += 3)
        x[i] *= 0.8;
    model.setPositions(x);
    Compression c;
    c.converged = model.solve({}).converged;
    const Eigen::VectorXd& y = model.positions();
    c.volumeChange = model.volume(y) / model.volume(model.restPositions()) - 1.0;
    for (int node : nodesAt(grid, 2, 0.5))
        if (std::abs(grid.nodes[std::size_t(node)].x() - 1.0) < 1e-9 &&
            std::abs(grid.nodes[std::size_t(node)].y() - 0.5) < 1e-9)
            c.bulge = y[3 * node] - 1.0;
    const Eigen::VectorXd g = model.elasticGradient(y);
    for (int node : top) // the plate pushes down: minus the elastic gradient
        c.force -= g[3 * node + 2];
    return c;
}

// Cook's membrane: the trapezoid (0,0), (48,44), (48,60), (0,44) in n x n
// hexahedra one unit thick; rows of constant xi are straight lines.
HexGrid cookMembrane(int n) {
    HexGrid grid;
    for (int k = 0; k <= 1; ++k)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) {
                const double xi = double(i) / n, eta = double(j) / n;
                const Eigen::Vector2d bottom(48 * xi, 44 * xi), top(48 * xi, 44 + 16 * xi);
                const Eigen::Vector2d p = (1 - eta) * bottom + eta * top;
                grid.nodes.emplace_back(p.x(), p.y(), double(k));
            }
    const auto node = [n](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            std::array<int, 8> element{};
            for (std::size_t a = 0; a < 8; ++a)
                element[a] = node(i + kHexCorners[a][0], j + kHexCorners[a][1], kHexCorners[a][2]);
            grid.elements.push_back(element);
            grid.cells.emplace_back(i, j, 0);
        }
    grid.cellCounts = {n, n, 1};
    return grid;
}

// The tip's vertical displacement under a total shear load 1 on the right
// edge, with E = 1, in the small-load limit. "Tip" is the midpoint (48, 52)
// of the loaded edge, where the literature measures it (Simo & Rifai 1990,
// FinEtools' cookstress): the upper corner (48, 60) moves ~5% more, 25.1
// converged, which is no reference. The load is scaled by 1e-3 and
// the displacement by 1e3, so the Neo-Hookean model answers linearly (to
// ~1e-3; smaller loads hit the precision of positions ~50 m from the origin).
// Plane strain: every z is held.
double cookTip(int n, double youngs, double nu, VolumeIntegration integration) {
    const HexGrid grid = cookMembrane(n);
    AccurateSettings s;
    s.material.youngsModulus = youngs;
    s.material.poissonRatio = nu;
    s.volumeIntegration = integration;
    for (int node = 0; node < grid.nodeCount(); ++node) {
        if (grid.nodes[std::size_t(node)].x() == 0.0)
            s.fixedNodes.push_back(node);
        s.fixedDofs.push_back(3 * node + 2);
    }
    AccurateModel model(grid, s);
    const double epsilon = 1e-3;
    Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * grid.nodeCount());
    for (int j = 0; j <= n; ++j)
        for (int k = 0; k <= 1; ++k) // consistent nodal loads of a uniform shear
            f[3 * (n + (n + 1) * (j + (n + 1) * k)) + 1] =
                epsilon * (j == 0 || j == n ? 0.5 : 1.0) / n / 2.0;
    model.setExternalForces(f);
    if (!model.solve({}).converged)
        return NAN;
    const int tip = n + (n + 1) * (n / 2); // (48, 52), z = 0
    return (model.positions()[3 * tip + 1] - model.restPositions()[3 * tip + 1]) / epsilon;
}

// A cantilever b x b x 10 b (b = 0.1 m, E = 1 MPa) in n x n x 10 n cubes,
// clamped at x = 0, under a dead tip load along -z of alpha E I / L^2, spread
// over the end face as a bilinear face integrates a uniform traction (corner
// 1, edge 2, inside 4). Returns the tip's mean displacement along -z and along
// x over the length; NAN if the solve fails.
struct Tip {
    double across = NAN, along = NAN;
};
Tip cantileverTip(int n, double nu, double alpha) {
    const double b = 0.1, L = 10 * b, E = 1e6, I = b * b * b * b / 12.0;
    const HexGrid grid = boxGrid(10 * n, n, n, b / n);
    AccurateSettings s;
    s.material.youngsModulus = E;
    s.material.poissonRatio = nu;
    s.fixedNodes = nodesAt(grid, 0, 0.0);
    AccurateModel model(grid, s);
    const std::vector<int> tip = nodesAt(grid, 0, L);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * grid.nodeCount());
    double weights = 0.0;
    for (int node : tip) {
        const Eigen::Vector3d& p = grid.nodes[std::size_t(node)];
        const double w = (p.y() > 1e-9 && p.y() < b - 1e-9 ? 2.0 : 1.0) *
                         (p.z() > 1e-9 && p.z() < b - 1e-9 ? 2.0 : 1.0);
        f[3 * node + 2] = -w;
        weights += w;
    }
    model.setExternalForces(f * (alpha * E * I / (L * L) / weights));
    if (!model.solve({}).converged)
        return {};
    Tip t{0.0, 0.0};
    for (int node : tip) {
        const Eigen::Vector3d u = (model.positions() - model.restPositions()).segment<3>(3 * node);
        t.across -= u.z() / (L * double(tip.size()));
        t.along += u.x() / (L * double(tip.size()));
    }
    return t;
}

// Plane stress (E, nu) is plane strain (E (1 + 2 nu) / (1 + nu)^2, nu / (1 + nu))
// for linear elasticity: the in-plane equations are the same.
Eigen::Vector2d planeStressAsPlaneStrain(double E, double nu) {
    return {E * (1 + 2 * nu) / ((1 + nu) * (1 + nu)), nu / (1 + nu)};
}

} // namespace

class TestAccurateLocking : public QObject {
    Q_OBJECT

private slots:
    void compressedBlockKeepsVolumeAndBulges();
    void cookMembraneReachesReference_data();
    void cookMembraneReachesReference();
    void cookMembraneDoesNotLock();
    void elasticaMatchesTheLiterature();
    void cantileverMeetsTheElastica_data();
    void cantileverMeetsTheElastica();
    void oneCellThickIsNotSofterThanTheBeam_data();
    void oneCellThickIsNotSofterThanTheBeam();
};

void TestAccurateLocking::compressedBlockKeepsVolumeAndBulges() {
    const Compression coarse = compressBlock(6, 0.49, VolumeIntegration::SelectiveReduced);
    const Compression fine = compressBlock(12, 0.49, VolumeIntegration::SelectiveReduced);
    const Compression locked = compressBlock(6, 0.49, VolumeIntegration::Full);
    qInfo("6^3: volume %+.3f%%, bulge %.3f, force %.1f N; 12^3: volume %+.3f%%, bulge %.3f, "
          "force %.1f N; full integration 6^3: force %.1f N, volume %+.3f%%",
          100 * coarse.volumeChange, coarse.bulge, coarse.force, 100 * fine.volumeChange,
          fine.bulge, fine.force, locked.force, 100 * locked.volumeChange);
    QVERIFY(coarse.converged && fine.converged && locked.converged);
    for (const Compression& c : {coarse, fine}) {
        QVERIFY(std::abs(c.volumeChange) < 0.01);
        QVERIFY(c.bulge > 0.05); // 20% compression at constant volume: ~10% each side
        QVERIFY(c.force > 0.0);
    }
    QVERIFY2(std::abs(coarse.force / fine.force - 1.0) < 0.1,
             qPrintable(QString::number(coarse.force / fine.force)));
    // The check can fail: fully integrated hexahedra lock and carry far more.
    QVERIFY(locked.force > 1.1 * fine.force);
}

void TestAccurateLocking::cookMembraneReachesReference_data() {
    QTest::addColumn<bool>("planeStress");
    QTest::newRow("plane stress (as plane strain)") << true;
    QTest::newRow("plane strain") << false;
}

// The tip displacement converges: 32 x 32 within 1% of 64 x 64; and for
// plane stress (E = 1, nu = 1/3) it is within 3% of the converged 23.96.
void TestAccurateLocking::cookMembraneReachesReference() {
    QFETCH(bool, planeStress);
    const Eigen::Vector2d m = planeStress ? planeStressAsPlaneStrain(1.0, 1.0 / 3.0)
                                          : Eigen::Vector2d(1.0, 1.0 / 3.0);
    const double fine = cookTip(64, m[0], m[1], VolumeIntegration::SelectiveReduced);
    const double tip = cookTip(32, m[0], m[1], VolumeIntegration::SelectiveReduced);
    qInfo("32 x 32: tip %.3f, 64 x 64: %.3f", tip, fine);
    QVERIFY2(std::abs(tip / fine - 1.0) < 0.01, qPrintable(QString::number(tip / fine)));
    if (planeStress)
        QVERIFY2(std::abs(tip / 23.96 - 1.0) < 0.03, qPrintable(QString::number(tip)));
}

// At nu = 0.4999 (plane strain) fully integrated hexahedra lock: the tip hardly
// moves. Selective reduced integration stays within 3% of a twice finer grid.
void TestAccurateLocking::cookMembraneDoesNotLock() {
    const double nu = 0.4999;
    const double fine = cookTip(64, 1.0, nu, VolumeIntegration::SelectiveReduced);
    const double sri = cookTip(32, 1.0, nu, VolumeIntegration::SelectiveReduced);
    const double full = cookTip(32, 1.0, nu, VolumeIntegration::Full);
    qInfo("nu = 0.4999: 32 x 32 selective %.3f, full %.3f; 64 x 64 selective %.3f", sri, full, fine);
    QVERIFY(fine > 10.0);
    QVERIFY2(std::abs(sri / fine - 1.0) < 0.03, qPrintable(QString::number(sri / fine)));
    QVERIFY2(full < 0.5 * fine, qPrintable(QString::number(full / fine)));
}

// The reference itself (Elastica.h): Euler-Bernoulli for a small load, and
// Bisshopp & Drucker's (1945) large deflection at P L^2 / EI = 1: the tip
// 0.3017 L down and 0.0564 L back.
void TestAccurateLocking::elasticaMatchesTheLiterature() {
    const double alpha = 1e-4;
    QVERIFY(std::abs(elasticaTip(alpha).across / (alpha / 3.0) - 1.0) < 1e-6);
    const sf::test::ElasticaTip large = elasticaTip(1.0);
    QVERIFY2(std::abs(large.across - 0.3017) < 1e-4, qPrintable(QString::number(large.across)));
    QVERIFY2(std::abs(large.along + 0.0564) < 1e-4, qPrintable(QString::number(large.along)));
}

void TestAccurateLocking::cantileverMeetsTheElastica_data() {
    QTest::addColumn<int>("cells"); // through the thickness
    QTest::addColumn<double>("nu");
    QTest::addColumn<double>("limit");
    for (double nu : {0.3, 0.45}) {
        QTest::addRow("4 cells thick, nu=%g", nu) << 4 << nu << 0.03;
        QTest::addRow("2 cells thick, nu=%g", nu) << 2 << nu << 0.10;
    }
}

// A cantilever ten times longer than thick under P L^2 / EI = 1: the
// elastica's tip moves 0.302 L down, where Euler-Bernoulli's linear theory
// says 0.333 L (10% more, so a linear answer fails at 4 cells) and 0.056 L
// back. The beam is slender enough for the elastica: shear adds 0.9% of the
// deflection at L / b = 10, and the strains stay below 5% (the material's own
// non-linearity, first order in the strain, cancels between the stretched
// and the compressed side; what is left is second order). The tip within 3%
// of the elastica on 4 cells through the
// thickness, within 10% on 2; and the tip has moved back along the axis,
// which no linear model does, by at least half the elastica's.
void TestAccurateLocking::cantileverMeetsTheElastica() {
    QFETCH(int, cells);
    QFETCH(double, nu);
    QFETCH(double, limit);
    const sf::test::ElasticaTip reference = elasticaTip(1.0);
    const Tip tip = cantileverTip(cells, nu, 1.0);
    qInfo("tip %.4f L down (elastica %.4f, ratio %.4f), %.4f L back (%.4f)", tip.across,
          reference.across, tip.across / reference.across, -tip.along, -reference.along);
    QVERIFY2(std::isfinite(tip.across), "the solve did not converge");
    QVERIFY2(std::abs(tip.across / reference.across - 1.0) < limit,
             qPrintable(QString::number(tip.across / reference.across)));
    QVERIFY(tip.along < 0.5 * reference.along);
}

void TestAccurateLocking::oneCellThickIsNotSofterThanTheBeam_data() {
    QTest::addColumn<double>("nu");
    QTest::newRow("nu=0.3") << 0.3;
    QTest::newRow("nu=0.45") << 0.45;
}

// One cell through the thickness, in the linear regime (P L^2 / EI = 1e-3):
// the trilinear element cannot bend without parasitic shear at its Gauss
// points, so it is stiffer than the beam, never softer (with a Lame lambda of
// -mu at the 8 points it deflected 1.67 x Euler-Bernoulli at nu = 0.3).
void TestAccurateLocking::oneCellThickIsNotSofterThanTheBeam() {
    QFETCH(double, nu);
    const double alpha = 1e-3;
    const Tip tip = cantileverTip(1, nu, alpha);
    qInfo("one cell thick: tip %.4f x Euler-Bernoulli", tip.across / (alpha / 3.0));
    QVERIFY2(std::isfinite(tip.across), "the solve did not converge");
    QVERIFY(tip.across > 0.0);
    QVERIFY2(tip.across < alpha / 3.0, qPrintable(QString::number(tip.across / (alpha / 3.0))));
}

QTEST_APPLESS_MAIN(TestAccurateLocking)
#include "tst_accuratelocking.moc"
