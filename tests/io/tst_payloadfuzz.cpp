// The project file's decoder against mutated payloads of a project with every
// section (meta, skin, skin_source, orientation, skin_recipe, coarse, accurate,
// probe, trajectories, examples, stamps), each framed with a valid checksum as a crafted file
// would be: past the checksum, the decoder alone stands between such a file
// and the program. Every mutant is either refused (a ProjectFormatError naming
// the file) or loads a project that is whole: every index in range, every
// number finite, every stage's settings valid for its grid, and the project
// saves and reopens as itself.
#include "EnvelopeFixtures.h"
#include "common/Error.h"
#include "io/CborFields.h"
#include "io/ProjectFile.h"
#include "io/ProjectSections.h"
#include "mesh/Voxeliser.h"

#include <QCborStreamWriter>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <functional>
#include <random>

using namespace sf;

namespace {

// A closed box from `low` to `high`, two triangles a face, outward.
IndexedMesh boxMesh(const Eigen::Vector3d& low, const Eigen::Vector3d& high) {
    IndexedMesh m;
    for (int k = 0; k < 8; ++k)
        m.positions.emplace_back(k & 1 ? high.x() : low.x(), k & 2 ? high.y() : low.y(),
                                 k & 4 ? high.z() : low.z());
    m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    return m;
}

// Every section present, each field away from its default, the arrays short
// so that most of the payload is structure (keys, counts, settings).
Project everySection() {
    Project p;
    p.name = "every section";
    p.importedMesh = boxMesh({0, 0, 0}, {2, 1, 1});
    p.skin = boxMesh({0.01, 0.01, 0.01}, {1.99, 0.99, 0.99});
    p.skinSource = {"box.obj", "obj", {}};
    p.skinSource.repair.inputVertices = 24;
    p.skinSource.repair.weldedVertices = 16;
    p.up = UpAxis::PlusY;
    p.skinRecipe = {SkinMethod::Loop, 1, 0.0, 0};
    CoarseSetup c;
    c.gridOptions.cellsAlongLongestAxis = 2;
    c.gridOptions.dropWeakConnections = true;
    c.grid = buildHexGrid(p.skin, c.gridOptions).grid;
    c.supports = {halfSpaceSupport({0, 0.2, 0}, {0, -1, 0}), boxSupport({1.5, -1, -1}, {3, 2, 2})};
    c.settings.fixedNodes = fixedNodes(c.grid.nodes, c.supports, 1e-9);
    c.settings.material = {12345.5, 0.4, 987.5};
    c.settings.damping = {0.25, 0.003};
    c.settings.timeStep = 1.0 / 240.0;
    c.settings.gravityEnabled = true;
    c.settings.gravity = {0.0, -9.81, 0.0};
    for (int e = 0; e < c.grid.elementCount(); ++e)
        c.settings.youngsModuli.push_back(1e4 + 250.0 * e);
    p.coarse = c;
    AccurateSetup a;
    a.gridOptions.cellsAlongLongestAxis = 4;
    a.grid = buildHexGrid(p.skin, a.gridOptions).grid;
    a.shellThickness = 0.25;
    a.shellStiffness = 3.0;
    a.settings.material = {23456.5, 0.45, 1100.0};
    a.settings.volumeIntegration = VolumeIntegration::Full;
    for (int e = 0; e < a.grid.elementCount(); ++e)
        a.settings.youngsModuli.push_back(2e4 + 500.0 * e);
    a.settings.fixedNodes = fixedNodes(a.grid.nodes, c.supports, 1e-9);
    a.settings.fixedDofs = {1, 5, 3 * a.grid.nodeCount() - 1};
    a.settings.gravityEnabled = true;
    a.settings.gravity = c.settings.gravity;
    a.settings.newtonTolerance = 1e-7;
    a.settings.newtonMaxIterations = 17;
    a.settings.loadHalvings = 4;
    a.settings.threads = 2;
    a.constraint = {ConstraintRegion::Footprint, 0.125};
    p.accurate = a;
    p.probe.radius = 0.15;
    p.probe.contact = {0.75, 6};
    p.trajectories = {lineTrajectory({0.5, 2, 0.5}, {1.5, 1.2, 0.5}, 4),
                      lineTrajectory({1, 1.5, 0}, {1, 1.5, 1}, 3)};
    p.trajectories[1].poses[1].orientation = Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5);
    p.trajectories[1].frameSeconds = 0.02;
    p.trajectories[1].role = TrajectoryRole::Test;
    p.trajectories[1].toolRadius = 0.0625;
    p.trajectories[1].source = TrajectorySource::Keyframes;
    p.trajectories[1].sourceDetail = "keys";
    p.trajectories[1].keyframes.keyframes = {{0.0, {Eigen::Vector3d(1, 1.5, 0), Eigen::Quaterniond::Identity()}},
                                             {0.04, {Eigen::Vector3d(1, 1.5, 1), Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5)}}};
    TrainingSet training;
    training.setupDigest = 0x0123456789abcdefull;
    training.every = 2;
    training.detailTolerance = 2e-4;
    training.kineticRatio = 0.5;
    training.skinVertices = int(p.skin.positions.size());
    TrajectoryTraining t;
    t.trajectory = "line";
    t.digest = 0xfedcba9876543210ull;
    t.frames = 4;
    t.contactFrames = 3;
    t.solvedFrames = 2;
    t.skippedSimilar = 1;
    t.failed = {{3, 0.5}};
    t.split = {1e-6, 2e-6, 3e-6, 4e-6};
    for (int e = 0; e < 2; ++e) {
        TrainingExample x;
        x.frame = 1 + e;
        x.u = Eigen::VectorXd::Constant(3 * c.grid.nodeCount(), 1e-3 * (e + 1));
        x.contactPoint = {1, 0.99, 0.5};
        x.contactNormal = {0, 1, 0};
        x.kineticEnergy = 1e-6;
        x.elasticEnergy = 1e-4;
        x.detail.vertices = {e, 5};
        x.detail.values = quantise(std::vector<Eigen::Vector3d>{{1e-4, 0, 0}, {0, -2e-4, 0}});
        t.examples.push_back(x);
        Stamp stamp;
        stamp.radius = 0.3;
        stamp.samples = 2;
        stamp.values = quantise(std::vector<Eigen::Vector3d>(4, Eigen::Vector3d(0, 0, 1e-4 * (e + 1))));
        stamp.edit.gain = 0.5 + e;
        t.stamps.push_back(stamp);
    }
    training.trajectories = {t};
    p.training = training;
    return p;
}

std::string meshProblem(const IndexedMesh& m, const std::string& what) {
    for (const Eigen::Vector3d& p : m.positions)
        if (!p.allFinite())
            return what + ": a position is not finite";
    for (const auto& t : m.triangles)
        for (int v : t)
            if (v < 0 || v >= int(m.positions.size()))
                return what + ": vertex " + std::to_string(v) + " out of range";
    return {};
}

std::string gridProblem(const HexGrid& g, const std::string& what) {
    if (!(g.cellSize > 0.0 && std::isfinite(g.cellSize)) || !g.origin.allFinite())
        return what + ": no cell size or origin";
    if (g.cells.size() != g.elements.size())
        return what + ": cells and elements differ in number";
    for (std::size_t e = 0; e < g.elements.size(); ++e) {
        if ((g.cells[e].array() < 0).any() || (g.cells[e].array() >= g.cellCounts.array()).any())
            return what + ": element " + std::to_string(e) + " outside the lattice";
        for (int n : g.elements[e])
            if (n < 0 || n >= g.nodeCount())
                return what + ": element " + std::to_string(e) + " has node " + std::to_string(n);
    }
    for (const Eigen::Vector3d& n : g.nodes)
        if (!n.allFinite())
            return what + ": a node is not finite";
    return {};
}

// `check` throws InvalidParameter for a setting out of range.
template <class F> std::string settingsProblem(const std::string& what, F&& check) {
    try {
        check();
    } catch (const InvalidParameter& e) {
        return what + ": " + e.what();
    }
    return {};
}

std::string supportProblem(const SupportRegion& r) {
    if (!r.a.allFinite() || !r.b.allFinite())
        return "a support is not finite";
    if (r.kind == SupportRegion::Kind::Box ? (r.a.array() > r.b.array()).any()
                                           : r.b.cwiseAbs().maxCoeff() == 0.0)
        return "a support is empty";
    return {};
}

std::string trajectoryProblem(const Trajectory& t) {
    if (!(t.frameSeconds > 0.0 && std::isfinite(t.frameSeconds)))
        return "trajectory '" + t.name + "': no frame time";
    for (const ToolPose& pose : t.poses)
        if (!pose.position.allFinite() || !pose.orientation.coeffs().allFinite() ||
            pose.orientation.coeffs().cwiseAbs().maxCoeff() == 0.0)
            return "trajectory '" + t.name + "': a pose is not a position and a turn";
    return {};
}

std::string trainingProblem(const TrainingSet& set) {
    for (const TrajectoryTraining& t : set.trajectories) {
        if (t.solvedFrames > t.contactFrames || t.contactFrames > t.frames)
            return "training '" + t.trajectory + "': more frames solved than in contact or in it";
        for (const TrainingExample& e : t.examples) {
            if (e.frame < 0 || e.frame >= t.frames || !e.u.allFinite() || !e.contactPoint.allFinite() ||
                !e.contactNormal.allFinite() || e.u.size() != t.examples.front().u.size())
                return "training '" + t.trajectory + "': an example is not whole";
            if (e.detail.vertices.size() != e.detail.values.size() ||
                !std::is_sorted(e.detail.vertices.begin(), e.detail.vertices.end()))
                return "training '" + t.trajectory + "': a detail is not sorted";
            // Of the skin trained on (a later one may differ: then it is stale).
            for (int v : e.detail.vertices)
                if (v < 0 || v >= set.skinVertices)
                    return "training '" + t.trajectory + "': a detail vertex out of range";
            if (!std::isfinite(e.detail.values.step) || e.detail.values.step < 0.0f)
                return "training '" + t.trajectory + "': a detail's step is not a step";
        }
        if (!t.stamps.empty() && t.stamps.size() != t.examples.size())
            return "training '" + t.trajectory + "': stamps not one per example";
        for (const Stamp& s : t.stamps)
            if (!(s.radius > 0.0) || s.samples < 2 || s.values.size() != std::size_t(s.samples * s.samples) ||
                !std::isfinite(s.values.step) || s.values.step < 0.0f || !(s.edit.gain >= 0.0) ||
                !(s.edit.cropRadius >= 0.0) || s.edit.smoothing < 0)
                return "training '" + t.trajectory + "': a stamp is not whole";
    }
    return {};
}

// Why `p` is not a project the program can work with; empty if it is. Written
// from what the stages need, not from what the decoder checks.
std::string wholenessProblem(const Project& p) {
    std::vector<std::string> problems = {meshProblem(p.skin, "skin"),
                                         meshProblem(p.importedMesh, "imported mesh")};
    if (p.coarse) {
        const CoarseSetup& c = *p.coarse;
        problems.push_back(gridProblem(c.grid, "coarse grid"));
        for (const SupportRegion& r : c.supports)
            problems.push_back(supportProblem(r));
        problems.push_back(settingsProblem("coarse settings", [&] {
            c.settings.validate(c.grid);
            if (!c.settings.youngsModuli.empty() &&
                int(c.settings.youngsModuli.size()) != c.grid.elementCount())
                throw InvalidParameter("youngs_modulus", "not one per element");
        }));
    }
    if (p.accurate) {
        const AccurateSetup& a = *p.accurate;
        problems.push_back(gridProblem(a.grid, "accurate grid"));
        problems.push_back(
            settingsProblem("accurate settings", [&] { a.settings.validate(a.grid); }));
        if (!(a.shellThickness >= 0.0 && std::isfinite(a.shellThickness) &&
              a.shellStiffness > 0.0 && std::isfinite(a.shellStiffness)))
            problems.push_back("accurate: no shell");
        if (!(a.constraint.footprintMargin >= 0.0 && std::isfinite(a.constraint.footprintMargin)))
            problems.push_back("accurate: no footprint margin");
    }
    problems.push_back(settingsProblem("probe", [&] {
        if (p.probe.radius != 0.0)
            kToolRadius.check(p.probe.radius);
        kFriction.check(p.probe.contact.friction);
        if (p.probe.contact.iterations < 1)
            throw InvalidParameter("iterations", "the contact needs a sweep");
    }));
    for (const Trajectory& t : p.trajectories)
        problems.push_back(trajectoryProblem(t));
    if (p.training)
        problems.push_back(trainingProblem(*p.training));
    problems.push_back(io::unsavableReason(p));
    for (const std::string& problem : problems)
        if (!problem.empty())
            return problem;
    // It saves and reopens as itself (the encoder and decoder of the file, in memory).
    QByteArray payload;
    {
        QCborStreamWriter out(&payload);
        io::encodeProject(p, out);
    }
    try {
        if (!(io::decodeProject(io::decodePayloadMap(payload)) == p))
            return "it reopens as another project";
    } catch (const std::exception& e) {
        return std::string("it does not reopen: ") + e.what();
    }
    return {};
}

void writeBytes(const QString& path, const QByteArray& bytes) {
    QFile::remove(path); // a new file each time: see tst_projectfile
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QCOMPARE(f.write(bytes), bytes.size());
}

// Calls `check(how, mutant)` for each mutant of `payload` while it returns
// true: every byte flipped four ways (as tst_projectfile once did on a quad),
// every length it can be cut to, and seeded chunks repeated, deleted or
// overwritten.
void forEachMutant(const QByteArray& payload,
                   const std::function<bool(const QString&, const QByteArray&)>& check) {
    for (qsizetype i = 0; i < payload.size(); ++i) {
        if (!check(QStringLiteral("cut to %1 bytes").arg(i), payload.left(i)))
            return;
        for (char mask : {char(0x01), char(0x20), char(0x80), char(0xff)}) {
            QByteArray bad = payload;
            bad[i] = char(bad[i] ^ mask);
            if (!check(QStringLiteral("byte %1 ^ %2").arg(i).arg(int(quint8(mask))), bad))
                return;
        }
    }
    std::mt19937 rng(20261217);
    auto below = [&](qsizetype n) {
        return qsizetype(std::uniform_int_distribution<qsizetype>(0, n - 1)(rng));
    };
    for (int k = 0; k < 3000; ++k) {
        QByteArray bad = payload;
        const qsizetype at = below(bad.size()),
                        length = 1 + below(std::min<qsizetype>(64, bad.size() - at));
        QString how;
        switch (k % 3) {
        case 0:
            bad.insert(below(bad.size() + 1), bad.mid(at, length));
            how = QStringLiteral("%1 bytes at %2 repeated").arg(length).arg(at);
            break;
        case 1:
            bad.remove(at, length);
            how = QStringLiteral("%1 bytes at %2 deleted").arg(length).arg(at);
            break;
        default:
            for (qsizetype j = at; j < at + length; ++j)
                bad[j] = char(below(256));
            how = QStringLiteral("%1 bytes at %2 overwritten").arg(length).arg(at);
        }
        if (!check(how, bad))
            return;
    }
}

// Frames `payload` with a valid checksum into `file` and loads it: it must be
// refused by a ProjectFormatError naming the file (counted in `refused`), or
// load whole.
void expectRefusedOrWhole(const QString& file, const QString& how, const QByteArray& payload,
                          int& refused) {
    writeBytes(file, test::frame(payload));
    std::string problem;
    try {
        problem = wholenessProblem(loadProject(file.toStdString()));
    } catch (const ProjectFormatError& e) {
        QCOMPARE(QString::fromStdString(e.file()), file);
        ++refused;
        return;
    } catch (const std::exception& e) {
        QFAIL(qPrintable(how + " threw " + QString::fromUtf8(e.what())));
    }
    QVERIFY2(problem.empty(), qPrintable(how + " loaded, but " + QString::fromStdString(problem)));
}

} // namespace

class TestPayloadFuzz : public QObject {
    Q_OBJECT

private:
    QTemporaryDir dir_;

private slots:
    void fixtureHasEverySection();
    void everyMutantIsRefusedOrWhole();
};

void TestPayloadFuzz::fixtureHasEverySection() {
    const Project p = everySection();
    QCOMPARE(QString::fromStdString(wholenessProblem(p)), QString());
    QVERIFY(p.coarse->grid.elementCount() >= 2 && !p.coarse->settings.fixedNodes.empty());
    QVERIFY(p.accurate->grid.elementCount() > p.coarse->grid.elementCount());
    QVERIFY(!p.accurate->settings.fixedNodes.empty());
    const QString file = dir_.filePath("every.sfproj");
    saveProject(p, file.toStdString());
    QFile f(file);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QCborMap payload = test::payloadOf(f.readAll());
    for (const char* section : {"meta", "skin", "skin_source", "orientation", "skin_recipe",
                                "coarse", "accurate", "probe", "trajectories", "examples", "stamps"})
        QVERIFY2(payload.contains(QString::fromLatin1(section)), section);
    QCOMPARE(payload.size(), qsizetype(11));
    QVERIFY(loadProject(file.toStdString()) == p);
}

void TestPayloadFuzz::everyMutantIsRefusedOrWhole() {
    const QString file = dir_.filePath("every.sfproj");
    saveProject(everySection(), file.toStdString());
    QFile f(file);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray good = f.readAll();
    const QByteArray payload =
        good.mid(test::kHeaderSize, good.size() - test::kHeaderSize - test::kChecksumSize);
    const QString mutantFile = dir_.filePath("mutant.sfproj");
    int refused = 0, mutants = 0;
    forEachMutant(payload, [&](const QString& how, const QByteArray& bytes) {
        ++mutants;
        expectRefusedOrWhole(mutantFile, how, bytes, refused);
        return !QTest::currentTestFailed();
    });
    qInfo("%d of %d mutants of a %lld-byte payload refused, the others loaded whole", refused,
          mutants, qint64(payload.size()));
}

QTEST_GUILESS_MAIN(TestPayloadFuzz)
#include "tst_payloadfuzz.moc"
