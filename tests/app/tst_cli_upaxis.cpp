// stampforge-cli and the up axis: `new` takes it from the file or from --up,
// `show`, `simulate` and `accurate` report it, and `grid` and the generated
// press follow it (the bottom support, gravity, the press from above).
#include "../core/MeshFixtures.h"
#include "../core/ShapeFixtures.h"

#include "CliRunner.h"

#include "io/ProjectFile.h"
#include "sim/fem/Gravity.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>

namespace {

using Result = sf::test::CliResult;
Result run(const QStringList& args) { return sf::test::runCli(args, 120000); }

// An ellipsoid whose poles lie on the y axis, so that its top along +y has the
// normal +y and its extents differ along every axis.
QByteArray yPoleEllipsoidCollada(const QByteArray& upAxis) {
    const sf::IndexedMesh sphere = sf::test::uvSphere(12, 16, 1.0);
    QList<double> xyz;
    for (const Eigen::Vector3d& p : sphere.positions) // z to y: a rotation, winding kept
        xyz << 0.4 * p.y() << 0.6 * p.z() << 0.5 * p.x();
    QList<int> triangles;
    for (const auto& t : sphere.triangles)
        triangles << t[0] << t[1] << t[2];
    return sf::test::colladaMesh(xyz, triangles, upAxis);
}

// The nodes of `grid` up to one cell of `coarse` above coarse's lowest node
// along `axis`: the bottom slab, counted by hand.
std::vector<int> bottomSlabNodes(const sf::HexGrid& grid, const sf::HexGrid& coarse, int axis) {
    double lowest = HUGE_VAL;
    for (const Eigen::Vector3d& n : coarse.nodes)
        lowest = std::min(lowest, n[axis]);
    std::vector<int> out;
    for (std::size_t i = 0; i < grid.nodes.size(); ++i)
        if (grid.nodes[i][axis] <= lowest + coarse.cellSize * (1.0 + 1e-6))
            out.push_back(static_cast<int>(i));
    return out;
}

} // namespace

class TestCliUpAxis : public QObject {
    Q_OBJECT

private:
    QTemporaryDir dir_;
    QString yUpMesh_, objMesh_;

private slots:
    void initTestCase();
    void newTakesTheFilesAxisOrTheOption_data();
    void newTakesTheFilesAxisOrTheOption();
    void badUpExitsTwoAndWritesNothing_data();
    void badUpExitsTwoAndWritesNothing();
    void yUpProjectIsHeldPressedAndPulledAlongY();
};

void TestCliUpAxis::initTestCase() {
    yUpMesh_ = dir_.filePath("ellipsoid.dae");
    objMesh_ = dir_.filePath("cube.obj");
    QVERIFY(sf::test::writeFile(yUpMesh_, yPoleEllipsoidCollada("Y_UP")));
    QVERIFY(sf::test::writeFile(objMesh_, sf::test::cubeObj()));
}

void TestCliUpAxis::newTakesTheFilesAxisOrTheOption_data() {
    QTest::addColumn<QString>("mesh");
    QTest::addColumn<QStringList>("options");
    QTest::addColumn<QString>("up");
    QTest::newRow("Collada Y_UP") << "ellipsoid.dae" << QStringList{} << "+y";
    QTest::newRow("OBJ declares nothing") << "cube.obj" << QStringList{} << "+z";
    QTest::newRow("--up -x over Y_UP") << "ellipsoid.dae" << QStringList{"--up", "-x"} << "-x";
    QTest::newRow("--up +Y over OBJ") << "cube.obj" << QStringList{"--up", "+Y"} << "+y";
}

void TestCliUpAxis::newTakesTheFilesAxisOrTheOption() {
    QFETCH(QString, mesh);
    QFETCH(QStringList, options);
    QFETCH(QString, up);
    const QString project = dir_.filePath(QString("new-%1.sfproj").arg(QTest::currentDataTag()));
    const Result made =
        run(QStringList{"new", project, "--mesh", dir_.filePath(mesh), "--json"} + options);
    QCOMPARE(made.exitCode, 0);
    QCOMPARE(made.json["up"].toString(), up);
    const Result shown = run({"show", project, "--json"});
    QCOMPARE(shown.exitCode, 0);
    QCOMPARE(shown.json["up"].toString(), up);
    QCOMPARE(QString::fromStdString(sf::formatUpAxis(sf::loadProject(project.toStdString()).up)),
             up);
}

void TestCliUpAxis::badUpExitsTwoAndWritesNothing_data() {
    QTest::addColumn<QString>("value");
    for (const char* bad : {"y", "up", "+w", "+x+y", "z+", ""})
        QTest::newRow(bad) << bad;
}

// Refused before the import: no new file, and an existing project (--force)
// keeps every byte.
void TestCliUpAxis::badUpExitsTwoAndWritesNothing() {
    QFETCH(QString, value);
    const QString fresh = dir_.filePath("refused.sfproj");
    QFile::remove(fresh);
    Result r = run({"new", fresh, "--mesh", objMesh_, "--up", value});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.startsWith("error: --up: '" + value.toUtf8() + "' is not one of"), r.err);
    QVERIFY(!QFile::exists(fresh));
    QVERIFY(QDir(dir_.path()).entryList({"refused*"}, QDir::Files).isEmpty());

    const QString existing = dir_.filePath("kept.sfproj");
    if (!QFile::exists(existing))
        QCOMPARE(run({"new", existing, "--mesh", objMesh_}).exitCode, 0);
    const QByteArray before = sf::test::fileDigest(existing);
    r = run({"new", existing, "--mesh", yUpMesh_, "--force", "--up", value});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.startsWith("error: --up: "), r.err);
    QCOMPARE(sf::test::fileDigest(existing), before);
}

void TestCliUpAxis::yUpProjectIsHeldPressedAndPulledAlongY() {
    const QString project = dir_.filePath("yup.sfproj");
    QCOMPARE(run({"new", project, "--mesh", yUpMesh_}).exitCode, 0);
    const Result g = run({"grid", project, "--cells", "7", "--accurate-cells", "8", "--support",
                          "bottom", "--gravity", "on", "--json"});
    QCOMPARE(g.exitCode, 0);
    const Eigen::Vector3d down(0, -sf::kStandardGravity, 0);
    {
        const sf::Project p = sf::loadProject(project.toStdString());
        QCOMPARE(p.up, sf::UpAxis::PlusY);
        QCOMPARE(p.coarse->settings.fixedNodes, bottomSlabNodes(p.coarse->grid, p.coarse->grid, 1));
        QCOMPARE(p.accurate->settings.fixedNodes,
                 bottomSlabNodes(p.accurate->grid, p.coarse->grid, 1));
        QCOMPARE(p.coarse->settings.gravity, down);
        QCOMPARE(p.accurate->settings.gravity, down);
    }
    const Result s =
        run({"simulate", project, "--frames", "30", "--settle", "0", "--store", "--json"});
    QCOMPARE(s.exitCode, 0);
    QCOMPARE(s.json["up"].toString(), "+y");
    QVERIFY(s.json["contact_frames"].toInt() > 0);
    const sf::Project p = sf::loadProject(project.toStdString());
    QCOMPARE(p.trajectories.size(), std::size_t(1));
    const sf::Trajectory& press = p.trajectories.front();
    const Eigen::Vector3d first = press.poses.front().position;
    QVERIFY2(first.y() > p.skin.bounds().max.y(), qPrintable(QString::number(first.y())));
    const Eigen::Vector3d travel = press.poses[8].position - first;
    QVERIFY2(travel.normalized().dot(Eigen::Vector3d(0, -1, 0)) > 1.0 - 1e-9,
             "the press does not come down along -y");
    const Result a = run({"accurate", project, "--frames", "4", "--json"});
    QCOMPARE(a.exitCode, 0);
    QCOMPARE(a.json["up"].toString(), "+y");
}

QTEST_GUILESS_MAIN(TestCliUpAxis)
#include "tst_cli_upaxis.moc"
