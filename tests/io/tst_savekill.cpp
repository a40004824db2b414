// The kill test: a process saving a large project is killed (SIGKILL)
// at random moments, over and over, and every time the file on disk opens and
// holds one whole generation: the old one or the new one, never a mixture.

#include "common/Error.h"
#include "io/ProjectFile.h"

#include <QDir>
#include <QElapsedTimer>
#include <QProcess>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>
#include <csignal>
#include <optional>

namespace {

using Qt::StringLiterals::operator""_s;

constexpr int kKills = 120;

// What the writer reported before it died: the last save it began and the last
// it finished (-1: none).
struct WriterLog {
    long begun = -1;
    long done = -1;
};

WriterLog parseLog(const QByteArray& output) {
    WriterLog log;
    for (const QByteArray& line : output.split('\n')) {
        const QList<QByteArray> words = line.split(' ');
        if (words.size() != 2)
            continue;
        (words[0] == "begin" ? log.begun : log.done) = words[1].toLong();
    }
    return log;
}

// The generation `project` claims by its name if its content agrees, exactly,
// with that generation of `zero` (see savekill_writer.cpp).
std::optional<long> generationOf(const sf::Project& project, const sf::Project& zero) {
    const QString name = QString::fromStdString(project.name);
    bool ok = name.startsWith("gen-");
    const long g = ok ? name.sliced(4).toLong(&ok) : 0;
    if (!ok || project.skin.triangles != zero.skin.triangles ||
        project.skin.positions.size() != zero.skin.positions.size() ||
        project.skinSource.repair.inputTriangles != std::size_t(g))
        return std::nullopt;
    for (std::size_t i = 0; i < zero.skin.positions.size(); ++i) {
        const Eigen::Vector3d& z = zero.skin.positions[i];
        if (project.skin.positions[i] != Eigen::Vector3d(z.x(), z.y(), z.z() + double(g)))
            return std::nullopt;
    }
    return g;
}

} // namespace

class TestSaveKill : public QObject {
    Q_OBJECT

private slots:
    void killedSavesLeaveAWholeGeneration();
};

void TestSaveKill::killedSavesLeaveAWholeGeneration() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath("project.sfproj");

    // Generation 0, saved to the end, is the reference and the first old file;
    // its duration (start-up and one save) scales the kill delays.
    QElapsedTimer timer;
    timer.start();
    QProcess first;
    first.start(SAVEKILL_WRITER, {path, "0", "1"});
    QVERIFY(first.waitForFinished());
    QVERIFY2(first.exitCode() == 0, first.readAllStandardError().constData());
    const int maxDelayMs = int(2 * timer.elapsed()) + 1;
    const sf::Project zero = sf::loadProject(path.toStdString());
    QCOMPARE(generationOf(zero, zero), 0);

    const quint32 seed = QRandomGenerator::global()->generate();
    QRandomGenerator rng(seed);
    long onDisk = 0;
    int killedInSave = 0;
    timer.restart();
    for (int kill = 0; kill < kKills; ++kill) {
        QProcess writer;
        writer.start(SAVEKILL_WRITER, {path, QString::number(onDisk + 1)});
        QVERIFY(writer.waitForStarted());
        QVERIFY2(!writer.waitForFinished(rng.bounded(maxDelayMs)),
                 writer.readAllStandardError().constData());
        ::kill(pid_t(writer.processId()), SIGKILL);
        QVERIFY(writer.waitForFinished());
        const WriterLog log = parseLog(writer.readAllStandardOutput());

        std::optional<long> g;
        try {
            g = generationOf(sf::loadProject(path.toStdString()), zero);
        } catch (const sf::ProjectFormatError& e) {
            QFAIL(qPrintable(
                u"kill %1 (seed %2) left a broken file: %3"_s.arg(kill).arg(seed).arg(e.what())));
        }
        QVERIFY2(g,
                 qPrintable(u"kill %1 (seed %2): a mixture of generations"_s.arg(kill).arg(seed)));
        // The old file is the last finished save; the new one is the save in
        // progress, which may have got past its rename before the kill.
        const long old = log.done >= 0 ? log.done : onDisk;
        QVERIFY2(
            *g == old || *g == log.begun,
            qPrintable(u"kill %1 (seed %2): generation %3 on disk, expected %4 or %5"_s.arg(kill)
                           .arg(seed)
                           .arg(*g)
                           .arg(old)
                           .arg(log.begun)));
        killedInSave += log.begun > log.done;
        onDisk = *g;
    }

    // QSaveFile names its temporary file only for the instant of the rename, so
    // a kill rarely leaves one; those it leaves are never cleaned up.
    QStringList strays = QDir(dir.path()).entryList(QDir::Files | QDir::Hidden);
    strays.removeOne("project.sfproj");
    qInfo("%d kills in %.1f s (seed %u, delays 0-%d ms), %d during a save, %ld generations saved, "
          "%lld stray temporary files %s",
          kKills, timer.elapsed() / 1000.0, seed, maxDelayMs, killedInSave, onDisk,
          qint64(strays.size()), qPrintable(strays.join(' ')));
    for (const QString& stray : strays)
        QVERIFY2(stray.startsWith("project.sfproj."), qPrintable(stray));
    QVERIFY2(killedInSave >= kKills / 4, "too few kills landed during a save");
}

QTEST_GUILESS_MAIN(TestSaveKill)
#include "tst_savekill.moc"
