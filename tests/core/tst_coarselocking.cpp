// The coarse model's element does not lock: its rest stiffness (selective
// reduced integration by default, full as an option) against the linear
// hexahedron assembled independently, its null space (the rigid motions, no
// hourglass mode), and a cantilever of the CoarseModel itself at nu = 0.45
// and 0.49 against Euler-Bernoulli at two resolutions, where the fully
// integrated element locks.
#include "BoxGrid.h"
#include "LinearHex.h"
#include "sim/coarse/CoarseModel.h"
#include "sim/fem/HexElement.h"

#include <Eigen/Eigenvalues>
#include <QtTest>
#include <cmath>
#include <random>

using namespace sf;
using sf::test::boxGrid;
using sf::test::linearHexStiffness;
using sf::test::nodesAt;
using sf::test::rigidModes;

Q_DECLARE_METATYPE(sf::VolumeIntegration)

namespace {

// 0: a cube; 1: a brick; 2: a general hexahedron (corners moved, faces not planar).
HexNodes restShape(int shape) {
    HexNodes X;
    for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i)
            X(i, a) = kHexCorners[std::size_t(a)][std::size_t(i)];
    if (shape == 1)
        return Eigen::Vector3d(0.1, 0.2, 0.05).asDiagonal() * X;
    X *= 0.1;
    if (shape == 2) {
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> jitter(-0.02, 0.02);
        for (int i = 0; i < 24; ++i)
            X.data()[i] += jitter(rng);
    }
    return X;
}

ElasticMaterial material(double E, double nu) {
    ElasticMaterial m;
    m.youngsModulus = E;
    m.poissonRatio = nu;
    return m;
}

void addElementRows() {
    QTest::addColumn<int>("shape");
    QTest::addColumn<double>("nu");
    QTest::addColumn<VolumeIntegration>("integration");
    const char* shapes[] = {"cube", "brick", "distorted"};
    for (VolumeIntegration integration :
         {VolumeIntegration::SelectiveReduced, VolumeIntegration::Full})
        for (double nu : {0.0, 0.3, 0.45, 0.49, 0.4999})
            for (int shape : {0, 1, 2})
                QTest::addRow("%s, nu=%g, %s", shapes[shape], nu,
                              integration == VolumeIntegration::Full ? "full" : "selective")
                    << shape << nu << integration;
}

// The tip deflection (mean over the end face's nodes) of a cantilever b x b x
// 10 b in n x n x 10 n cubes of the CoarseModel, clamped at x = 0, under a tip
// load along -z that Euler-Bernoulli answers with 1e-4 of the length (the
// linear regime), over Euler-Bernoulli's P L^3 / (3 E I). The statics: backward
// Euler with h = 1 s (h^2 K >> M) repeated until a step moves the tip by
// 1e-10 of its deflection.
double cantileverOverBeamTheory(int n, double nu, VolumeIntegration integration) {
    const double b = 0.1, L = 10 * b, E = 1e6, I = b * b * b * b / 12.0;
    const double beamTheory = 1e-4 * L, P = 3.0 * E * I * beamTheory / (L * L * L);
    const HexGrid grid = boxGrid(10 * n, n, n, b / n);
    CoarseSettings s;
    s.material = material(E, nu);
    s.volumeIntegration = integration;
    s.fixedNodes = nodesAt(grid, 0, 0.0);
    s.sleepSpeed = 0.0;
    s.solverTolerance = 1e-12;
    s.solverMaxIterations = 5000;
    CoarseModel model(grid, s);
    const std::vector<int> tip = nodesAt(grid, 0, L);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * grid.nodeCount());
    double weights = 0.0; // a bilinear face under a uniform traction: corner 1, edge 2, inside 4
    for (int node : tip) {
        const Eigen::Vector3d& p = grid.nodes[std::size_t(node)];
        const double w = (p.y() > 1e-9 && p.y() < b - 1e-9 ? 2.0 : 1.0) *
                         (p.z() > 1e-9 && p.z() < b - 1e-9 ? 2.0 : 1.0);
        f[3 * node + 2] = -w;
        weights += w;
    }
    model.setExternalForces(f * (P / weights));
    const auto deflection = [&] {
        double sum = 0.0;
        for (int node : tip)
            sum -= model.positions()[3 * node + 2] - model.restPositions()[3 * node + 2];
        return sum / double(tip.size());
    };
    double last = 0.0;
    for (int step = 0; step < 200; ++step) {
        model.step(1.0);
        const double now = deflection();
        if (std::abs(now - last) <= 1e-10 * std::abs(now))
            return now / beamTheory;
        last = now;
    }
    return NAN; // did not come to rest
}

} // namespace

class TestCoarseLocking : public QObject {
    Q_OBJECT

private slots:
    void selectiveReducedIsTheDefault();
    void stiffnessIsTheLinearElement_data();
    void stiffnessIsTheLinearElement();
    void nullSpaceIsTheRigidMotions_data();
    void nullSpaceIsTheRigidMotions();
    void cantileverApproachesBeamTheory_data();
    void cantileverApproachesBeamTheory();
};

void TestCoarseLocking::selectiveReducedIsTheDefault() {
    QCOMPARE(CoarseSettings{}.volumeIntegration, VolumeIntegration::SelectiveReduced);
    const HexNodes X = restShape(2);
    QCOMPARE(hexStiffness(X, material(1e4, 0.45)),
             hexStiffness(X, material(1e4, 0.45), VolumeIntegration::SelectiveReduced));
}

void TestCoarseLocking::stiffnessIsTheLinearElement_data() {
    addElementRows();
}

// hexStiffness against the textbook assembly from B matrices and the split
// elasticity matrix (LinearHex.h): mu Dmu at the 8 points and lambda Dlambda
// with the mean B, or both at the points.
void TestCoarseLocking::stiffnessIsTheLinearElement() {
    QFETCH(int, shape);
    QFETCH(double, nu);
    QFETCH(VolumeIntegration, integration);
    const HexNodes X = restShape(shape);
    const ElasticMaterial m = material(2e4, nu);
    const HexStiffness K = hexStiffness(X, m, integration);
    const HexStiffness expected = linearHexStiffness(X, m.lame()[0], m.lame()[1], integration);
    const double error = (K - expected).norm() / expected.norm();
    QVERIFY2(error < 1e-12, qPrintable(QString::number(error)));
}

void TestCoarseLocking::nullSpaceIsTheRigidMotions_data() {
    addElementRows();
}

// Rank 18 with either rule: the 6 rigid motions have no energy, every other
// motion some. With the lambda part sampled once, 7 of the 8 volume
// constraints are gone, yet the mu part at the 8 points alone holds every
// deformation, so no hourglass (zero-energy) mode appears. The numerical
// rank, with eigenvalues below 1e-9 of the largest counted as zero (round-off
// is some 1e-15 of it; the smallest deformation, a bending mode of the
// brick at nu = 0.4999, where the largest is 5000 mu, is 2e-6 of it): the
// null space has dimension 6, and K takes the rigid motions to zero.
void TestCoarseLocking::nullSpaceIsTheRigidMotions() {
    QFETCH(int, shape);
    QFETCH(double, nu);
    QFETCH(VolumeIntegration, integration);
    const HexNodes X = restShape(shape);
    const HexStiffness K = hexStiffness(X, material(1e4, nu), integration);
    QVERIFY((K - K.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * K.cwiseAbs().maxCoeff());
    const Eigen::Matrix<double, 24, 1> lambda =
        Eigen::SelfAdjointEigenSolver<HexStiffness>(K).eigenvalues(); // ascending
    const double largest = lambda[23];
    const auto zeros = (lambda.array().abs() < 1e-9 * largest).count();
    QVERIFY2(zeros == 6,
             qPrintable(QStringLiteral("%1 zero eigenvalues; the 7th is %2 of the largest")
                            .arg(zeros)
                            .arg(lambda[6] / largest)));
    const Eigen::Matrix<double, 24, 6> R = rigidModes(X);
    QVERIFY((K * R).norm() < 1e-12 * largest * R.norm());
}

void TestCoarseLocking::cantileverApproachesBeamTheory_data() {
    QTest::addColumn<double>("nu");
    QTest::newRow("nu=0.45") << 0.45;
    QTest::newRow("nu=0.49") << 0.49;
}

// How far the element may be from Euler-Bernoulli, from its own error in
// bending: the trilinear interpolant of pure bending (curvature k, beam b
// thick, cells h) has, where the exact field has none, the shear strains
// -k (x - x_c) / 2 and nu k (y - y_c) / 2 and the strain -nu k (z - z_c),
// (x_c, y_c, z_c) the cell's centre, and the lambda part, seeing only each
// cell's mean dilatation, misses the dilatation's variance within the cell. With mu
// |eps|^2 at the 2x2x2 points (exact for this quadratic) and lambda/2 tr^2 at
// the mean, the interpolant stores U_I = U (1 + c (h/b)^2) against the exact
// energy U = E k^2 b^2 / 24 per volume,
//   c = (1/2 - nu + 3 nu^2 / 2) / (1 + nu)   (0.244 at nu 0.45, 0.248 at 0.49),
// and the discrete solution, the minimiser, is at most that much stiffer in
// bending. On top, the continuum itself departs from Euler-Bernoulli at L / b
// = 10: its shear deflection adds 3 E I / (5/6 G A L^2) = 0.9%, and the clamp,
// holding the root face's Poisson contraction, stiffens by about as much; 2% is
// allowed for both. So |deflection / Euler-Bernoulli - 1| < c / n^2 + 0.02:
// 8.1% at 2 cells, 3.5% at 4. Fully integrated, the element locks (0.76 and
// 0.91 at nu 0.45, 0.62 and 0.79 at 0.49) and misses it: the check can fail.
void TestCoarseLocking::cantileverApproachesBeamTheory() {
    QFETCH(double, nu);
    const double c = (0.5 - nu + 1.5 * nu * nu) / (1.0 + nu);
    double previousError = HUGE_VAL;
    for (int n : {2, 4}) {
        const double sri = cantileverOverBeamTheory(n, nu, VolumeIntegration::SelectiveReduced);
        const double full = cantileverOverBeamTheory(n, nu, VolumeIntegration::Full);
        const double tolerance = c / (n * n) + 0.02;
        qInfo("%d x %d x %d cells: tip / Euler-Bernoulli %.4f selective reduced, %.4f full "
              "(tolerance %.3f)",
              10 * n, n, n, sri, full, tolerance);
        QVERIFY2(std::abs(sri - 1.0) < tolerance, qPrintable(QString::number(sri)));
        QVERIFY2(std::abs(full - 1.0) > tolerance, qPrintable(QString::number(full)));
        // Refining approaches the beam.
        QVERIFY(std::abs(sri - 1.0) < previousError);
        previousError = std::abs(sri - 1.0);
    }
}

QTEST_APPLESS_MAIN(TestCoarseLocking)
#include "tst_coarselocking.moc"
