// Support regions select the fixed nodes; a support that holds nothing, or one
// that holds everything, is refused with a message that says so.
#include "common/Error.h"
#include "sim/fem/Supports.h"

#include <QtTest>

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

QTEST_GUILESS_MAIN(TestSupports)
#include "tst_supports.moc"
