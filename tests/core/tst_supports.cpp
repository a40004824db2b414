// Support regions select the fixed nodes; a support that holds nothing, or one
// that holds everything, is refused with a message that says so. The bottom
// slab is whole coarse cells, the same on a nested grid, and the held skin of
// two models is compared vertex by vertex.
#include "BoxGrid.h"

#include "common/Error.h"
#include "mesh/Embedding.h"
#include "sim/fem/SupportAgreement.h"
#include "sim/fem/Supports.h"

#include <QtTest>
#include <algorithm>
#include <numeric>

using namespace sf;

class TestSupports : public QObject {
    Q_OBJECT

private:
    // A 3x3x3 lattice of nodes with spacing 1.
    static std::vector<Eigen::Vector3d> lattice() {
        std::vector<Eigen::Vector3d> nodes;
        for (int z = 0; z < 3; ++z)
            for (int y = 0; y < 3; ++y)
                for (int x = 0; x < 3; ++x)
                    nodes.emplace_back(x, y, z);
        return nodes;
    }

private slots:
    void boxSelectsItsNodes();
    void halfSpaceSelectsOneSide();
    void boundaryNodesNeedTheTolerance();
    void regionsUnite();
    void emptyRegionIsRefused();
    void everythingFixedIsRefused();
    void badRegionsAreRefused();
    void boxAroundHoldsItsPoints();
    void bottomSlabIsWholeCoarseCells_data();
    void bottomSlabIsWholeCoarseCells();
    void bottomSlabOfAThinBodyIsRefused();
    void heldPointsByHand();
};

void TestSupports::boxSelectsItsNodes() {
    const auto fixed = fixedNodes(lattice(), {boxSupport({-0.5, -0.5, -0.5}, {0.5, 2.5, 2.5})}, 0);
    QCOMPARE(fixed.size(), std::size_t(9)); // the x = 0 face
    for (int i : fixed)
        QCOMPARE(lattice()[i].x(), 0.0);
}

void TestSupports::halfSpaceSelectsOneSide() {
    const auto fixed = fixedNodes(lattice(), {halfSpaceSupport({0, 0, 0.5}, {0, 0, 1})}, 0);
    QCOMPARE(fixed.size(), std::size_t(9)); // z = 0
    for (int i : fixed)
        QCOMPARE(lattice()[i].z(), 0.0);
}

void TestSupports::boundaryNodesNeedTheTolerance() {
    const SupportRegion plane = halfSpaceSupport({0, 0, 0}, {0, 0, 1});
    QCOMPARE(fixedNodes(lattice(), {plane}, 1e-9).size(), std::size_t(9));
    QVERIFY_THROWS_EXCEPTION(
        InvalidParameter, fixedNodes(lattice(), {halfSpaceSupport({0, 0, -1e-6}, {0, 0, 1})}, 0));
}

void TestSupports::regionsUnite() {
    const auto fixed = fixedNodes(
        lattice(), {boxSupport({0, 0, 0}, {0, 2, 2}), boxSupport({0, 0, 0}, {2, 0, 2})}, 1e-9);
    QCOMPARE(fixed.size(), std::size_t(9 + 9 - 3));
    QVERIFY(std::is_sorted(fixed.begin(), fixed.end()));
}

void TestSupports::emptyRegionIsRefused() {
    try {
        fixedNodes(lattice(), {boxSupport({5, 5, 5}, {6, 6, 6})}, 1e-9);
        QFAIL("no error");
    } catch (const InvalidParameter& e) {
        QVERIFY2(QByteArray(e.what()).startsWith("supports: the box"), e.what());
        QVERIFY(QByteArray(e.what()).contains("holds no grid node"));
    }
}

void TestSupports::everythingFixedIsRefused() {
    try {
        fixedNodes(lattice(), {boxSupport({-1, -1, -1}, {3, 3, 3})}, 1e-9);
        QFAIL("no error");
    } catch (const InvalidParameter& e) {
        QVERIFY2(QByteArray(e.what()).contains("nothing is left to move"), e.what());
    }
    QVERIFY(fixedNodes(lattice(), {}, 1e-9).empty()); // no support asked for: a free object
}

void TestSupports::badRegionsAreRefused() {
    QVERIFY_THROWS_EXCEPTION(InvalidParameter, boxSupport({1, 0, 0}, {0, 1, 1}));
    QVERIFY_THROWS_EXCEPTION(InvalidParameter, halfSpaceSupport({0, 0, 0}, {0, 0, 0}));
    QVERIFY_THROWS_EXCEPTION(
        InvalidParameter, boxSupport({0, 0, 0}, {std::numeric_limits<double>::infinity(), 1, 1}));
}

void TestSupports::boxAroundHoldsItsPoints() {
    const std::vector<Eigen::Vector3d> picked = {{0, 1, 2}, {1, 1, 2}, {0, 2, 2}};
    const SupportRegion box = boxAround(picked, 0.1);
    QCOMPARE(box.kind, SupportRegion::Kind::Box);
    QCOMPARE(box.a, Eigen::Vector3d(-0.1, 0.9, 1.9));
    QCOMPARE(box.b, Eigen::Vector3d(1.1, 2.1, 2.1));
    const auto fixed = fixedNodes(lattice(), {box}, 0);
    QCOMPARE(fixed.size(), std::size_t(4)); // the 2x2 square the points span at z = 2
    QVERIFY_THROWS_EXCEPTION(InvalidParameter, boxAround({}, 0.1));
}

void TestSupports::bottomSlabIsWholeCoarseCells_data() {
    QTest::addColumn<double>("height");
    QTest::addColumn<int>("up");
    QTest::addColumn<double>("top"); // the expected slab top, from the lattice by hand
    // The coarse grid: 3 x 4 x 5 cells of 0.5 m from (-1, -2, -3).
    QTest::newRow("default, +z") << 0.0 << int(UpAxis::PlusZ) << -2.5;
    QTest::newRow("0.2 m: at least one cell") << 0.2 << int(UpAxis::PlusZ) << -2.5;
    QTest::newRow("1.1 m: two cells") << 1.1 << int(UpAxis::PlusZ) << -2.0;
    QTest::newRow("default, +y") << 0.0 << int(UpAxis::PlusY) << -1.5;
    QTest::newRow("1.3 m, +y: three cells") << 1.3 << int(UpAxis::PlusY) << -0.5;
}

void TestSupports::bottomSlabIsWholeCoarseCells() {
    QFETCH(double, height);
    QFETCH(int, up);
    QFETCH(double, top);
    const UpAxis axis = UpAxis(up);
    const int component = axis == UpAxis::PlusZ ? 2 : 1;
    const HexGrid coarse = test::boxGrid(3, 4, 5, 0.5, {-1, -2, -3});
    const HexGrid fine = test::boxGrid(9, 12, 15, 0.5 / 3, {-1, -2, -3}); // nested, 3 per cell
    const std::vector<SupportRegion> supports = {bottomSupport(height)};
    for (const HexGrid* grid : {&coarse, &fine}) {
        std::vector<int> expected;
        for (std::size_t i = 0; i < grid->nodes.size(); ++i)
            if (grid->nodes[i][component] <= top + 1e-9)
                expected.push_back(int(i));
        QCOMPARE(heldNodes(*grid, supports, coarse, axis), expected);
    }
    QVERIFY(QString::fromStdString(supports[0].describe()).contains("bottom slab"));
}

void TestSupports::bottomSlabOfAThinBodyIsRefused() {
    const HexGrid plate = test::boxGrid(6, 6, 1, 0.5);
    try {
        heldNodes(plate, {bottomSupport()}, plate, UpAxis::PlusZ);
        QFAIL("a slab holding the whole body was accepted");
    } catch (const InvalidParameter& e) {
        QVERIFY2(QByteArray(e.what()).contains("whole body"), e.what());
    }
    // Along +y the plate is six cells high: one is held (two node rows).
    QCOMPARE(heldNodes(plate, {bottomSupport()}, plate, UpAxis::PlusY).size(),
             std::size_t(7 * 2 * 2));
    QVERIFY_THROWS_EXCEPTION(InvalidParameter, bottomSupport(-0.1));
    // A height beyond any grid (a file's 1e300, say) holds the whole body: refused.
    QVERIFY_THROWS_EXCEPTION(InvalidParameter,
                             heldNodes(plate, {bottomSupport(1e300)}, plate, UpAxis::PlusY));
}

void TestSupports::heldPointsByHand() {
    // One coarse cell [0,1]^3 and the same cube in 2 x 2 x 2 cells; both hold
    // their z = 0 nodes. A point on the bottom face rests on them only; one a
    // quarter up does not, in either; one outside, below the face, is carried by
    // extrapolation with weights on the top nodes too.
    const HexGrid coarse = test::boxGrid(1, 1, 1, 1.0);
    const HexGrid fine = test::boxGrid(2, 2, 2, 0.5);
    const std::vector<Eigen::Vector3d> points = {{0.3, 0.6, 0.0}, {0.3, 0.6, 0.25}, {0.5, 0.5, -0.1}};
    const Embedding c = embedPoints(points, coarse), f = embedPoints(points, fine);
    const std::vector<int> coarseBottom = test::nodesAt(coarse, 2, 0.0);
    const std::vector<int> fineBottom = test::nodesAt(fine, 2, 0.0);
    QCOMPARE(heldPoints(c, coarseBottom), (std::vector<char>{1, 0, 0}));
    QCOMPARE(heldPoints(f, fineBottom), (std::vector<char>{1, 0, 0}));
    QCOMPARE(supportMismatch(c, coarseBottom, f, fineBottom), 0.0);
    // The fine grid also holds its z = 0.5 layer: its bottom cells are held
    // whole, and so are the quarter-up point and the one below them, there only.
    std::vector<int> fineLower = fineBottom;
    for (int n : test::nodesAt(fine, 2, 0.5))
        fineLower.push_back(n);
    std::sort(fineLower.begin(), fineLower.end());
    QCOMPARE(heldPoints(f, fineLower), (std::vector<char>{1, 1, 1}));
    QCOMPARE(supportMismatch(c, coarseBottom, f, fineLower), 2.0 / 3.0);
    // Every node held: every point, the outside one too.
    std::vector<int> all(std::size_t(coarse.nodeCount()));
    std::iota(all.begin(), all.end(), 0);
    QCOMPARE(heldPoints(c, all), (std::vector<char>{1, 1, 1}));
    QVERIFY_THROWS_EXCEPTION(Error, supportMismatch(c, all, embedPoints({{0, 0, 0}}, fine), {}));
}

QTEST_GUILESS_MAIN(TestSupports)
#include "tst_supports.moc"
