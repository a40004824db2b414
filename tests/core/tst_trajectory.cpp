// The generated probe trajectories: where they start, how deep they go, that
// they move smoothly, and that bad moves are refused.
#include "common/Error.h"
#include "train/Trajectory.h"

#include <QtTest>

using namespace sf;

class TestTrajectory : public QObject {
    Q_OBJECT

private slots:
    void lineHasEvenSteps();
    void lineNeedsTwoFrames();
    void pressGoesInHoldsAndComesBack();
    void pressThenSlideMovesAlongTheSurface();
    void pressSpeedIsBounded();
    void badPressesAreRefused_data();
    void badPressesAreRefused();
};

void TestTrajectory::lineHasEvenSteps() {
    const Trajectory t = lineTrajectory({0, 0, 0}, {1, 2, 2}, 4);
    QCOMPARE(t.frameCount(), 4);
    QCOMPARE(t.poses.front().position, Eigen::Vector3d(0, 0, 0));
    QCOMPARE(t.poses.back().position, Eigen::Vector3d(1, 2, 2));
    for (int i = 1; i < 4; ++i)
        QVERIFY(std::abs((t.poses[i].position - t.poses[i - 1].position).norm() - 1.0) < 1e-12);
}

void TestTrajectory::lineNeedsTwoFrames() {
    QVERIFY_THROWS_EXCEPTION(InvalidParameter, lineTrajectory({0, 0, 0}, {1, 0, 0}, 1));
}

void TestTrajectory::pressGoesInHoldsAndComesBack() {
    PressMove m;
    m.surfacePoint = {0, 0, 1};
    m.inwardNormal = {0, 0, -2}; // not normalised on purpose
    m.toolRadius = 0.1;
    m.depth = 0.2;
    m.framesIn = 10;
    m.framesHold = 5;
    m.framesOut = 10;
    const Trajectory t = pressTrajectory(m);
    QCOMPARE(t.frameCount(), 1 + 10 + 5 + 10);
    QCOMPARE(t.name, std::string("press"));
    // Starts clear of the surface: the sphere does not touch it.
    QVERIFY(t.poses.front().position.z() - m.toolRadius > 1.0);
    // The tip reaches exactly `depth` below the surface, and stays there.
    double deepestTip = 1e9;
    for (const ToolPose& p : t.poses)
        deepestTip = std::min(deepestTip, p.position.z() - m.toolRadius);
    QVERIFY(std::abs(deepestTip - (1.0 - 0.2)) < 1e-12);
    QCOMPARE(t.poses[11].position, t.poses[15].position);
    QVERIFY((t.poses.back().position - t.poses.front().position).norm() < 1e-12);
}

void TestTrajectory::pressThenSlideMovesAlongTheSurface() {
    PressMove m;
    m.surfacePoint = {0, 0, 0};
    m.inwardNormal = {0, 0, -1};
    m.toolRadius = 0.05;
    m.depth = 0.02;
    m.slideDirection = {1, 0, 0.7}; // made tangent
    m.slideDistance = 0.3;
    m.framesSlide = 20;
    const Trajectory t = pressTrajectory(m);
    QCOMPARE(t.name, std::string("press-slide"));
    const int slideEnd = 1 + m.framesIn + m.framesHold + m.framesSlide - 1;
    const Eigen::Vector3d slid =
        t.poses[slideEnd].position - t.poses[slideEnd - m.framesSlide].position;
    QVERIFY((slid - Eigen::Vector3d(0.3, 0, 0)).norm() < 1e-12);
}

void TestTrajectory::pressSpeedIsBounded() {
    // Eased moves: no step is more than 1.5x the mean step of its phase.
    PressMove m;
    m.surfacePoint = {0, 0, 0};
    m.inwardNormal = {0, 0, -1};
    m.toolRadius = 0.1;
    m.depth = 0.3;
    const Trajectory t = pressTrajectory(m);
    const double meanIn = (0.1 * 0.1 + 0.3) / m.framesIn;
    for (int i = 1; i <= m.framesIn; ++i)
        QVERIFY((t.poses[i].position - t.poses[i - 1].position).norm() <= 1.5 * meanIn + 1e-12);
}

void TestTrajectory::badPressesAreRefused_data() {
    QTest::addColumn<int>("which");
    QTest::newRow("zero normal") << 0;
    QTest::newRow("negative depth") << 1;
    QTest::newRow("zero radius") << 2;
    QTest::newRow("no frames in") << 3;
    QTest::newRow("slide along the normal") << 4;
}

void TestTrajectory::badPressesAreRefused() {
    QFETCH(int, which);
    PressMove m;
    m.surfacePoint = {0, 0, 0};
    m.inwardNormal = {0, 0, -1};
    m.toolRadius = 0.1;
    m.depth = 0.1;
    switch (which) {
    case 0:
        m.inwardNormal = Eigen::Vector3d::Zero();
        break;
    case 1:
        m.depth = -0.1;
        break;
    case 2:
        m.toolRadius = 0.0;
        break;
    case 3:
        m.framesIn = 0;
        break;
    case 4:
        m.slideDirection = {0, 0, 1};
        m.slideDistance = 0.1;
        m.framesSlide = 5;
        break;
    }
    QVERIFY_THROWS_EXCEPTION(InvalidParameter, pressTrajectory(m));
}

QTEST_GUILESS_MAIN(TestTrajectory)
#include "tst_trajectory.moc"
