// stampforge-cli train: the contract fields (examples, skipped, data_bytes,
// train_s, threads, failed_frames, trajectories), the same project bytes with
// --threads 1 and 2, --resume keeping what is current, show reporting the
// examples and stamps and whether they are stale, shards merged to the same
// project bytes as one run, and exit status 2 with the project unchanged for
// a project that cannot train and for a bad part.
#include "CliRunner.h"
#include "io/ProjectFile.h"

#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QtTest>

class TestCliTrain : public QObject {
    Q_OBJECT

private:
    using Result = sf::test::CliResult;
    static Result run(const QStringList& args) { return sf::test::runCli(args, 300000); }
    QTemporaryDir dir_;
    QString ready_; // the capsule with grids (held at its bottom) and two short presses
    QString copyOf(const QString& from, const QString& name) {
        const QString path = dir_.filePath(name + ".sfproj");
        QFile::remove(path);
        QFile::copy(from, path);
        return path;
    }
    static QByteArray bytes(const QString& path) {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }

private slots:
    void initTestCase();
    void trainReportsTheContractFields();
    void threadCountDoesNotChangeTheProject();
    void resumeKeepsWhatIsCurrent();
    void projectsThatCannotTrainAreRefused();
    void shardsMergeToTheSingleRun();
};

void TestCliTrain::initTestCase() {
    QVERIFY(dir_.isValid());
    ready_ = dir_.filePath("ready.sfproj");
    QCOMPARE(run({"new", ready_, "--mesh", STAMPFORGE_SOURCE_DIR "/resources/samples/bumpy-capsule.obj"}).exitCode, 0);
    QCOMPARE(run({"grid", ready_, "--cells", "5", "--accurate-cells", "10", "--support", "bottom"}).exitCode, 0);
    QCOMPARE(run({"trajectory", ready_, "--generate", "grid", "--count", "2", "--frames", "40"}).exitCode, 0);
    QCOMPARE(run({"trajectory", ready_, "--generate", "press", "--frames", "40", "--test"}).exitCode, 0);
}

void TestCliTrain::trainReportsTheContractFields() {
    const QString project = copyOf(ready_, "fields");
    const Result r = run({"train", project, "--json"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.json["examples"].toInt() > 0);
    QVERIFY(r.json.contains("skipped"));
    QVERIFY(r.json["data_bytes"].toInteger() > 0);
    QVERIFY(r.json["train_s"].toDouble() > 0.0);
    QVERIFY(r.json["threads"].toInt() >= 1);
    QCOMPARE(r.json["failed_frames"].toInt(), 0);
    QCOMPARE(r.json["trained_trajectories"].toInt(), 2); // the test press is held out
    const QJsonArray list = r.json["trajectories"].toArray();
    QCOMPARE(list.size(), 2);
    int examples = 0;
    for (const auto& t : list) {
        QVERIFY(t.toObject()["contact_frames"].toInt() > 0);
        QVERIFY(t.toObject()["near_share"].toDouble() > 0.0);
        QVERIFY(t.toObject()["kinetic_over_elastic_max"].toDouble() <= 0.25);
        examples += t.toObject()["examples"].toInt();
    }
    QCOMPARE(examples, r.json["examples"].toInt());
    const Result show = run({"show", project, "--json"});
    QCOMPARE(show.json["examples"].toInt(), r.json["examples"].toInt());
    QCOMPARE(r.json["stamps"].toInt(), r.json["examples"].toInt()); // one each
    QCOMPARE(show.json["stamps"].toInt(), r.json["stamps"].toInt());
    QCOMPARE(show.json["trained_trajectories"].toInt(), 2);
    QCOMPARE(show.json["test_trajectories"].toInt(), 1);
    QCOMPARE(show.json["training_stale"].toBool(), false);
    // A new material makes it stale (kept until trained again).
    QCOMPARE(run({"grid", project, "--cells", "5", "--accurate-cells", "10", "--support", "bottom",
                  "--youngs-modulus", "45000"}).exitCode, 0);
    const Result after = run({"show", project, "--json"});
    QCOMPARE(after.json["training_stale"].toBool(), true);
    QCOMPARE(after.json["examples"].toInt(), r.json["examples"].toInt());
}

void TestCliTrain::threadCountDoesNotChangeTheProject() {
    const QString one = copyOf(ready_, "one"), two = copyOf(ready_, "two");
    const Result r1 = run({"train", one, "--threads", "1", "--json"});
    const Result r2 = run({"train", two, "--threads", "2", "--json"});
    QCOMPARE(r1.exitCode, 0);
    QCOMPARE(r2.exitCode, 0);
    QCOMPARE(r1.json["threads"].toInt(), 1);
    QCOMPARE(r2.json["threads"].toInt(), 2);
    QCOMPARE(r1.json["data_bytes"].toInteger(), r2.json["data_bytes"].toInteger());
    QCOMPARE(bytes(one), bytes(two));
}

void TestCliTrain::resumeKeepsWhatIsCurrent() {
    const QString project = copyOf(ready_, "resume");
    QCOMPARE(run({"train", project}).exitCode, 0);
    const QByteArray first = bytes(project);
    Result r = run({"train", project, "--resume", "--json"});
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(r.json["reused_trajectories"].toInt(), 2);
    QCOMPARE(r.json["trained_trajectories"].toInt(), 0);
    QCOMPARE(bytes(project), first);
    // A third press: only it is trained.
    QCOMPARE(run({"trajectory", project, "--generate", "grid", "--count", "1", "--seed", "5", "--frames", "40"}).exitCode, 0);
    r = run({"train", project, "--resume", "--json"});
    QCOMPARE(r.json["reused_trajectories"].toInt(), 2);
    QCOMPARE(r.json["trained_trajectories"].toInt(), 1);
}

void TestCliTrain::projectsThatCannotTrainAreRefused() {
    const QString bare = dir_.filePath("bare.sfproj");
    QCOMPARE(run({"new", bare, "--mesh", STAMPFORGE_SOURCE_DIR "/resources/samples/bumpy-capsule.obj"}).exitCode, 0);
    QByteArray before = sf::test::fileDigest(bare);
    Result r = run({"train", bare});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("no accurate grid"), r.err.constData());
    QCOMPARE(sf::test::fileDigest(bare), before);
    const QString untrained = copyOf(ready_, "untrained");
    for (const char* name : {"grid-01", "grid-02"})
        QCOMPARE(run({"trajectory", untrained, "--remove", name}).exitCode, 0);
    before = sf::test::fileDigest(untrained);
    r = run({"train", untrained});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("no training trajectory"), r.err.constData());
    QCOMPARE(sf::test::fileDigest(untrained), before);
    r = run({"train", copyOf(ready_, "every0"), "--every", "0"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--every"), r.err.constData());
}

// Two trajectories in three shards (one part trains nothing): merged in any
// order, the project file is the one a single run writes, byte for byte; a
// missing, corrupt or foreign part is refused and the project kept.
void TestCliTrain::shardsMergeToTheSingleRun() {
    const QString single = copyOf(ready_, "single");
    QCOMPARE(run({"train", single, "--json"}).exitCode, 0);
    const QString project = copyOf(ready_, "sharded");
    QStringList parts;
    for (int k = 0; k < 3; ++k) {
        const QString part = dir_.filePath(QString("part%1.sfproj").arg(k));
        const Result r = run({"train", project, "--shard", QString("%1/3").arg(k), "--out", part, "--json"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.json["shard"].toString(), QString("%1/3").arg(k));
        QCOMPARE(r.json["trained_trajectories"].toInt(), k < 2 ? 1 : 0);
        parts.append(part);
    }
    const QByteArray before = bytes(project);
    const auto refused = [&](const QStringList& given, const char* reason) {
        const Result r = run(QStringList{"merge", project} + given);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(reason), r.err.constData());
        QCOMPARE(bytes(project), before);
    };
    refused({parts[0], parts[2]}, "shard 1 of 3 is missing");
    refused({parts[0], parts[0], parts[1], parts[2]}, "are both shard 0/3");
    refused({single}, "not a part of a sharded");
    const QString corrupt = dir_.filePath("corrupt.sfproj");
    {
        QByteArray b = bytes(parts[1]);
        b[b.size() / 2] = char(b[b.size() / 2] ^ 0x40);
        QFile f(corrupt);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(b);
    }
    refused({parts[0], corrupt, parts[2]}, "corrupt.sfproj");
    const QString other = copyOf(ready_, "other");
    QCOMPARE(run({"grid", other, "--cells", "5", "--accurate-cells", "10", "--support", "bottom",
                  "--youngs-modulus", "45000"}).exitCode, 0);
    const Result foreign = run({"merge", other, parts[0], parts[1], parts[2]});
    QCOMPARE(foreign.exitCode, 2);
    QVERIFY2(foreign.err.contains("another set-up"), foreign.err.constData());

    const Result merged = run({"merge", project, parts[2], parts[0], parts[1], "--json"});
    QCOMPARE(merged.exitCode, 0);
    QCOMPARE(merged.json["parts"].toInt(), 3);
    QVERIFY(merged.json["stamps"].toInt() > 0);
    QCOMPARE(bytes(project), bytes(single));
}

QTEST_GUILESS_MAIN(TestCliTrain)
#include "tst_cli_train.moc"
