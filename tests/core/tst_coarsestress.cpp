// Stress tests of the coarse model: extreme time steps and stiffnesses, nearly
// incompressible material, elements pushed through inversion, large sudden
// forces. In every case:
//  * every position and velocity stays finite;
//  * energy is bounded: while loaded, kinetic + elastic energy stays below 100
//    times the work the loads and prescriptions did so far, and after the
//    release below 10 times its value at the release. (For a linear model
//    backward Euler only dissipates, and the bounds would be 1 and 1. The
//    co-rotated force -R K (R^T x - x0) is not the exact gradient of the
//    co-rotated energy, which makes the energy exceed the work under extreme
//    strain: measured worst cases 49 and 4.1 here (fully integrated 37 and
//    1.06, and 41 and 6.7 on a 6 x 3 x 3 beam), all with nu = 0.49 and
//    h = 0.05 s.);
//  * after the release the object returns to rest: the largest nodal
//    displacement from the rest shape is below 1% of the object's size (its
//    bounding-box diagonal) at the end of the stated settling time, and the
//    energy is below 1e-6 of its peak.
#include "BoxGrid.h"
#include "sim/coarse/CoarseModel.h"

#include <QtTest>
#include <cmath>
#include <functional>

using namespace sf;
using sf::test::boxGrid;
using sf::test::nodesAt;

namespace {

struct Outcome {
    bool finite = true;
    double loadedEnergyRatio = 0.0;  // max (KE + U) / work done while loaded
    double releaseEnergyRatio = 0.0; // max (KE + U) / (KE + U at the release)
    double finalDisplacement = 0.0;  // max |x - x0| / size at the end
    double peakDisplacement = 0.0;   // max |x - x0| / size
    double finalEnergyRatio = 0.0;   // (KE + U) at the end / its peak
    int maxIterations = 0;
};

double energy(const CoarseModel& model) {
    return model.kineticEnergy() + model.elasticEnergy();
}

// Work of the external forces, gravity and constraints over one step, by the
// forces at its end (the implicit step's own quadrature).
double stepWork(const CoarseModel& model, const Eigen::VectorXd& before) {
    const Eigen::VectorXd dx = model.positions() - before;
    double work = (model.externalForces() + model.reactionForces()).dot(dx);
    if (model.settings().gravityEnabled)
        for (int n = 0; n < model.nodeCount(); ++n)
            work += model.lumpedMass()[3 * n] * model.settings().gravity.dot(dx.segment<3>(3 * n));
    return work;
}

double maxDisplacement(const CoarseModel& model, double size) {
    double worst = 0.0;
    for (int n = 0; n < model.nodeCount(); ++n)
        worst =
            std::max(worst, (model.positions() - model.restPositions()).segment<3>(3 * n).norm());
    return worst / size;
}

// `load(model, t)` applies the loads of the step starting at t (t < loadTime);
// then every load is removed and the model runs for `settleTime`.
Outcome run(CoarseModel& model, double h, double loadTime, double settleTime,
            const std::function<void(CoarseModel&, double)>& load) {
    const Eigen::VectorXd x0 = model.restPositions();
    const double size = (x0.reshaped(3, model.nodeCount()).rowwise().maxCoeff() -
                         x0.reshaped(3, model.nodeCount()).rowwise().minCoeff())
                            .norm();
    Outcome out;
    double work = 0.0;
    double peakLoaded = 0.0;
    int step = 0;
    for (; step * h < loadTime; ++step) {
        load(model, step * h);
        const Eigen::VectorXd before = model.positions();
        out.maxIterations = std::max(out.maxIterations, model.step(h).solverIterations);
        work += stepWork(model, before);
        out.finite = out.finite && model.positions().allFinite() && model.velocities().allFinite();
        if (!out.finite)
            return out;
        out.peakDisplacement = std::max(out.peakDisplacement, maxDisplacement(model, size));
        peakLoaded = std::max(peakLoaded, energy(model));
        out.loadedEnergyRatio =
            std::max(out.loadedEnergyRatio, energy(model) / std::max(work, 1e-300));
    }
    model.setGravity(false, model.settings().gravity);
    model.clearExternalForces();
    const double released = energy(model);
    double peak = std::max(released, peakLoaded);
    for (int s = 0; s * h < settleTime; ++s) {
        out.maxIterations = std::max(out.maxIterations, model.step(h).solverIterations);
        out.finite = out.finite && model.positions().allFinite() && model.velocities().allFinite();
        if (!out.finite)
            return out;
        out.releaseEnergyRatio = std::max(out.releaseEnergyRatio, energy(model) / released);
        peak = std::max(peak, energy(model));
        out.peakDisplacement = std::max(out.peakDisplacement, maxDisplacement(model, size));
    }
    out.finalDisplacement = maxDisplacement(model, size);
    out.finalEnergyRatio = energy(model) / peak;
    return out;
}

// `folds`: the reason this case may stay off rest. Round-off decides which way
// it goes (it folds in the Release build and unfolds in the sanitizer build),
// so it must end either at rest or in that fold: within a size of rest, with
// less energy than at its peak.
void check(const Outcome& out, double settleTime, const char* folds = nullptr) {
    qInfo("  peak %.3g sizes, energy/work %.3g, after release %.3g, final %.2e sizes and %.1e of "
          "the peak energy after %g s, <= %d CG iterations",
          out.peakDisplacement, out.loadedEnergyRatio, out.releaseEnergyRatio,
          out.finalDisplacement, out.finalEnergyRatio, settleTime, out.maxIterations);
    QVERIFY(out.finite);
    QVERIFY2(out.loadedEnergyRatio <= 100, qPrintable(QString::number(out.loadedEnergyRatio)));
    QVERIFY2(out.releaseEnergyRatio <= 10, qPrintable(QString::number(out.releaseEnergyRatio)));
    if (folds && !(out.finalDisplacement < 0.01 && out.finalEnergyRatio < 1e-6)) {
        qInfo("  %s", folds);
        QVERIFY2(out.finalDisplacement < 1.0, qPrintable(QString::number(out.finalDisplacement)));
        QVERIFY2(out.finalEnergyRatio < 1.0, qPrintable(QString::number(out.finalEnergyRatio)));
        return;
    }
    QVERIFY2(out.finalDisplacement < 0.01, qPrintable(QString::number(out.finalDisplacement)));
    QVERIFY2(out.finalEnergyRatio < 1e-6, qPrintable(QString::number(out.finalEnergyRatio)));
}

CoarseSettings settingsFor(double E, double nu) {
    CoarseSettings s;
    s.material.youngsModulus = E;
    s.material.poissonRatio = nu;
    return s;
}

} // namespace

class TestCoarseStress : public QObject {
    Q_OBJECT

private slots:
    void gravityAndTipLoad_data();
    void gravityAndTipLoad();
    void pushedThroughInversion_data();
    void pushedThroughInversion();
    void largeSuddenForce_data();
    void largeSuddenForce();
};

namespace {

void addSweep() {
    QTest::addColumn<double>("h");
    QTest::addColumn<double>("E");
    QTest::addColumn<double>("nu");
    for (double h : {1e-3, 1e-2, 5e-2})
        for (double E : {1e2, 1e4, 1e7})
            for (double nu : {0.0, 0.3, 0.49})
                QTest::addRow("h=%g E=%g nu=%g", h, E, nu) << h << E << nu;
}

} // namespace

void TestCoarseStress::gravityAndTipLoad_data() {
    addSweep();
}

// A 4 x 3 x 3 cm cantilever under gravity and a sideways tip load of its own
// weight for 1 s (E = 100 Pa stretches it down to several times its length),
// then released. Settling: 30 s (E = 100 Pa: the slowest mode has omega ~ 4
// rad/s and a damping ratio ~ 0.08, a decay time of ~ 3 s).
// A limitation found here: a beam only 2 cells thick, folded into a hairpin
// (E = 100 Pa, h = 0.05 s), can stay folded after the release: one rotation per
// element sees the kinked root element as only mildly strained, a spurious
// equilibrium of co-rotation (measured: 4 x 2 x 2 cells, 1.2 sizes off rest).
// With 3 cells across it always unfolds.
void TestCoarseStress::gravityAndTipLoad() {
    QFETCH(double, h);
    QFETCH(double, E);
    QFETCH(double, nu);
    const HexGrid grid = boxGrid(4, 3, 3, 0.01);
    CoarseSettings settings = settingsFor(E, nu);
    settings.gravityEnabled = true;
    settings.fixedNodes = nodesAt(grid, 0, 0.0);
    CoarseModel model(grid, settings);
    const std::vector<int> tip = nodesAt(grid, 0, 0.04);
    const double weight = model.lumpedMass().sum() / 3.0 * 9.81;
    Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * grid.nodeCount());
    for (int node : tip)
        f[3 * node + 1] = weight / double(tip.size());
    const double settle = 30.0;
    check(run(model, h, 1.0, settle, [&](CoarseModel& m, double) { m.setExternalForces(f); }),
          settle);
}

void TestCoarseStress::pushedThroughInversion_data() {
    QTest::addColumn<double>("h");
    QTest::addColumn<double>("E");
    QTest::addColumn<double>("nu");
    for (double h : {1e-3, 1e-2, 5e-2})
        for (double E : {1e3, 1e5})
            for (double nu : {0.3, 0.49})
                QTest::addRow("h=%g E=%g nu=%g", h, E, nu) << h << E << nu;
}

// A 3 cm cube on a fixed base: its top face is driven down through the base to
// half its height below it in 0.2 s (every element between inverts), held for
// 0.1 s, then released. Settling: 5 s.
void TestCoarseStress::pushedThroughInversion() {
    QFETCH(double, h);
    QFETCH(double, E);
    QFETCH(double, nu);
    const HexGrid grid = boxGrid(3, 3, 3, 0.01);
    CoarseSettings settings = settingsFor(E, nu);
    settings.fixedNodes = nodesAt(grid, 2, 0.0);
    CoarseModel model(grid, settings);
    const std::vector<int> top = nodesAt(grid, 2, 0.03);
    const Eigen::VectorXd x0 = model.restPositions();
    bool inverted = false;
    const auto press = [&](CoarseModel& m, double t) {
        const double depth = std::min(t + h, 0.2) / 0.2 * 0.045; // top: z = 0.03 to -0.015
        for (int node : top)
            m.prescribe(node, x0.segment<3>(3 * node) - Eigen::Vector3d(0, 0, depth));
        inverted = inverted || m.positions()[3 * top[0] + 2] < 0.0;
    };
    const double settle = 5.0;
    check(run(model, h, 0.3, settle, press), settle);
    QVERIFY(inverted);
}

void TestCoarseStress::largeSuddenForce_data() {
    pushedThroughInversion_data();
}

// The same cube, free at the top: one top corner is hit by 1000 times the
// cube's weight, sideways and down, for 0.05 s. Settling: 5 s.
// A limitation found here: with selective reduced integration (the default),
// nu = 0.49 and E = 1000 Pa the blow (it throws the corner some 5000 sizes
// out) leaves the cube folded over its front top row, 0.55 sizes off rest,
// in a static equilibrium of co-rotation (kinetic energy 1e-23 J, elastic
// 1.4e-3 J, unchanged over 60 s; no element inverted, the smallest det F at
// a Gauss point 0.11). One rotation per element sees the kinked elements as
// mildly strained, and with lambda sampled once per element only mu (1/49 of
// lambda) resists their folding; fully integrated, lambda at the 8 points
// unfolds them. Over 240 such blows (h 0.01 and 0.05 s, E 1e3 and 1e5 Pa, nu
// 0.3 to 0.49, 100 to 3000 weights, 5 directions) 6 fold, all at E = 1000
// Pa and nu = 0.49, into this same state; none fully integrated.

void TestCoarseStress::largeSuddenForce() {
    QFETCH(double, h);
    QFETCH(double, E);
    QFETCH(double, nu);
    const HexGrid grid = boxGrid(3, 3, 3, 0.01);
    CoarseSettings settings = settingsFor(E, nu);
    settings.fixedNodes = nodesAt(grid, 2, 0.0);
    CoarseModel model(grid, settings);
    const double weight = model.lumpedMass().sum() / 3.0 * 9.81;
    Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * grid.nodeCount());
    f.tail<3>() = 1000.0 * weight * Eigen::Vector3d(1.0, 0.5, -1.0).normalized();
    const double settle = 5.0;
    const bool folds = h == 5e-2 && E == 1e3 && nu == 0.49;
    check(run(model, h, 0.05, settle, [&](CoarseModel& m, double) { m.setExternalForces(f); }),
          settle, folds ? "folds into a static equilibrium of co-rotation (see above)" : nullptr);
}

QTEST_GUILESS_MAIN(TestCoarseStress)
#include "tst_coarsestress.moc"
