// The accurate model's quasi-static solver: the assembled derivatives, the
// patch test, rigid motions, recovery from inverted states, agreement with the
// coarse model's linear stiffness for small loads, a cantilever under a large
// load under refinement, tandem targets, load stepping, determinism over
// thread counts, no allocation per iteration, cancellation and parameters;
// the inexact Newton (CG preconditioned by an old factor) and the predictor
// for moved supports.
#include "AllocationCounter.h"
#include "BoxGrid.h"
#include "Elastica.h"
#include "FiniteDifference.h"
#include "common/Error.h"
#include "mesh/Embedding.h"
#include "sim/accurate/AccurateModel.h"
#include "sim/fem/HexElement.h"
#include "sim/solve/HexSparsity.h"
#include "sim/solve/PreconditionedCg.h"
#include "sim/accurate/StableNeoHookean.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <QtTest>
#include <algorithm>
#include <atomic>
#include <functional>
#include <random>


using namespace sf;
using sf::test::boxGrid;
using sf::test::finiteDifferenceGradient;
using sf::test::finiteDifferenceJacobian;
using sf::test::nodesAt;
using sf::test::relativeError;

namespace {

// The top face (z = 0.3) of a 3x3x3 box of 0.1 cells pulled down by `depth`.
TandemTargets topFacePulledDown(const HexGrid& grid, double depth) {
    TandemTargets targets;
    for (int n : nodesAt(grid, 2, 0.3)) {
        targets.vertices.push_back(n);
        targets.positions.push_back(grid.nodes[std::size_t(n)] - Eigen::Vector3d(0, 0, depth));
    }
    return targets;
}

AccurateSettings settingsFor(double E, double nu) {
    AccurateSettings s;
    s.material.youngsModulus = E;
    s.material.poissonRatio = nu;
    return s;
}

std::vector<int> boundaryNodes(const HexGrid& grid);

// A box grid with its interior nodes moved (a general, non-cube mesh).
HexGrid distorted(HexGrid grid, double amount) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> jitter(-amount, amount);
    const std::vector<int> boundary = boundaryNodes(grid);
    for (int n = 0; n < grid.nodeCount(); ++n) {
        const Eigen::Vector3d move(jitter(rng), jitter(rng), jitter(rng));
        if (!std::binary_search(boundary.begin(), boundary.end(), n))
            grid.nodes[std::size_t(n)] += grid.cellSize * move;
    }
    return grid;
}

std::vector<int> boundaryNodes(const HexGrid& grid) {
    std::vector<int> nodes;
    const Eigen::Vector3d top = grid.origin + grid.cellSize * grid.cellCounts.cast<double>();
    for (int n = 0; n < grid.nodeCount(); ++n) {
        const Eigen::Vector3d& p = grid.nodes[std::size_t(n)];
        const double eps = 1e-9 * grid.cellSize;
        if (((p - grid.origin).array().abs() < eps).any() || ((p - top).array().abs() < eps).any())
            nodes.push_back(n);
    }
    return nodes;
}

Eigen::VectorXd affine(const Eigen::VectorXd& X, const Eigen::Matrix3d& A, const Eigen::Vector3d& t) {
    Eigen::VectorXd x(X.size());
    for (Eigen::Index n = 0; n < X.size() / 3; ++n)
        x.segment<3>(3 * n) = A * X.segment<3>(3 * n) + t;
    return x;
}

// The tip (x = L) nodes' mean z displacement.
double tipDeflection(const AccurateModel& model, const HexGrid& grid, double length) {
    const std::vector<int> tip = nodesAt(grid, 0, length);
    double sum = 0.0;
    for (int n : tip)
        sum += model.positions()[3 * n + 2] - model.restPositions()[3 * n + 2];
    return sum / double(tip.size());
}

// A downward force `total` spread evenly over the tip nodes.
Eigen::VectorXd tipLoad(const HexGrid& grid, double length, double total) {
    const std::vector<int> tip = nodesAt(grid, 0, length);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * grid.nodeCount());
    for (int n : tip)
        f[3 * n + 2] = -total / double(tip.size());
    return f;
}

void expectInvalid(const std::function<void()>& action, const char* prefix) {
    try {
        action();
    } catch (const InvalidParameter& error) {
        QVERIFY2(QString(error.what()).startsWith(prefix), error.what());
        return;
    }
    QFAIL(qPrintable(QStringLiteral("no InvalidParameter, expected %1").arg(prefix)));
}

} // namespace

class TestAccurateSolver : public QObject {
    Q_OBJECT

private slots:
    void assembledDerivatives_data();
    void assembledDerivatives();
    void solverSystemDerivatives_data();
    void solverSystemDerivatives();
    void patchTest_data();
    void patchTest();
    void rigidMotionsStayPut();
    void recoversFromInversion_data();
    void recoversFromInversion();
    void smallLoadsAgreeWithCoarseStiffness_data();
    void smallLoadsAgreeWithCoarseStiffness();
    void cantileverConvergesUnderRefinement();
    void tandemTargetsHold();
    void failedStepsAreHalved();
    void releasedContactIsLetGoOfInSteps();
    void failedSolveKeepsTheLastConvergedStep();
    void threadCountGivesIdenticalResults();
    void newtonIterationsAllocateNothing();
    void cancellationKeepsTheLastState();
    void invalidParametersAreNamed();
    void preconditionedCgSolvesWithAnOldFactor();
    void warmFramesReuseTheFactor();
    void changedContactIsCorrectedLocally();
    void coldCompressionConvergesQuickly_data();
    void coldCompressionConvergesQuickly();
};

void TestAccurateSolver::assembledDerivatives_data() {
    QTest::addColumn<bool>("general");
    QTest::addColumn<bool>("invert");
    QTest::newRow("voxel grid") << false << false;
    QTest::newRow("voxel grid, inverted elements") << false << true;
    QTest::newRow("distorted mesh") << true << false;
    QTest::newRow("distorted mesh, inverted elements") << true << true;
}

// The assembled gradient and Hessian against central differences of the
// assembled energy: the scatter of element blocks is right.
void TestAccurateSolver::assembledDerivatives() {
    QFETCH(bool, general);
    QFETCH(bool, invert);
    const HexGrid box = boxGrid(3, 2, 2, 0.1);
    const HexGrid grid = general ? distorted(box, 0.15) : box;
    AccurateModel model(grid, settingsFor(1e4, 0.45));
    QCOMPARE(model.usesOneElementShape(), !general);
    std::mt19937 rng(4);
    std::normal_distribution<double> normal(0.0, 0.02);
    Eigen::VectorXd x = model.restPositions();
    for (Eigen::Index i = 0; i < x.size(); ++i)
        x[i] += normal(rng);
    if (invert) // push a middle node through its neighbours
        x.segment<3>(3 * 1) += Eigen::Vector3d(0.0, 0.25, 0.25);
    const Eigen::VectorXd g = model.elasticGradient(x);
    QVERIFY(g.norm() > 1.0);
    const auto energy = [&](const Eigen::VectorXd& y) { return model.elasticEnergy(y); };
    const auto gradient = [&](const Eigen::VectorXd& y) { return model.elasticGradient(y); };
    const double gError = relativeError(g, finiteDifferenceGradient(energy, x, 1e-7));
    const double hError = relativeError(Eigen::MatrixXd(model.elasticHessian(x, false)),
                                        finiteDifferenceJacobian(gradient, x, 1e-7));
    QVERIFY2(gError < 1e-6, qPrintable(QString::number(gError)));
    QVERIFY2(hError < 1e-6, qPrintable(QString::number(hError)));
}

void TestAccurateSolver::solverSystemDerivatives_data() {
    QTest::addColumn<bool>("general");
    QTest::addColumn<bool>("invert");
    QTest::newRow("voxel grid") << false << false;
    QTest::newRow("voxel grid, inverted element") << false << true;
    QTest::newRow("distorted mesh, inverted element") << true << true;
}

// The system Newton solves, through the solver's own assembly (parallel
// colours, the scatter into the permuted pattern, the tandem penalty, loads,
// fixed DOFs): its gradient and Hessian against central differences of its
// energy, on the free DOFs.
void TestAccurateSolver::solverSystemDerivatives() {
    QFETCH(bool, general);
    QFETCH(bool, invert);
    const HexGrid box = boxGrid(3, 3, 2, 0.1);
    const HexGrid grid = general ? distorted(box, 0.15) : box;
    AccurateSettings s = settingsFor(1e4, 0.45);
    s.fixedNodes = nodesAt(grid, 2, 0.0);
    s.gravityEnabled = true;
    s.threads = 2;
    s.tandemStiffness = 10.0; // stiff enough to matter, soft enough for differences
    std::vector<Eigen::Vector3d> skin;
    for (int n : nodesAt(grid, 2, 0.2))
        skin.push_back(grid.nodes[std::size_t(n)] - Eigen::Vector3d(0.01, 0.02, 0.03));
    AccurateModel model(grid, s, embedPoints(skin, grid));
    TandemTargets targets;
    for (int j : {0, 5, 7}) {
        targets.vertices.push_back(j);
        targets.positions.push_back(skin[std::size_t(j)] + Eigen::Vector3d(0.0, 0.01, -0.02));
    }
    Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * model.nodeCount());
    f[3 * (model.nodeCount() - 1) + 1] = 50.0;
    model.setExternalForces(f);
    std::mt19937 rng(11);
    std::normal_distribution<double> normal(0.0, 0.01);
    Eigen::VectorXd x = model.restPositions();
    std::vector<int> free;
    std::vector<char> fixed(std::size_t(x.size()), 0);
    for (int n : s.fixedNodes)
        for (int axis = 0; axis < 3; ++axis)
            fixed[std::size_t(3 * n + axis)] = 1;
    for (Eigen::Index i = 0; i < x.size(); ++i)
        if (!fixed[std::size_t(i)]) {
            x[i] += normal(rng);
            free.push_back(int(i));
        }
    if (invert) // a top corner pushed through its element
        x.segment<3>(3 * (model.nodeCount() - 1)) -= Eigen::Vector3d(0.15, 0.15, 0.15);
    const AccurateModel::Linearisation at = model.linearise(x, targets, false);
    QCOMPARE(at.invertedElements > 0, invert);
    QVERIFY(at.gradient.norm() > 1.0);
    for (Eigen::Index i = 0; i < x.size(); ++i)
        if (fixed[std::size_t(i)])
            QCOMPARE(at.gradient[i], 0.0);
    const auto onFree = [&](const Eigen::VectorXd& y) {
        Eigen::VectorXd out(Eigen::Index(free.size()));
        for (std::size_t k = 0; k < free.size(); ++k)
            out[Eigen::Index(k)] = y[free[k]];
        return out;
    };
    const auto embed = [&](const Eigen::VectorXd& yFree) {
        Eigen::VectorXd y = x;
        for (std::size_t k = 0; k < free.size(); ++k)
            y[free[k]] = yFree[Eigen::Index(k)];
        return y;
    };
    const auto energy = [&](const Eigen::VectorXd& y) { return model.linearise(embed(y), targets, false).energy; };
    const auto gradient = [&](const Eigen::VectorXd& y) {
        return onFree(model.linearise(embed(y), targets, false).gradient);
    };
    const Eigen::VectorXd xFree = onFree(x);
    const double gError = relativeError(onFree(at.gradient), finiteDifferenceGradient(energy, xFree, 1e-7));
    Eigen::MatrixXd H(free.size(), free.size());
    const Eigen::MatrixXd full(at.hessian);
    for (std::size_t a = 0; a < free.size(); ++a)
        for (std::size_t b = 0; b < free.size(); ++b)
            H(Eigen::Index(a), Eigen::Index(b)) = full(free[a], free[b]);
    const double hError = relativeError(H, finiteDifferenceJacobian(gradient, xFree, 1e-7));
    qInfo("gradient %.2e, Hessian %.2e", gError, hError);
    QVERIFY2(gError < 1e-6, qPrintable(QString::number(gError)));
    QVERIFY2(hError < 1e-6, qPrintable(QString::number(hError)));
    for (Eigen::Index i = 0; i < x.size(); ++i)
        if (fixed[std::size_t(i)])
            QCOMPARE(full(i, i), 1.0);
}

void TestAccurateSolver::patchTest_data() {
    QTest::addColumn<bool>("general");
    QTest::addColumn<int>("integration");
    QTest::addColumn<double>("nu");
    for (int integration : {0, 1})
        for (double nu : {0.3, 0.49}) {
            const char* rule = integration ? "full" : "selective";
            QTest::addRow("voxel, %s, nu=%g", rule, nu) << false << integration << nu;
            QTest::addRow("distorted, %s, nu=%g", rule, nu) << true << integration << nu;
        }
}

// Affine boundary positions (10% strains and a rotation): the interior nodes
// land on the same affine map, to the solver's tolerance.
void TestAccurateSolver::patchTest() {
    QFETCH(bool, general);
    QFETCH(int, integration);
    QFETCH(double, nu);
    const HexGrid box = boxGrid(4, 3, 3, 0.05);
    const HexGrid grid = general ? distorted(box, 0.2) : box;
    AccurateSettings s = settingsFor(2e4, nu);
    s.volumeIntegration = VolumeIntegration(integration);
    s.fixedNodes = boundaryNodes(grid);
    s.newtonTolerance = 1e-10;
    AccurateModel model(grid, s);
    Eigen::Matrix3d A;
    A << 1.1, 0.05, 0.0, -0.03, 0.92, 0.04, 0.02, 0.0, 1.05;
    A = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix() * A;
    const Eigen::VectorXd expected = affine(model.restPositions(), A, {0.01, 0.02, -0.03});
    Eigen::VectorXd start = model.restPositions();
    for (int n : s.fixedNodes)
        start.segment<3>(3 * n) = expected.segment<3>(3 * n);
    model.setPositions(start);
    const AccurateSolveStats stats = model.solve({});
    if (!stats.converged)
        qInfo("residual %.2e after %d iterations, %d halvings", stats.relativeResidual,
              stats.newtonIterations, stats.loadHalvings);
    QVERIFY(stats.converged);
    QVERIFY(stats.newtonIterations > 0);
    const double error = (model.positions() - expected).cwiseAbs().maxCoeff() / grid.cellSize;
    qInfo("patch error %.2e cells, %d iterations (%d projected)", error, stats.newtonIterations,
          stats.projectedIterations);
    QVERIFY2(error < 1e-8, qPrintable(QString::number(error)));
}

// Rotations and translations of the whole free object: no energy, no force,
// nothing to do.
void TestAccurateSolver::rigidMotionsStayPut() {
    const HexGrid grid = boxGrid(3, 3, 2, 0.1);
    AccurateModel model(grid, settingsFor(1e4, 0.45));
    for (double degrees : {30.0, 120.0, 180.0}) {
        const Eigen::Matrix3d R =
            Eigen::AngleAxisd(degrees * M_PI / 180, Eigen::Vector3d(1, -1, 2).normalized()).toRotationMatrix();
        const Eigen::VectorXd x = affine(model.restPositions(), R, {1.0, -2.0, 0.5});
        model.setPositions(x);
        QVERIFY(std::abs(model.elasticEnergy(x)) < 1e-12 * 1e4 * 0.018);
        QVERIFY(model.elasticGradient(x).cwiseAbs().maxCoeff() < 1e-9 * 1e4 * 0.01);
        const AccurateSolveStats stats = model.solve({});
        QVERIFY(stats.converged);
        QVERIFY((model.positions() - x).cwiseAbs().maxCoeff() < 1e-12);
    }
    // ... while a stretch does store energy (the check above can fail).
    const Eigen::VectorXd stretched =
        affine(model.restPositions(), Eigen::Vector3d(1.01, 1, 1).asDiagonal(), Eigen::Vector3d::Zero());
    QVERIFY(model.elasticEnergy(stretched) > 1e-6);
}

// The top layer pushed through the fixed bottom: every element inverted.
// The solver untangles it and comes back to the rest shape.
void TestAccurateSolver::recoversFromInversion_data() {
    QTest::addColumn<int>("cap");
    QTest::newRow("default iteration cap") << int(kNewtonMaxIterations.defaultValue);
    // The recovery takes 11 iterations. With no loads, targets or supports to
    // scale, halving cannot help: the solve gets all its halvings' iterations.
    QTest::newRow("4 iterations per load step") << 4;
}

void TestAccurateSolver::recoversFromInversion() {
    QFETCH(int, cap);
    const HexGrid grid = boxGrid(3, 3, 3, 0.1);
    AccurateSettings s = settingsFor(1e4, 0.45);
    s.fixedNodes = nodesAt(grid, 2, 0.0);
    s.newtonMaxIterations = cap;
    AccurateModel model(grid, s);
    Eigen::VectorXd x = model.restPositions();
    for (int n = 0; n < grid.nodeCount(); ++n)
        x[3 * n + 2] *= -0.5; // mirrored and squashed through the bottom plane
    model.setPositions(x);
    QVERIFY(model.elasticGradient(x).norm() > 1.0);
    const AccurateSolveStats stats = model.solve({});
    qInfo("inverted start: %d iterations (%d projected, %d step doublings), %d load halvings, %d "
          "inverted after",
          stats.newtonIterations, stats.projectedIterations, stats.stepDoublings,
          stats.loadHalvings, stats.invertedElements);
    QVERIFY(stats.converged);
    QCOMPARE(stats.loadHalvings, 0);
    if (cap == 4)
        QVERIFY(stats.newtonIterations > cap); // the halvings' budget was needed
    QCOMPARE(stats.invertedElements, 0);
    QVERIFY(model.positions().allFinite());
    QVERIFY((model.positions() - model.restPositions()).cwiseAbs().maxCoeff() < 1e-6);
}

void TestAccurateSolver::smallLoadsAgreeWithCoarseStiffness_data() {
    QTest::addColumn<int>("integration");
    QTest::addColumn<double>("nu");
    QTest::addColumn<double>("tolerance");
    for (int integration : {0, 1})
        for (double nu : {0.3, 0.45, 0.49})
            QTest::addRow("%s, nu=%g", integration ? "full" : "selective", nu)
                << integration << nu << 1e-3;
}

// As the load goes to zero the accurate model's answer is the coarse model's
// static one, K0 u = f with the coarse element stiffness (HexElement.h) of the
// same integration rule (the same discretisation, so the same linearisation).
void TestAccurateSolver::smallLoadsAgreeWithCoarseStiffness() {
    QFETCH(int, integration);
    QFETCH(double, nu);
    QFETCH(double, tolerance);
    const double h = 0.05, length = 8 * h;
    const HexGrid grid = boxGrid(8, 2, 2, h);
    AccurateSettings s = settingsFor(3e4, nu);
    s.volumeIntegration = VolumeIntegration(integration);
    s.fixedNodes = nodesAt(grid, 0, 0.0);
    s.newtonTolerance = 1e-9;
    AccurateModel model(grid, s);
    const Eigen::VectorXd f = tipLoad(grid, length, 1e-3); // deflection ~1e-4 of the length
    model.setExternalForces(f);
    QVERIFY(model.solve({}).converged);
    const double accurate = tipDeflection(model, grid, length);

    // The coarse model's linear stiffness, assembled densely, fixed DOFs removed.
    const int n = 3 * grid.nodeCount();
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
    HexNodes cube;
    for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i)
            cube(i, a) = h * kHexCorners[std::size_t(a)][std::size_t(i)];
    const HexStiffness Ke = hexStiffness(cube, s.material, s.volumeIntegration);
    for (const auto& element : grid.elements)
        for (int a = 0; a < 8; ++a)
            for (int b = 0; b < 8; ++b)
                K.block<3, 3>(3 * element[std::size_t(a)], 3 * element[std::size_t(b)]) +=
                    Ke.block<3, 3>(3 * a, 3 * b);
    std::vector<int> free;
    std::vector<char> fixed(std::size_t(n), 0);
    for (int node : s.fixedNodes)
        fixed[std::size_t(3 * node)] = fixed[std::size_t(3 * node + 1)] = fixed[std::size_t(3 * node + 2)] = 1;
    for (int dof = 0; dof < n; ++dof)
        if (!fixed[std::size_t(dof)])
            free.push_back(dof);
    Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
    const Eigen::MatrixXd Kff = K(free, free);
    const Eigen::VectorXd ff = f(free);
    const Eigen::VectorXd uf = Kff.ldlt().solve(ff);
    u(free) = uf;
    double linear = 0.0;
    const std::vector<int> tip = nodesAt(grid, 0, length);
    for (int node : tip)
        linear += u[3 * node + 2] / double(tip.size());
    QVERIFY(linear < 0.0);
    const double difference = std::abs(accurate - linear) / std::abs(linear);
    qInfo("tip deflection: accurate %.6e, coarse linear %.6e, difference %.2e", accurate, linear,
          difference);
    QVERIFY2(difference < tolerance, qPrintable(QString::number(difference)));
}

// A cantilever (8:1:1) under a tip load that bends it by about a quarter of
// its length (P L^2 / EI = 0.98): the tip deflection converges from below
// as the grid is refined (the trilinear element is stiffer than the beam in
// bending; each change smaller than the one before), to within 3% of Euler's
// elastica (Elastica.h; shear adds 1.2% at this slenderness) at 4 cells
// through the thickness, which is 9% below the linear answer.
void TestAccurateSolver::cantileverConvergesUnderRefinement() {
    const double length = 1.0, E = 1e5, load = 2.0;
    std::vector<double> deflections;
    for (int n : {1, 2, 4}) {
        const HexGrid grid = boxGrid(8 * n, n, n, 0.125 / n);
        AccurateSettings s = settingsFor(E, 0.3);
        s.fixedNodes = nodesAt(grid, 0, 0.0);
        AccurateModel model(grid, s);
        model.setExternalForces(tipLoad(grid, length, load));
        const AccurateSolveStats stats = model.solve({});
        QVERIFY(stats.converged);
        deflections.push_back(tipDeflection(model, grid, length));
        qInfo("%d elements: tip deflection %.5f (%d Newton iterations, %d load steps)",
              model.elementCount(), deflections.back(), stats.newtonIterations, stats.loadSteps);
    }
    const double second = deflections[2] - deflections[1], first = deflections[1] - deflections[0];
    QVERIFY(first < 0.0 && second < 0.0);
    QVERIFY2(std::abs(second) < std::abs(first), qPrintable(QString::number(second / first)));
    const double alpha = load * length * length / (E * std::pow(0.125, 4) / 12.0);
    const double elastica = sf::test::elasticaTip(alpha).across * length;
    QVERIFY2(std::abs(-deflections[2] / elastica - 1.0) < 0.03,
             qPrintable(QStringLiteral("%1 vs elastica %2").arg(deflections[2]).arg(elastica)));
}

// Points on the top face pulled down by a fifth of a cell: the penalty holds
// them to 1e-3 of a cell (its force over k: kTandemStiffness), and the rest of
// the grid follows.
void TestAccurateSolver::tandemTargetsHold() {
    const HexGrid grid = boxGrid(4, 4, 2, 0.05);
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 8; ++j)
            points.emplace_back(0.025 * i + 0.0125, 0.025 * j + 0.0125, 0.1);
    AccurateSettings s = settingsFor(1e4, 0.45);
    s.fixedNodes = nodesAt(grid, 2, 0.0);
    AccurateModel model(grid, s, embedPoints(points, grid));
    TandemTargets targets;
    for (int j = 0; j < 64; ++j)
        if ((points[std::size_t(j)].head<2>() - Eigen::Vector2d(0.1, 0.1)).norm() < 0.04) {
            targets.vertices.push_back(j);
            targets.positions.push_back(points[std::size_t(j)] - Eigen::Vector3d(0.0, 0.0, 0.01));
        }
    QVERIFY(targets.vertices.size() >= 8);
    const AccurateSolveStats stats = model.solve(targets);
    qInfo("constraint error %.2e cells, residual %.1e, %d iterations", stats.maxConstraintErrorRelative,
          stats.relativeResidual, stats.newtonIterations);
    QVERIFY(stats.converged);
    QVERIFY(stats.maxConstraintErrorRelative < 1e-3);
    std::vector<Eigen::Vector3d> skin;
    model.skinPositions(skin);
    QVERIFY(std::abs(skin[0].z() - 0.1) > 1e-5); // a corner point, not constrained, moved too
}

// Newton capped at 4 iterations cannot pull the top face down by 40% at
// once: the targets' change is halved until it can, and the solve ends where
// the uncapped one does.
void TestAccurateSolver::failedStepsAreHalved() {
    const HexGrid grid = boxGrid(3, 3, 3, 0.1);
    AccurateSettings s = settingsFor(1e4, 0.45);
    s.fixedNodes = nodesAt(grid, 2, 0.0);
    const TandemTargets targets = topFacePulledDown(grid, 0.12);
    std::vector<Eigen::VectorXd> results;
    for (int cap : {30, 4}) {
        s.newtonMaxIterations = cap;
        AccurateModel model(grid, s, embedPoints(grid.nodes, grid));
        const AccurateSolveStats stats = model.solve(targets);
        qInfo("cap %d: converged %d, %d load steps, %d halvings, %d iterations", cap, stats.converged,
              stats.loadSteps, stats.loadHalvings, stats.newtonIterations);
        QVERIFY(stats.converged);
        QCOMPARE(stats.loadHalvings > 0, cap == 4);
        results.push_back(model.positions());
    }
    QVERIFY((results[0] - results[1]).cwiseAbs().maxCoeff() < 1e-5 * grid.cellSize);
}

// Vertices the targets no longer hold are let go of over the load steps (a
// release at once could not be halved): a release too large for one step's
// iterations is halved like a press, and ends where a whole step does, at rest.
void TestAccurateSolver::releasedContactIsLetGoOfInSteps() {
    const HexGrid grid = boxGrid(3, 3, 3, 0.1);
    AccurateSettings s = settingsFor(1e4, 0.45);
    s.fixedNodes = nodesAt(grid, 2, 0.0);
    const TandemTargets press = topFacePulledDown(grid, 0.12);
    for (int cap : {30, 4}) {
        s.newtonMaxIterations = cap;
        AccurateModel model(grid, s, embedPoints(grid.nodes, grid));
        QVERIFY(model.solve(press).converged);
        const AccurateSolveStats release = model.solve({});
        qInfo("cap %d: release converged %d, %d load steps, %d halvings, %d iterations", cap,
              release.converged, release.loadSteps, release.loadHalvings, release.newtonIterations);
        QVERIFY(release.converged);
        QCOMPARE(release.loadHalvings > 0, cap == 4);
        const double offRest = (model.positions() - model.restPositions()).cwiseAbs().maxCoeff();
        QVERIFY2(offRest < 1e-6 * grid.cellSize, qPrintable(QString::number(offRest)));
    }
}

// A solve that fails part of the way keeps the last converged load step:
// its free nodes and its supports together (the supports' goal is kept for
// the next solve), and reports that state's residual against the whole frame.
void TestAccurateSolver::failedSolveKeepsTheLastConvergedStep() {
    const HexGrid grid = boxGrid(3, 3, 3, 0.1);
    AccurateSettings s = settingsFor(1e4, 0.45);
    const std::vector<int> top = nodesAt(grid, 2, 0.3);
    s.fixedNodes = nodesAt(grid, 2, 0.0);
    s.fixedNodes.insert(s.fixedNodes.end(), top.begin(), top.end());
    s.newtonMaxIterations = 2;
    s.loadHalvings = 3;
    AccurateModel model(grid, s);
    Eigen::VectorXd goal = model.restPositions();
    for (int n : top)
        goal[3 * n + 2] -= 0.15; // 50% compression: not in 2 iterations per step
    model.setPositions(goal);
    const AccurateSolveStats failed = model.solve({});
    qInfo("kept load fraction %.4f, residual %.2e after %d iterations", failed.loadFraction,
          failed.relativeResidual, failed.newtonIterations);
    QVERIFY(!failed.converged);
    QVERIFY(failed.loadFraction > 0.0 && failed.loadFraction < 1.0);
    QVERIFY(failed.relativeResidual > s.newtonTolerance && std::isfinite(failed.relativeResidual));
    const Eigen::VectorXd kept = model.positions();
    QVERIFY(kept.allFinite());
    for (int n : top) // the supports where the kept step put them
        QVERIFY(std::abs(kept[3 * n + 2] - (0.3 - failed.loadFraction * 0.15)) < 1e-12);
    // That state is an equilibrium of its load step: a solve with the
    // supports held there converges at once.
    {
        AccurateSettings t = s;
        t.newtonMaxIterations = 30;
        AccurateModel check(grid, t);
        check.setPositions(kept);
        const AccurateSolveStats again = check.solve({});
        QVERIFY(again.converged);
        QVERIFY((check.positions() - kept).cwiseAbs().maxCoeff() < 1e-6 * grid.cellSize);
    }
    // The goal is not forgotten: with more iterations the next solve gets there.
    AccurateSettings more = s;
    more.newtonMaxIterations = 30;
    AccurateModel reference(grid, more);
    reference.setPositions(goal);
    QVERIFY(reference.solve({}).converged);
    for (int attempt = 0; attempt < 20 && !model.solve({}).converged; ++attempt) {
    }
    for (int n : top)
        QVERIFY(std::abs(model.positions()[3 * n + 2] - goal[3 * n + 2]) < 1e-12);
    QVERIFY((model.positions() - reference.positions()).cwiseAbs().maxCoeff() < 1e-4 * grid.cellSize);
}

void TestAccurateSolver::threadCountGivesIdenticalResults() {
    const HexGrid grid = boxGrid(6, 5, 4, 0.05);
    Eigen::VectorXd reference;
    for (int threads : {1, 2, 3}) {
        AccurateSettings s = settingsFor(1e4, 0.49);
        s.fixedNodes = nodesAt(grid, 2, 0.0);
        s.gravityEnabled = true;
        s.threads = threads;
        AccurateModel model(grid, s);
        QCOMPARE(model.threadCount(), threads);
        QVERIFY(model.solve({}).converged);
        if (reference.size() == 0)
            reference = model.positions();
        else
            QVERIFY(model.positions() == reference); // bit for bit
    }
    QVERIFY((reference - AccurateModel(grid, settingsFor(1e4, 0.49)).restPositions()).norm() > 1e-6);
}

// After the first solve has sized everything, Newton iterations allocate
// nothing through operator new. Only that is counted here: the factorisation's
// libraries allocate with malloc on every call (13 in this solve, traced to
// cholmod_factorize, cholmod_solve2 and libgomp's omp_set_max_active_levels
// under CholeskyFactor::factorize), so malloc, and with it Eigen's
// temporaries, is not checked in this loop.
void TestAccurateSolver::newtonIterationsAllocateNothing() {
    const HexGrid grid = boxGrid(4, 4, 3, 0.05);
    AccurateSettings s = settingsFor(1e4, 0.45);
    s.fixedNodes = nodesAt(grid, 2, 0.0);
    s.threads = 2;
    AccurateModel model(grid, s, embedPoints(grid.nodes, grid));
    TandemTargets targets;
    for (int n : nodesAt(grid, 2, 0.15)) {
        targets.vertices.push_back(n);
        targets.positions.push_back(grid.nodes[std::size_t(n)]);
    }
    QVERIFY(model.solve(targets).converged);
    for (Eigen::Vector3d& p : targets.positions)
        p.z() -= 0.01;
    test::startCountingAllocations(false);
    const AccurateSolveStats stats = model.solve(targets);
    const long allocated = test::stopCountingAllocations();
    QVERIFY(stats.converged);
    QVERIFY(stats.newtonIterations >= 2);
    QCOMPARE(allocated, 0L);
}

void TestAccurateSolver::cancellationKeepsTheLastState() {
    const HexGrid grid = boxGrid(4, 2, 2, 0.05);
    AccurateSettings s = settingsFor(1e4, 0.45);
    s.fixedNodes = nodesAt(grid, 0, 0.0);
    s.gravityEnabled = true;
    AccurateModel model(grid, s);
    std::atomic<bool> cancel{true};
    SolveControl control;
    control.cancel = &cancel;
    AccurateSolveStats stats = model.solve({}, control);
    QVERIFY(stats.cancelled && !stats.converged);
    QVERIFY(model.positions() == model.restPositions());
    // Cancelled from the progress callback after the first iteration.
    cancel = false;
    std::vector<double> residuals;
    control.progress = [&](const SolveProgress& p) {
        residuals.push_back(p.relativeResidual);
        cancel = p.iteration >= 1;
    };
    stats = model.solve({}, control);
    QVERIFY(stats.cancelled);
    QCOMPARE(stats.newtonIterations, 1);
    QCOMPARE(int(residuals.size()), 2);
    // The iteration is undone: the state kept is the start, and so is the residual.
    QCOMPARE(stats.relativeResidual, residuals.front());
    QVERIFY(model.positions() == model.restPositions());
    // Not cancelled, it converges.
    control = {};
    QVERIFY(model.solve({}, control).converged);
}

void TestAccurateSolver::invalidParametersAreNamed() {
    const HexGrid grid = boxGrid(2, 2, 2, 0.05);
    const auto build = [&](const std::function<void(AccurateSettings&)>& change) {
        AccurateSettings s;
        change(s);
        AccurateModel model(grid, s);
    };
    expectInvalid([&] { build([](AccurateSettings& s) { s.material.youngsModulus = 0.0; }); }, "youngs_modulus");
    expectInvalid([&] { build([](AccurateSettings& s) { s.material.poissonRatio = 0.5; }); }, "poisson_ratio");
    expectInvalid([&] { build([](AccurateSettings& s) { s.material.density = -1.0; }); }, "density");
    expectInvalid([&] { build([](AccurateSettings& s) { s.newtonTolerance = 0.0; }); }, "newton_tolerance");
    expectInvalid([&] { build([](AccurateSettings& s) { s.newtonTolerance = 0.2; }); }, "newton_tolerance");
    expectInvalid([&] { build([](AccurateSettings& s) { s.newtonMaxIterations = 0; }); }, "newton_max_iterations");
    expectInvalid([&] { build([](AccurateSettings& s) { s.tandemStiffness = 0.5; }); }, "tandem_stiffness");
    expectInvalid([&] { build([](AccurateSettings& s) { s.threads = -1; }); }, "threads");
    expectInvalid([&] { build([](AccurateSettings& s) { s.fixedNodes = {27}; }); }, "fixed_nodes");
    expectInvalid([&] { build([](AccurateSettings& s) { s.fixedDofs = {-1}; }); }, "fixed_dofs");
    expectInvalid([&] { build([](AccurateSettings& s) { s.youngsModuli = {1e4}; }); }, "youngs_moduli");
    expectInvalid([&] { build([](AccurateSettings& s) { s.youngsModuli.assign(8, -1.0); }); }, "youngs_modulus");
    AccurateModel model(grid, AccurateSettings{}, embedPoints(grid.nodes, grid));
    expectInvalid([&] { model.solve({{27}, {Eigen::Vector3d::Zero()}}); }, "tandem_targets");
    expectInvalid([&] { model.solve({{0, 1}, {Eigen::Vector3d::Zero()}}); }, "tandem_targets");
    const Eigen::Vector3d p = grid.nodes[2];
    expectInvalid([&] { model.solve({{2, 5, 2}, {p, p, p}}); }, "tandem_targets"); // twice
    QVERIFY(model.solve({{2, 5}, {p, grid.nodes[5]}}).converged); // the check left no marks
    expectInvalid([&] { model.setExternalForces(Eigen::VectorXd::Zero(3)); }, "external_forces");
    AccurateSettings a, b;
    QVERIFY(a == b);
    b.volumeIntegration = VolumeIntegration::Full;
    QVERIFY(!(a == b));
}

// Element matrices B^T B + I (symmetric positive definite) in a hex pattern
// with fixed DOFs: CG on one such matrix, preconditioned by the factor of
// another, reaches the direct solution; the upper-triangle product is A x.
void TestAccurateSolver::preconditionedCgSolvesWithAnOldFactor() {
    const HexGrid grid = boxGrid(3, 3, 2, 0.1);
    std::vector<char> fixed(std::size_t(3 * grid.nodeCount()), 0);
    for (int n : nodesAt(grid, 2, 0.0))
        fixed[std::size_t(3 * n)] = fixed[std::size_t(3 * n + 1)] = fixed[std::size_t(3 * n + 2)] = 1;
    HexSparsity sparsity(grid.elements, grid.nodeCount(), fixed);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    const auto fill = [&](double spread) {
        sparsity.setZero();
        for (int e = 0; e < int(grid.elements.size()); ++e) {
            const Eigen::Matrix<double, 24, 24> B =
                Eigen::Matrix<double, 24, 24>::NullaryExpr([&] { return spread * uniform(rng); });
            sparsity.addElement(e, B.transpose() * B + HexStiffness::Identity());
        }
        sparsity.setFixedDiagonal();
    };
    fill(1.0);
    CholeskyFactor factor(sparsity.matrix());
    QVERIFY(factor.factorize(sparsity.matrix()));
    fill(1.2); // another matrix of the pattern
    const Eigen::Index n = sparsity.matrix().rows();
    Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(n, [&] { return uniform(rng); });
    Eigen::VectorXd x(n), y(n);
    symmetricProduct(sparsity.matrix(), b, y);
    const Eigen::VectorXd full = sparsity.matrix().selfadjointView<Eigen::Upper>() * b;
    QVERIFY((y - full).norm() <= 1e-13 * full.norm());
    PreconditionedCg cg;
    cg.resize(n);
    const CgResult result = cg.solve(sparsity.matrix(), factor, b, x, 1e-12, 200);
    QVERIFY(result.converged && !result.negativeCurvature);
    QVERIFY(result.iterations > 1);
    Eigen::VectorXd direct(n);
    QVERIFY(factor.factorize(sparsity.matrix()));
    factor.solve(b, direct);
    QVERIFY((x - direct).norm() <= 1e-9 * direct.norm());
}

// A warm frame reuses the last frame's factor (CG only) and ends where a
// fresh model, factorising, ends from the same state.
void TestAccurateSolver::warmFramesReuseTheFactor() {
    const HexGrid grid = boxGrid(5, 5, 3, 0.05);
    AccurateSettings s = settingsFor(1e4, 0.45);
    s.fixedNodes = nodesAt(grid, 2, 0.0);
    s.newtonTolerance = 1e-8; // the penalty's round-off is near 1e-10
    TandemTargets targets;
    for (int n : nodesAt(grid, 2, 0.15))
        if ((grid.nodes[std::size_t(n)].head<2>() - Eigen::Vector2d(0.125, 0.125)).norm() < 0.06) {
            targets.vertices.push_back(n);
            targets.positions.push_back(grid.nodes[std::size_t(n)] - Eigen::Vector3d(0, 0, 0.005));
        }
    AccurateModel warm(grid, s, embedPoints(grid.nodes, grid));
    QVERIFY(warm.solve(targets).converged);
    const Eigen::VectorXd first = warm.positions();
    for (Eigen::Vector3d& p : targets.positions)
        p.z() -= 0.005;
    const AccurateSolveStats stats = warm.solve(targets);
    QVERIFY(stats.converged);
    QCOMPARE(stats.factorizations, 0);
    QVERIFY(stats.cgIterations > 0);
    AccurateModel fresh(grid, s, embedPoints(grid.nodes, grid));
    fresh.setPositions(first);
    const AccurateSolveStats freshStats = fresh.solve(targets);
    QVERIFY(freshStats.converged && freshStats.factorizations > 0);
    const double difference = (warm.positions() - fresh.positions()).cwiseAbs().maxCoeff();
    qInfo("%d CG iterations; %.1e cells from the fresh model's", stats.cgIterations,
          difference / grid.cellSize);
    QVERIFY(difference < 1e-6 * grid.cellSize);
}

// A contact set that grows every frame: the old factor with an exact local
// correction around the vertices that joined (LocalCorrection.h) preconditions
// CG, no new factor, and each frame's answer is that of a model factorising
// afresh from the same start.
void TestAccurateSolver::changedContactIsCorrectedLocally() {
    const HexGrid grid = boxGrid(20, 20, 4, 0.05);
    AccurateSettings s = settingsFor(1e4, 0.45);
    s.fixedNodes = nodesAt(grid, 2, 0.0);
    s.newtonTolerance = 1e-8;
    const Embedding skin = embedPoints(grid.nodes, grid);
    AccurateModel warm(grid, s, skin);
    const double top = 0.2, half = 0.5;
    std::size_t lastContact = 0;
    for (int f = 0; f < 3; ++f) { // a fourth frame's region passes the 25% share: a new factor
        TandemTargets targets;
        const double radius = 0.15 + 0.05 * f, depth = 0.01 * (f + 1);
        for (int n : nodesAt(grid, 2, top)) {
            const Eigen::Vector3d& p = grid.nodes[std::size_t(n)];
            const double r = (p.head<2>() - Eigen::Vector2d(half, half)).norm();
            if (r < radius) {
                targets.vertices.push_back(n);
                targets.positions.push_back(p - Eigen::Vector3d(0, 0, depth * (1 - r * r / (radius * radius))));
            }
        }
        QVERIFY(targets.vertices.size() > lastContact); // vertices join every frame
        lastContact = targets.vertices.size();
        AccurateModel fresh(grid, s, skin);
        fresh.setPositions(warm.positions());
        const AccurateSolveStats w = warm.solve(targets);
        const AccurateSolveStats r = fresh.solve(targets);
        const double difference = (warm.positions() - fresh.positions()).cwiseAbs().maxCoeff();
        qInfo("frame %d: %zu in contact; warm %d factorisations, %d CG iterations; fresh %d "
              "factorisations; difference %.1e cells",
              f, targets.vertices.size(), w.factorizations, w.cgIterations, r.factorizations,
              difference / grid.cellSize);
        QVERIFY(w.converged && r.converged);
        QVERIFY(r.factorizations > 0);
        if (f > 0) {
            QCOMPARE(w.factorizations, 0);
            QVERIFY(w.cgIterations > 0);
        }
        QVERIFY2(difference < 1e-7 * grid.cellSize, qPrintable(QString::number(difference)));
    }
}

void TestAccurateSolver::coldCompressionConvergesQuickly_data() {
    QTest::addColumn<double>("nu");
    QTest::newRow("nu 0.3") << 0.3;
    QTest::newRow("nu 0.45") << 0.45;
    QTest::newRow("nu 0.49") << 0.49;
}

// A cube compressed 10% between plates in one step from rest: the predictor
// moves the interior with the plates, and Newton on the exact Hessian reaches
// 1e-8 in a few iterations, without load halving or the projected Hessian
// (it needed 37, 26 of them projected, at nu 0.49 before).
void TestAccurateSolver::coldCompressionConvergesQuickly() {
    QFETCH(double, nu);
    const HexGrid grid = boxGrid(6, 6, 6, 1.0 / 6);
    AccurateSettings s = settingsFor(1e4, nu);
    s.newtonTolerance = 1e-8;
    const std::vector<int> top = nodesAt(grid, 2, 1.0);
    s.fixedNodes = nodesAt(grid, 2, 0.0);
    s.fixedNodes.insert(s.fixedNodes.end(), top.begin(), top.end());
    AccurateModel model(grid, s);
    Eigen::VectorXd x = model.restPositions();
    for (int node : top)
        x[3 * node + 2] -= 0.1;
    model.setPositions(x);
    const AccurateSolveStats stats = model.solve({});
    qInfo("nu %.2f: %d iterations, %d projected, %d factorisations, %d CG iterations", nu,
          stats.newtonIterations, stats.projectedIterations, stats.factorizations, stats.cgIterations);
    QVERIFY(stats.converged);
    QVERIFY(stats.relativeResidual <= 1e-8);
    QVERIFY(stats.newtonIterations <= 12);
    QCOMPARE(stats.projectedIterations, 0);
    QCOMPARE(stats.loadHalvings, 0);
    QCOMPARE(stats.invertedElements, 0);
}

QTEST_APPLESS_MAIN(TestAccurateSolver)
#include "tst_accuratesolver.moc"
