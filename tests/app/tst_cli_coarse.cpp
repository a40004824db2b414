// stampforge-cli grid and simulate: the contract fields, the project updated
// only on success, and exit status 2 with "error: ..." for every bad setup.
#include "../core/MeshFixtures.h"

#include "CliRunner.h"

#include "io/ProjectFile.h"
#include "project/Project.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

class TestCliCoarse : public QObject {
    Q_OBJECT

private:
    using Result = sf::test::CliResult;
    static Result run(const QStringList& args) { return sf::test::runCli(args, 120000); }
    static QByteArray digest(const QString& path) { return sf::test::fileDigest(path); }
    QTemporaryDir dir_;
    QString capsule_; // a project made from the bundled sample mesh
    QString freshProject(const QString& name) {
        const QString path = dir_.filePath(name + ".sfproj");
        QFile::remove(path);
        QFile::copy(capsule_, path);
        return path;
    }

private slots:
    void initTestCase();
    void gridReportsTheContractFields();
    void gridIsStoredAndShown();
    void gridBuildsTheAccurateStage();
    void gridSetsTheCoarseIntegration();
    void gridReportsWhetherTheSupportsAgree();
    void simulatePressAndSlide_data();
    void simulatePressAndSlide();
    void simulateStoresTheTrajectory();
    void realWorldPressKeepsContact_data();
    void realWorldPressKeepsContact();
    void badSetupsExitTwoAndKeepTheProject_data();
    void badSetupsExitTwoAndKeepTheProject();
    void openSheetEnclosesNoVolume();
    void simulateNeedsAGrid();
};

void TestCliCoarse::initTestCase() {
    capsule_ = dir_.filePath("capsule.sfproj");
    const Result r = run({"new", capsule_, "--mesh",
                          STAMPFORGE_SOURCE_DIR "/resources/samples/bumpy-capsule.obj", "--json"});
    QCOMPARE(r.exitCode, 0);
}

void TestCliCoarse::gridReportsTheContractFields() {
    const QString project = freshProject("grid");
    const Result r = run({"grid", project, "--cells", "8", "--support", "bottom", "--json"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.json["coarse_elements"].toInt() > 50);
    QVERIFY(r.json["coarse_nodes"].toInt() > r.json["coarse_elements"].toInt());
    QCOMPARE(r.json["unembedded_vertices"].toInt(-1), 0);
    QVERIFY(r.json["embedding_affine_error"].toDouble(1) < 1e-12);
    QCOMPARE(r.json["components"].toInt(), 1);
    QVERIFY(r.json["fixed_nodes"].toInt() > 0);
}

void TestCliCoarse::gridIsStoredAndShown() {
    const QString project = freshProject("shown");
    const Result g = run({"grid", project, "--cells", "6", "--json"});
    QCOMPARE(g.exitCode, 0);
    const Result s = run({"show", project, "--json"});
    QCOMPARE(s.exitCode, 0);
    QCOMPARE(s.json["coarse_elements"].toInt(), g.json["coarse_elements"].toInt());
    QCOMPARE(s.json["coarse_nodes"].toInt(), g.json["coarse_nodes"].toInt());
    QCOMPARE(s.json["accurate_elements"].toInt(), g.json["accurate_elements"].toInt());
    QCOMPARE(s.json["gravity"].toBool(true), false);
    QVERIFY(!s.json.contains("gravity_vector"));
    // The scene's gravity, set on the grid: -z for a +Z-up project.
    QCOMPARE(run({"grid", project, "--cells", "6", "--gravity", "on"}).exitCode, 0);
    const Result on = run({"show", project, "--json"});
    QCOMPARE(on.json["gravity"].toBool(false), true);
    const QJsonArray g3 = on.json["gravity_vector"].toArray();
    QCOMPARE(g3.size(), 3);
    QCOMPARE(g3[2].toDouble(), -9.81);
    QCOMPARE(g3[0].toDouble(1), 0.0);
}

void TestCliCoarse::gridBuildsTheAccurateStage() {
    const QString project = freshProject("accurate-grid");
    const Result g = run({"grid", project, "--cells", "5", "--support", "bottom",
                          "--accurate-cells", "15", "--shell-thickness", "0.05",
                          "--shell-stiffness", "6", "--accurate-poisson-ratio", "0.49", "--json"});
    QCOMPARE(g.exitCode, 0);
    // Three times finer along each axis: near 27 times the elements.
    QVERIFY2(g.json["accurate_elements"].toInt() > 15 * g.json["coarse_elements"].toInt(),
             qPrintable(QString::number(g.json["accurate_elements"].toInt())));
    QCOMPARE(g.json["accurate_unembedded_vertices"].toInt(-1), 0);
    QVERIFY(g.json["accurate_fixed_nodes"].toInt() > g.json["fixed_nodes"].toInt());
    const int shell = g.json["shell_elements"].toInt();
    QVERIFY(shell > 0 && shell < g.json["accurate_elements"].toInt());
    QCOMPARE(g.json["accurate_cells"].toInt(), 15);
    QCOMPARE(g.json["accurate_subdivisions"].toInt(), 3);
    // Rebuilding the coarse grid alone rebuilds the accurate one nested in it,
    // as near the resolution it had as a whole number per coarse cell allows
    // (15 cells over 6 coarse ones: 3 each, 18), with the material as set.
    const Result again = run({"grid", project, "--cells", "6", "--json"});
    QCOMPARE(again.exitCode, 0);
    QCOMPARE(again.json["accurate_cells"].toInt(), 18);
    QCOMPARE(again.json["accurate_subdivisions"].toInt(), 3);
    const int shellAgain = again.json["shell_elements"].toInt();
    QVERIFY(shellAgain > 0 && shellAgain < again.json["accurate_elements"].toInt());
    const Result shown = run({"show", project, "--json"});
    QCOMPARE(shown.json["accurate_elements"].toInt(), again.json["accurate_elements"].toInt());
    // A request between two whole numbers per coarse cell gets the nearer one, and says so.
    const Result rounded = run({"grid", project, "--cells", "6", "--accurate-cells", "20", "--json"});
    QCOMPARE(rounded.exitCode, 0);
    QCOMPARE(rounded.json["accurate_cells"].toInt(), 18);
    QVERIFY2(rounded.err.contains("18 accurate cells, 3 per coarse cell, rather than 20"),
             rounded.err.constData());
}

// The bottom slab holds the same cells in both models; a plane halfway between
// two coarse node layers does not (the coarse model holds whole cells): the
// grid says so, and the tandem solve refuses the set-up.
void TestCliCoarse::gridReportsWhetherTheSupportsAgree() {
    const QString project = freshProject("agree");
    const Result slab = run({"grid", project, "--cells", "6", "--support", "bottom", "--json"});
    QCOMPARE(slab.exitCode, 0);
    QCOMPARE(slab.json["support_mismatch_relative"].toDouble(-1), 0.0);
    QVERIFY2(!slab.err.contains("different parts"), slab.err.constData());
    const double cell = slab.json["cell_size"].toDouble();
    const QString twoCells = "bottom:" + QString::number(2.2 * cell);
    const Result higher = run({"grid", project, "--cells", "6", "--support", twoCells, "--json"});
    QCOMPARE(higher.exitCode, 0);
    QCOMPARE(higher.json["support_mismatch_relative"].toDouble(-1), 0.0);
    QVERIFY(higher.json["fixed_nodes"].toInt() > slab.json["fixed_nodes"].toInt());

    const sf::Project p = sf::loadProject(project.toStdString());
    double lowest = HUGE_VAL;
    for (const Eigen::Vector3d& n : p.coarse->grid.nodes)
        lowest = std::min(lowest, n.z());
    const QString plane = QString("plane:0,0,%1,0,0,1").arg(lowest + 1.5 * cell, 0, 'g', 17);
    const Result off = run({"grid", project, "--cells", "6", "--support", plane, "--json"});
    QCOMPARE(off.exitCode, 0);
    const double mismatch = off.json["support_mismatch_relative"].toDouble();
    QVERIFY2(mismatch > 0.01 && mismatch < 0.5, qPrintable(QString::number(mismatch)));
    QVERIFY2(off.err.contains("warning: the supports hold different parts of the skin"),
             off.err.constData());
    const QByteArray before = digest(project);
    const Result refused = run({"accurate", project, "--frames", "4", "--json"});
    QCOMPARE(refused.exitCode, 2);
    QVERIFY2(refused.err.contains("different parts of the skin"), refused.err.constData());
    QCOMPARE(digest(project), before);
}

// --coarse-volume-integration is stored in the project, kept by a rebuild
// that does not name it, and leaves the accurate model's rule alone.
void TestCliCoarse::gridSetsTheCoarseIntegration() {
    using sf::VolumeIntegration;
    const QString project = freshProject("integration");
    const auto stored = [&] { return sf::loadProject(project.toStdString()); };
    QCOMPARE(run({"grid", project, "--cells", "5", "--json"}).exitCode, 0);
    QCOMPARE(stored().coarse->settings.volumeIntegration, VolumeIntegration::SelectiveReduced);
    QCOMPARE(run({"grid", project, "--cells", "5", "--coarse-volume-integration", "full", "--json"})
                 .exitCode,
             0);
    QCOMPARE(stored().coarse->settings.volumeIntegration, VolumeIntegration::Full);
    QCOMPARE(stored().accurate->settings.volumeIntegration, VolumeIntegration::SelectiveReduced);
    QCOMPARE(run({"grid", project, "--cells", "6", "--json"}).exitCode, 0);
    QCOMPARE(stored().coarse->settings.volumeIntegration, VolumeIntegration::Full);
    QCOMPARE(run({"grid", project, "--coarse-volume-integration", "selective-reduced", "--json"})
                 .exitCode,
             0);
    QCOMPARE(stored().coarse->settings.volumeIntegration, VolumeIntegration::SelectiveReduced);
}

void TestCliCoarse::simulatePressAndSlide_data() {
    QTest::addColumn<QString>("trajectory");
    QTest::newRow("press") << "press";
    QTest::newRow("slide") << "slide";
}

void TestCliCoarse::simulatePressAndSlide() {
    QFETCH(QString, trajectory);
    const QString project = freshProject("sim-" + trajectory);
    QCOMPARE(run({"grid", project, "--cells", "6", "--support", "bottom"}).exitCode, 0);
    const Result r = run({"simulate", project, "--trajectory", trajectory, "--frames", "60",
                          "--settle", "2", "--json"});
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(r.json["frames"].toInt(), 60);
    QCOMPARE(r.json["all_finite"].toBool(), true);
    QVERIFY(r.json["contact_frames"].toInt() > 10);
    QVERIFY(r.json["max_displacement"].toDouble() > 0.0);
    QVERIFY(r.json["step_ms"].toDouble() > 0.0);
    QVERIFY(r.json["step_max_ms"].toDouble() >= r.json["step_ms"].toDouble());
    // Back near rest two seconds after the tool has left.
    QVERIFY2(r.json["rest_displacement_relative"].toDouble() < 0.05,
             qPrintable(QString::number(r.json["rest_displacement_relative"].toDouble())));
}

void TestCliCoarse::realWorldPressKeepsContact_data() {
    QTest::addColumn<QString>("mesh");
    const QString root = "/usr/share/assimp/models/"; // Debian's assimp-testmodels
    QTest::newRow("Wuson OBJ") << root + "OBJ/WusonOBJ.obj";
    QTest::newRow("Wuson PLY") << root + "PLY/Wuson.ply";
}

// A generated press on a coarsely tessellated real-world mesh: the contact set
// never empties while the tool is in (before the tool collided with the
// skin's triangles, it emptied about 10 frames into the press), and it lasts
// to the end of the hold.
void TestCliCoarse::realWorldPressKeepsContact() {
    QFETCH(QString, mesh);
    if (!QFile::exists(mesh))
        QSKIP("assimp-testmodels is not installed (scripts/deps.sh installs it)");
    const QString project = dir_.filePath(QFileInfo(mesh).baseName() + ".sfproj");
    QCOMPARE(run({"new", project, "--mesh", mesh, "--force"}).exitCode, 0);
    QCOMPARE(run({"grid", project, "--support", "bottom"}).exitCode, 0);
    const int frames = 60;
    const Result r = run({"simulate", project, "--trajectory", "press", "--frames", QString::number(frames), "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QCOMPARE(r.json["all_finite"].toBool(), true);
    // The generated press: in for 40% of the frames, then a hold of 10%.
    const int holdEnd = frames * 4 / 10 + frames / 10 - 1;
    // (toInt(-1): a field that went missing must not read as a frame or as no gap.)
    const int first = r.json["first_contact_frame"].toInt(-1);
    QVERIFY2(first >= 0 && first < frames * 4 / 10, qPrintable(QString::number(first)));
    QCOMPARE(r.json["contact_gap_frames"].toInt(-1), 0);
    QVERIFY2(r.json["last_contact_frame"].toInt() >= holdEnd,
             qPrintable(QString::number(r.json["last_contact_frame"].toInt())));
    QVERIFY(r.json["max_tool_force"].toDouble() > 0.0);
    QVERIFY(r.json["max_touched_area"].toDouble() > 0.0);
}

void TestCliCoarse::simulateStoresTheTrajectory() {
    const QString project = freshProject("store");
    QCOMPARE(run({"grid", project, "--cells", "5"}).exitCode, 0);
    QCOMPARE(run({"simulate", project, "--frames", "20", "--settle", "0", "--store"}).exitCode, 0);
    QCOMPARE(run({"show", project, "--json"}).json["trajectories"].toInt(), 1);
    const Result again = run({"simulate", project, "--trajectory", "press", "--json"});
    QCOMPARE(again.exitCode, 0);
}

void TestCliCoarse::badSetupsExitTwoAndKeepTheProject_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    QTest::newRow("zero cells") << QStringList{"--cells", "0"} << "--cells";
    QTest::newRow("negative cells") << QStringList{"--cells", "-3"} << "--cells";
    QTest::newRow("too many cells") << QStringList{"--cells", "5000"} << "--cells";
    QTest::newRow("fractional cells") << QStringList{"--cells", "4.5"} << "--cells";
    QTest::newRow("E zero") << QStringList{"--youngs-modulus", "0"} << "--youngs-modulus";
    QTest::newRow("E negative") << QStringList{"--youngs-modulus", "-5"} << "--youngs-modulus";
    QTest::newRow("nu 0.5") << QStringList{"--poisson-ratio", "0.5"} << "--poisson-ratio";
    QTest::newRow("nu 0.7") << QStringList{"--poisson-ratio", "0.7"} << "--poisson-ratio";
    QTest::newRow("negative density") << QStringList{"--density", "-1"} << "--density";
    QTest::newRow("support holds nothing")
        << QStringList{"--support", "box:10,10,10,11,11,11"} << "holds no grid node";
    QTest::newRow("support holds everything")
        << QStringList{"--support", "box:-10,-10,-10,10,10,10"} << "nothing is left to move";
    QTest::newRow("bad support") << QStringList{"--support", "circle:1"} << "--support";
    QTest::newRow("negative bottom") << QStringList{"--support", "bottom:-1"} << "--support";
    QTest::newRow("bottom not a number") << QStringList{"--support", "bottom:x"} << "--support";
    QTest::newRow("bottom holds everything") << QStringList{"--support", "bottom:100"}
                                             << "would hold the whole body";
    QTest::newRow("time step") << QStringList{"--time-step", "0"} << "--time-step";
    QTest::newRow("accurate cells 0") << QStringList{"--accurate-cells", "0"} << "--accurate-cells";
    QTest::newRow("too many accurate cells") << QStringList{"--accurate-cells", "5000"}
                                             << "--accurate-cells";
    QTest::newRow("negative accurate density") << QStringList{"--accurate-density", "-1"}
                                               << "--accurate-density";
    QTest::newRow("accurate nu 0.5") << QStringList{"--accurate-poisson-ratio", "0.5"}
                                     << "--accurate-poisson-ratio";
    QTest::newRow("accurate E 0") << QStringList{"--accurate-youngs-modulus", "0"}
                                  << "--accurate-youngs-modulus";
    QTest::newRow("shell stiffness 0") << QStringList{"--shell-stiffness", "0"}
                                       << "--shell-stiffness";
    QTest::newRow("negative shell") << QStringList{"--shell-thickness", "-0.1"}
                                    << "--shell-thickness";
    QTest::newRow("volume integration") << QStringList{"--volume-integration", "mixed"}
                                        << "--volume-integration";
    QTest::newRow("coarse volume integration")
        << QStringList{"--coarse-volume-integration", "selective_reduced"}
        << "--coarse-volume-integration";
    QTest::newRow("newton tolerance") << QStringList{"--newton-tolerance", "0"}
                                      << "--newton-tolerance";
}

void TestCliCoarse::badSetupsExitTwoAndKeepTheProject() {
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const QString project = freshProject("bad");
    QCOMPARE(run({"grid", project, "--cells", "5"}).exitCode, 0);
    const QByteArray before = digest(project);
    const Result r = run(QStringList{"grid", project} + args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.startsWith("error: "), r.err.constData());
    QVERIFY2(r.err.contains(message.toUtf8()), r.err.constData());
    QCOMPARE(digest(project), before);
}

void TestCliCoarse::openSheetEnclosesNoVolume() {
    const QString mesh = dir_.filePath("sheet.obj");
    QVERIFY(sf::test::writeFile(mesh, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n"));
    const QString project = dir_.filePath("sheet.sfproj");
    QCOMPARE(run({"new", project, "--mesh", mesh}).exitCode, 0);
    const Result r = run({"grid", project});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("encloses no volume"), r.err.constData());
}

void TestCliCoarse::simulateNeedsAGrid() {
    const Result r = run({"simulate", capsule_});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("has no coarse grid"), r.err.constData());
}

QTEST_GUILESS_MAIN(TestCliCoarse)
#include "tst_cli_coarse.moc"
