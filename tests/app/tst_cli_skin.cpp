// stampforge-cli skin: the contract fields, a skin always built from the
// imported mesh (repeating a command does not compound), the grids a new skin
// removes, show reporting how the skin was made, and exit status 2 with
// "error: --option: why" and a byte-identical project for every bad request.
#include "CliRunner.h"
#include "io/ProjectFile.h"

#include <QFile>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

Q_DECLARE_METATYPE(sf::IndexedMesh)

class TestCliSkin : public QObject {
    Q_OBJECT

private:
    using Result = sf::test::CliResult;
    static Result run(const QStringList& args) { return sf::test::runCli(args, 120000); }
    QTemporaryDir dir_;
    QString capsule_; // the bundled sample: closed, 3010 vertices, 6016 faces
    QString freshProject(const QString& name) {
        const QString path = dir_.filePath(name + ".sfproj");
        QFile::remove(path);
        QFile::copy(capsule_, path);
        return path;
    }
    // A project holding `skin` as its imported mesh, written through core/io (the
    // CLI's own import never makes an empty or non-manifold skin).
    QString projectWithSkin(const QString& name, const sf::IndexedMesh& skin) {
        sf::Project project;
        project.name = name.toStdString();
        project.skin = skin;
        const QString path = dir_.filePath(name + ".sfproj");
        sf::saveProject(project, path.toStdString());
        return path;
    }

private slots:
    void initTestCase();
    void skinReportsTheContractFields_data();
    void skinReportsTheContractFields();
    void repeatingDoesNotCompound();
    void aNewSkinRemovesTheGrids();
    void showReportsHowTheSkinWasMade();
    void badRequestsExitTwoAndKeepTheProject_data();
    void badRequestsExitTwoAndKeepTheProject();
    void badSourcesExitTwoAndKeepTheProject_data();
    void badSourcesExitTwoAndKeepTheProject();
};

void TestCliSkin::initTestCase() {
    QVERIFY(dir_.isValid());
    capsule_ = dir_.filePath("capsule.sfproj");
    const Result r = run({"new", capsule_, "--mesh",
                          STAMPFORGE_SOURCE_DIR "/resources/samples/bumpy-capsule.obj", "--json"});
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(r.json["faces"].toInt(), 6016);
}

void TestCliSkin::skinReportsTheContractFields_data() {
    QTest::addColumn<QStringList>("options");
    QTest::addColumn<QString>("method");
    QTest::addColumn<int>("faces"); // 0: not known in advance
    QTest::newRow("loop") << QStringList{"--subdivide", "loop", "--levels", "2"} << "loop"
                          << 16 * 6016;
    QTest::newRow("sqrt3") << QStringList{"--subdivide", "sqrt3"} << "sqrt3" << 3 * 6016;
    QTest::newRow("edge length") << QStringList{"--edge-length", "0.02"} << "edge_length" << 0;
    QTest::newRow("decimate") << QStringList{"--target-vertices", "1000"} << "decimate"
                              << 2 * 1000 - 4;
    QTest::newRow("imported") << QStringList{"--imported"} << "imported" << 6016;
}

void TestCliSkin::skinReportsTheContractFields() {
    QFETCH(QStringList, options);
    QFETCH(QString, method);
    QFETCH(int, faces);
    const QString project = freshProject("contract");
    const Result r = run(QStringList{"skin", project, "--json"} + options);
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.err.isEmpty(), r.err.constData()); // --json: no progress on stderr either
    QCOMPARE(r.json["skin_method"].toString(), method);
    if (faces > 0)
        QCOMPARE(r.json["faces"].toInt(), faces);
    QVERIFY(r.json["vertices"].toInt() > 0);
    QVERIFY(r.json["mean_edge_length"].toDouble() > 0.0);
    QCOMPARE(r.json["source_faces"].toInt(), 6016);
    QVERIFY(r.json.contains("hausdorff_relative"));
    const double hausdorff = r.json["hausdorff_relative"].toDouble(-1);
    QVERIFY(hausdorff >= 0.0 && hausdorff < 0.05);
    if (method == "imported" || method == "edge_length") // nothing moves off the source
        QVERIFY(hausdorff < 1e-12);
    else
        QVERIFY(hausdorff > 0.0);
    const Result human = run(QStringList{"skin", project, "--quiet"} + options);
    QCOMPARE(human.exitCode, 0);
    QVERIFY(human.out.contains("hausdorff_relative"));
}

void TestCliSkin::repeatingDoesNotCompound() {
    const QString project = freshProject("repeat");
    const Result first = run({"skin", project, "--subdivide", "loop", "--json"});
    QCOMPARE(first.exitCode, 0);
    const QByteArray once = sf::test::fileDigest(project);
    const Result second = run({"skin", project, "--subdivide", "loop", "--json"});
    QCOMPARE(second.exitCode, 0);
    QCOMPARE(second.json["faces"].toInt(), 4 * 6016);
    QCOMPARE(sf::test::fileDigest(project), once);
    // And back to the imported mesh, bit for bit the project `new` made.
    QCOMPARE(run({"skin", project, "--imported", "--json"}).exitCode, 0);
    QCOMPARE(sf::test::fileDigest(project), sf::test::fileDigest(capsule_));
}

void TestCliSkin::aNewSkinRemovesTheGrids() {
    const QString project = freshProject("grids");
    QCOMPARE(run({"grid", project, "--cells", "6", "--json"}).exitCode, 0);
    const Result r = run({"skin", project, "--target-vertices", "2000", "--json"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.json["grids_removed"].toBool());
    const Result shown = run({"show", project, "--json"});
    QCOMPARE(shown.json["coarse_elements"].toInt(-1), 0);
    QCOMPARE(shown.json["accurate_elements"].toInt(-1), 0);
    // The grids are built again from the new skin, every vertex embedded.
    const Result grid = run({"grid", project, "--cells", "6", "--json"});
    QCOMPARE(grid.exitCode, 0);
    QCOMPARE(grid.json["unembedded_vertices"].toInt(-1), 0);
}

void TestCliSkin::showReportsHowTheSkinWasMade() {
    const QString project = freshProject("show");
    QCOMPARE(run({"show", project, "--json"}).json["skin_method"].toString(), "imported");
    QCOMPARE(run({"skin", project, "--edge-length", "0.03", "--json"}).exitCode, 0);
    const Result shown = run({"show", project, "--json"});
    QCOMPARE(shown.exitCode, 0);
    QCOMPARE(shown.json["skin_method"].toString(), "edge_length");
    QCOMPARE(shown.json["edge_length"].toDouble(), 0.03);
    QCOMPARE(shown.json["source_vertices"].toInt(), 3010);
    QVERIFY(shown.json["vertices"].toInt() > 3010);
}

void TestCliSkin::badRequestsExitTwoAndKeepTheProject_data() {
    QTest::addColumn<QStringList>("options");
    QTest::addColumn<QString>("error");
    // 6016 faces x 4^3 = 385K fits, x 4^7 = 98.6M does not; x 3^8 = 39.5M neither.
    QTest::newRow("loop over the budget") << QStringList{"--subdivide", "loop", "--levels", "7"}
                                          << "error: --levels: would make about 98566144 faces";
    QTest::newRow("sqrt3 over the budget") << QStringList{"--subdivide", "sqrt3", "--levels", "8"}
                                           << "error: --levels: would make about";
    QTest::newRow("too many levels") << QStringList{"--subdivide", "loop", "--levels", "9"}
                                     << "error: --levels: 9 is out of range";
    QTest::newRow("no level") << QStringList{"--subdivide", "loop", "--levels", "0"}
                              << "error: --levels: 0 is out of range";
    QTest::newRow("half a level") << QStringList{"--subdivide", "loop", "--levels", "1.5"}
                                  << "error: --levels: '1.5' is not a whole number";
    QTest::newRow("unknown scheme") << QStringList{"--subdivide", "butterfly"}
                                    << "error: --subdivide: 'butterfly' is neither loop nor sqrt3";
    QTest::newRow("target above the source")
        << QStringList{"--target-vertices", "3011"}
        << "error: --target-vertices: 3011 is above the source's 3010";
    QTest::newRow("target of 3") << QStringList{"--target-vertices", "3"}
                                 << "error: --target-vertices: 3 is below 4";
    QTest::newRow("negative target") << QStringList{"--target-vertices", "-5"}
                                     << "error: --target-vertices: '-5' is not a whole number";
    QTest::newRow("zero edge length")
        << QStringList{"--edge-length", "0"} << "error: --edge-length: 0 is not a positive length";
    QTest::newRow("negative edge length") << QStringList{"--edge-length", "-0.1"}
                                          << "error: --edge-length: -0.1 is not a positive length";
    QTest::newRow("edge length over the budget")
        << QStringList{"--edge-length", "1e-5"} << "error: --edge-length: would make about";
    QTest::newRow("no method") << QStringList{} << "error: skin: choose one of";
    QTest::newRow("two methods") << QStringList{"--imported", "--edge-length", "1"}
                                 << "error: skin: choose one of";
    QTest::newRow("levels alone") << QStringList{"--target-vertices", "100", "--levels", "2"}
                                  << "error: --levels: only with --subdivide";
}

void TestCliSkin::badRequestsExitTwoAndKeepTheProject() {
    QFETCH(QStringList, options);
    QFETCH(QString, error);
    const QString project = freshProject("bad");
    const QByteArray before = sf::test::fileDigest(project);
    const Result r = run(QStringList{"skin", project, "--json"} + options);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.startsWith(error.toUtf8()), r.err.constData());
    QVERIFY(r.out.isEmpty());
    QCOMPARE(sf::test::fileDigest(project), before);
}

void TestCliSkin::badSourcesExitTwoAndKeepTheProject_data() {
    QTest::addColumn<sf::IndexedMesh>("skin");
    QTest::addColumn<QStringList>("options");
    QTest::addColumn<QString>("error");
    const sf::IndexedMesh sheet{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}},
                                {{0, 1, 2}, {0, 2, 3}}};
    // Three triangles on the edge 0-1: OpenMesh's subdividers assume two at most.
    const sf::IndexedMesh fin{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}},
                              {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}};
    QTest::newRow("empty") << sf::IndexedMesh{} << QStringList{"--subdivide", "loop"}
                           << ": the imported mesh: has no triangles";
    QTest::newRow("non-manifold") << fin << QStringList{"--target-vertices", "4"}
                                  << ": the imported mesh: is not manifold";
    QTest::newRow("sqrt3 on an open sheet")
        << sheet << QStringList{"--subdivide", "sqrt3"}
        << "error: --subdivide: sqrt(3) subdivision needs a closed mesh";
}

void TestCliSkin::badSourcesExitTwoAndKeepTheProject() {
    QFETCH(sf::IndexedMesh, skin);
    QFETCH(QStringList, options);
    QFETCH(QString, error);
    const QString project = projectWithSkin(QTest::currentDataTag(), skin);
    const QByteArray before = sf::test::fileDigest(project);
    const Result r = run(QStringList{"skin", project} + options);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(error.toUtf8()) && r.err.startsWith("error: "), r.err.constData());
    QCOMPARE(sf::test::fileDigest(project), before);
}

QTEST_GUILESS_MAIN(TestCliSkin)
#include "tst_cli_skin.moc"
