// Stress cases of the probe against the coarse model (the list): a fast
// probe (10 m/s), a probe that teleports into the object, a press to 90% of the
// thickness. In each: positions stay finite, the energy stays bounded, and the
// object returns to rest after the tool has left.
#include "ContactFixtures.h"
#include "mesh/Voxeliser.h"
#include "sim/contact/ProbeSimulation.h"
#include "sim/fem/Supports.h"
#include "train/Trajectory.h"

#include <QtTest>

using namespace sf;

namespace {

// A 0.2 x 0.1 x 0.1 m block (a hand-sized, soft object), its bottom fixed. The
// skin is finely tessellated (16 x 16 quads a face).
struct Block {
    IndexedMesh skin = test::boxSkin({0.2, 0.1, 0.1}, 16);
    HexGrid grid;
    CoarseSettings settings;
    Block() {
        HexGridOptions options;
        options.cellsAlongLongestAxis = 8;
        grid = buildHexGrid(skin, options).grid;
        settings.fixedNodes =
            fixedNodes(grid.nodes, {halfSpaceSupport({0, 0, 0.001}, {0, 0, 1})}, 1e-9);
        settings.timeStep = 0.005;
    }
};

struct Outcome {
    bool finite = true;
    double maxEnergy = 0.0;       // kinetic + elastic, J
    double restDisplacement = 0.0; // after settling, m
    double peakDisplacement = 0.0; // the case really loaded the object
    int contactFrames = 0;
};

// Runs `poses`, then `settleSeconds` with the tool parked far away.
Outcome run(const Block& block, const std::vector<ToolPose>& poses, double radius,
            double settleSeconds, double youngsModulus = 3e4) {
    CoarseSettings settings = block.settings;
    settings.material.youngsModulus = youngsModulus;
    ProbeSimulation sim(block.grid, settings, block.skin, radius);
    Outcome out;
    auto track = [&](const ProbeFrame& f) {
        out.finite = out.finite && f.finite;
        out.maxEnergy = std::max(out.maxEnergy, sim.model().kineticEnergy() + sim.model().elasticEnergy());
        out.restDisplacement = f.maxDisplacement;
        out.peakDisplacement = std::max(out.peakDisplacement, f.maxDisplacement);
        out.contactFrames += f.contactVertices > 0;
    };
    for (const ToolPose& p : poses)
        track(sim.advance(p));
    ToolPose away;
    away.position = {0.1, 0.05, 10.0};
    const int settle = static_cast<int>(settleSeconds / settings.timeStep);
    for (int i = 0; i < settle; ++i)
        track(sim.advance(away));
    return out;
}

// Energy bound: the work a tool could do pressing the whole block flat,
// E * volume, is far above anything a sane frame produces.
constexpr double kEnergyBound = 3e4 * 0.2 * 0.1 * 0.1;

} // namespace

class TestProbeStress : public QObject {
    Q_OBJECT

private slots:
    void fastProbe();
    void teleportIntoTheObject();
    void pressToNinetyPercent_data();
    void pressToNinetyPercent();
};

void TestProbeStress::fastProbe() {
    // 10 m/s across the top, 1 cm deep: 5 cm per 5 ms frame.
    const Block block;
    const Trajectory t = lineTrajectory({-0.1, 0.05, 0.1 + 0.02 - 0.01}, {0.3, 0.05, 0.11}, 9);
    const double speed = (t.poses[1].position - t.poses[0].position).norm() / 0.005;
    QVERIFY(speed >= 9.9);
    const Outcome o = run(block, t.poses, 0.02, 2.0);
    QVERIFY(o.contactFrames >= 3);
    QVERIFY(o.peakDisplacement > 2e-3);
    QVERIFY(o.finite);
    QVERIFY2(o.maxEnergy < kEnergyBound, qPrintable(QString::number(o.maxEnergy)));
    QVERIFY2(o.restDisplacement < 1e-3, qPrintable(QString::number(o.restDisplacement)));
}

void TestProbeStress::teleportIntoTheObject() {
    // The tool appears sunk 3 cm into the top (its centre inside the block),
    // stays 10 frames, then vanishes. The first frame's push sends the skin
    // off at the push's speed, so it may run ahead of the tool for a frame.
    const Block block;
    ToolPose inside;
    inside.position = {0.1, 0.05, 0.085};
    const Outcome o = run(block, std::vector<ToolPose>(10, inside), 0.03, 3.0);
    QVERIFY2(o.contactFrames >= 9, qPrintable(QString::number(o.contactFrames)));
    QVERIFY(o.peakDisplacement > 5e-3);
    QVERIFY(o.finite);
    QVERIFY2(o.maxEnergy < kEnergyBound, qPrintable(QString::number(o.maxEnergy)));
    QVERIFY2(o.restDisplacement < 1e-3, qPrintable(QString::number(o.restDisplacement)));
}

void TestProbeStress::pressToNinetyPercent_data() {
    QTest::addColumn<double>("youngsModulus");
    QTest::addColumn<double>("settleSeconds");
    // The soft block rings for seconds (its slowest mode, lightly damped):
    // 2.1e-3 m off rest 4 s after the tool left, 4.6e-4 m after 8 s.
    QTest::newRow("soft 1e2 Pa") << 1e2 << 8.0;
    QTest::newRow("tissue 3e4 Pa") << 3e4 << 4.0;
    QTest::newRow("stiff 1e7 Pa") << 1e7 << 4.0;
}

void TestProbeStress::pressToNinetyPercent() {
    QFETCH(double, youngsModulus);
    QFETCH(double, settleSeconds);
    const Block block;
    PressMove m;
    m.surfacePoint = {0.1, 0.05, 0.1};
    m.inwardNormal = {0, 0, -1};
    m.toolRadius = 0.02;
    m.depth = 0.09; // 90% of the 10 cm thickness
    m.framesIn = 60;
    m.framesHold = 20;
    m.framesOut = 60;
    const Outcome o = run(block, pressTrajectory(m).poses, m.toolRadius, settleSeconds, youngsModulus);
    QVERIFY2(o.peakDisplacement > 0.05, qPrintable(QString::number(o.peakDisplacement)));
    QVERIFY(o.finite);
    QVERIFY2(o.maxEnergy < kEnergyBound * youngsModulus / 3e4,
             qPrintable(QString::number(o.maxEnergy)));
    // Back within 1% of the block's size after the settling time.
    QVERIFY2(o.restDisplacement < 2e-3, qPrintable(QString::number(o.restDisplacement)));
}

QTEST_GUILESS_MAIN(TestProbeStress)
#include "tst_probestress.moc"
