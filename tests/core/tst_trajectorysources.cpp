// The sources of probe trajectories: points spread over a region of the skin
// (on the surface, inside the region, evenly: nearest-neighbour distances
// within a factor of each other), generated grids reproducible from their
// seed and starting where the surface is, keyframes joined linearly and
// smoothly (through every keyframe, without a kink), and tool tracks read
// from CSV with every malformed row reported by its line.
#include "ShapeFixtures.h"
#include "common/Error.h"
#include "io/ToolTrackCsv.h"
#include "mesh/TriangleGeometry.h"
#include "train/TrajectoryGenerator.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

using namespace sf;
using sf::test::icosphere;

namespace {

// The distance from p to the skin (brute force over its triangles).
double distanceToSkin(const IndexedMesh& skin, const Eigen::Vector3d& p) {
    double best = HUGE_VAL;
    for (const auto& t : skin.triangles)
        best = std::min(best, (p - closestPointOnTriangle(p, skin.positions[t[0]], skin.positions[t[1]],
                                                          skin.positions[t[2]]).point).norm());
    return best;
}

std::vector<double> nearestNeighbourDistances(const std::vector<SurfacePoint>& points) {
    std::vector<double> nearest;
    for (std::size_t i = 0; i < points.size(); ++i) {
        double best = HUGE_VAL;
        for (std::size_t j = 0; j < points.size(); ++j)
            if (j != i)
                best = std::min(best, (points[i].position - points[j].position).norm());
        nearest.push_back(best);
    }
    return nearest;
}

Keyframe at(double time, const Eigen::Vector3d& position,
            const Eigen::Quaterniond& turn = Eigen::Quaterniond::Identity()) {
    return {time, {position, turn}};
}

GeneratorSettings settingsFor(double radius) {
    GeneratorSettings s;
    s.toolRadius = radius;
    s.frames = 40;
    s.frameSeconds = 0.01;
    return s;
}

} // namespace

class TestTrajectorySources : public QObject {
    Q_OBJECT
private slots:
    void spreadPointsLieOnTheRegionEvenly();
    void regionsParseAndRefuse_data();
    void regionsParseAndRefuse();
    void gridIsReproducibleAndStartsAtTheSurface();
    void emptyRegionIsRefused();
    void linearKeyframesInterpolate();
    void smoothKeyframesPassThroughWithoutAKink();
    void badKeyframesAreNamed();
    void csvReadsWithAndWithoutHeader();
    void malformedCsvRowsNameTheirLine_data();
    void malformedCsvRowsNameTheirLine();

private:
    QTemporaryDir dir_;
    std::string csv(const char* name, const std::string& text) {
        const std::string path = dir_.filePath(name).toStdString();
        std::ofstream(path) << text;
        return path;
    }
};

void TestTrajectorySources::spreadPointsLieOnTheRegionEvenly() {
    const IndexedMesh sphere = icosphere(4, 1.0);
    SurfaceRegion up; // +z: normal . z >= 0.7
    const std::vector<int> triangles = regionTriangles(sphere, UpAxis::PlusZ, up);
    QVERIFY(!triangles.empty());
    const std::vector<SurfacePoint> points = spreadPoints(sphere, triangles, 40, 7);
    QCOMPARE(points.size(), std::size_t(40));
    for (const SurfacePoint& p : points) {
        QVERIFY(distanceToSkin(sphere, p.position) < 1e-12);
        QVERIFY(std::find(triangles.begin(), triangles.end(), p.triangle) != triangles.end());
        // On the unit sphere the outward normal is the position, to the tessellation's accuracy.
        QVERIFY(p.normal.dot(p.position.normalized()) > 0.99);
        QVERIFY(p.normal.z() > 0.6);
    }
    // Farthest-point sampling: each point is at least the covering radius from
    // the others, and none is farther than about twice it from its nearest.
    const std::vector<double> nearest = nearestNeighbourDistances(points);
    const auto [lo, hi] = std::minmax_element(nearest.begin(), nearest.end());
    qInfo("nearest-neighbour distances %.4f .. %.4f (ratio %.2f)", *lo, *hi, *hi / *lo);
    QVERIFY(*hi < 2.5 * *lo);
    // A random scatter of as many points is far less even (ratio ~5-10).
    QCOMPARE(spreadPoints(sphere, triangles, 40, 7).front().position, points.front().position);
    QVERIFY(spreadPoints(sphere, triangles, 40, 8).front().position != points.front().position);
}

void TestTrajectorySources::regionsParseAndRefuse_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<bool>("valid");
    QTest::newRow("up") << "up" << true;
    QTest::newRow("all") << "all" << true;
    QTest::newRow("box") << "box:-1,-1,0,1,1,2" << true;
    QTest::newRow("facing") << "facing:1,0,0,0.5" << true;
    QTest::newRow("box of five") << "box:0,0,0,1,1" << false;
    QTest::newRow("box inside out") << "box:1,0,0,0,1,1" << false;
    QTest::newRow("facing no direction") << "facing:0,0,0,0.5" << false;
    QTest::newRow("facing cosine 2") << "facing:0,0,1,2" << false;
    QTest::newRow("word in box") << "box:0,0,a,1,1,1" << false;
    QTest::newRow("trailing comma") << "box:0,0,0,1,1,1," << false;
    QTest::newRow("down") << "down" << false;
}

void TestTrajectorySources::regionsParseAndRefuse() {
    QFETCH(QString, text);
    QFETCH(bool, valid);
    std::string why;
    const auto region = parseSurfaceRegion(text.toStdString(), why);
    QCOMPARE(region.has_value(), valid);
    if (valid) { // and the text form reads back as the same region
        std::string again;
        QVERIFY(parseSurfaceRegion(formatSurfaceRegion(*region), again) == region);
    } else {
        QVERIFY(!why.empty());
    }
}

void TestTrajectorySources::gridIsReproducibleAndStartsAtTheSurface() {
    const IndexedMesh sphere = icosphere(4, 1.0);
    std::string why;
    const SurfaceRegion box = *parseSurfaceRegion("box:-2,-2,0.2,2,2,2", why);
    GeneratorSettings s = settingsFor(0.1);
    const std::vector<Trajectory> a = gridTrajectories(sphere, UpAxis::PlusZ, box, 6, s);
    QCOMPARE(a, gridTrajectories(sphere, UpAxis::PlusZ, box, 6, s));
    s.seed = 2;
    QVERIFY(a != gridTrajectories(sphere, UpAxis::PlusZ, box, 6, s));
    QCOMPARE(a.size(), std::size_t(6));
    for (const Trajectory& t : a) {
        QCOMPARE(t.source, TrajectorySource::Generated);
        QCOMPARE(t.toolRadius, 0.1);
        QCOMPARE(t.frameSeconds, 0.01);
        QCOMPARE(t.frameCount(), s.frames);
        // The tool starts 1.1 radii out along the normal of its surface point:
        // 1.1 radii from the skin (the sphere's facets are 0.3% of its radius off it).
        const Eigen::Vector3d start = t.poses.front().position;
        QVERIFY(std::abs(distanceToSkin(sphere, start) - 0.11) < 0.003);
        QVERIFY(start.z() > 0.2); // above the box's floor
        // In by 0.2 of the thickness along the normal (the sphere's diameter,
        // 2): the centre 0.4 - 0.1 below the surface, 0.7 from the middle.
        double deepest = HUGE_VAL;
        for (const ToolPose& p : t.poses)
            deepest = std::min(deepest, p.position.norm());
        QVERIFY2(std::abs(deepest - 0.7) < 0.01, qPrintable(QString::number(deepest)));
    }
    // Slides of the same seed start at the same points and move 2 radii
    // along the surface at the bottom of the press.
    s.seed = 1;
    s.move = GeneratedMove::Slide;
    const std::vector<Trajectory> slides = gridTrajectories(sphere, UpAxis::PlusZ, box, 6, s);
    for (std::size_t i = 0; i < slides.size(); ++i) {
        QCOMPARE(slides[i].poses.front().position, a[i].poses.front().position);
        PressMove m;
        splitPressFrames(m, s.frames, true);
        const Eigen::Vector3d held = slides[i].poses[std::size_t(m.framesIn + m.framesHold)].position;
        const Eigen::Vector3d slid = slides[i].poses[std::size_t(m.framesIn + m.framesHold + m.framesSlide)].position;
        QVERIFY(std::abs((slid - held).norm() - 0.2) < 1e-12);
        // Tangent to the surface point's normal (within the 1% that the
        // interpolated normal differs from the sphere's radial one).
        QVERIFY(std::abs((slid - held).dot(held.normalized())) < 0.01 * 0.2);
    }
}

void TestTrajectorySources::emptyRegionIsRefused() {
    std::string why;
    const SurfaceRegion nowhere = *parseSurfaceRegion("box:5,5,5,6,6,6", why);
    QVERIFY_THROWS_EXCEPTION(InvalidParameter,
                             gridTrajectories(icosphere(2), UpAxis::PlusZ, nowhere, 4, settingsFor(0.1)));
    GeneratorSettings deep = settingsFor(0.1);
    deep.depthFraction = 1.0;
    QVERIFY_THROWS_EXCEPTION(InvalidParameter,
                             gridTrajectories(icosphere(2), UpAxis::PlusZ, SurfaceRegion{}, 4, deep));
}

void TestTrajectorySources::linearKeyframesInterpolate() {
    KeyframeTrack track;
    track.interpolation = Interpolation::Linear;
    track.keyframes = {at(0.0, {0, 0, 0}), at(1.0, {1, 0, 0}),
                       at(1.5, {1, 2, 0}, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())))};
    validateKeyframes(track);
    const std::vector<ToolPose> poses = sampleKeyframes(track, 0.25);
    QCOMPARE(poses.size(), std::size_t(7)); // 0, 0.25, ..., 1.5
    QVERIFY((poses[2].position - Eigen::Vector3d(0.5, 0, 0)).norm() < 1e-15);
    QVERIFY((poses[5].position - Eigen::Vector3d(1, 1, 0)).norm() < 1e-15);
    // Half way through the quarter turn: an eighth of a turn.
    QVERIFY(std::abs(Eigen::AngleAxisd(poses[5].orientation).angle() - M_PI / 4) < 1e-12);
    QCOMPARE(poses.back().position, track.keyframes.back().pose.position);
    // A span that is not a whole number of frames still ends at the last keyframe.
    const std::vector<ToolPose> uneven = sampleKeyframes(track, 0.4);
    QCOMPARE(uneven.size(), std::size_t(5)); // 0, 0.4, 0.8, 1.2, then 1.5
    QCOMPARE(uneven.back().position, track.keyframes.back().pose.position);
}

void TestTrajectorySources::smoothKeyframesPassThroughWithoutAKink() {
    KeyframeTrack track;
    track.keyframes = {at(0.0, {0, 0, 0}), at(0.5, {1, 1, 0}), at(1.5, {2, 0, 1}), at(2.0, {3, 0, 0})};
    validateKeyframes(track);
    const double h = 1e-3;
    const std::vector<ToolPose> poses = sampleKeyframes(track, h);
    for (const Keyframe& k : track.keyframes) {
        const auto f = std::size_t(std::lround(k.time / h));
        QVERIFY((poses[f].position - k.pose.position).norm() < 1e-12);
    }
    // At an inner keyframe the velocity from the left equals the one from the
    // right (to the difference quotient's O(h) error); linear joins kink there.
    auto velocityJump = [&](const std::vector<ToolPose>& p, std::size_t f) {
        const Eigen::Vector3d left = (p[f] .position - p[f - 1].position) / h;
        const Eigen::Vector3d right = (p[f + 1].position - p[f].position) / h;
        return (right - left).norm();
    };
    const std::size_t at = 500; // t = 0.5
    QVERIFY(velocityJump(poses, at) < 0.02);
    // ... and it is Catmull-Rom's: the chord of the neighbours over their time
    // apart (to the central difference's O(h^2) error, 3e-3 here).
    const Eigen::Vector3d velocity = (poses[at + 1].position - poses[at - 1].position) / (2 * h);
    QVERIFY2((velocity - Eigen::Vector3d(2, 0, 1) / 1.5).norm() < 1e-2, qPrintable(QString("%1 %2 %3").arg(velocity.x()).arg(velocity.y()).arg(velocity.z())));
    KeyframeTrack linear = track;
    linear.interpolation = Interpolation::Linear;
    QVERIFY(velocityJump(sampleKeyframes(linear, h), at) > 1.0);
}

void TestTrajectorySources::badKeyframesAreNamed() {
    KeyframeTrack track;
    track.keyframes = {at(0.0, {0, 0, 0}), at(1.0, {0, 0, 0}), at(1.0, {1, 0, 0})};
    try {
        validateKeyframes(track);
        QFAIL("a time that does not increase was accepted");
    } catch (const InvalidParameter& e) {
        QVERIFY2(std::string(e.what()).find("keyframe 3") != std::string::npos, e.what());
    }
    track.keyframes.resize(1);
    QVERIFY_THROWS_EXCEPTION(InvalidParameter, validateKeyframes(track));
    track.keyframes = {at(0.0, {0, 0, 0}), at(1.0, {NAN, 0, 0})};
    QVERIFY_THROWS_EXCEPTION(InvalidParameter, validateKeyframes(track));
    track.keyframes = {at(0.0, {0, 0, 0}), at(1.0, {1, 0, 0}, Eigen::Quaterniond(0, 0, 0, 0))};
    QVERIFY_THROWS_EXCEPTION(InvalidParameter, validateKeyframes(track));
}

void TestTrajectorySources::csvReadsWithAndWithoutHeader() {
    const KeyframeTrack plain = readToolTrackCsv(csv("plain.csv", "0,0,0,1\n0.5, 0, 0, 0.5\n\n# done\n1,0,0,0\n"),
                                                 Interpolation::Linear);
    QCOMPARE(plain.keyframes.size(), std::size_t(3));
    QCOMPARE(plain.keyframes[1].pose.position, Eigen::Vector3d(0, 0, 0.5));
    QCOMPARE(plain.interpolation, Interpolation::Linear);
    const KeyframeTrack turned = readToolTrackCsv(
        csv("turned.csv", "t,x,y,z,qx,qy,qz,qw\r\n0,0,0,0,0,0,0,2\r\n1,1,0,0,0,0,1,1\r\n"), Interpolation::Smooth);
    QCOMPARE(turned.keyframes.size(), std::size_t(2));
    QVERIFY(std::abs(turned.keyframes[0].pose.orientation.w() - 1.0) < 1e-15); // normalised
    QVERIFY(std::abs(Eigen::AngleAxisd(turned.keyframes[1].pose.orientation).angle() - M_PI / 2) < 1e-12);
}

void TestTrajectorySources::malformedCsvRowsNameTheirLine_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("where");
    QTest::newRow("word") << "0,0,0,0\n1,0,x,0\n" << "line 2";
    QTest::newRow("five columns") << "t,x,y,z\n0,0,0,0\n1,0,0,0,0\n" << "line 3";
    QTest::newRow("mixed columns") << "0,0,0,0\n1,0,0,0,0,0,0,1\n" << "line 2";
    QTest::newRow("time back") << "0,0,0,0\n# c\n2,0,0,0\n1,0,0,0\n" << "line 4";
    QTest::newRow("no turn") << "0,0,0,0,0,0,0,1\n1,0,0,0,0,0,0,0\n" << "line 2";
    QTest::newRow("bad header") << "t,x,y\n0,0,0,0\n" << "line 1";
    QTest::newRow("first row, a number missing") << "0,0.01,,0.02\n1,0,0,0\n2,0,0,0\n" << "line 1";
    QTest::newRow("first row, a letter O") << "0,0.01,0.02,O.1\n1,0,0,0\n2,0,0,0\n" << "line 1";
    QTest::newRow("infinite") << "0,0,0,0\n1,inf,0,0\n" << "line 2";
    QTest::newRow("one row") << "0,0,0,0\n" << "two";
    QTest::newRow("empty") << "" << "two";
}

void TestTrajectorySources::malformedCsvRowsNameTheirLine() {
    QFETCH(QString, text);
    QFETCH(QString, where);
    const std::string path = csv("bad.csv", text.toStdString());
    try {
        readToolTrackCsv(path, Interpolation::Linear);
        QFAIL("a malformed track was read");
    } catch (const InvalidParameter& e) {
        const std::string message = e.what();
        QVERIFY2(message.find(path) == 0, message.c_str());
        QVERIFY2(message.find(where.toStdString()) != std::string::npos, message.c_str());
    }
    QVERIFY_THROWS_EXCEPTION(InvalidParameter, readToolTrackCsv(dir_.filePath("missing.csv").toStdString(),
                                                                Interpolation::Linear));
}

QTEST_GUILESS_MAIN(TestTrajectorySources)
#include "tst_trajectorysources.moc"
