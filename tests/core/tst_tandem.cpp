// Tandem stepping: a sphere probe presses a ball held at its bottom; the
// coarse probe simulation drives the accurate model through the contact set.
// The accurate skin follows the coarse one where the tool touches, and
// differs elsewhere for a layered (stiff shell, soft core) accurate material.
#include "ShapeFixtures.h"
#include "mesh/Voxeliser.h"
#include "mesh/ShellLayers.h"
#include "sim/fem/Supports.h"
#include "train/TandemSimulation.h"

#include <QtTest>
#include <algorithm>

using namespace sf;

namespace {

struct Scene {
    IndexedMesh skin;
    HexGrid coarseGrid, accurateGrid;
    CoarseSettings coarse;
    AccurateSettings accurate;
    Trajectory press;
};

// A ball of radius 5 cm, coarse grid 6 cells across, accurate 12 nested in it
// (as the accurate stage builds it); both held by the bottom slab (one coarse
// cell); pressed 1 cm deep at the top by a 2 cm sphere.
Scene ballScene(bool layered, bool surfaceCells = true) {
    Scene s;
    s.skin = test::icosphere(3, 0.05);
    HexGridOptions options;
    options.cellsAlongLongestAxis = 6;
    options.keepSurfaceCells = surfaceCells;
    s.coarseGrid = buildHexGrid(s.skin, options).grid;
    s.accurateGrid = buildNestedHexGrid(s.skin, s.coarseGrid, 2, options).grid;
    s.coarse.fixedNodes = heldNodes(s.coarseGrid, {bottomSupport()}, s.coarseGrid, UpAxis::PlusZ);
    s.accurate.fixedNodes =
        heldNodes(s.accurateGrid, {bottomSupport()}, s.coarseGrid, UpAxis::PlusZ);
    s.accurate.material = s.coarse.material;
    if (layered)
        s.accurate.youngsModuli =
            layeredYoungsModuli(s.accurateGrid, s.accurate.material.youngsModulus,
                                s.accurateGrid.cellSize, 10.0); // one cell thick
    const auto top = std::max_element(s.skin.positions.begin(), s.skin.positions.end(),
                                      [](const auto& a, const auto& b) { return a.z() < b.z(); });
    PressMove move;
    move.surfacePoint = *top;
    move.inwardNormal = -Eigen::Vector3d::UnitZ();
    move.toolRadius = 0.02;
    move.depth = 0.01;
    move.framesIn = 8;
    move.framesHold = 2;
    move.framesOut = 1;
    s.press = pressTrajectory(move);
    return s;
}

} // namespace

class TestTandem : public QObject {
    Q_OBJECT

private slots:
    void accurateSkinFollowsTheContact();
    void cancelStopsTheRun();
    void restSkinsAgree();
    void gravityMustActOnBoth();
    void supportsMustHoldTheSameSkin();
    void sameGridAndLinearRegimeLeaveNoDetail();
};

namespace {

struct PressFigures {
    int contactFrames = 0;
    bool allConverged = true;
    double worstConstraint = 0.0; // cells
    double contactDetail = 0.0, freeDetail = 0.0, maxMove = 0.0; // m
    std::vector<std::vector<Eigen::Vector3d>> sa;                 // per contact frame
};

PressFigures runPress(const Scene& s) {
    TandemSimulation tandem(s.coarseGrid, s.coarse, s.accurateGrid, s.accurate, s.skin, 0.02);
    PressFigures p;
    tandem.run(s.press, [&](int, const TandemFrame& frame) {
        p.allConverged = p.allConverged && frame.accurate.converged &&
                         frame.detail.size() == s.skin.positions.size();
        if (frame.contactVertices.empty())
            return;
        ++p.contactFrames;
        p.sa.push_back(frame.sa);
        p.worstConstraint = std::max(p.worstConstraint, frame.accurate.maxConstraintErrorRelative);
        std::vector<char> inContact(frame.detail.size(), 0);
        for (int j : frame.contactVertices) {
            inContact[std::size_t(j)] = 1;
            p.contactDetail = std::max(p.contactDetail, frame.detail[std::size_t(j)].norm());
        }
        for (std::size_t j = 0; j < frame.detail.size(); ++j) {
            p.maxMove = std::max(p.maxMove, (frame.sc[j] - s.skin.positions[j]).norm());
            if (!inContact[j])
                p.freeDetail = std::max(p.freeDetail, frame.detail[j].norm());
        }
    });
    return p;
}

} // namespace

// The constraint holds to the penalty's ~1e-4 cells (kTandemStiffness), and
// away from the contact the accurate skin differs from the coarse one. That
// detail has two causes, both the method's to capture: the accurate model
// itself (finer, non-linear: a homogeneous ball shows it too) and the
// material; the stiff shell changes the accurate skin by a good part of it.
// An upper bound, from Hertz's solution: outside the contact a pressed
// surface deflects at most half the approach, and both skins are held
// together at the contact and at the supports, so away from the contact they
// differ by less than half of the largest motion (here 4-7% of it).
void TestTandem::accurateSkinFollowsTheContact() {
    const Scene layeredBall = ballScene(true);
    const PressFigures layered = runPress(layeredBall);
    const PressFigures homogeneous = runPress(ballScene(false));
    double shellEffect = 0.0;
    for (std::size_t f = 0; f < std::min(layered.sa.size(), homogeneous.sa.size()); ++f)
        for (std::size_t j = 0; j < layered.sa[f].size(); ++j)
            shellEffect = std::max(shellEffect, (layered.sa[f][j] - homogeneous.sa[f][j]).norm());
    for (const PressFigures& p : {layered, homogeneous})
        qInfo("%d contact frames: constraint error %.2e cells, detail %.2e m in contact, %.2e m "
              "elsewhere, coarse skin moved %.2e m",
              p.contactFrames, p.worstConstraint, p.contactDetail, p.freeDetail, p.maxMove);
    qInfo("layered against homogeneous accurate skin: up to %.2e m", shellEffect);
    for (const PressFigures& p : {layered, homogeneous}) {
        QVERIFY(p.allConverged);
        QVERIFY(p.contactFrames >= 4);
        QVERIFY(p.maxMove > 1e-3);
        QVERIFY2(p.worstConstraint < 1e-3, qPrintable(QString::number(p.worstConstraint)));
        QVERIFY(p.contactDetail < 1e-3 * layeredBall.accurateGrid.cellSize);
        QVERIFY(p.freeDetail > 0.02 * p.maxMove);
        QVERIFY2(p.freeDetail < 0.5 * p.maxMove, qPrintable(QString::number(p.freeDetail)));
    }
    QCOMPARE(layered.sa.size(), homogeneous.sa.size());
    QVERIFY2(shellEffect > 0.2 * layered.freeDetail, qPrintable(QString::number(shellEffect)));
}

void TestTandem::cancelStopsTheRun() {
    const Scene s = ballScene(false);
    TandemSimulation tandem(s.coarseGrid, s.coarse, s.accurateGrid, s.accurate, s.skin, 0.02);
    std::atomic<bool> cancel{false};
    SolveControl control;
    control.cancel = &cancel;
    int frames = 0;
    tandem.run(s.press, [&](int f, const TandemFrame&) { frames = f + 1; cancel = f >= 2; }, control);
    QCOMPARE(frames, 3);
}

// Without surface cells most skin vertices lie outside both grids, each
// attached to its nearest element: extrapolated, both embeddings give the skin
// itself at rest, so nothing of the set-up is stored as detail.
void TestTandem::restSkinsAgree() {
    const Scene s = ballScene(false, false);
    const TandemSimulation tandem(s.coarseGrid, s.coarse, s.accurateGrid, s.accurate, s.skin, 0.02);
    QVERIFY(embedPoints(s.skin.positions, s.coarseGrid).outsideCount > 100);
    std::vector<Eigen::Vector3d> sc, sa;
    tandem.coarse().skinPositions(sc);
    tandem.accurate().skinPositions(sa);
    const double diagonal = s.skin.bounds().diagonal();
    for (std::size_t j = 0; j < sc.size(); ++j) {
        QVERIFY((sc[j] - s.skin.positions[j]).norm() < 1e-12 * diagonal);
        QVERIFY((sa[j] - s.skin.positions[j]).norm() < 1e-12 * diagonal);
    }
}

void TestTandem::gravityMustActOnBoth() {
    Scene s = ballScene(false);
    s.coarse.gravityEnabled = true;
    QVERIFY_THROWS_EXCEPTION(InvalidParameter, TandemSimulation(s.coarseGrid, s.coarse,
                                                                s.accurateGrid, s.accurate, s.skin,
                                                                0.02));
    s.accurate.gravityEnabled = true;
    s.accurate.gravity = -s.coarse.gravity;
    QVERIFY_THROWS_EXCEPTION(InvalidParameter, TandemSimulation(s.coarseGrid, s.coarse,
                                                                s.accurateGrid, s.accurate, s.skin,
                                                                0.02));
    s.accurate.gravity = s.coarse.gravity;
    TandemSimulation both(s.coarseGrid, s.coarse, s.accurateGrid, s.accurate, s.skin, 0.02);
    // Both sag: the frame's accurate skin and coarse skin move down, away from rest.
    const TandemFrame& f = both.advance(ToolPose{Eigen::Vector3d(0, 0, 1.0)}); // tool far above
    double coarseSag = 0.0, accurateSag = 0.0;
    for (std::size_t j = 0; j < f.sc.size(); ++j) {
        coarseSag = std::min(coarseSag, f.sc[j].z() - s.skin.positions[j].z());
        accurateSag = std::min(accurateSag, f.sa[j].z() - s.skin.positions[j].z());
    }
    QVERIFY2(coarseSag < 0.0 && accurateSag < 0.0,
             qPrintable(QString("%1 %2").arg(coarseSag).arg(accurateSag)));
}

// The accurate model held by a slab half a coarse cell thinner than the coarse
// one: the skin vertices of the band between them are held by the coarse model
// only, and their whole coarse motion would be stored as detail.
void TestTandem::supportsMustHoldTheSameSkin() {
    Scene s = ballScene(false);
    double lowest = 1e9;
    for (const Eigen::Vector3d& n : s.coarseGrid.nodes)
        lowest = std::min(lowest, n.z());
    s.accurate.fixedNodes = fixedNodes(
        s.accurateGrid.nodes,
        {halfSpaceSupport({0, 0, lowest + 0.5 * s.coarseGrid.cellSize}, {0, 0, 1})},
        1e-6 * s.accurateGrid.cellSize);
    try {
        TandemSimulation(s.coarseGrid, s.coarse, s.accurateGrid, s.accurate, s.skin, 0.02);
        QFAIL("supports holding different parts of the skin were accepted");
    } catch (const InvalidParameter& e) {
        QVERIFY2(QByteArray(e.what()).contains("different parts of the skin"), e.what());
    }
}

// Both models on one grid, of one material, in the linear regime (the tool
// 2e-5 m into a 5 cm ball, held 3 s): the accurate element linearised is the
// coarse one (selective reduced, tst_neohookean), and the coarse model comes
// to rest in elastic equilibrium with forces at the contact vertices only
// (StepResponse), so the accurate model's constraint on those vertices gives
// back the coarse skin: detail below 1e-3 of the displacement (the models'
// difference is second order in the strain, 1e-4 here). With the contact's
// corrections on the nodes under the touched points alone (mass-weighted, as
// an explicit step would take them) it was 8.2e-2: the rest state then holds
// the stiffness forces of each step's motion into the tool as well.
void TestTandem::sameGridAndLinearRegimeLeaveNoDetail() {
    Scene s = ballScene(false);
    s.accurateGrid = buildNestedHexGrid(s.skin, s.coarseGrid, 1, HexGridOptions{}).grid;
    QCOMPARE(s.accurateGrid.nodes, s.coarseGrid.nodes);
    s.accurate.fixedNodes = s.coarse.fixedNodes;
    TandemSimulation tandem(s.coarseGrid, s.coarse, s.accurateGrid, s.accurate, s.skin, 0.02);
    const auto top = std::max_element(s.skin.positions.begin(), s.skin.positions.end(),
                                      [](const auto& a, const auto& b) { return a.z() < b.z(); });
    const double depth = 2e-5;
    const Eigen::Vector3d clear = *top + Eigen::Vector3d(0, 0, 0.02);
    const TandemFrame* frame = nullptr;
    const int in = 20, hold = int(3.0 / s.coarse.timeStep);
    for (int f = 1; f <= in + hold; ++f) {
        const double into = depth * std::min(1.0, double(f) / in);
        frame = &tandem.advance(ToolPose{clear - Eigen::Vector3d(0, 0, into)});
        QVERIFY(frame->accurate.converged);
    }
    QVERIFY(!frame->contactVertices.empty());
    double detail = 0.0, moved = 0.0;
    for (std::size_t j = 0; j < frame->sc.size(); ++j) {
        detail = std::max(detail, frame->detail[j].norm());
        moved = std::max(moved, (frame->sc[j] - s.skin.positions[j]).norm());
    }
    qInfo("%zu in contact: detail %.3e m, coarse skin moved %.3e m (ratio %.2e)",
          frame->contactVertices.size(), detail, moved, detail / moved);
    QVERIFY(moved > 0.5 * depth);
    QVERIFY2(detail < 1e-3 * moved, qPrintable(QString::number(detail / moved)));
}

QTEST_APPLESS_MAIN(TestTandem)
#include "tst_tandem.moc"
