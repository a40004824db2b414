// stampforge-cli as users and scripts call it: the JSON contract, the exit
// statuses, and "error: FILE: reason" for every kind of bad input, including
// files that crash or hang Debian's assimp.
#include "../core/MeshFixtures.h"
#include "CliRunner.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

class TestCli : public QObject {
    Q_OBJECT

private:
    using Result = sf::test::CliResult;
    QTemporaryDir dir_;
    static Result run(const QStringList& args, int timeoutMs = 60000) {
        return sf::test::runCli(args, timeoutMs);
    }
    QString written(const QString& name, const QByteArray& data) {
        const QString path = dir_.filePath(name);
        if (!sf::test::writeFile(path, data))
            qFatal("cannot write %s", qPrintable(path));
        return path;
    }

private slots:
    void infoPrintsTheContractFields();
    void infoOnRealWorldMeshes_data();
    void infoOnRealWorldMeshes();
    void badInputExitsTwo_data();
    void badInputExitsTwo();
    void newAndShowRoundTrip();
    void newRefusesToOverwrite();
    void newOnBadMeshWritesNothing();
    void showOnCorruptProjectExitsTwo();
    void usageErrors();
};

void TestCli::infoPrintsTheContractFields() {
    const Result r = run({"info", written("cube.ply", sf::test::cubePlyAscii()), "--json"});
    QCOMPARE(r.exitCode, 0);
    QJsonParseError parse;
    const QJsonObject o = QJsonDocument::fromJson(r.out, &parse).object();
    QCOMPARE(parse.error, QJsonParseError::NoError);
    QCOMPARE(o["format"].toString(), QString("ply"));
    QCOMPARE(o["vertices"].toInt(), 8);
    QCOMPARE(o["faces"].toInt(), 12);
    QCOMPARE(o["components"].toInt(), 1);
    QCOMPARE(o["closed"].toBool(), true);
    QCOMPARE(o["bbox_min"].toArray(), (QJsonArray{0, 0, 0}));
    QCOMPARE(o["bbox_max"].toArray(), (QJsonArray{1, 1, 1}));
    QCOMPARE(o["non_manifold_edges"].toInt(), 0);
    QVERIFY(r.err.isEmpty());
    const Result human = run({"info", written("cube.off", sf::test::cubeOff())});
    QCOMPARE(human.exitCode, 0);
    QVERIFY(human.out.contains("vertices"));
    QVERIFY(!human.out.startsWith("{"));
}

void TestCli::infoOnRealWorldMeshes_data() {
    QTest::addColumn<QString>("path");
    QTest::addColumn<int>("faces");
    const QString root = "/usr/share/assimp/models/";
    QTest::newRow("obj") << root + "OBJ/spider.obj" << 1312;
    QTest::newRow("stl") << root + "STL/Spider_ascii.stl" << 1312;
    QTest::newRow("ply") << root + "PLY/Wuson.ply" << 3732;
}

void TestCli::infoOnRealWorldMeshes() {
    QFETCH(QString, path);
    QFETCH(int, faces);
    if (!QFile::exists(path))
        QSKIP("assimp-testmodels is not installed");
    const Result r = run({"info", path, "--json"});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(o["faces"].toInt(), faces);
    for (const char* key : {"format", "vertices", "components", "closed", "bbox_min", "bbox_max"})
        QVERIFY2(o.contains(key), key);
}

void TestCli::badInputExitsTwo_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QByteArray>("data");
    QTest::addColumn<QString>("reason");
    QTest::newRow("empty") << "empty.stl" << QByteArray() << "empty";
    QTest::newRow("unknown") << "noise.qqq" << QByteArray(64, 'z') << "format";
    QTest::newRow("points") << "pts.obj" << QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\np 1\np 2\n")
                            << "no triangles";
    QTest::newRow("nan") << "nan.stl" << sf::test::stlBinary(12, std::nanf(""), 1.f, 0.f)
                         << "non-finite";
    QTest::newRow("truncated") << "cut.stl" << sf::test::cubeStlBinary().left(300) << "";
    QTest::newRow("assimp aborts") << "abort.ply" << sf::test::plyThatAbortsAssimp()
                                   << "the importer failed on this file";
    QTest::newRow("assimp hangs") << "hang.ply" << sf::test::plyThatHangsAssimp()
                                  << "the importer failed on this file";
}

void TestCli::badInputExitsTwo() {
    QFETCH(QString, name);
    QFETCH(QByteArray, data);
    QFETCH(QString, reason);
    const QString path = written(name, data);
    for (const QString& command : {QString("info"), QString("new")}) {
        QStringList args = command == "info"
                               ? QStringList{"info", path}
                               : QStringList{"new", dir_.filePath("out.sfproj"), "--mesh", path};
        args << "--import-timeout" << "2";
        const Result r = run(args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.startsWith(("error: " + path + ": ").toUtf8()), r.err.constData());
        QVERIFY2(r.err.contains(reason.toUtf8()), r.err.constData());
        QVERIFY(r.out.isEmpty());
    }
    QVERIFY(!QFile::exists(dir_.filePath("out.sfproj")));
}

void TestCli::newAndShowRoundTrip() {
    const QString mesh = written("rt.obj", sf::test::cubeObj());
    const QString project = dir_.filePath("rt.sfproj");
    const Result made = run({"new", project, "--mesh", mesh, "--json"});
    QCOMPARE(made.exitCode, 0);
    const QJsonObject n = QJsonDocument::fromJson(made.out).object();
    QCOMPARE(n["project"].toString(), project);
    QCOMPARE(n["vertices"].toInt(), 8);
    QCOMPARE(n["faces"].toInt(), 12);
    const Result shown = run({"show", project, "--json"});
    QCOMPARE(shown.exitCode, 0);
    const QJsonObject s = QJsonDocument::fromJson(shown.out).object();
    QCOMPARE(s["version"].toInt(), 1);
    QCOMPARE(s["vertices"].toInt(), 8);
    QCOMPARE(s["faces"].toInt(), 12);
    QCOMPARE(s["name"].toString(), QString("rt"));
    QCOMPARE(s["source_file"].toString(), QString("rt.obj"));
    for (const char* key :
         {"coarse_elements", "accurate_elements", "trajectories", "examples", "stamps"})
        QCOMPARE(s[key].toInt(-1), 0);
}

void TestCli::newRefusesToOverwrite() {
    const QString mesh = written("ow.stl", sf::test::cubeStlAscii());
    const QString project = dir_.filePath("ow.sfproj");
    QCOMPARE(run({"new", project, "--mesh", mesh}).exitCode, 0);
    const QByteArray before = [&] {
        QFile f(project);
        f.open(QIODevice::ReadOnly);
        return f.readAll();
    }();
    const Result again = run({"new", project, "--mesh", written("ow2.off", sf::test::cubeOff())});
    QCOMPARE(again.exitCode, 2);
    QVERIFY(again.err.contains("already exists"));
    QFile f(project);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), before);
    QCOMPARE(run({"new", project, "--mesh", mesh, "--force"}).exitCode, 0);
}

void TestCli::newOnBadMeshWritesNothing() {
    const QString project = dir_.filePath("keep.sfproj");
    QCOMPARE(run({"new", project, "--mesh", written("k.obj", sf::test::cubeObj())}).exitCode, 0);
    QFile f(project);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray before = f.readAll();
    f.close();
    const Result r = run({"new", project, "--mesh", written("bad.ply", sf::test::plyThatAbortsAssimp()),
                          "--force"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), before);
}

void TestCli::showOnCorruptProjectExitsTwo() {
    const QString project = dir_.filePath("c.sfproj");
    QCOMPARE(run({"new", project, "--mesh", written("c.obj", sf::test::cubeObj())}).exitCode, 0);
    QFile f(project);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray good = f.readAll();
    f.close();
    written("cut.sfproj", good.left(good.size() / 2));
    const Result r = run({"show", dir_.filePath("cut.sfproj")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.startsWith(("error: " + dir_.filePath("cut.sfproj") + ": ").toUtf8()),
             r.err.constData());
    QCOMPARE(run({"show", dir_.filePath("missing.sfproj")}).exitCode, 2);
}

void TestCli::usageErrors() {
    QCOMPARE(run({}).exitCode, 2);
    QCOMPARE(run({"frobnicate"}).exitCode, 2);
    QCOMPARE(run({"info"}).exitCode, 2);
    QCOMPARE(run({"info", "x.obj", "--bogus"}).exitCode, 2);
    const Result r = run({"info", "x.obj", "--import-timeout", "-3"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("--import-timeout"));
    QCOMPARE(run({"--help"}).exitCode, 0);
    for (const char* c : {"info", "new", "show"}) {
        const Result help = run({c, "--help"});
        QCOMPARE(help.exitCode, 0);
        QVERIFY(help.out.contains("stampforge-cli"));
    }
}

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
