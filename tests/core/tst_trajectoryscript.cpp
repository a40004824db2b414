// Trajectory scripts (core/script): presses at sampled points made exactly as
// the generators make them, moves and waits of the frame counts their
// seconds give, errors named by line and column (a syntax error where the
// parser stopped, a runtime error and a bad argument at their statement),
// a runaway script interrupted within its time limit, and nothing returned
// from a script that fails.
#include "ShapeFixtures.h"
#include "mesh/SurfaceRegion.h"
#include "mesh/SurfaceSamples.h"
#include "script/TrajectoryScript.h"
#include "train/TrajectoryGenerator.h"

#include <QElapsedTimer>
#include <QtTest>

#include <atomic>
#include <chrono>
#include <thread>

using namespace sf;

namespace {

const IndexedMesh& ball() {
    static const IndexedMesh skin = test::icosphere(3, 0.05);
    return skin;
}

ScriptSetting setting() {
    ScriptSetting s;
    s.skin = &ball();
    s.toolRadius = 0.01;
    s.frameSeconds = 0.01;
    s.timeLimitSeconds = 5.0;
    return s;
}

ScriptError errorOf(const std::string& source, double timeLimit = 5.0) {
    ScriptSetting s = setting();
    s.timeLimitSeconds = timeLimit;
    try {
        runTrajectoryScript(source, "test.js", s);
    } catch (const ScriptError& e) {
        return e;
    }
    return ScriptError("test.js", 0, 0, "no error");
}

} // namespace

class TestTrajectoryScript : public QObject {
    Q_OBJECT
private slots:
    void pressesAtSampledPointsAreTheGenerators() {
        const ScriptRun run = runTrajectoryScript(
            "var points = sample('up', 3, 5);\n"
            "for (var i = 0; i < points.length; ++i) { press(points[i], 0.2, 2.99); emit('p' + i); }\n"
            "log(points.length + ' presses, radius ' + radius);\n",
            "test.js", setting());
        QCOMPARE(run.trajectories.size(), std::size_t(3));
        std::string why;
        const std::vector<SurfacePoint> points =
            spreadPoints(ball(), regionTriangles(ball(), UpAxis::PlusZ, *parseSurfaceRegion("up", why)), 3, 5);
        GeneratorSettings g;
        g.toolRadius = 0.01;
        g.frameSeconds = 0.01;
        g.depthFraction = 0.2;
        g.frames = 299; // 2.99 s at 0.01 s
        for (std::size_t i = 0; i < 3; ++i) {
            const Trajectory& t = run.trajectories[i];
            QCOMPARE(t.name, "p" + std::to_string(i));
            QCOMPARE(t.source, TrajectorySource::Script);
            QCOMPARE(t.toolRadius, 0.01);
            QCOMPARE(t.frameSeconds, 0.01);
            const Trajectory expected = moveAt(ball(), points[i], g, Eigen::Vector3d::Zero(), "press");
            QCOMPARE(t.poses, expected.poses);
        }
        QCOMPARE(run.log, std::vector<std::string>{"3 presses, radius 0.01"});
        // The same script, the same trajectories.
        QCOMPARE(runTrajectoryScript("var p = sample('up', 3, 5); press(p[1], 0.2, 2.99); emit('again');",
                                     "test.js", setting()).trajectories[0].poses,
                 run.trajectories[1].poses);
    }

    void movesAndWaitsTakeTheirFrames() {
        const ScriptRun run = runTrajectoryScript(
            "moveTo([0, 0, 0.1], 0);\nmoveTo([0, 0, 0.2], 0.1);\nwait(0.05);\nemit('line', {test: true});\n"
            "press(top(), 0.1, 1);\nmoveTo([0.1, 0, 0.1], 0.3);\nemit('after');\n",
            "test.js", setting());
        QCOMPARE(run.trajectories.size(), std::size_t(2));
        const Trajectory& line = run.trajectories[0];
        QCOMPARE(line.role, TrajectoryRole::Test);
        QCOMPARE(line.frameCount(), 1 + 10 + 5);
        QVERIFY((line.poses[5].position - Eigen::Vector3d(0, 0, 0.15)).norm() < 1e-15);
        QCOMPARE(line.poses[15].position, Eigen::Vector3d(0, 0, 0.2));
        // The top press from rest: 100 frames, then 30 to the point.
        QCOMPARE(run.trajectories[1].frameCount(), 100 + 30);
        QCOMPARE(run.trajectories[1].role, TrajectoryRole::Training);
    }

    void errorsNameTheirLineAndColumn() {
        // "var b = a +;": the parser stops at the ';', column 12.
        ScriptError e = errorOf("var a = 1;\nvar b = a +;\n");
        QCOMPARE(e.line(), 2);
        QCOMPARE(e.column(), 12);
        QVERIFY2(QString(e.what()).startsWith("test.js:2:12: SyntaxError"), e.what());
        // A runtime error: its statement's first character.
        e = errorOf("var x = 1;\n\n   nosuch(x);\n");
        QCOMPARE(e.line(), 3);
        QCOMPARE(e.column(), 4);
        QVERIFY2(QString(e.what()).contains("nosuch"), e.what());
        // A bad argument to the API, at the call.
        e = errorOf("var p = top();\nmoveTo([0, 0, 1], 0);\n  press(p, 0.1);\n");
        QCOMPARE(e.line(), 3);
        QVERIFY2(QString(e.what()).contains("press: seconds must be a number"), e.what());
        e = errorOf("moveTo([0, 0], 1);");
        QVERIFY2(QString(e.what()).contains("[x, y, z]"), e.what());
        e = errorOf("press([0, 0, 1], 0.1, 1);");
        QVERIFY2(QString(e.what()).contains("from top() or sample()"), e.what());
        e = errorOf("sample('sideways', 3, 1);");
        QVERIFY2(QString(e.what()).contains("sideways"), e.what());
        e = errorOf("wait(1);");
        QVERIFY2(QString(e.what()).contains("nowhere yet"), e.what());
        e = errorOf("moveTo([0, 0, 1], 1);\nemit('press');");
        QVERIFY2(QString(e.what()).contains("cannot name"), e.what());
        e = errorOf("var nothing = 1;");
        QVERIFY2(QString(e.what()).contains("emitted no trajectory"), e.what());
        QCOMPARE(e.line(), 0); // no line is at fault
        e = errorOf("moveTo([0, 0, 1], 1e9);");
        QVERIFY2(QString(e.what()).contains("frames"), e.what());
    }

    void runawayScriptIsInterrupted() {
        QElapsedTimer clock;
        clock.start();
        const ScriptError e = errorOf("var i = 0;\nwhile (true) { ++i; }\n", 0.2);
        QVERIFY2(QString(e.what()).contains("interrupted"), e.what());
        QVERIFY(clock.elapsed() < 3000);
        // An emit before the loop is not kept: a failed run returns nothing (errorOf threw).
        QVERIFY_THROWS_EXCEPTION(ScriptError, [] {
            ScriptSetting s = setting();
            s.timeLimitSeconds = 0.2;
            runTrajectoryScript("moveTo([0,0,1],0); moveTo([0,0,2],1); emit('kept?');\nfor (;;) {}", "test.js", s);
        }());
    }

    // Cancelled from another thread (the window closing), long before its time limit.
    void runningScriptIsCancelled() {
        std::atomic<bool> cancel{false};
        ScriptSetting s = setting();
        s.timeLimitSeconds = 60.0;
        s.cancel = &cancel;
        QElapsedTimer clock;
        clock.start();
        std::thread stopper([&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(200));
            cancel = true;
        });
        std::string what;
        try {
            runTrajectoryScript("for (;;) {}", "test.js", s);
        } catch (const ScriptError& e) {
            what = e.what();
        }
        stopper.join();
        QCOMPARE(QString::fromStdString(what), QString("test.js: cancelled"));
        QVERIFY(clock.elapsed() < 5000);
        // Not set: the script runs to its end.
        cancel = false;
        QCOMPARE(runTrajectoryScript("press(top(), 0.1, 1); emit('a');", "test.js", s).trajectories.size(), std::size_t(1));
    }
};

QTEST_GUILESS_MAIN(TestTrajectoryScript)
#include "tst_trajectoryscript.moc"
