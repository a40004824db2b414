// The .sfproj file: exact round trips, compactness, the documented layout, and
// refusal (with a reason naming the file, never a crash) of every broken file.
// The test frames payloads itself, from docs/project-format.md, so that files
// with a valid checksum but a malformed payload can be built.

#include "EnvelopeFixtures.h"

#include "common/Error.h"
#include "io/ProjectFile.h"

#include <QCborArray>
#include <QCborMap>
#include <QCborStreamWriter>
#include <QCborValue>
#include <QCryptographicHash>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>
#include <QtEndian>
#include <bit>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <limits>
#include <linux/fs.h>
#include <memory>
#include <numbers>
#include <optional>
#include <sys/ioctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

Q_DECLARE_METATYPE(sf::Project)

namespace {

using Qt::StringLiterals::operator""_L1;
using Qt::StringLiterals::operator""_s;

using sf::test::frame;
using sf::test::kChecksumSize;
using sf::test::kHeaderSize;
using sf::test::payloadOf;

sf::Project quadProject() {
    sf::Project p;
    p.name = "quad";
    p.skin.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    p.skin.triangles = {{0, 1, 2}, {0, 2, 3}};
    p.skinSource = {"quad.obj", "obj", {}};
    p.skinSource.repair.inputVertices = 6;
    p.skinSource.repair.weldedVertices = 2;
    return p;
}

// A wavy (n+1) x (n+1) grid: 2 n^2 triangles, like a scanned surface patch.
sf::Project gridProject(int n) {
    sf::Project p;
    p.name = "grid " + std::to_string(n);
    for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i)
            p.skin.positions.emplace_back(i * 0.01, j * 0.01, 0.05 * std::sin(i * 0.3 + j * 0.2));
    }
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            const int v = j * (n + 1) + i;
            p.skin.triangles.push_back({v, v + 1, v + n + 2});
            p.skin.triangles.push_back({v, v + n + 2, v + n + 1});
        }
    }
    return p;
}

// Every finite bit pattern is equally likely: denormals, -0.0, huge and tiny.
double randomFiniteDouble(QRandomGenerator& rng) {
    for (;;) {
        const double d = std::bit_cast<double>(rng.generate64());
        if (std::isfinite(d))
            return d;
    }
}

sf::Project randomProject(int vertices, int triangles, quint32 seed) {
    QRandomGenerator rng(seed);
    sf::Project p;
    p.name = "random " + std::to_string(seed);
    for (int i = 0; i < vertices; ++i)
        p.skin.positions.emplace_back(randomFiniteDouble(rng), randomFiniteDouble(rng),
                                      randomFiniteDouble(rng));
    for (int t = 0; t < triangles; ++t)
        p.skin.triangles.push_back(
            {rng.bounded(vertices), rng.bounded(vertices), rng.bounded(vertices)});
    return p;
}

// operator== says -0.0 == 0.0; an exact round trip must keep the bits too.
bool bitwiseEqual(const sf::Project& a, const sf::Project& b) {
    const auto& pa = a.skin.positions;
    const auto& pb = b.skin.positions;
    return a == b && pa.size() == pb.size() &&
           (pa.empty() || std::memcmp(pa.data(), pb.data(), pa.size() * sizeof(pa[0])) == 0);
}

QByteArray readBytes(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// A new file each time: ext4 flushes a file truncated and rewritten on close,
// which would make the thousands of rewrites here wait on the disk.
void writeBytes(const QString& path, const QByteArray& bytes) {
    QFile::remove(path);
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QCOMPARE(f.write(bytes), bytes.size());
}

std::optional<sf::ProjectFormatError> loadError(const std::string& path) {
    try {
        sf::loadProject(path);
    } catch (const sf::ProjectFormatError& e) {
        return e;
    }
    return std::nullopt;
}

bool contains(const std::string& text, const char* part) {
    return text.find(part) != std::string::npos;
}

// Root ignores permission bits, so for root the folder is made immutable too.
class ReadOnlyFolder {
public:
    explicit ReadOnlyFolder(const QString& path) : path_(QFile::encodeName(path)) {
        ::chmod(path_.constData(), 0555);
        ok_ = ::geteuid() != 0 || setImmutable(true);
    }
    ~ReadOnlyFolder() {
        if (::geteuid() == 0)
            setImmutable(false);
        ::chmod(path_.constData(), 0755);
    }
    bool ok() const { return ok_; }

private:
    bool setImmutable(bool on) {
        const int fd = ::open(path_.constData(), O_RDONLY | O_DIRECTORY);
        int flags = 0;
        bool done = fd >= 0 && ::ioctl(fd, FS_IOC_GETFLAGS, &flags) == 0;
        flags = on ? flags | FS_IMMUTABLE_FL : flags & ~FS_IMMUTABLE_FL;
        done = done && ::ioctl(fd, FS_IOC_SETFLAGS, &flags) == 0;
        if (fd >= 0)
            ::close(fd);
        return done;
    }

    QByteArray path_;
    bool ok_ = false;
};

// Files beyond `limit` bytes fail with EFBIG, as a full disk fails with ENOSPC.
class FileSizeLimit {
public:
    explicit FileSizeLimit(rlim_t limit) {
        oldHandler_ = std::signal(SIGXFSZ, SIG_IGN);
        ::getrlimit(RLIMIT_FSIZE, &old_);
        const rlimit small{limit, old_.rlim_max};
        ::setrlimit(RLIMIT_FSIZE, &small);
    }
    ~FileSizeLimit() {
        ::setrlimit(RLIMIT_FSIZE, &old_);
        std::signal(SIGXFSZ, oldHandler_);
    }

private:
    rlimit old_{};
    void (*oldHandler_)(int) = nullptr;
};

} // namespace

class TestProjectFile : public QObject {
    Q_OBJECT

private:
    QTemporaryDir dataDir_;              // for the _data() functions, which run before init()
    std::unique_ptr<QTemporaryDir> dir_; // a fresh one for each test
    std::string path(const QString& name) const { return dir_->filePath(name).toStdString(); }
    QString qpath(const QString& name) const { return dir_->filePath(name); }
    QCborMap quadPayload();
    QByteArray withField(const QString& section, const QString& key, const QCborValue& value);
    QByteArray withoutField(const QString& section, const QString& key);
    void addMalformedRow(const char* name, const QByteArray& payload, const char* reason);

private slots:
    void init() {
        dir_ = std::make_unique<QTemporaryDir>();
        QVERIFY(dir_->isValid());
    }

    void roundTripIsExact_data();
    void roundTripIsExact();
    void savingTwiceGivesIdenticalBytes();
    void saveReplacesTheOldFile();
    void unicodePathWorks();
    void saveThroughSymlinkReplacesTarget();
    void fileIsCompact_data();
    void fileIsCompact();
    void fileLayoutIsAsDocumented();

    void truncatedFileIsRefused_data();
    void truncatedFileIsRefused();
    void flippedByteIsRefused_data();
    void flippedByteIsRefused();
    void wrongSignatureIsRefused_data();
    void wrongSignatureIsRefused();
    void newerVersionIsRefused_data();
    void newerVersionIsRefused();
    void badEnvelopeIsRefused_data();
    void badEnvelopeIsRefused();
    void malformedPayloadIsRefused_data();
    void malformedPayloadIsRefused();
    void optionalAdditionsAreIgnored();
    void fileWithoutUpAxisOpensAsPlusZ();
    void unreadablePathIsRefused_data();
    void unreadablePathIsRefused();

    void saveIntoMissingFolderFails();
    void saveIntoReadOnlyFolderKeepsOldFile();
    void saveThatRunsOutOfSpaceKeepsOldFile();
    void unsavableProjectIsRefused_data();
    void unsavableProjectIsRefused();
};

void TestProjectFile::roundTripIsExact_data() {
    QTest::addColumn<sf::Project>("project");
    QTest::newRow("empty project") << sf::Project{};
    QTest::newRow("quad") << quadProject();
    sf::Project extremes = quadProject();
    constexpr double kDenormal = std::numeric_limits<double>::denorm_min();
    extremes.skin.positions = {{1e-300, -0.0, 1e300},
                               {kDenormal, -kDenormal, std::numeric_limits<double>::max()},
                               {std::numeric_limits<double>::lowest(), -1e-310, 0.1},
                               {std::numeric_limits<double>::min(), 1.0 / 3.0, -std::numbers::pi}};
    QTest::newRow("extreme values") << extremes;
    QTest::newRow("random bit patterns") << randomProject(3000, 6000, 7);
    sf::Project unnamed = quadProject();
    unnamed.name.clear();
    unnamed.skinSource = {};
    QTest::newRow("empty texts") << unnamed;
    sf::Project unicode = quadProject();
    unicode.name = "Ünïcödé 日本語 🦊";
    unicode.skinSource.fileName = "ハンド.obj";
    QTest::newRow("unicode texts") << unicode;
    sf::Project control = quadProject();
    control.name = std::string("nul\0and\nnewline", 15);
    QTest::newRow("control characters") << control;
    sf::Project repaired = quadProject();
    repaired.skinSource.repair = {1, 2, 3, 4, 5, 6, 7, 8, std::size_t(1) << 53};
    QTest::newRow("repair counts") << repaired;
    QTest::newRow("large mesh") << gridProject(300);
    for (sf::UpAxis up : {sf::UpAxis::PlusY, sf::UpAxis::MinusX, sf::UpAxis::MinusZ}) {
        sf::Project turned = quadProject();
        turned.up = up;
        QTest::newRow(("up " + sf::formatUpAxis(up)).c_str()) << turned;
    }
    for (const sf::SkinRecipe& recipe : {sf::SkinRecipe{sf::SkinMethod::Loop, 2, 0.0, 0},
                                         sf::SkinRecipe{sf::SkinMethod::Sqrt3, 1, 0.0, 0},
                                         sf::SkinRecipe{sf::SkinMethod::EdgeLength, 0, 0.1 / 3, 0},
                                         sf::SkinRecipe{sf::SkinMethod::Decimate, 0, 0.0, 3}}) {
        sf::Project built = gridProject(4);
        built.importedMesh = quadProject().skin;
        built.skinRecipe = recipe;
        QTest::addRow("skin built by %s", sf::skinMethodName(recipe.method)) << built;
    }
}

void TestProjectFile::roundTripIsExact() {
    QFETCH(sf::Project, project);
    sf::saveProject(project, path("p.sfproj"));
    const sf::Project loaded = sf::loadProject(path("p.sfproj"));
    QVERIFY(bitwiseEqual(loaded, project));
}

void TestProjectFile::savingTwiceGivesIdenticalBytes() {
    const sf::Project project = randomProject(500, 900, 3);
    sf::saveProject(project, path("a.sfproj"));
    sf::saveProject(project, path("b.sfproj"));
    QCOMPARE(readBytes(qpath("a.sfproj")), readBytes(qpath("b.sfproj")));
}

void TestProjectFile::saveReplacesTheOldFile() {
    sf::saveProject(randomProject(100, 100, 1), path("p.sfproj"));
    const sf::Project second = quadProject();
    sf::saveProject(second, path("p.sfproj"));
    QVERIFY(bitwiseEqual(sf::loadProject(path("p.sfproj")), second));
    QCOMPARE(QDir(dir_->path()).entryList(QDir::Files), QStringList{"p.sfproj"});
}

void TestProjectFile::unicodePathWorks() {
    const std::string p = path(u"Projekt ü 日本 🦊.sfproj"_s);
    sf::saveProject(quadProject(), p);
    QVERIFY(sf::loadProject(p) == quadProject());
}

void TestProjectFile::saveThroughSymlinkReplacesTarget() {
    QVERIFY(QDir(dir_->path()).mkdir("real"));
    sf::saveProject(randomProject(10, 10, 5), path("real/p.sfproj"));
    QVERIFY(QFile::link(qpath("real/p.sfproj"), qpath("link.sfproj")));
    sf::saveProject(quadProject(), path("link.sfproj"));
    QVERIFY(QFileInfo(qpath("link.sfproj")).isSymLink());
    QVERIFY(bitwiseEqual(sf::loadProject(path("real/p.sfproj")), quadProject()));
}

void TestProjectFile::fileIsCompact_data() {
    QTest::addColumn<int>("gridSize");
    QTest::newRow("10K triangles") << 71;
    QTest::newRow("100K triangles") << 224;
}

void TestProjectFile::fileIsCompact() {
    QFETCH(int, gridSize);
    const sf::Project project = gridProject(gridSize);
    QElapsedTimer timer;
    timer.start();
    sf::saveProject(project, path("p.sfproj"));
    const double saveMs = timer.nsecsElapsed() / 1e6;
    timer.restart();
    QVERIFY(sf::loadProject(path("p.sfproj")) == project);
    const double loadMs = timer.nsecsElapsed() / 1e6;
    const qint64 size = QFileInfo(qpath("p.sfproj")).size();
    const qint64 arrays =
        qint64(24 * project.skin.positions.size() + 12 * project.skin.triangles.size());
    qInfo("%zu vertices, %zu triangles: %lld bytes (arrays %lld), save %.1f ms, load %.1f ms",
          project.skin.positions.size(), project.skin.triangles.size(), size, arrays, saveMs,
          loadMs);
    QVERIFY(size >= arrays);
    QVERIFY2(size <= arrays + 1024, "more than 1 KiB beyond the packed arrays");
}

void TestProjectFile::fileLayoutIsAsDocumented() {
    const sf::Project project = quadProject();
    sf::saveProject(project, path("p.sfproj"));
    const QByteArray file = readBytes(qpath("p.sfproj"));
    QCOMPARE(file.left(8), QByteArray("SFPROJ\r\n"));
    QCOMPARE(qFromLittleEndian<quint32>(file.constData() + 8), sf::kProjectFormatVersion);
    QCOMPARE(qFromLittleEndian<quint32>(file.constData() + 12), 0u);
    const quint64 length = qFromLittleEndian<quint64>(file.constData() + 16);
    QCOMPARE(qint64(length), file.size() - kHeaderSize - kChecksumSize);
    QCOMPARE(file.right(kChecksumSize), QCryptographicHash::hash(file.chopped(kChecksumSize),
                                                                 QCryptographicHash::Blake2b_256));

    const QCborMap payload = payloadOf(file);
    // No coarse grid yet, so no "coarse" section; the probe and trajectory
    // sections are always written (tst_stagesections covers their contents).
    QCOMPARE(payload.keys(), (QList<QCborValue>{"meta"_L1, "skin"_L1, "skin_source"_L1,
                                                "probe"_L1, "trajectories"_L1}));
    const QCborMap skin = payload.value("skin"_L1).toMap();
    QCOMPARE(skin.value("vertex_count"_L1).toInteger(), qint64(4));
    QCOMPARE(skin.value("triangle_count"_L1).toInteger(), qint64(2));
    const QByteArray positions = skin.value("positions"_L1).toByteArray();
    QCOMPARE(qFromLittleEndian<double>(positions.constData() + 3 * 8), 1.0); // vertex 1's x
    const QByteArray triangles = skin.value("triangles"_L1).toByteArray();
    QCOMPARE(qFromLittleEndian<quint32>(triangles.constData() + 5 * 4), 3u); // triangle 1's c
    QCOMPARE(payload.value("meta"_L1).toMap().value("name"_L1).toString(), u"quad"_s);
}

void TestProjectFile::truncatedFileIsRefused_data() {
    QTest::addColumn<sf::Project>("project");
    QTest::addColumn<int>("step");
    QTest::newRow("small file, every length") << quadProject() << 1;
    QTest::newRow("large file, spread of lengths") << gridProject(100) << 4099;
}

void TestProjectFile::truncatedFileIsRefused() {
    QFETCH(sf::Project, project);
    QFETCH(int, step);
    sf::saveProject(project, path("whole.sfproj"));
    const QByteArray whole = readBytes(qpath("whole.sfproj"));
    QList<qsizetype> lengths;
    for (qsizetype n = 0; n < whole.size(); n += step)
        lengths << n;
    for (qsizetype n = 1; n <= kHeaderSize + 1; ++n)
        lengths << n << whole.size() - n; // inside the header and inside the checksum
    for (qsizetype n : lengths) {
        writeBytes(qpath("cut.sfproj"), whole.left(n));
        const auto error = loadError(path("cut.sfproj"));
        QVERIFY2(error, qPrintable(u"loaded when cut to %1 bytes"_s.arg(n)));
        QVERIFY2(contains(error->reason(), n == 0 ? "empty" : "truncated"), error->what());
    }
}

void TestProjectFile::flippedByteIsRefused_data() {
    QTest::addColumn<sf::Project>("project");
    QTest::addColumn<int>("step");
    QTest::newRow("small file, every byte") << quadProject() << 1;
    QTest::newRow("large file, spread of bytes") << gridProject(100) << 3989;
}

void TestProjectFile::flippedByteIsRefused() {
    QFETCH(sf::Project, project);
    QFETCH(int, step);
    sf::saveProject(project, path("good.sfproj"));
    const QByteArray good = readBytes(qpath("good.sfproj"));
    for (qsizetype i = 0; i < good.size(); i += (i < kHeaderSize ? 1 : step)) {
        for (char mask : {char(0x01), char(0x80)}) {
            QByteArray bad = good;
            bad[i] = char(bad[i] ^ mask);
            writeBytes(qpath("bad.sfproj"), bad);
            QVERIFY2(loadError(path("bad.sfproj")),
                     qPrintable(u"loaded with byte %1 flipped"_s.arg(i)));
        }
    }
}

void TestProjectFile::wrongSignatureIsRefused_data() {
    QTest::addColumn<QByteArray>("bytes");
    QTest::newRow("text") << QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    QTest::newRow("png") << QByteArray("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16);
    QTest::newRow("one byte") << QByteArray("x");
    QTest::newRow("lower case") << frame(QByteArray("\xa0", 1)).replace(0, 6, "sfproj");
    const QByteArray good = frame(QByteArray("\xa0", 1));
    QTest::newRow("line ends converted") << QByteArray("SFPROJ\n") + good.mid(8);
}

void TestProjectFile::wrongSignatureIsRefused() {
    QFETCH(QByteArray, bytes);
    writeBytes(qpath("other.sfproj"), bytes);
    const auto error = loadError(path("other.sfproj"));
    QVERIFY(error);
    QVERIFY2(contains(error->reason(), "not a StampForge project"), error->what());
}

void TestProjectFile::newerVersionIsRefused_data() {
    QTest::addColumn<quint32>("version");
    QTest::newRow("next") << sf::kProjectFormatVersion + 1;
    QTest::newRow("largest") << std::numeric_limits<quint32>::max();
}

void TestProjectFile::newerVersionIsRefused() {
    QFETCH(quint32, version);
    // The payload of a newer format may be anything; it must not be looked at.
    writeBytes(qpath("newer.sfproj"), frame("future bytes", version));
    const auto error = loadError(path("newer.sfproj"));
    QVERIFY(error);
    const std::string expected = "written by a newer StampForge (format " +
                                 std::to_string(version) + ", this build reads up to " +
                                 std::to_string(sf::kProjectFormatVersion) + ")";
    QCOMPARE(QString::fromStdString(error->reason()), QString::fromStdString(expected));
}

void TestProjectFile::badEnvelopeIsRefused_data() {
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QString>("reason");
    const QByteArray payload = QCborValue(QCborMap{}).toCbor();
    QTest::newRow("empty") << QByteArray() << "the file is empty";
    QTest::newRow("version 0") << frame(payload, 0) << "invalid format version 0";
    QTest::newRow("trailing byte") << frame(payload) + 'x' << "1 bytes of unexpected data";
    QByteArray huge = frame(payload);
    qToLittleEndian<quint64>(~quint64(0), huge.data() + 16);
    QTest::newRow("huge length") << huge << "header announces a payload of 18446744073709551615";
    QByteArray wrongSum = frame(payload);
    wrongSum[wrongSum.size() - 1] = char(wrongSum.back() ^ 1);
    QTest::newRow("wrong checksum") << wrongSum << "checksum mismatch";
}

void TestProjectFile::badEnvelopeIsRefused() {
    QFETCH(QByteArray, bytes);
    QFETCH(QString, reason);
    writeBytes(qpath("bad.sfproj"), bytes);
    const auto error = loadError(path("bad.sfproj"));
    QVERIFY(error);
    QVERIFY2(contains(error->reason(), reason.toUtf8().constData()), error->what());
}

QCborMap TestProjectFile::quadPayload() {
    const QString file = dataDir_.filePath("quad.sfproj");
    sf::saveProject(quadProject(), file.toStdString());
    return payloadOf(readBytes(file));
}

QByteArray TestProjectFile::withField(const QString& section, const QString& key,
                                      const QCborValue& value) {
    QCborMap payload = quadPayload();
    QCborMap fields = payload.value(section).toMap();
    fields.insert(key, value);
    payload.insert(section, fields);
    return QCborValue(payload).toCbor();
}

QByteArray TestProjectFile::withoutField(const QString& section, const QString& key) {
    QCborMap payload = quadPayload();
    QCborMap fields = payload.value(section).toMap();
    fields.remove(key);
    payload.insert(section, fields);
    return QCborValue(payload).toCbor();
}

void TestProjectFile::addMalformedRow(const char* name, const QByteArray& payload,
                                      const char* reason) {
    QTest::newRow(name) << payload << QString::fromUtf8(reason);
}

void TestProjectFile::malformedPayloadIsRefused_data() {
    QTest::addColumn<QByteArray>("payload");
    QTest::addColumn<QString>("reason");
    const QCborMap good = quadPayload();
    const QByteArray goodBytes = QCborValue(good).toCbor();
    auto without = [&](const char* section) {
        QCborMap p = good;
        p.remove(QLatin1StringView(section));
        return QCborValue(p).toCbor();
    };
    auto with = [&](const char* section, const QCborValue& value) {
        QCborMap p = good;
        p.insert(QLatin1StringView(section), value);
        return QCborValue(p).toCbor();
    };
    const QByteArray positions = good.value("skin"_L1).toMap().value("positions"_L1).toByteArray();
    const QByteArray triangles = good.value("skin"_L1).toMap().value("triangles"_L1).toByteArray();
    auto withPosition = [&](double x) {
        QByteArray bytes = positions;
        qToLittleEndian<double>(x, bytes.data() + 2 * 24 + 8);
        return withField("skin", "positions", bytes);
    };
    auto withIndex = [&](quint32 index) {
        QByteArray bytes = triangles;
        qToLittleEndian<quint32>(index, bytes.data() + 4);
        return withField("skin", "triangles", bytes);
    };

    addMalformedRow("not CBOR", "\xff\xff\xff", "malformed payload");
    addMalformedRow("no payload", QByteArray(), "malformed payload");
    addMalformedRow("array", QCborValue(QCborArray{1, 2}).toCbor(), "top level is not a CBOR map");
    addMalformedRow("bytes after the map", goodBytes + '\0', "unexpected bytes after");
    addMalformedRow("meta missing", without("meta"), "the required section 'meta' is missing");
    QCborMap sideways = good;
    sideways.insert("orientation"_L1, QCborMap{{"up"_L1, "sideways"_L1}});
    addMalformedRow("up axis unknown", QCborValue(sideways).toCbor(),
                    "the field 'up' is 'sideways', not one of +x, -x, +y, -y, +z, -z");
    QCborMap numbered = good;
    numbered.insert("orientation"_L1, QCborMap{{"up"_L1, 2}});
    addMalformedRow("up axis not text", QCborValue(numbered).toCbor(), "'up'");
    addMalformedRow("skin missing", without("skin"), "the required section 'skin' is missing");
    addMalformedRow("skin_source missing", without("skin_source"),
                    "section 'skin_source' is missing");
    addMalformedRow("skin a number", with("skin", 7), "the section 'skin' must be a map");
    addMalformedRow("name missing", withoutField("meta", "name"), "the field 'name' is missing");
    addMalformedRow("name a number", withField("meta", "name", 1), "'name' must be a text string");
    addMalformedRow("name bytes", withField("meta", "name", QByteArray("x")), "text string");
    addMalformedRow("vertex_count text", withField("skin", "vertex_count", "4"_L1), "an integer");
    addMalformedRow("vertex_count double", withField("skin", "vertex_count", 4.0), "an integer");
    addMalformedRow("vertex_count negative", withField("skin", "vertex_count", -1),
                    "is -1, outside");
    addMalformedRow("vertex_count huge", withField("skin", "vertex_count", qint64(1) << 40),
                    "outside [0, 2147483647]");
    addMalformedRow("vertex_count too big for positions", withField("skin", "vertex_count", 5),
                    "'positions' holds 96 bytes, the counts call for 120");
    addMalformedRow("triangle_count too big", withField("skin", "triangle_count", 3),
                    "'triangles' holds 24 bytes, the counts call for 36");
    addMalformedRow("positions text", withField("skin", "positions", "x"_L1), "a byte string");
    addMalformedRow("positions short", withField("skin", "positions", positions.chopped(1)),
                    "holds 95 bytes");
    addMalformedRow("triangles missing", withoutField("skin", "triangles"),
                    "'triangles' is missing");
    addMalformedRow("index out of range", withIndex(4),
                    "triangle 0 refers to vertex 4, but there are 4");
    addMalformedRow("index 2^32-1", withIndex(0xffffffffu), "refers to vertex 4294967295");
    addMalformedRow("NaN position", withPosition(std::nan("")),
                    "vertex 2 has a coordinate that is not");
    addMalformedRow("infinite position", withPosition(HUGE_VAL), "not a finite number");
    addMalformedRow("repair missing", withoutField("skin_source", "repair"), "'repair' is missing");
    addMalformedRow("repair a list", withField("skin_source", "repair", QCborArray{}),
                    "must be a map");
    QCborMap repair = good.value("skin_source"_L1).toMap().value("repair"_L1).toMap();
    repair.insert("split_vertices"_L1, -3);
    addMalformedRow("repair count negative", withField("skin_source", "repair", repair),
                    "map 'repair': the field 'split_vertices' is -3");
    repair.remove("split_vertices"_L1);
    addMalformedRow("repair count missing", withField("skin_source", "repair", repair),
                    "'split_vertices' is missing");
    addMalformedRow("format a bool", withField("skin_source", "format", true), "text string");
    addMalformedRow("unknown section", with("runtime", QCborMap{{"cells"_L1, 8}}),
                    "written by a newer StampForge: the section 'runtime' is unknown");
    addMalformedRow("unknown section, optional false",
                    with("runtime", QCborMap{{"optional"_L1, false}}), "newer StampForge");
    addMalformedRow("optional flag a number", with("view", QCborMap{{"optional"_L1, 1}}),
                    "'optional' must be true or false");
    addMalformedRow("unknown section a number", with("view", 1),
                    "the section 'view' must be a map");
    QCborMap intKey = good;
    intKey.insert(7, QCborMap{});
    addMalformedRow("integer key", QCborValue(intKey).toCbor(), "a key is not a text string");

    QByteArray duplicate;
    QCborStreamWriter writer(&duplicate);
    writer.startMap(4);
    for (const char* name : {"meta", "skin", "skin_source", "meta"}) {
        writer.append(QLatin1StringView(name));
        good.value(QLatin1StringView(name)).toCbor(writer);
    }
    writer.endMap();
    addMalformedRow("duplicate section", duplicate, "the key 'meta' appears twice");
    QByteArray badUtf8 = withField("meta", "name", "@@"_L1);
    badUtf8.replace("\x62@@", "\x62\xff\xfe");
    addMalformedRow("name not UTF-8", badUtf8, "malformed payload");
    QCborMap recipe = good.value("skin"_L1).toMap();
    recipe.insert("method"_L1, "catmull_clark"_L1);
    addMalformedRow("unknown skin method", with("skin_recipe", recipe),
                    "the method 'catmull_clark' is not a skin recipe");
    recipe.insert("method"_L1, "loop"_L1);
    addMalformedRow("skin recipe without settings", with("skin_recipe", recipe),
                    "section 'skin_recipe'");

    // Lengths that announce far more than the payload holds, and deep nesting.
    addMalformedRow("map of 2^32 entries", QByteArray("\xba\xff\xff\xff\xff", 5),
                    "malformed payload");
    addMalformedRow("byte string of 2^62 bytes",
                    QByteArray("\xa1\x64skin\x5b\x40\0\0\0\0\0\0\0", 15), "malformed payload");
    addMalformedRow("nested million-element arrays",
                    QByteArray("\x9a\x00\x0f\xff\xff", 5).repeated(30), "malformed payload");
    addMalformedRow("nested 100000 deep", QByteArray(100000, '\x81') + '\0', "nested deeper than");
}

void TestProjectFile::malformedPayloadIsRefused() {
    QFETCH(QByteArray, payload);
    QFETCH(QString, reason);
    writeBytes(qpath("bad.sfproj"), frame(payload));
    const auto error = loadError(path("bad.sfproj"));
    QVERIFY(error);
    QCOMPARE(QString::fromStdString(error->file()), qpath("bad.sfproj"));
    QVERIFY2(contains(error->reason(), reason.toUtf8().constData()), error->what());
}

void TestProjectFile::optionalAdditionsAreIgnored() {
    QCborMap payload = quadPayload();
    payload.insert("thumbnail"_L1, QCborMap{{"optional"_L1, true}, {"png"_L1, QByteArray("..")}});
    QCborMap skin = payload.value("skin"_L1).toMap();
    skin.insert("normals_hint"_L1, "smooth"_L1);
    payload.insert("skin"_L1, skin);
    writeBytes(qpath("newer.sfproj"), frame(QCborValue(payload).toCbor()));
    QVERIFY(bitwiseEqual(sf::loadProject(path("newer.sfproj")), quadProject()));
}

// Files from before the orientation section (the quad payload has none) are +Z,
// and a +Z project is written without it, so that older builds still open it.
void TestProjectFile::fileWithoutUpAxisOpensAsPlusZ() {
    writeBytes(qpath("old.sfproj"), frame(QCborValue(quadPayload()).toCbor()));
    QCOMPARE(sf::loadProject(path("old.sfproj")).up, sf::UpAxis::PlusZ);
    sf::saveProject(quadProject(), path("z.sfproj"));
    QVERIFY(!payloadOf(readBytes(qpath("z.sfproj"))).contains("orientation"_L1));
    sf::Project turned = quadProject();
    turned.up = sf::UpAxis::PlusY;
    sf::saveProject(turned, path("y.sfproj"));
    const QCborMap orientation =
        payloadOf(readBytes(qpath("y.sfproj"))).value("orientation"_L1).toMap();
    QCOMPARE(orientation.value("up"_L1).toString(), "+y");
}

void TestProjectFile::unreadablePathIsRefused_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("reason");
    QTest::newRow("missing") << dataDir_.filePath("missing.sfproj") << "the file does not exist";
    QTest::newRow("folder") << dataDir_.path() << "is a folder";
    QTest::newRow("device") << "/dev/zero"
                            << "is not a regular file";
}

void TestProjectFile::unreadablePathIsRefused() {
    QFETCH(QString, file);
    QFETCH(QString, reason);
    const auto error = loadError(file.toStdString());
    QVERIFY(error);
    QCOMPARE(QString::fromStdString(error->file()), file);
    QVERIFY2(contains(error->reason(), reason.toUtf8().constData()), error->what());
}

void TestProjectFile::saveIntoMissingFolderFails() {
    const std::string p = path("missing/p.sfproj");
    try {
        sf::saveProject(quadProject(), p);
        QFAIL("saved into a missing folder");
    } catch (const sf::ProjectFormatError& e) {
        QCOMPARE(e.file(), p);
        QVERIFY2(contains(e.reason(), "cannot save: "), e.what());
    }
    QVERIFY(!QFileInfo::exists(qpath("missing")));
}

void TestProjectFile::saveIntoReadOnlyFolderKeepsOldFile() {
    QVERIFY(QDir(dir_->path()).mkdir("ro"));
    const std::string p = path("ro/p.sfproj");
    sf::saveProject(quadProject(), p);
    const QByteArray old = readBytes(qpath("ro/p.sfproj"));
    {
        ReadOnlyFolder readOnly(qpath("ro"));
        if (!readOnly.ok())
            QSKIP("cannot make a folder read-only for root here (needs CAP_LINUX_IMMUTABLE)");
        try {
            sf::saveProject(gridProject(10), p);
            QFAIL("saved into a read-only folder");
        } catch (const sf::ProjectFormatError& e) {
            QCOMPARE(e.file(), p);
            QVERIFY2(contains(e.reason(), "cannot save: "), e.what());
        }
    }
    QCOMPARE(readBytes(qpath("ro/p.sfproj")), old);
    QCOMPARE(QDir(qpath("ro")).entryList(QDir::Files), QStringList{"p.sfproj"});
}

void TestProjectFile::saveThatRunsOutOfSpaceKeepsOldFile() {
    const std::string p = path("p.sfproj");
    sf::saveProject(quadProject(), p);
    const QByteArray old = readBytes(qpath("p.sfproj"));
    try {
        const FileSizeLimit limit(64 * 1024);
        sf::saveProject(gridProject(100), p);
        QFAIL("saved beyond the file size limit");
    } catch (const sf::ProjectFormatError& e) {
        QVERIFY2(contains(e.reason(), "cannot save: "), e.what());
    }
    QCOMPARE(readBytes(qpath("p.sfproj")), old);
    QCOMPARE(QDir(dir_->path()).entryList(QDir::Files), QStringList{"p.sfproj"});
}

void TestProjectFile::unsavableProjectIsRefused_data() {
    QTest::addColumn<sf::Project>("project");
    QTest::addColumn<QString>("reason");
    sf::Project p = quadProject();
    p.skin.triangles[1][2] = 4;
    QTest::newRow("index too large") << p << "triangle 1 refers to vertex 4, but there are 4";
    p = quadProject();
    p.skin.triangles[0][0] = -1;
    QTest::newRow("negative index") << p << "refers to vertex -1";
    p = quadProject();
    p.skin.positions[3].y() = std::nan("");
    QTest::newRow("NaN") << p << "vertex 3 has a coordinate that is not a finite number";
    p = quadProject();
    p.name = "caf\xe9";
    QTest::newRow("Latin-1 name") << p << "the project name is not valid UTF-8";
    p = quadProject();
    p.skinRecipe.method = sf::SkinMethod::Loop;
    QTest::newRow("built skin without its source") << p << "the imported mesh it was built from is empty";
    p.importedMesh = quadProject().skin;
    p.importedMesh.triangles[0][1] = 9;
    QTest::newRow("built skin, bad source") << p << "the imported mesh: triangle 0 refers to vertex 9";
}

void TestProjectFile::unsavableProjectIsRefused() {
    QFETCH(sf::Project, project);
    QFETCH(QString, reason);
    try {
        sf::saveProject(project, path("p.sfproj"));
        QFAIL("saved a project that would not open again");
    } catch (const sf::ProjectFormatError& e) {
        QVERIFY2(contains(e.reason(), reason.toUtf8().constData()), e.what());
    }
    QVERIFY(!QFileInfo::exists(qpath("p.sfproj")));
}

QTEST_GUILESS_MAIN(TestProjectFile)
#include "tst_projectfile.moc"
