// One up axis: read from the file at import (Collada's <up_axis>, FBX's
// metadata, glTF's +Y), carried out of the isolated importer, and followed by
// the bottom support, the generated press, gravity and a later change of axis.
#include "BoxGrid.h"
#include "MeshFixtures.h"
#include "ShapeFixtures.h"
#include "common/Error.h"
#include "mesh/IsolatedImport.h"
#include "mesh/MeshImport.h"
#include "project/AccurateStage.h"
#include "project/UpAxisChange.h"
#include "sim/fem/Gravity.h"
#include "sim/fem/Supports.h"
#include "train/PressPoint.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>

using namespace sf;

Q_DECLARE_METATYPE(sf::UpAxis)

namespace {

// The nodes lowest along `up` (within a millionth of a cell), sorted.
// The nodes of `grid` at most one cell of `coarse` above coarse's lowest node
// along up: the bottom slab, counted by hand.
std::vector<int> bottomSlabNodes(const HexGrid& grid, const HexGrid& coarse, UpAxis up) {
    double lowest = HUGE_VAL;
    for (const Eigen::Vector3d& n : coarse.nodes)
        lowest = std::min(lowest, heightOf(n, up));
    std::vector<int> out;
    for (std::size_t i = 0; i < grid.nodes.size(); ++i)
        if (heightOf(grid.nodes[i], up) <= lowest + coarse.cellSize * (1.0 + 1e-6))
            out.push_back(static_cast<int>(i));
    return out;
}

std::vector<int> unionOf(std::vector<int> a, const std::vector<int>& b) {
    a.insert(a.end(), b.begin(), b.end());
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    return a;
}

// The octahedron stretched so that every axis tells apart: its tips on the axes,
// each pointing straight out (its vertex normal is the axis).
IndexedMesh stretchedOctahedron() {
    IndexedMesh mesh = test::octahedron();
    for (Eigen::Vector3d& p : mesh.positions)
        p = p.cwiseProduct(Eigen::Vector3d(1.0, 1.5, 2.0));
    return mesh;
}

} // namespace

class TestUpAxis : public QObject {
    Q_OBJECT

private:
    QTemporaryDir dir_;
    std::string written(const QString& name, const QByteArray& data) {
        const QString path = dir_.filePath(name);
        if (!test::writeFile(path, data))
            qFatal("cannot write %s", qPrintable(path));
        return path.toStdString();
    }

private slots:
    void formatsAndParses_data();
    void formatsAndParses();
    void refusesBadText_data();
    void refusesBadText();
    void colladaKeepsItsCoordinatesAndUpAxis_data();
    void colladaKeepsItsCoordinatesAndUpAxis();
    void isolatedImportCarriesTheUpAxis();
    void formatsWithoutADeclaration_data();
    void formatsWithoutADeclaration();
    void realWorldFiles_data();
    void realWorldFiles();
    void bottomSupportIsLowestAlongUp_data();
    void bottomSupportIsLowestAlongUp();
    void generatedPressComesDownAlongUp_data();
    void generatedPressComesDownAlongUp();
    void slideStaysHorizontal();
    void gravityPointsDown();
    void changingTheAxisReResolvesTheStages();
    void changingTheAxisFailsWithoutChange();
};

void TestUpAxis::formatsAndParses_data() {
    QTest::addColumn<UpAxis>("up");
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("component");
    QTest::addColumn<double>("sign");
    QTest::newRow("+x") << UpAxis::PlusX << "+x" << 0 << 1.0;
    QTest::newRow("-x") << UpAxis::MinusX << "-x" << 0 << -1.0;
    QTest::newRow("+y") << UpAxis::PlusY << "+y" << 1 << 1.0;
    QTest::newRow("-y") << UpAxis::MinusY << "-y" << 1 << -1.0;
    QTest::newRow("+z") << UpAxis::PlusZ << "+z" << 2 << 1.0;
    QTest::newRow("-z") << UpAxis::MinusZ << "-z" << 2 << -1.0;
}

void TestUpAxis::formatsAndParses() {
    QFETCH(UpAxis, up);
    QFETCH(QString, text);
    QFETCH(int, component);
    QFETCH(double, sign);
    const Eigen::Vector3d vector = sign * Eigen::Vector3d::Unit(component);
    QCOMPARE(QString::fromStdString(formatUpAxis(up)), text);
    QCOMPARE(parseUpAxis(text.toStdString()), std::optional<UpAxis>(up));
    QCOMPARE(parseUpAxis(text.toUpper().toStdString()), std::optional<UpAxis>(up));
    QCOMPARE(upVector(up), vector);
    QCOMPARE(heightOf(Eigen::Vector3d(2, 3, 5), up), vector.dot(Eigen::Vector3d(2, 3, 5)));
}

void TestUpAxis::refusesBadText_data() {
    QTest::addColumn<QString>("text");
    for (const char* bad : {"", "y", "+", "+w", "++x", "+xy", "x+", " +y", "*z"})
        QTest::newRow(bad) << bad;
}

void TestUpAxis::refusesBadText() {
    QFETCH(QString, text);
    QVERIFY(!parseUpAxis(text.toStdString()));
}

void TestUpAxis::colladaKeepsItsCoordinatesAndUpAxis_data() {
    QTest::addColumn<QByteArray>("declared");
    QTest::addColumn<UpAxis>("up");
    QTest::newRow("Y_UP") << QByteArray("Y_UP") << UpAxis::PlusY;
    QTest::newRow("Z_UP") << QByteArray("Z_UP") << UpAxis::PlusZ;
    QTest::newRow("X_UP") << QByteArray("X_UP") << UpAxis::PlusX;
    QTest::newRow("none (Collada's default)") << QByteArray() << UpAxis::PlusY;
}

// The box from the origin to (1, 2, 3) comes out as written whatever the file
// declares (assimp would have turned Z_UP and X_UP to Y_UP), with that axis as up.
void TestUpAxis::colladaKeepsItsCoordinatesAndUpAxis() {
    QFETCH(QByteArray, declared);
    QFETCH(UpAxis, up);
    const std::string path =
        written("box_" + QString::fromLatin1(declared) + ".dae",
                test::colladaBox(1, 2, 3, declared));
    const ImportedMesh m = importMesh(path);
    QCOMPARE(m.up, up);
    const BoundingBox box = m.mesh.bounds();
    QVERIFY2((box.min - Eigen::Vector3d(0, 0, 0)).norm() < 1e-6, declared.constData());
    QVERIFY2((box.max - Eigen::Vector3d(1, 2, 3)).norm() < 1e-6, declared.constData());
}

void TestUpAxis::isolatedImportCarriesTheUpAxis() {
    for (const char* declared : {"Y_UP", "X_UP"}) {
        const std::string path = written(QString("iso_%1.dae").arg(declared),
                                         test::colladaBox(1, 2, 3, declared));
        QCOMPARE(importMeshIsolated(path).up, importMesh(path).up);
    }
    QCOMPARE(importMeshIsolated(written("iso.dae", test::colladaBox(1, 2, 3, "Y_UP"))).up,
             UpAxis::PlusY);
}

void TestUpAxis::formatsWithoutADeclaration_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QByteArray>("data");
    QTest::addColumn<UpAxis>("up");
    QTest::newRow("glTF (+Y by its specification)")
        << "cube.gltf" << test::cubeGltf() << UpAxis::PlusY;
    QTest::newRow("obj") << "cube.obj" << test::cubeObj() << UpAxis::PlusZ;
    QTest::newRow("stl") << "cube.stl" << test::cubeStlBinary() << UpAxis::PlusZ;
    QTest::newRow("ply") << "cube.ply" << test::cubePlyAscii() << UpAxis::PlusZ;
}

void TestUpAxis::formatsWithoutADeclaration() {
    QFETCH(QString, name);
    QFETCH(QByteArray, data);
    QFETCH(UpAxis, up);
    QCOMPARE(importMesh(written(name, data)).up, up);
}

void TestUpAxis::realWorldFiles_data() {
    QTest::addColumn<QString>("path");
    QTest::addColumn<UpAxis>("up");
    const QString models = "/usr/share/assimp/models/";
    QTest::newRow("Collada duck (Y_UP)") << models + "Collada/duck.dae" << UpAxis::PlusY;
    QTest::newRow("Collada regr01 (Z_UP)") << models + "Collada/regr01.dae" << UpAxis::PlusZ;
    QTest::newRow("FBX box (UpAxis 1)") << models + "FBX/box.fbx" << UpAxis::PlusY;
    QTest::newRow("OBJ box") << models + "OBJ/box.obj" << UpAxis::PlusZ;
}

void TestUpAxis::realWorldFiles() {
    QFETCH(QString, path);
    QFETCH(UpAxis, up);
    if (!QFile::exists(path))
        QSKIP(qPrintable(path + " is missing (Debian package assimp-testmodels)"));
    QCOMPARE(importMeshIsolated(path.toStdString()).up, up);
}

void TestUpAxis::bottomSupportIsLowestAlongUp_data() {
    QTest::addColumn<UpAxis>("up");
    for (int i = 0; i < 6; ++i)
        QTest::newRow(formatUpAxis(UpAxis(i)).c_str()) << UpAxis(i);
}

void TestUpAxis::bottomSupportIsLowestAlongUp() {
    QFETCH(UpAxis, up);
    const HexGrid grid = test::boxGrid(3, 4, 5, 0.1, Eigen::Vector3d(-0.2, 0.3, 1.0));
    const std::vector<int> fixed = heldNodes(grid, {bottomSupport()}, grid, up);
    QVERIFY(!fixed.empty());
    QCOMPARE(fixed, bottomSlabNodes(grid, grid, up));
}

void TestUpAxis::generatedPressComesDownAlongUp_data() {
    bottomSupportIsLowestAlongUp_data();
}

// The first pose is above the skin along up, and the press moves straight down.
void TestUpAxis::generatedPressComesDownAlongUp() {
    QFETCH(UpAxis, up);
    const IndexedMesh skin = stretchedOctahedron();
    const Eigen::Vector3d u = upVector(up);
    const PressPoint at = topPressPoint(skin, up);
    QCOMPARE(at.position, skin.positions[at.vertex]);
    QVERIFY((at.inwardNormal + u).norm() < 1e-9);
    const Trajectory t = generatedTrajectory(skin, up, GeneratedMove::Press, 0.2, 0.1, 40);
    double top = -HUGE_VAL;
    for (const Eigen::Vector3d& p : skin.positions)
        top = std::max(top, heightOf(p, up));
    const Eigen::Vector3d first = t.poses.front().position;
    QVERIFY2(heightOf(first, up) > top + 0.1, qPrintable(QString::number(heightOf(first, up))));
    const Eigen::Vector3d travel = t.poses[t.poses.size() / 3].position - first;
    QVERIFY(travel.norm() > 0.0);
    QVERIFY2(travel.normalized().dot(-u) > 1.0 - 1e-9, "the press does not move along -up");
}

void TestUpAxis::slideStaysHorizontal() {
    const IndexedMesh skin = stretchedOctahedron();
    const Trajectory t =
        generatedTrajectory(skin, UpAxis::PlusY, GeneratedMove::Slide, 0.2, 0.1, 100);
    // Frames 50..79 slide (in 40%, hold 10%, slide 30%); the longer horizontal
    // extent of the stretched octahedron is along z (4 against 2 along x).
    const Eigen::Vector3d slide = t.poses[79].position - t.poses[51].position;
    QVERIFY(slide.norm() > 0.0);
    QVERIFY2(std::abs(slide.normalized().z()) > 1.0 - 1e-9, "the slide is not along z");
}

void TestUpAxis::gravityPointsDown() {
    QCOMPARE(gravityFor(UpAxis::PlusY), Eigen::Vector3d(0, -kStandardGravity, 0));
    QCOMPARE(gravityFor(UpAxis::MinusX), Eigen::Vector3d(kStandardGravity, 0, 0));
    const IndexedMesh ball = test::icosphere(2, 0.5);
    CoarseSetup coarse;
    coarse.grid = buildHexGrid(ball, {}).grid;
    coarse.supports = {bottomSupport()};
    AccurateRequest request;
    request.gridOptions.cellsAlongLongestAxis = 6;
    const AccurateSetup a = buildAccurateSetup(ball, UpAxis::PlusY, coarse, request);
    QCOMPARE(a.settings.gravity, Eigen::Vector3d(0, -kStandardGravity, 0));
    QCOMPARE(a.settings.fixedNodes, bottomSlabNodes(a.grid, coarse.grid, UpAxis::PlusY));
}

// From +Z to +Y: the bottom moves to the lowest y, a box the user placed stays,
// gravity turns, and the accurate grid's fixed nodes follow.
void TestUpAxis::changingTheAxisReResolvesTheStages() {
    Project p;
    p.skin = test::icosphere(2, 0.5);
    CoarseSetup coarse;
    coarse.grid = buildHexGrid(p.skin, {}).grid;
    const SupportRegion box = boxSupport({-1, -1, -1}, {1, 1, -0.3});
    coarse.supports = {bottomSupport(), box};
    coarse.settings.fixedNodes = heldNodes(coarse.grid, coarse.supports, coarse.grid, UpAxis::PlusZ);
    p.coarse = coarse;
    AccurateRequest request;
    request.gridOptions.cellsAlongLongestAxis = 6;
    p.accurate = buildAccurateSetup(p.skin, UpAxis::PlusZ, coarse, request);

    changeUpAxis(p, UpAxis::PlusY);
    QCOMPARE(p.up, UpAxis::PlusY);
    QCOMPARE(p.coarse->supports.size(), std::size_t(2));
    QCOMPARE(p.coarse->supports[0], bottomSupport());
    QCOMPARE(p.coarse->supports[1], box);
    QCOMPARE(p.coarse->settings.fixedNodes,
             unionOf(bottomSlabNodes(coarse.grid, coarse.grid, UpAxis::PlusY),
                     fixedNodes(coarse.grid.nodes, {box}, 1e-9)));
    QCOMPARE(p.coarse->settings.gravity, Eigen::Vector3d(0, -kStandardGravity, 0));
    QCOMPARE(p.accurate->settings.gravity, Eigen::Vector3d(0, -kStandardGravity, 0));
    QCOMPARE(p.accurate->settings.fixedNodes,
             unionOf(bottomSlabNodes(p.accurate->grid, coarse.grid, UpAxis::PlusY),
                     fixedNodes(p.accurate->grid.nodes, {box}, 1e-9)));
}

void TestUpAxis::changingTheAxisFailsWithoutChange() {
    Project p;
    p.skin = test::icosphere(2, 0.5);
    CoarseSetup coarse;
    coarse.grid = test::boxGrid(2, 2, 2, 1.0);
    // A box holding all but the top layer: with the bottom along +Z that leaves the
    // top free, but along -Z the bottom is the top layer and nothing could move.
    coarse.supports = {bottomSupport(), boxSupport({-1, -1, -1}, {3, 3, 1.5})};
    coarse.settings.fixedNodes = heldNodes(coarse.grid, coarse.supports, coarse.grid, UpAxis::PlusZ);
    p.coarse = coarse;
    const Project before = p;
    QVERIFY_THROWS_EXCEPTION(InvalidParameter, changeUpAxis(p, UpAxis::MinusZ));
    QCOMPARE(p, before);
}

QTEST_APPLESS_MAIN(TestUpAxis)
#include "tst_upaxis.moc"
