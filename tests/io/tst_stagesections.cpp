// The sections the stages add to the project file: the coarse setup (grid,
// supports, material), the accurate setup (finer grid, layered material, solver),
// the probe and the trajectories. Exact round trips,
// older files without them, and refusal of malformed ones.
#include "EnvelopeFixtures.h"

#include "common/Error.h"
#include "io/PackedArrays.h"
#include "io/ProjectFile.h"
#include "mesh/Voxeliser.h"

#include <QCborArray>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace sf;

namespace {

// A closed box 2 x 1 x 1, two triangles per face.
IndexedMesh boxMesh() {
    IndexedMesh m;
    for (int z = 0; z < 2; ++z)
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 2; ++x)
                m.positions.emplace_back(2.0 * x, y, z);
    const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                         {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : q) {
        m.triangles.push_back({f[0], f[1], f[2]});
        m.triangles.push_back({f[0], f[2], f[3]});
    }
    return m;
}

Project coarseProject() {
    Project p;
    p.name = "staged";
    p.skin = boxMesh();
    p.skinSource = {"box.obj", "obj", {}};
    CoarseSetup c;
    c.gridOptions.cellsAlongLongestAxis = 4;
    c.gridOptions.dropWeakConnections = true;
    c.grid = buildHexGrid(p.skin, c.gridOptions).grid;
    c.supports = {halfSpaceSupport({0, 0, 0.1}, {0, 0, 1}), boxSupport({1.9, -1, -1}, {3, 2, 2}),
                  bottomSupport(0.3)};
    c.settings.fixedNodes = heldNodes(c.grid, c.supports, c.grid, UpAxis::PlusZ);
    c.settings.material = {12345.678, 0.4321, 987.6};
    c.settings.volumeIntegration = VolumeIntegration::Full; // not the default
    c.settings.damping = {0.25, 0.003};
    c.settings.timeStep = 1.0 / 240.0;
    c.settings.gravityEnabled = true;
    c.settings.gravity = {0.1, -9.7, 0.3};
    for (int e = 0; e < c.grid.elementCount(); ++e)
        c.settings.youngsModuli.push_back(1e4 + 17.25 * e);
    p.coarse = c;
    AccurateSetup a;
    a.gridOptions.cellsAlongLongestAxis = 8;
    a.grid = buildHexGrid(p.skin, a.gridOptions).grid;
    a.shellThickness = 0.25;
    a.shellStiffness = 7.5;
    a.settings.material = {23456.5, 0.49, 1100.25};
    a.settings.volumeIntegration = VolumeIntegration::Full;
    for (int e = 0; e < a.grid.elementCount(); ++e)
        a.settings.youngsModuli.push_back(2e4 + 3.5 * e);
    a.settings.fixedNodes = heldNodes(a.grid, c.supports, c.grid, UpAxis::PlusZ);
    a.settings.fixedDofs = {2, 5, 3 * a.grid.nodeCount() - 1};
    a.settings.gravityEnabled = true; // the scene's: the coarse section's
    a.settings.gravity = c.settings.gravity;
    a.settings.newtonTolerance = 1e-8;
    a.settings.newtonMaxIterations = 17;
    a.settings.tandemStiffness = 3e5;
    a.settings.loadHalvings = 4;
    a.settings.threads = 2;
    p.accurate = a;
    p.probe.radius = 0.123;
    p.probe.contact.friction = 0.75;
    p.probe.contact.iterations = 6;
    PressMove m;
    m.surfacePoint = {1, 0.5, 1};
    m.inwardNormal = {0, 0, -1};
    m.toolRadius = 0.123;
    m.depth = 0.2;
    p.trajectories = {pressTrajectory(m), lineTrajectory({0, 0, 2}, {2, 1, 2}, 7)};
    p.trajectories[1].poses[3].orientation = Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5);
    p.trajectories[1].frameSeconds = 0.02;
    p.trajectories[1].role = TrajectoryRole::Test;
    p.trajectories[1].toolRadius = 0.0625;
    p.trajectories[1].sourceDetail = "a line, for the test";
    Trajectory keyed;
    keyed.name = "keyed";
    keyed.source = TrajectorySource::Keyframes;
    keyed.keyframes.interpolation = Interpolation::Linear;
    keyed.keyframes.keyframes = {{0.0, {Eigen::Vector3d(0, 0, 1), Eigen::Quaterniond::Identity()}},
                                 {0.3, {Eigen::Vector3d(0.1, 0, 1), Eigen::Quaterniond(0.6, 0.8, 0, 0)}}};
    keyed.frameSeconds = 0.1;
    keyed.poses = sampleKeyframes(keyed.keyframes, keyed.frameSeconds);
    p.trajectories.push_back(keyed);
    // Training results: examples with a dense and an empty detail, a failure.
    TrainingSet training;
    training.setupDigest = 0xfedcba9876543210ull;
    training.every = 3;
    training.detailTolerance = 2e-4;
    training.kineticRatio = 0.5;
    training.skinVertices = int(p.skin.positions.size());
    TrajectoryTraining t;
    t.trajectory = "press";
    t.digest = 0x0123456789abcdefull;
    t.frames = 151;
    t.contactFrames = 90;
    t.solvedFrames = 88;
    t.skippedSimilar = 3;
    t.skippedMoving = 4;
    t.failed = {{17, 0.25}, {18, 1e-3}};
    t.split = {1e-6, 2.5e-6, 3.5e-6, 1e-5};
    for (int e = 0; e < 3; ++e) {
        TrainingExample x;
        x.frame = 20 + 7 * e;
        x.u = Eigen::VectorXd::LinSpaced(3 * c.grid.nodeCount(), -0.01 * e, 0.02);
        x.contactPoint = {0.1 * e, 0.5, 1.0};
        x.contactNormal = {0, 0, 1};
        x.kineticEnergy = 1e-5 * e;
        x.elasticEnergy = 3e-4;
        std::vector<Eigen::Vector3d> d;
        for (int v = e; v < int(p.skin.positions.size()) && e < 2; v += 2) {
            x.detail.vertices.push_back(v);
            d.emplace_back(1e-4 * v, -2e-5, 3e-6);
        }
        x.detail.values = quantise(d);
        t.examples.push_back(x);
        // Its stamp: a small chart with a ramp, edited.
        Stamp stamp;
        stamp.radius = 0.2 + 0.01 * e;
        stamp.samples = 4 + e;
        std::vector<Eigen::Vector3d> values;
        for (int k = 0; k < stamp.samples * stamp.samples; ++k)
            values.emplace_back(1e-5 * k, -1e-6 * e, 2e-6);
        stamp.values = quantise(values);
        stamp.edit = {1.0 + e, e, 0.1 * e, e != 1};
        t.stamps.push_back(stamp);
    }
    training.stampSettings = {0.25, 12};
    training.trajectories = {t};
    p.training = training;
    return p;
}

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeAll(const QString& path, const QByteArray& bytes) {
    QFile::remove(path);
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(bytes);
}

} // namespace

class TestStageSections : public QObject {
    Q_OBJECT

private:
    QTemporaryDir dir_;
    QString path(const char* name) const { return dir_.filePath(name); }
    // The saved coarseProject() with one field of one map of the coarse section replaced.
    QByteArray withCoarseField(const QString& map, const QString& key, const QCborValue& value) {
        return withStageField("coarse", map, key, value);
    }
    // The same for any stage's section; an empty `map` replaces a field of the section itself.
    QByteArray withStageField(const QString& stage, const QString& map, const QString& key,
                              const QCborValue& value);

private slots:
    void roundTripIsExact();
    void projectWithoutStagesRoundTrips();
    void olderFileWithoutSectionsOpens();
    void coarseFileWithoutIntegrationOpens();
    void trajectoryWithoutRoleOpensForTraining();
    void malformedTrajectoryIsRefused_data();
    void malformedTrajectoryIsRefused();
    void malformedTrainingIsRefused_data();
    void malformedTrainingIsRefused();
    void malformedStampsAreRefused_data();
    void malformedStampsAreRefused();
    void firstTrainingFormatOpens();
    void examplesWithoutStampsOpen();
    void accurateGravityIsTheScenes();
    void malformedCoarseIsRefused_data();
    void malformedCoarseIsRefused();
    void malformedAccurateIsRefused_data();
    void malformedAccurateIsRefused();
};

QByteArray TestStageSections::withStageField(const QString& stage, const QString& map,
                                             const QString& key, const QCborValue& value) {
    saveProject(coarseProject(), path("base.sfproj").toStdString());
    QCborMap payload = test::payloadOf(readAll(path("base.sfproj")));
    QCborMap section = payload.value(stage).toMap();
    if (map.isEmpty()) {
        section.insert(key, value);
    } else {
        QCborMap inner = section.value(map).toMap();
        inner.insert(key, value);
        section.insert(map, inner);
    }
    payload.insert(stage, section);
    return test::frame(QCborValue(payload).toCbor());
}

void TestStageSections::roundTripIsExact() {
    const Project p = coarseProject();
    QVERIFY(p.coarse->grid.elementCount() > 4);
    QVERIFY(!p.coarse->settings.fixedNodes.empty());
    QVERIFY(p.accurate->grid.elementCount() > p.coarse->grid.elementCount());
    QVERIFY(!p.accurate->settings.fixedNodes.empty());
    saveProject(p, path("rt.sfproj").toStdString());
    const Project back = loadProject(path("rt.sfproj").toStdString());
    QVERIFY(back == p);
    // Saving what was loaded gives the same bytes: nothing drifts through a cycle.
    saveProject(back, path("rt2.sfproj").toStdString());
    QCOMPARE(readAll(path("rt2.sfproj")), readAll(path("rt.sfproj")));
}

void TestStageSections::projectWithoutStagesRoundTrips() {
    Project p = coarseProject();
    p.coarse.reset();
    p.accurate.reset();
    p.trajectories.clear();
    saveProject(p, path("bare.sfproj").toStdString());
    const Project back = loadProject(path("bare.sfproj").toStdString());
    QVERIFY(!back.coarse);
    QVERIFY(back == p);
    QVERIFY(!test::payloadOf(readAll(path("bare.sfproj"))).contains(QStringLiteral("coarse")));
    QVERIFY(!test::payloadOf(readAll(path("bare.sfproj"))).contains(QStringLiteral("accurate")));
}

void TestStageSections::olderFileWithoutSectionsOpens() {
    // A file of the foundation: meta, skin and skin_source only.
    saveProject(coarseProject(), path("new.sfproj").toStdString());
    QCborMap payload = test::payloadOf(readAll(path("new.sfproj")));
    for (const char* section : {"coarse", "accurate", "probe", "trajectories"})
        payload.remove(QString(section));
    writeAll(path("old.sfproj"), test::frame(QCborValue(payload).toCbor()));
    const Project old = loadProject(path("old.sfproj").toStdString());
    QVERIFY(!old.coarse);
    QVERIFY(!old.accurate);
    QVERIFY(old.trajectories.empty());
    QCOMPARE(old.probe, ProbeSetup{});
    QCOMPARE(old.skin, coarseProject().skin);
}

// Trajectories written before they had a tool, a role and a source open as
// training trajectories of the project's tool, from a file.
void TestStageSections::trajectoryWithoutRoleOpensForTraining() {
    saveProject(coarseProject(), path("new.sfproj").toStdString());
    QCborMap payload = test::payloadOf(readAll(path("new.sfproj")));
    QCborMap section = payload.value("trajectories").toMap();
    QCborArray list = section.value("list").toArray();
    for (qsizetype i = 0; i < list.size(); ++i) {
        QCborMap t = list[i].toMap();
        for (const char* key : {"tool_radius", "role", "source", "source_detail", "interpolation",
                                "keyframe_count", "keyframes"})
            t.remove(QString(key));
        list[i] = t;
    }
    section.insert(QStringLiteral("list"), list);
    payload.insert(QStringLiteral("trajectories"), section);
    writeAll(path("old.sfproj"), test::frame(QCborValue(payload).toCbor()));
    const Project old = loadProject(path("old.sfproj").toStdString());
    QCOMPARE(old.trajectories.size(), coarseProject().trajectories.size());
    for (std::size_t i = 0; i < old.trajectories.size(); ++i) {
        const Trajectory& t = old.trajectories[i];
        QCOMPARE(t.role, TrajectoryRole::Training);
        QCOMPARE(t.toolRadius, 0.0);
        QCOMPARE(t.source, TrajectorySource::File);
        QVERIFY(t.keyframes.keyframes.empty());
        QCOMPARE(t.poses, coarseProject().trajectories[i].poses);
    }
}

void TestStageSections::malformedTrajectoryIsRefused_data() {
    QTest::addColumn<QString>("key");
    QTest::addColumn<QCborValue>("value");
    QTest::addColumn<QString>("reason");
    QTest::newRow("role") << "role" << QCborValue("held out") << "role 'held out'";
    QTest::newRow("source") << "source" << QCborValue("dream") << "source 'dream'";
    QTest::newRow("negative radius") << "tool_radius" << QCborValue(-1.0) << "tool_radius";
    QTest::newRow("keyframes short") << "keyframe_count" << QCborValue(3) << "keyframes";
}

void TestStageSections::malformedTrainingIsRefused_data() {
    QTest::addColumn<QString>("key");
    QTest::addColumn<QCborValue>("value");
    QTest::addColumn<QString>("reason");
    QTest::newRow("digest") << "digest" << QCborValue("12xz") << "digest";
    QTest::newRow("fewer frames solved than skipped") << "solved_frames" << QCborValue(2) << "outside [0, 2]";
    QTest::newRow("u of another grid") << "u" << QCborValue(QByteArray(24, 0)) << "'u'";
    QTest::newRow("detail values missing") << "detail_values" << QCborValue(QByteArray()) << "detail_values";
    QTest::newRow("detail mask short") << "detail_masks" << QCborValue(QByteArray(1, 0)) << "detail_masks";
    QTest::newRow("negative step") << "detail_steps" << QCborValue(QByteArray::fromHex("000080bf000080bf000080bf"))
                                   << "negative";
    QTest::newRow("no u size") << "u_size" << QCborValue(0) << "'u' holds";
}

void TestStageSections::malformedTrainingIsRefused() {
    QFETCH(QString, key);
    QFETCH(QCborValue, value);
    QFETCH(QString, reason);
    saveProject(coarseProject(), path("base.sfproj").toStdString());
    QCborMap payload = test::payloadOf(readAll(path("base.sfproj")));
    QCborMap section = payload.value("examples").toMap();
    QCborArray list = section.value("list").toArray();
    QCborMap t = list.first().toMap();
    t.insert(key, value);
    list.first() = t;
    section.insert(QStringLiteral("list"), list);
    payload.insert(QStringLiteral("examples"), section);
    writeAll(path("bad.sfproj"), test::frame(QCborValue(payload).toCbor()));
    try {
        loadProject(path("bad.sfproj").toStdString());
        QFAIL("malformed training data was loaded");
    } catch (const ProjectFormatError& e) {
        QVERIFY2(QString(e.what()).contains(reason), e.what());
    }
}

void TestStageSections::malformedStampsAreRefused_data() {
    QTest::addColumn<QString>("key");
    QTest::addColumn<QCborValue>("value");
    QTest::addColumn<QString>("reason");
    QTest::newRow("another trajectory's") << "trajectory" << QCborValue("slide") << "of 'slide'";
    QTest::newRow("another training's") << "digest" << QCborValue("00000000000000aa") << "another training";
    QTest::newRow("fewer stamps than examples") << "stamp_count" << QCborValue(2) << "2 stamps for 3 examples";
    QTest::newRow("one sample a side") << "samples" << QCborValue(QByteArray::fromHex("010000000500000006000000"))
                                       << "outside [2, 256]";
    QTest::newRow("values short") << "values" << QCborValue(QByteArray(10, 0)) << "'values'";
    QTest::newRow("gain out of range") << "gains" << QCborValue(QByteArray::fromHex(
                                              "000000000000f0bf000000000000f03f000000000000f03f"))
                                       << "gain";
    QTest::newRow("enabled not 0 or 1") << "enabled" << QCborValue(QByteArray::fromHex("020000000000000001000000"))
                                        << "'enabled'";
}

void TestStageSections::malformedStampsAreRefused() {
    QFETCH(QString, key);
    QFETCH(QCborValue, value);
    QFETCH(QString, reason);
    saveProject(coarseProject(), path("base.sfproj").toStdString());
    QCborMap payload = test::payloadOf(readAll(path("base.sfproj")));
    QCborMap section = payload.value("stamps").toMap();
    QCborArray list = section.value("list").toArray();
    QCborMap t = list.first().toMap();
    t.insert(key, value);
    list.first() = t;
    section.insert(QStringLiteral("list"), list);
    payload.insert(QStringLiteral("stamps"), section);
    writeAll(path("bad.sfproj"), test::frame(QCborValue(payload).toCbor()));
    try {
        loadProject(path("bad.sfproj").toStdString());
        QFAIL("malformed stamps were loaded");
    } catch (const ProjectFormatError& e) {
        QVERIFY2(QString(e.what()).contains(reason), e.what());
    }
    // Stamps with no examples to go with them.
    payload = test::payloadOf(readAll(path("base.sfproj")));
    payload.remove(QStringLiteral("examples"));
    writeAll(path("bad.sfproj"), test::frame(QCborValue(payload).toCbor()));
    QVERIFY_THROWS_EXCEPTION(ProjectFormatError, loadProject(path("bad.sfproj").toStdString()));
}

// The first training build wrote the examples in a "training" section, the
// detail as int32 vertex lists and float32 values: such a file opens, its
// detail quantised, and is saved again as "examples".
void TestStageSections::firstTrainingFormatOpens() {
    const Project p = coarseProject();
    saveProject(p, path("new.sfproj").toStdString());
    QCborMap payload = test::payloadOf(readAll(path("new.sfproj")));
    QCborMap section = payload.value("examples").toMap();
    QCborArray list = section.value("list").toArray();
    QCborMap t = list.first().toMap();
    std::vector<int> counts, vertices;
    std::vector<float> values;
    for (const TrainingExample& e : p.training->trajectories.front().examples) {
        counts.push_back(int(e.detail.vertices.size()));
        vertices.insert(vertices.end(), e.detail.vertices.begin(), e.detail.vertices.end());
        for (std::size_t k = 0; k < e.detail.values.size(); ++k)
            for (int c = 0; c < 3; ++c)
                values.push_back(e.detail.values[k][c]);
    }
    for (const char* key : {"detail_masks", "detail_steps", "detail_values"})
        t.remove(QString(key));
    t.insert(QStringLiteral("detail_counts"), io::packInts(counts.data(), counts.size()));
    t.insert(QStringLiteral("detail_vertices"), io::packInts(vertices.data(), vertices.size()));
    t.insert(QStringLiteral("detail_values"), io::packFloats(values.data(), values.size()));
    list.first() = t;
    section.insert(QStringLiteral("list"), list);
    payload.remove(QStringLiteral("examples"));
    payload.remove(QStringLiteral("stamps"));
    payload.insert(QStringLiteral("training"), section);
    writeAll(path("first.sfproj"), test::frame(QCborValue(payload).toCbor()));
    const Project old = loadProject(path("first.sfproj").toStdString());
    QVERIFY(old.training);
    const TrajectoryTraining& got = old.training->trajectories.front();
    const TrajectoryTraining& want = p.training->trajectories.front();
    QCOMPARE(got.examples.size(), want.examples.size());
    for (std::size_t i = 0; i < got.examples.size(); ++i) {
        QCOMPARE(got.examples[i].detail.vertices, want.examples[i].detail.vertices);
        QCOMPARE(got.examples[i].u, want.examples[i].u);
        for (std::size_t k = 0; k < got.examples[i].detail.values.size(); ++k)
            QVERIFY((got.examples[i].detail.values[k] - want.examples[i].detail.values[k]).norm() <=
                    2.0f * want.examples[i].detail.values.step);
    }
    QVERIFY(got.stamps.empty());
    saveProject(old, path("again.sfproj").toStdString());
    const QCborMap again = test::payloadOf(readAll(path("again.sfproj")));
    QVERIFY(again.contains(QStringLiteral("examples")) && !again.contains(QStringLiteral("training")));
    // Both at once is not a file this program writes.
    payload.insert(QStringLiteral("examples"), test::payloadOf(readAll(path("new.sfproj"))).value("examples"));
    writeAll(path("both.sfproj"), test::frame(QCborValue(payload).toCbor()));
    QVERIFY_THROWS_EXCEPTION(ProjectFormatError, loadProject(path("both.sfproj").toStdString()));
}

// Examples trained before stamps existed: they open without stamps (train
// --resume bakes them).
void TestStageSections::examplesWithoutStampsOpen() {
    saveProject(coarseProject(), path("new.sfproj").toStdString());
    QCborMap payload = test::payloadOf(readAll(path("new.sfproj")));
    payload.remove(QStringLiteral("stamps"));
    writeAll(path("nostamps.sfproj"), test::frame(QCborValue(payload).toCbor()));
    const Project p = loadProject(path("nostamps.sfproj").toStdString());
    QVERIFY(p.training);
    QVERIFY(p.training->trajectories.front().stamps.empty());
    QCOMPARE(p.training->stampSettings, StampSettings{});
    QCOMPARE(p.training->trajectories.front().examples, coarseProject().training->trajectories.front().examples);
}

void TestStageSections::malformedTrajectoryIsRefused() {
    QFETCH(QString, key);
    QFETCH(QCborValue, value);
    QFETCH(QString, reason);
    saveProject(coarseProject(), path("base.sfproj").toStdString());
    QCborMap payload = test::payloadOf(readAll(path("base.sfproj")));
    QCborMap section = payload.value("trajectories").toMap();
    QCborArray list = section.value("list").toArray();
    QCborMap keyed = list.last().toMap();
    keyed.insert(key, value);
    list.last() = keyed;
    section.insert(QStringLiteral("list"), list);
    payload.insert(QStringLiteral("trajectories"), section);
    writeAll(path("bad.sfproj"), test::frame(QCborValue(payload).toCbor()));
    try {
        loadProject(path("bad.sfproj").toStdString());
        QFAIL("a malformed trajectory was loaded");
    } catch (const ProjectFormatError& e) {
        QVERIFY2(QString(e.what()).contains(reason), e.what());
    }
}

// Coarse sections written before the coarse element had a choice (always
// fully integrated) load as fully integrated: an old project behaves as it did.
void TestStageSections::coarseFileWithoutIntegrationOpens() {
    Project saved = coarseProject();
    saved.coarse->settings.volumeIntegration = VolumeIntegration::SelectiveReduced;
    saveProject(saved, path("new.sfproj").toStdString());
    QCborMap payload = test::payloadOf(readAll(path("new.sfproj")));
    QCborMap coarse = payload.value("coarse").toMap();
    QCborMap settings = coarse.value("settings").toMap();
    QVERIFY(settings.contains(QStringLiteral("volume_integration")));
    settings.remove(QStringLiteral("volume_integration"));
    coarse.insert(QStringLiteral("settings"), settings);
    payload.insert(QStringLiteral("coarse"), coarse);
    writeAll(path("old.sfproj"), test::frame(QCborValue(payload).toCbor()));
    const Project old = loadProject(path("old.sfproj").toStdString());
    QCOMPARE(old.coarse->settings.volumeIntegration, VolumeIntegration::Full);
    saved.coarse->settings.volumeIntegration = VolumeIntegration::Full;
    QVERIFY(old == saved);
}

// The accurate section has no gravity of its own: an older file's copy, even
// one that differs from the scene's, is not read.
void TestStageSections::accurateGravityIsTheScenes() {
    const Project saved = coarseProject();
    QVERIFY(saved.coarse->settings.gravityEnabled);
    saveProject(saved, path("new.sfproj").toStdString());
    QCborMap payload = test::payloadOf(readAll(path("new.sfproj")));
    QCborMap accurate = payload.value("accurate").toMap();
    QCborMap settings = accurate.value("settings").toMap();
    QVERIFY(!settings.contains(QStringLiteral("gravity_enabled")));
    settings.insert(QStringLiteral("gravity_enabled"), false);
    accurate.insert(QStringLiteral("settings"), settings);
    payload.insert(QStringLiteral("accurate"), accurate);
    writeAll(path("old.sfproj"), test::frame(QCborValue(payload).toCbor()));
    const Project old = loadProject(path("old.sfproj").toStdString());
    QVERIFY(old.accurate->settings.gravityEnabled);
    QCOMPARE(old.accurate->settings.gravity, saved.coarse->settings.gravity);
}

void TestStageSections::malformedCoarseIsRefused_data() {
    QTest::addColumn<QString>("map");
    QTest::addColumn<QString>("key");
    QTest::addColumn<QCborValue>("value");
    QTest::addColumn<QString>("reason");
    QTest::newRow("poisson 0.5") << "settings" << "poisson_ratio" << QCborValue(0.5) << "poisson";
    QTest::newRow("E negative") << "settings" << "youngs_modulus" << QCborValue(-1.0) << "youngs";
    QTest::newRow("E not a number") << "settings" << "youngs_modulus" << QCborValue("soft")
                                    << "must be a number";
    QTest::newRow("integration") << "settings" << "volume_integration" << QCborValue("mixed")
                                 << "volume integration";
    QTest::newRow("integration not text") << "settings" << "volume_integration" << QCborValue(1)
                                          << "must be a text string";
    QTest::newRow("fixed node count") << "settings" << "fixed_node_count" << QCborValue(99999)
                                      << "fixed_nodes";
    QTest::newRow("node count") << "grid" << "node_count" << QCborValue(3) << "elements";
    QTest::newRow("cell size") << "grid" << "cell_size" << QCborValue(0.0) << "cell_size";
    QTest::newRow("nodes") << "grid" << "nodes" << QCborValue(QByteArray(5, 'x')) << "nodes";
    QTest::newRow("cells outside lattice")
        << "grid" << "cell_counts" << QCborValue(QCborMap{{"x", 1}, {"y", 1}, {"z", 1}})
        << "outside the lattice";
}

void TestStageSections::malformedCoarseIsRefused() {
    QFETCH(QString, map);
    QFETCH(QString, key);
    QFETCH(QCborValue, value);
    QFETCH(QString, reason);
    writeAll(path("bad.sfproj"), withCoarseField(map, key, value));
    try {
        loadProject(path("bad.sfproj").toStdString());
        QFAIL("a malformed coarse section was accepted");
    } catch (const ProjectFormatError& e) {
        QVERIFY2(e.reason().find("section 'coarse'") != std::string::npos, e.what());
        QVERIFY2(e.reason().find(reason.toStdString()) != std::string::npos, e.what());
    }
}

void TestStageSections::malformedAccurateIsRefused_data() {
    QTest::addColumn<QString>("map");
    QTest::addColumn<QString>("key");
    QTest::addColumn<QCborValue>("value");
    QTest::addColumn<QString>("reason");
    QTest::newRow("poisson 0.5") << "settings" << "poisson_ratio" << QCborValue(0.5) << "poisson";
    QTest::newRow("density negative") << "settings" << "density" << QCborValue(-2.0) << "density";
    QTest::newRow("integration") << "settings" << "volume_integration" << QCborValue("mixed")
                                 << "volume integration";
    QTest::newRow("tolerance 0") << "settings" << "newton_tolerance" << QCborValue(0.0)
                                 << "newton_tolerance";
    QTest::newRow("fixed dof") << "settings" << "fixed_dofs"
                               << QCborValue(QByteArray(12, char(0xff))) << "fixed_dofs";
    QTest::newRow("moduli count") << "settings" << "element_youngs_moduli_count" << QCborValue(3)
                                  << "element_youngs_moduli";
    QTest::newRow("shell stiffness") << "" << "shell_stiffness" << QCborValue(0.0) << "shell";
    QTest::newRow("grid nodes") << "grid" << "node_count" << QCborValue(3) << "elements";
}

void TestStageSections::malformedAccurateIsRefused() {
    QFETCH(QString, map);
    QFETCH(QString, key);
    QFETCH(QCborValue, value);
    QFETCH(QString, reason);
    writeAll(path("bad.sfproj"), withStageField("accurate", map, key, value));
    try {
        loadProject(path("bad.sfproj").toStdString());
        QFAIL("a malformed accurate section was accepted");
    } catch (const ProjectFormatError& e) {
        QVERIFY2(e.reason().find("section 'accurate'") != std::string::npos, e.what());
        QVERIFY2(e.reason().find(reason.toStdString()) != std::string::npos, e.what());
    }
}

QTEST_GUILESS_MAIN(TestStageSections)
#include "tst_stagesections.moc"
