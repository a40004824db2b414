// stampforge-cli trajectory: the contract fields (trajectories,
// training_trajectories, test_trajectories, frames), a grid reproducible from
// its seed, keyframes and tool tracks sampled at the coarse time step, a
// script's trajectories (its log on stderr, --test holding them out), list
// and remove, names kept unique, and exit status 2 with the input and the
// reason (a CSV row by its line) and a byte-identical project for every bad
// request.
#include "CliRunner.h"
#include "io/ProjectFile.h"

#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QtTest>

class TestCliTrajectory : public QObject {
    Q_OBJECT

private:
    using Result = sf::test::CliResult;
    static Result run(const QStringList& args) { return sf::test::runCli(args, 120000); }
    QTemporaryDir dir_;
    QString capsule_;
    QString freshProject(const QString& name) {
        const QString path = dir_.filePath(name + ".sfproj");
        QFile::remove(path);
        QFile::copy(capsule_, path);
        return path;
    }
    QString file(const QString& name, const QByteArray& text) {
        const QString path = dir_.filePath(name);
        QFile f(path);
        if (f.open(QIODevice::WriteOnly | QIODevice::Truncate))
            f.write(text);
        return path;
    }

private slots:
    void initTestCase();
    void gridReportsTheContractFields();
    void gridIsReproducibleFromItsSeed();
    void keyframesAndTracksAreSampledAtTheTimeStep();
    void scriptAddsWhatItEmits();
    void listAndRemove();
    void storedToolRadiusIsUsed();
    void badRequestsExitTwoAndKeepTheProject_data();
    void badRequestsExitTwoAndKeepTheProject();
};

void TestCliTrajectory::initTestCase() {
    QVERIFY(dir_.isValid());
    capsule_ = dir_.filePath("capsule.sfproj");
    const Result r = run({"new", capsule_, "--mesh",
                          STAMPFORGE_SOURCE_DIR "/resources/samples/bumpy-capsule.obj", "--json"});
    QCOMPARE(r.exitCode, 0);
}

void TestCliTrajectory::gridReportsTheContractFields() {
    const QString project = freshProject("grid");
    Result r = run({"trajectory", project, "--generate", "grid", "--count", "5", "--frames", "60", "--json"});
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(r.json["trajectories"].toInt(), 5);
    QCOMPARE(r.json["training_trajectories"].toInt(), 5);
    QCOMPARE(r.json["test_trajectories"].toInt(), 0);
    QCOMPARE(r.json["frames"].toInt(), 5 * 60);
    QCOMPARE(r.json["added"].toArray().first().toString(), QString("grid-01"));
    r = run({"trajectory", project, "--generate", "press", "--test", "--json"});
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(r.json["trajectories"].toInt(), 6);
    QCOMPARE(r.json["test_trajectories"].toInt(), 1);
    // The stored trajectories: the tool's radius (the project's: 8% of the
    // bounding-box diagonal) and the role.
    const sf::Project p = sf::loadProject(project.toStdString());
    QCOMPARE(p.trajectories.size(), std::size_t(6));
    QCOMPARE(p.trajectories.back().role, sf::TrajectoryRole::Test);
    QCOMPARE(p.trajectories.front().toolRadius, p.probe.radiusFor(p.skin));
    // show counts them.
    r = run({"show", project, "--json"});
    QCOMPARE(r.json["trajectories"].toInt(), 6);
}

void TestCliTrajectory::gridIsReproducibleFromItsSeed() {
    const QString a = freshProject("seed-a"), b = freshProject("seed-b"), c = freshProject("seed-c");
    for (const QString& p : {a, b})
        QCOMPARE(run({"trajectory", p, "--generate", "grid", "--count", "4", "--move", "slide", "--seed", "9"}).exitCode, 0);
    QCOMPARE(run({"trajectory", c, "--generate", "grid", "--count", "4", "--move", "slide", "--seed", "10"}).exitCode, 0);
    const auto ta = sf::loadProject(a.toStdString()).trajectories;
    QCOMPARE(ta, sf::loadProject(b.toStdString()).trajectories);
    QVERIFY(ta != sf::loadProject(c.toStdString()).trajectories);
}

void TestCliTrajectory::keyframesAndTracksAreSampledAtTheTimeStep() {
    const QString project = freshProject("tracks");
    const QString keys = file("keys.csv", "t,x,y,z\n0,0,0,0.1\n0.05,0,0,0.09\n0.1,0.01,0,0.08\n");
    Result r = run({"trajectory", project, "--keyframes", keys, "--interpolation", "linear", "--json"});
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(r.json["frames"].toInt(), 11); // 0.1 s at the default 0.01 s step
    QCOMPARE(r.json["added"].toArray().first().toString(), QString("keys"));
    r = run({"trajectory", project, "--csv", keys, "--json"}); // the same name again: made unique
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(r.json["added"].toArray().first().toString(), QString("keys-2"));
    const sf::Project p = sf::loadProject(project.toStdString());
    QCOMPARE(p.trajectories[0].source, sf::TrajectorySource::Keyframes);
    QCOMPARE(p.trajectories[0].keyframes.keyframes.size(), std::size_t(3)); // kept, to edit again
    QCOMPARE(p.trajectories[1].source, sf::TrajectorySource::Imported);
    QVERIFY(p.trajectories[1].keyframes.keyframes.empty());
    QVERIFY((p.trajectories[0].poses[5].position - Eigen::Vector3d(0, 0, 0.09)).norm() < 1e-12);
}

void TestCliTrajectory::listAndRemove() {
    const QString project = freshProject("list");
    QCOMPARE(run({"trajectory", project, "--generate", "grid", "--count", "3"}).exitCode, 0);
    Result r = run({"trajectory", project, "--list", "--json"});
    QCOMPARE(r.exitCode, 0);
    const QJsonArray list = r.json["list"].toArray();
    QCOMPARE(list.size(), 3);
    QCOMPARE(list[1].toObject()["name"].toString(), QString("grid-02"));
    QCOMPARE(list[1].toObject()["role"].toString(), QString("training"));
    QCOMPARE(list[1].toObject()["source"].toString(), QString("generated"));
    r = run({"trajectory", project, "--remove", "grid-02", "--json"});
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(r.json["trajectories"].toInt(), 2);
    QCOMPARE(sf::loadProject(project.toStdString()).trajectories[1].name, std::string("grid-03"));
}

// A stored trajectory's tool is the one simulate uses, unless --radius says.
void TestCliTrajectory::storedToolRadiusIsUsed() {
    const QString project = freshProject("radius");
    QCOMPARE(run({"grid", project, "--cells", "4", "--support", "bottom"}).exitCode, 0);
    QCOMPARE(run({"trajectory", project, "--generate", "press", "--radius", "0.05", "--frames", "20"}).exitCode, 0);
    Result r = run({"simulate", project, "--trajectory", "top-press", "--settle", "0", "--json"});
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(r.json["tool_radius"].toDouble(), 0.05);
    r = run({"simulate", project, "--trajectory", "top-press", "--radius", "0.07", "--settle", "0", "--json"});
    QCOMPARE(r.json["tool_radius"].toDouble(), 0.07);
}

void TestCliTrajectory::scriptAddsWhatItEmits() {
    const QString project = freshProject("script");
    const QString script = file("two.js", "var p = sample('up', 2, 3);\n"
                                          "press(p[0], 0.1, 1); emit('scripted');\n"
                                          "slide(p[1], 0.1, 1, 2); emit('scripted');\n"
                                          "log('two moves');\n");
    const Result r = run({"trajectory", project, "--script", script, "--test", "--json"});
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(r.json["added"].toArray(), (QJsonArray{"scripted", "scripted-2"}));
    QCOMPARE(r.json["test_trajectories"].toInt(), 2);
    QVERIFY2(r.err.contains("two.js: two moves"), r.err.constData());
    const sf::Project p = sf::loadProject(project.toStdString());
    QCOMPARE(p.trajectories[0].source, sf::TrajectorySource::Script);
    QCOMPARE(p.trajectories[0].sourceDetail, std::string("two.js"));
    QCOMPARE(p.trajectories[0].frameCount(), 100);
}

void TestCliTrajectory::badRequestsExitTwoAndKeepTheProject_data() {
    QTest::addColumn<QStringList>("options");
    QTest::addColumn<QString>("message");
    const QString word = file("word.csv", "0,0,0,0\n0.1,0,0,0\n0.2,0,zero,0\n");
    const QString back = file("back.csv", "t,x,y,z\n0,0,0,0\n0.1,0,0,0\n0.05,0,0,0\n");
    QTest::newRow("csv word") << QStringList{"--csv", word} << "word.csv line 3: column 3";
    QTest::newRow("csv time back") << QStringList{"--csv", back} << "back.csv line 4";
    QTest::newRow("csv missing") << QStringList{"--csv", dir_.filePath("none.csv")} << "none.csv";
    QTest::newRow("two sources") << QStringList{"--generate", "press", "--list"} << "choose one";
    QTest::newRow("no source") << QStringList{} << "choose one";
    QTest::newRow("generator") << QStringList{"--generate", "poke"} << "'poke' is neither press nor slide";
    QTest::newRow("region") << QStringList{"--generate", "grid", "--region", "box:1,2"} << "--region";
    QTest::newRow("empty region") << QStringList{"--generate", "grid", "--region", "box:9,9,9,10,10,10"}
                                  << "holds no skin";
    QTest::newRow("count 0") << QStringList{"--generate", "grid", "--count", "0"} << "--count";
    QTest::newRow("count half") << QStringList{"--generate", "grid", "--count", "2.5"} << "--count";
    QTest::newRow("depth 1") << QStringList{"--generate", "grid", "--depth", "1"} << "--depth";
    QTest::newRow("seed negative") << QStringList{"--generate", "grid", "--seed", "-1"} << "--seed";
    QTest::newRow("region for press") << QStringList{"--generate", "press", "--region", "all"} << "--region";
    QTest::newRow("depth for csv") << QStringList{"--csv", word, "--depth", "0.1"} << "--depth";
    QTest::newRow("remove unknown") << QStringList{"--remove", "nothing"} << "'nothing'";
    QTest::newRow("named press") << QStringList{"--generate", "grid", "--name", "press"} << "generates one anew";
    QTest::newRow("file named press") << QStringList{"--csv", file("press.csv", "0,0,0,0\n1,0,0,0\n")}
                                      << "generates one anew";
    QTest::newRow("interpolation") << QStringList{"--keyframes", back, "--interpolation", "cubic"} << "--interpolation";
    QTest::newRow("script syntax") << QStringList{"--script", file("syntax.js", "var a = 1;\nvar b = a +;\n")}
                                   << "syntax.js:2:12: SyntaxError";
    QTest::newRow("script runtime") << QStringList{"--script", file("runtime.js", "moveTo([0,0,9], 0);\n  nosuch();\n")}
                                    << "runtime.js:2:3: ReferenceError";
    QTest::newRow("script timeout") << QStringList{"--script", file("loop.js", "moveTo([0,0,9], 0); moveTo([0,0,8], 1); emit('x');\nfor (;;) {}\n"),
                                                   "--time-limit", "0.3"}
                                    << "loop.js: interrupted: it ran longer than the time limit of 0.3 s";
    QTest::newRow("script missing") << QStringList{"--script", dir_.filePath("none.js")} << "none.js";
    QTest::newRow("time limit without script") << QStringList{"--generate", "press", "--time-limit", "1"} << "--time-limit";
}

void TestCliTrajectory::badRequestsExitTwoAndKeepTheProject() {
    QFETCH(QStringList, options);
    QFETCH(QString, message);
    const QString project = freshProject("bad");
    QCOMPARE(run({"trajectory", project, "--generate", "grid", "--count", "2"}).exitCode, 0);
    const QByteArray before = sf::test::fileDigest(project);
    const Result r = run(QStringList{"trajectory", project} + options);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(message.toUtf8()), r.err.constData());
    QCOMPARE(sf::test::fileDigest(project), before);
}

QTEST_GUILESS_MAIN(TestCliTrajectory)
#include "tst_cli_trajectory.moc"
