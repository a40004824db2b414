// Setting up the accurate stage: surface depths and the layered material they
// give, a finer grid of the same skin, and the coarse supports carried over.
#include "BoxGrid.h"
#include "ShapeFixtures.h"

#include "common/Error.h"
#include "mesh/Embedding.h"
#include "mesh/ShellLayers.h"
#include "project/AccurateStage.h"

#include <QtTest>

#include <algorithm>
#include <random>
#include <set>

using namespace sf;

namespace {

int countOf(const std::vector<int>& v, int value) {
    return int(std::count(v.begin(), v.end(), value));
}

CoarseSetup coarseBall(const IndexedMesh& skin) {
    CoarseSetup c;
    c.gridOptions.cellsAlongLongestAxis = 5;
    c.grid = buildHexGrid(skin, c.gridOptions).grid;
    c.supports = {bottomSupport()};
    c.settings.fixedNodes = heldNodes(c.grid, c.supports, c.grid, UpAxis::PlusZ);
    return c;
}

} // namespace

class TestAccurateStage : public QObject {
    Q_OBJECT

private slots:
    void depthsOfABox();
    void depthsOfAnLShape();
    void shellOfGivenThickness();
    void homogeneousNeedsNoModuli();
    void finerGridWithTheCoarseSupports();
    void accurateGridNestsInTheCoarse_data();
    void accurateGridNestsInTheCoarse();
    void coarseMotionIsAnAccurateMotion();
    void boxSupportCarriesOver();
    void badSettingsAreRefused();
};

void TestAccurateStage::depthsOfABox() {
    const std::vector<int> depth = surfaceDepths(test::boxGrid(5, 5, 5, 0.1));
    QCOMPARE(countOf(depth, 0), 125 - 27);
    QCOMPARE(countOf(depth, 1), 27 - 1);
    QCOMPARE(countOf(depth, 2), 1);
    QCOMPARE(depth[std::size_t(2 + 5 * (2 + 5 * 2))], 2); // the centre
}

void TestAccurateStage::depthsOfAnLShape() {
    // A 6x6x6 block with a 3x3x6 quarter removed: the re-entrant corner is surface too.
    HexGrid full = test::boxGrid(6, 6, 6, 1.0);
    HexGrid l = full;
    l.cells.clear();
    l.elements.clear();
    for (std::size_t e = 0; e < full.cells.size(); ++e)
        if (!(full.cells[e].x() >= 3 && full.cells[e].y() >= 3)) {
            l.cells.push_back(full.cells[e]);
            l.elements.push_back(full.elements[e]);
        }
    const std::vector<int> depth = surfaceDepths(l);
    for (std::size_t e = 0; e < l.cells.size(); ++e) {
        const Eigen::Vector3i c = l.cells[e];
        const bool touchesCut = (c.x() == 2 && c.y() >= 3) || (c.y() == 2 && c.x() >= 3);
        if (touchesCut)
            QCOMPARE(depth[e], 0);
        QVERIFY(depth[e] >= 0);
        QVERIFY(depth[e] <= 2);
    }
}

void TestAccurateStage::shellOfGivenThickness() {
    const HexGrid grid = test::boxGrid(6, 6, 6, 0.1);
    // 0.15 m: the centres 0.05 and 0.15 m deep, two layers.
    const std::vector<double> moduli = layeredYoungsModuli(grid, 1e4, 0.15, 8.0);
    QCOMPARE(moduli.size(), grid.elements.size());
    QCOMPARE(int(std::count(moduli.begin(), moduli.end(), 8e4)), 216 - 8);
    QCOMPARE(int(std::count(moduli.begin(), moduli.end(), 1e4)), 8);
    // Thinner than a cell: still the outermost layer.
    const std::vector<double> thin = layeredYoungsModuli(grid, 1e4, 0.01, 8.0);
    QCOMPARE(int(std::count(thin.begin(), thin.end(), 8e4)), 216 - 64);
}

void TestAccurateStage::homogeneousNeedsNoModuli() {
    const HexGrid grid = test::boxGrid(3, 3, 3, 0.1);
    QVERIFY(layeredYoungsModuli(grid, 1e4, 0.0, 8.0).empty());
    QVERIFY(layeredYoungsModuli(grid, 1e4, 0.2, 1.0).empty());
}

void TestAccurateStage::finerGridWithTheCoarseSupports() {
    const IndexedMesh ball = test::icosphere(3);
    const CoarseSetup coarse = coarseBall(ball);
    AccurateRequest request;
    request.gridOptions.cellsAlongLongestAxis = 15;
    request.shellThickness = 0.2;
    request.shellStiffness = 5.0;
    const AccurateSetup a = buildAccurateSetup(ball, UpAxis::PlusZ, coarse, request);
    QVERIFY(a.grid.elementCount() > 8 * coarse.grid.elementCount());
    QCOMPARE(a.settings.youngsModuli.size(), a.grid.elements.size());
    QVERIFY(std::count(a.settings.youngsModuli.begin(), a.settings.youngsModuli.end(),
                       5.0 * a.settings.material.youngsModulus) > 0);
    QVERIFY(std::count(a.settings.youngsModuli.begin(), a.settings.youngsModuli.end(),
                       a.settings.material.youngsModulus) > 0);
    // The bottom slab, one coarse cell high from the coarse grid's lowest nodes:
    // in both grids every node up to that height is held, and nothing above it.
    double lowest = 1e9;
    for (const Eigen::Vector3d& n : coarse.grid.nodes)
        lowest = std::min(lowest, n.z());
    const double top = lowest + coarse.grid.cellSize;
    for (const auto& [grid, fixed] : {std::pair{&coarse.grid, &coarse.settings.fixedNodes},
                                      std::pair{&a.grid, &a.settings.fixedNodes}}) {
        std::vector<int> below;
        for (std::size_t i = 0; i < grid->nodes.size(); ++i)
            if (grid->nodes[i].z() <= top + 1e-9)
                below.push_back(int(i));
        QVERIFY(below.size() > 4);
        QCOMPARE(*fixed, below);
    }
    // Held alike: the skin vertices resting on fixed nodes only are the same ones.
    QCOMPARE(supportMismatchOf(ball, coarse, a), 0.0);
}

void TestAccurateStage::accurateGridNestsInTheCoarse_data() {
    QTest::addColumn<int>("requested");
    QTest::addColumn<int>("subdivisions"); // of the 5 coarse cells along the longest axis
    QTest::newRow("a multiple") << 15 << 3;
    QTest::newRow("rounded down") << 12 << 2;
    QTest::newRow("rounded up") << 13 << 3;
    QTest::newRow("coarser than the coarse grid") << 2 << 1;
}

void TestAccurateStage::accurateGridNestsInTheCoarse() {
    QFETCH(int, requested);
    QFETCH(int, subdivisions);
    // A stretched ball: its short axes do not fit a whole number of cells, so a
    // lattice fitted to the skin on its own would not line up with the coarse one.
    IndexedMesh skin = test::icosphere(3);
    for (Eigen::Vector3d& p : skin.positions)
        p = p.cwiseProduct(Eigen::Vector3d(1.0, 0.52, 0.31));
    const CoarseSetup coarse = coarseBall(skin);
    AccurateRequest request;
    request.gridOptions.cellsAlongLongestAxis = requested;
    const AccurateSetup a = buildAccurateSetup(skin, UpAxis::PlusZ, coarse, request);
    QCOMPARE(accurateSubdivisions(coarse.grid, request.gridOptions), subdivisions);
    QCOMPARE(a.gridOptions.cellsAlongLongestAxis, 5 * subdivisions); // what was used
    QCOMPARE(a.grid.origin, coarse.grid.origin);
    QCOMPARE(a.grid.cellCounts, (subdivisions * coarse.grid.cellCounts).eval());
    QVERIFY(std::abs(a.grid.cellSize * subdivisions - coarse.grid.cellSize) <=
            1e-14 * coarse.grid.cellSize);
    std::set<std::array<int, 3>> parents;
    for (const Eigen::Vector3i& c : coarse.grid.cells)
        parents.insert({c.x(), c.y(), c.z()});
    for (const Eigen::Vector3i& c : a.grid.cells) {
        const Eigen::Vector3i parent = c / subdivisions; // cells are non-negative
        QVERIFY(parents.count({parent.x(), parent.y(), parent.z()}));
    }
    // Every skin vertex lies in a cell of both grids.
    QCOMPARE(embedPoints(skin.positions, a.grid).outsideCount, 0);
}

// Nested grids let the accurate skin follow the coarse one exactly: put every
// accurate node where the coarse grid's motion carries it, and the two skins
// coincide (the tandem constraint, (Aa xa)_j = (Ac xc)_j, can be met at every
// vertex at once). A grid fitted to the skin on its own cannot.
void TestAccurateStage::coarseMotionIsAnAccurateMotion() {
    IndexedMesh skin = test::icosphere(3);
    for (Eigen::Vector3d& p : skin.positions)
        p = p.cwiseProduct(Eigen::Vector3d(1.0, 0.52, 0.31));
    const CoarseSetup coarse = coarseBall(skin);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> move(-0.3, 0.3);
    Eigen::VectorXd xc(3 * coarse.grid.nodeCount());
    for (int n = 0; n < coarse.grid.nodeCount(); ++n)
        for (int a = 0; a < 3; ++a)
            xc[3 * n + a] = coarse.grid.nodes[std::size_t(n)][a] + move(rng) * coarse.grid.cellSize;
    std::vector<Eigen::Vector3d> coarseSkin;
    embeddedPoints(embedPoints(skin.positions, coarse.grid).weights, xc, coarseSkin);
    const double diagonal = skin.bounds().diagonal();

    const auto worstMismatch = [&](const HexGrid& fine) {
        std::vector<Eigen::Vector3d> carried;
        embeddedPoints(embedPoints(fine.nodes, coarse.grid).weights, xc, carried);
        Eigen::VectorXd xa(3 * fine.nodeCount());
        for (int n = 0; n < fine.nodeCount(); ++n)
            xa.segment<3>(3 * n) = carried[std::size_t(n)];
        std::vector<Eigen::Vector3d> fineSkin;
        embeddedPoints(embedPoints(skin.positions, fine).weights, xa, fineSkin);
        double worst = 0.0;
        for (std::size_t j = 0; j < fineSkin.size(); ++j)
            worst = std::max(worst, (fineSkin[j] - coarseSkin[j]).norm());
        return worst / diagonal;
    };
    AccurateRequest request;
    request.gridOptions.cellsAlongLongestAxis = 15;
    const double nested = worstMismatch(buildAccurateSetup(skin, UpAxis::PlusZ, coarse, request).grid);
    QVERIFY2(nested < 1e-13, qPrintable(QString::number(nested)));
    HexGridOptions own;
    own.cellsAlongLongestAxis = 15;
    const double fitted = worstMismatch(buildHexGrid(skin, own).grid);
    QVERIFY2(fitted > 1e-4, qPrintable(QString::number(fitted))); // the contrast is real
}

void TestAccurateStage::boxSupportCarriesOver() {
    const IndexedMesh ball = test::icosphere(3);
    CoarseSetup coarse = coarseBall(ball);
    coarse.supports = {boxSupport({-2, -2, -2}, {-0.5, 2, 2})};
    AccurateRequest request;
    request.gridOptions.cellsAlongLongestAxis = 10;
    const AccurateSetup a = buildAccurateSetup(ball, UpAxis::PlusZ, coarse, request);
    QVERIFY(!a.settings.fixedNodes.empty());
    for (int n : a.settings.fixedNodes)
        QVERIFY(a.grid.nodes[std::size_t(n)].x() <= -0.5 + 1e-9);
    QVERIFY(a.settings.youngsModuli.empty()); // homogeneous by default
    // A box whose face is halfway between two coarse node layers, on one of the
    // accurate grid's: the coarse model holds one cell layer of the skin, the
    // accurate one half a coarse cell more.
    double lowest = 1e9;
    for (const Eigen::Vector3d& n : coarse.grid.nodes)
        lowest = std::min(lowest, n.x());
    coarse.supports = {boxSupport({-2, -2, -2}, {lowest + 1.5 * coarse.grid.cellSize, 2, 2})};
    coarse.settings.fixedNodes = heldNodes(coarse.grid, coarse.supports, coarse.grid, UpAxis::PlusZ);
    const AccurateSetup offLayers = buildAccurateSetup(ball, UpAxis::PlusZ, coarse, request);
    const double mismatch = supportMismatchOf(ball, coarse, offLayers);
    QVERIFY2(mismatch > 0.0 && mismatch < 0.5, qPrintable(QString::number(mismatch)));
    QVERIFY(!supportMismatchWarning(mismatch).empty());
    QVERIFY(supportMismatchWarning(0.0).empty());
}

void TestAccurateStage::badSettingsAreRefused() {
    const IndexedMesh ball = test::icosphere(2);
    const CoarseSetup coarse = coarseBall(ball);
    AccurateRequest request;
    request.shellStiffness = 0.0;
    QVERIFY_THROWS_EXCEPTION(InvalidParameter,
                             buildAccurateSetup(ball, UpAxis::PlusZ, coarse, request));
    request = {};
    request.settings.material.poissonRatio = 0.5;
    QVERIFY_THROWS_EXCEPTION(InvalidParameter,
                             buildAccurateSetup(ball, UpAxis::PlusZ, coarse, request));
    request = {};
    request.gridOptions.cellsAlongLongestAxis = 0;
    QVERIFY_THROWS_EXCEPTION(InvalidParameter,
                             buildAccurateSetup(ball, UpAxis::PlusZ, coarse, request));
}

QTEST_APPLESS_MAIN(TestAccurateStage)
#include "tst_accuratestage.moc"
