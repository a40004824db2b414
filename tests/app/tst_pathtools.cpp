// Stage 4 in the window, every way to add a trajectory: the generator's
// preview follows its fields (drawn in the viewport, an error says why it
// draws nothing), keyframes are added, edited and refused with the row
// named, a script's error marks its line and a runaway script is stopped
// (the project unchanged both times), a tool track CSV's bad row is named by
// its line, and a recording of the interactive probe becomes a trajectory
// at the simulation's rate. Each addition is undone.
#include "BallWindow.h"

#include "InteractiveProbe.h"
#include "CoarseTools.h"
#include "MainWindow.h"
#include "PathTools.h"
#include "ProjectDocument.h"

#include "io/ProjectFile.h"
#include "panels/KeyframeDialog.h"
#include "panels/ScriptEditor.h"
#include "panels/ScriptHighlighter.h"
#include "panels/TrajectoryPanel.h"
#include "viewport/Viewport.h"

#include <QAction>
#include <QCheckBox>
#include <QDialogButtonBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QtTest>

using namespace sf;

namespace {

int differingPixels(const QImage& a, const QImage& b) {
    int n = 0;
    for (int y = 0; y < std::min(a.height(), b.height()); ++y)
        for (int x = 0; x < std::min(a.width(), b.width()); ++x)
            n += a.pixel(x, y) != b.pixel(x, y);
    return n;
}

} // namespace

class TestPathTools : public QObject {
    Q_OBJECT

private:
    QTemporaryDir dir_;
    std::unique_ptr<gui::MainWindow> window_;
    widgets::TrajectoryPanel* paths() { return window_->trajectoryPanel(); }
    gui::PathTools* tools() { return window_->pathTools(); }
    widgets::Viewport* view() { return window_->viewport(); }
    const Project& project() { return window_->document()->project(); }
    // The project as it is now, to compare with later (Project's == compares every field).
    Project snapshot() { return project(); }
    void click(const char* name) {
        auto* button = window_->findChild<QPushButton*>(name);
        QVERIFY2(button, name);
        QTest::mouseClick(button, Qt::LeftButton);
    }
    void setCell(QTableWidget* table, int row, int column, const QString& text) {
        table->item(row, column)->setText(text);
    }
    void okKeyframes() {
        auto* buttons = tools()->keyframeDialog()->findChild<QDialogButtonBox*>();
        QTest::mouseClick(buttons->button(QDialogButtonBox::Ok), Qt::LeftButton);
    }
    void saveShot(const QString& name, QWidget* widget = nullptr) {
        const QString shots = qEnvironmentVariable("STAMPFORGE_TEST_SHOTS");
        if (!shots.isEmpty())
            (widget ? widget : static_cast<QWidget*>(window_.get()))->grab().save(shots + "/" + name + ".png");
    }
    QString writeFile(const QString& name, const QByteArray& text) {
        QFile f(dir_.filePath(name));
        if (!f.open(QIODevice::WriteOnly))
            return {};
        f.write(text);
        return f.fileName();
    }

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init() {
        window_ = test::ballWindow(dir_.path());
        QVERIFY(window_);
    }
    void cleanup() { window_.reset(); }

    void previewFollowsTheGenerator();
    void keyframesAddedEditedAndRefused();
    void scriptErrorsMarkTheirLine();
    void scriptAddsTrajectories();
    void highlighterColoursTheScript();
    void toolTrackImportNamesTheBadLine();
    void recordingKeepsTheProbeTrack();
    void playbackKeys();
};

void TestPathTools::previewFollowsTheGenerator() {
    const QImage before = view()->grabFramebuffer();
    paths()->findChild<QSpinBox*>("generateCount")->setValue(3);
    QTRY_COMPARE_WITH_TIMEOUT(view()->pathPreviewCount(), 3, 3000);
    QVERIFY(paths()->previewNote().contains("3 trajectories"));
    QVERIFY(project().trajectories.empty()); // a preview adds nothing
    const QImage shown = view()->grabFramebuffer();
    QVERIFY2(differingPixels(before, shown) > 200, "the preview's lines are not in the image");
    saveShot("path-preview");
    // What Generate adds is what the preview drew.
    const std::vector<Trajectory> expected = tools()->generated(paths()->request());
    QCOMPARE(expected.size(), std::size_t(3));

    paths()->findChild<QSpinBox*>("generateCount")->setValue(5);
    QTRY_COMPARE_WITH_TIMEOUT(view()->pathPreviewCount(), 5, 3000);
    paths()->findChild<QLineEdit*>("generateRegion")->setText("box:9,9,9,10,10,10");
    QTRY_COMPARE_WITH_TIMEOUT(view()->pathPreviewCount(), 0, 3000);
    QVERIFY2(paths()->previewNote().startsWith("No preview"), qPrintable(paths()->previewNote()));
    paths()->findChild<QLineEdit*>("generateRegion")->setText("up");
    QTRY_COMPARE_WITH_TIMEOUT(view()->pathPreviewCount(), 5, 3000);
    paths()->findChild<QCheckBox*>("previewPaths")->setChecked(false);
    QCOMPARE(view()->pathPreviewCount(), 0);
    paths()->findChild<QCheckBox*>("previewPaths")->setChecked(true);
    QCOMPARE(view()->pathPreviewCount(), 5);

    click("generateTrajectories");
    QCOMPARE(project().trajectories.size(), std::size_t(5));
    QCOMPARE(view()->pathPreviewCount(), 0); // drawn as trajectories now, not twice
    auto* list = paths()->findChild<QTreeWidget*>("trajectoryList");
    list->setCurrentItem(list->topLevelItem(1));
    QVERIFY(view()->trajectoryPathShown());
    list->setCurrentItem(nullptr);
    QVERIFY(!view()->trajectoryPathShown());
}

void TestPathTools::keyframesAddedEditedAndRefused() {
    const double h = project().coarse->settings.timeStep;
    click("newKeyframes");
    widgets::KeyframeDialog* dialog = tools()->keyframeDialog();
    QVERIFY(dialog && dialog->isVisible());
    auto* table = dialog->findChild<QTableWidget*>("keyframeTable");
    QCOMPARE(table->rowCount(), 4); // a press at the top to start from
    saveShot("keyframes", dialog);
    okKeyframes();
    QVERIFY(!dialog->isVisible());
    QCOMPARE(project().trajectories.size(), std::size_t(1));
    const Trajectory added = project().trajectories[0];
    QCOMPARE(added.source, TrajectorySource::Keyframes);
    QCOMPARE(added.keyframes.keyframes.size(), std::size_t(4));
    QCOMPARE(added.frameCount(), int(std::lround(2.5 / h)) + 1);
    QCOMPARE(added.frameSeconds, h);
    // The path goes through every keyframe at its time.
    for (const Keyframe& k : added.keyframes.keyframes)
        QVERIFY((added.poses[std::size_t(std::lround(k.time / h))].position - k.pose.position).norm() < 1e-9);

    // Edited: the last keyframe half a second later, a turn on the second.
    auto* list = paths()->findChild<QTreeWidget*>("trajectoryList");
    list->setCurrentItem(list->topLevelItem(0));
    QVERIFY(window_->findChild<QPushButton*>("editKeyframes")->isEnabled());
    click("editKeyframes");
    QVERIFY(dialog->isVisible());
    setCell(table, 3, 0, "3");
    for (int c = 4; c < 8; ++c)
        setCell(table, 1, c, c == 6 ? "0.7071067811865476" : c == 7 ? "0.7071067811865476" : "0");
    okKeyframes();
    QVERIFY(!dialog->isVisible());
    QCOMPARE(project().trajectories.size(), std::size_t(1));
    QCOMPARE(project().trajectories[0].frameCount(), int(std::lround(3.0 / h)) + 1);
    QCOMPARE(project().trajectories[0].keyframes.keyframes[3].time, 3.0);
    // The cells not edited keep their exact values (the table shows them rounded).
    QVERIFY(project().trajectories[0].keyframes.keyframes[0] == added.keyframes.keyframes[0]);
    QVERIFY(project().trajectories[0].keyframes.keyframes[2] == added.keyframes.keyframes[2]);
    QVERIFY(std::abs(project().trajectories[0].keyframes.keyframes[1].pose.orientation.z() - std::sqrt(0.5)) < 1e-12);
    window_->document()->undoStack()->undo();
    QVERIFY(project().trajectories[0] == added);

    // Refused, with the row named; the dialog stays open and nothing changes.
    const Project before = snapshot();
    click("editKeyframes");
    setCell(table, 2, 0, "soon");
    okKeyframes();
    QVERIFY(dialog->isVisible());
    QVERIFY2(dialog->error().contains("row 3") && dialog->error().contains("Time"), qPrintable(dialog->error()));
    setCell(table, 2, 0, "0.5"); // before row 2's time
    okKeyframes();
    QVERIFY(dialog->isVisible());
    QVERIFY2(dialog->error().contains("keyframe 3"), qPrintable(dialog->error()));
    setCell(table, 2, 0, "1.5");
    setCell(table, 2, 5, "1"); // one quaternion cell of four
    okKeyframes();
    QVERIFY2(dialog->error().contains("row 3") && dialog->error().contains("four"), qPrintable(dialog->error()));
    dialog->reject();
    QVERIFY(snapshot() == before);
    // Cancelled, or OK without a change: no edit either.
    click("editKeyframes");
    okKeyframes();
    QVERIFY(snapshot() == before);
    window_->document()->undoStack()->undo();
    QVERIFY(project().trajectories.empty());
}

void TestPathTools::scriptErrorsMarkTheirLine() {
    click("openScriptEditor");
    widgets::ScriptEditor* editor = tools()->scriptEditor();
    QVERIFY(editor && editor->isVisible());
    const Project before = snapshot();
    QSignalSpy done(tools(), &gui::PathTools::scriptFinished);

    struct Case {
        const char* source;
        int line;
        const char* says;
    };
    const Case cases[] = {
        {"var p = top();\npress(p, 0.1, 1);\nnoSuchFunction();\nemit(\"x\");\n", 3, "noSuchFunction"},
        {"var a = 1;\nvar b = ;\n", 2, ""},
        {"press(top(), 0.1, 1);\nemit(\"ok\");\npress([0, 0, 0], 0.1, 1);\n", 3, "normal"},
    };
    for (const Case& c : cases) {
        editor->setSource(QString::fromLatin1(c.source), dir_.filePath("broken.js"));
        QTest::mouseClick(editor->findChild<QPushButton*>("runScript"), Qt::LeftButton);
        QVERIFY(done.wait(20000));
        QCOMPARE(done.takeFirst().first().toBool(), false);
        QCOMPARE(editor->markedLine(), c.line);
        QCOMPARE(editor->editor()->textCursor().blockNumber() + 1, c.line);
        // The cursor at the column the message gives ("FILE:LINE:COLUMN: ...").
        const QStringList parts = editor->message().split(':');
        QVERIFY(parts.size() > 3);
        QCOMPARE(editor->editor()->textCursor().positionInBlock() + 1, parts[2].toInt());
        QVERIFY2(editor->message().contains("broken.js:" + QString::number(c.line)), qPrintable(editor->message()));
        QVERIFY2(editor->message().contains(c.says), qPrintable(editor->message()));
        QVERIFY(snapshot() == before); // nothing of a failed run is kept
    }
    saveShot("script-error", editor);
    // A syntax error's column is the engine's: after "var b = " on line 2.
    editor->setSource("var a = 1;\nvar b = ;\n", dir_.filePath("broken.js"));
    QTest::mouseClick(editor->findChild<QPushButton*>("runScript"), Qt::LeftButton);
    QVERIFY(done.wait(20000));
    done.clear();
    QCOMPARE(editor->editor()->textCursor().positionInBlock() + 1, 9);
    // A script that emits nothing: no line is at fault, none is marked.
    editor->setSource("var nothing = top();\n", dir_.filePath("empty.js"));
    QTest::mouseClick(editor->findChild<QPushButton*>("runScript"), Qt::LeftButton);
    QVERIFY(done.wait(20000));
    QCOMPARE(done.takeFirst().first().toBool(), false);
    QCOMPARE(editor->markedLine(), 0);
    QVERIFY2(editor->message().contains("emitted no trajectory"), qPrintable(editor->message()));
    // An edit takes the mark away.
    editor->editor()->appendPlainText("// fixed");
    QCOMPARE(editor->markedLine(), 0);

    // A runaway script is interrupted at its time limit; the window stays responsive meanwhile.
    editor->setSource("while (true) {}\n", dir_.filePath("runaway.js"));
    editor->findChild<QDoubleSpinBox*>("scriptTimeLimit")->setValue(0.5);
    QElapsedTimer clock;
    clock.start();
    QTest::mouseClick(editor->findChild<QPushButton*>("runScript"), Qt::LeftButton);
    QVERIFY(tools()->scriptRunning());
    QVERIFY(!editor->findChild<QPushButton*>("runScript")->isEnabled());
    QVERIFY(done.wait(20000));
    QCOMPARE(done.takeFirst().first().toBool(), false);
    QVERIFY2(editor->message().contains("interrupted"), qPrintable(editor->message()));
    QVERIFY(clock.elapsed() < 15000);
    QVERIFY(snapshot() == before);

    // Closing the window while a script runs cancels it: the window goes at once,
    // not when the time limit ends.
    editor->setSource("while (true) {}\n", dir_.filePath("runaway.js"));
    editor->findChild<QDoubleSpinBox*>("scriptTimeLimit")->setValue(120.0);
    QTest::mouseClick(editor->findChild<QPushButton*>("runScript"), Qt::LeftButton);
    QVERIFY(tools()->scriptRunning());
    QTest::qWait(100);
    clock.restart();
    window_.reset();
    QVERIFY2(clock.elapsed() < 5000, qPrintable(QString::number(clock.elapsed())));
}

void TestPathTools::scriptAddsTrajectories() {
    click("openScriptEditor");
    widgets::ScriptEditor* editor = tools()->scriptEditor();
    QSignalSpy done(tools(), &gui::PathTools::scriptFinished);
    QCOMPARE(editor->source(), widgets::ScriptEditor::exampleScript()); // the example to start from
    QTest::mouseClick(editor->findChild<QPushButton*>("runScript"), Qt::LeftButton);
    QVERIFY(done.wait(20000));
    QCOMPARE(done.takeFirst().first().toBool(), true);
    QCOMPARE(project().trajectories.size(), std::size_t(4));
    int test = 0;
    for (const Trajectory& t : project().trajectories) {
        QCOMPARE(t.source, TrajectorySource::Script);
        QVERIFY(t.frameCount() > 10);
        test += t.role == TrajectoryRole::Test;
    }
    QCOMPARE(test, 1);
    QVERIFY(editor->message().contains("Added 4"));
    // Saved and run again from the file: names are made unique, and undo takes a run out.
    const QString saved = dir_.filePath("example.js");
    QVERIFY(editor->saveFile(saved));
    QVERIFY(editor->openFile(saved));
    QCOMPARE(editor->source(), widgets::ScriptEditor::exampleScript());
    QTest::mouseClick(editor->findChild<QPushButton*>("runScript"), Qt::LeftButton);
    QVERIFY(done.wait(20000));
    QCOMPARE(project().trajectories.size(), std::size_t(8));
    QCOMPARE(project().trajectories[4].name, std::string("scripted-1-2"));
    window_->document()->undoStack()->undo();
    QCOMPARE(project().trajectories.size(), std::size_t(4));
}

void TestPathTools::highlighterColoursTheScript() {
    click("openScriptEditor");
    widgets::ScriptEditor* editor = tools()->scriptEditor();
    editor->setSource("var p = top(); // the top\n"
                      "press(p, 0.15, \"not var\");\n"
                      "/* a comment\n"
                      "over var lines */ wait(2);\n",
                      {});
    QCoreApplication::processEvents();
    const QTextDocument& document = *editor->editor()->document();
    using H = widgets::ScriptHighlighter;
    QCOMPARE(H::kindAt(&document, 0, 0), QString("keyword"));   // var
    QCOMPARE(H::kindAt(&document, 0, 4), QString());            // p
    QCOMPARE(H::kindAt(&document, 0, 8), QString("api"));       // top
    QCOMPARE(H::kindAt(&document, 0, 18), QString("comment"));  // the top
    QCOMPARE(H::kindAt(&document, 1, 0), QString("api"));       // press
    QCOMPARE(H::kindAt(&document, 1, 9), QString("number"));    // 0.15
    QCOMPARE(H::kindAt(&document, 1, 17), QString("string"));   // var inside a string
    QCOMPARE(H::kindAt(&document, 2, 5), QString("comment"));
    QCOMPARE(H::kindAt(&document, 3, 5), QString("comment"));   // var inside the block comment
    QCOMPARE(H::kindAt(&document, 3, 18), QString("api"));      // wait, after it ends
    // Each hides what the other would start: a comment mark in a string, a quote or a
    // block comment's start in a line comment.
    editor->setSource("log(\"http://x /* not\");\n"
                      "wait(1); // it's /* still\n"
                      "wait(2);\n",
                      {});
    QCoreApplication::processEvents();
    QCOMPARE(H::kindAt(&document, 0, 10), QString("string"));  // the // inside the string
    QCOMPARE(H::kindAt(&document, 0, 21), QString());          // ) after the string
    QCOMPARE(H::kindAt(&document, 1, 12), QString("comment"));
    QCOMPARE(H::kindAt(&document, 2, 0), QString("api"));      // no block comment runs on
    QCOMPARE(H::kindAt(&document, 2, 5), QString("number"));
}

void TestPathTools::toolTrackImportNamesTheBadLine() {
    const Project before = snapshot();
    QSignalSpy failed(tools(), &gui::PathTools::failed);
    const QString bad = writeFile("bad.csv", "t,x,y,z\n0,0,0,0.1\n0.5,0,0,zero\n1,0,0,0\n");
    QVERIFY(!tools()->importTrack(bad));
    QCOMPARE(failed.count(), 1);
    const QString message = failed.first().at(1).toString();
    QVERIFY2(message.contains("bad.csv") && message.contains("line 3"), qPrintable(message));
    QVERIFY(snapshot() == before);

    const double h = project().coarse->settings.timeStep;
    const QString good = writeFile("track.csv", "0,0,0,0.1\n0.5,0,0,0.08\n1,0,0,0.1\n");
    QVERIFY(tools()->importTrack(good));
    QCOMPARE(project().trajectories.size(), std::size_t(1));
    const Trajectory& t = project().trajectories[0];
    QCOMPARE(t.name, std::string("track"));
    QCOMPARE(t.source, TrajectorySource::Imported);
    QCOMPARE(t.frameCount(), int(std::lround(1.0 / h)) + 1);
    QVERIFY((t.poses[std::size_t(std::lround(0.5 / h))].position - Eigen::Vector3d(0, 0, 0.08)).norm() < 1e-12);
    window_->document()->undoStack()->undo();
    QVERIFY(snapshot() == before);
}

void TestPathTools::recordingKeepsTheProbeTrack() {
    const Project before = snapshot();
    gui::InteractiveProbe* probe = window_->coarseTools()->probe();
    QVERIFY(!probe->running());
    QSignalSpy recorded(tools(), &gui::PathTools::recorded);
    click("recordProbe"); // turns the probe on
    QVERIFY(probe->running());
    QVERIFY(probe->recording());
    QCOMPARE(window_->findChild<QPushButton*>("recordProbe")->text(), QString("Stop Recording"));
    // Before the tool is used nothing is kept; then two presses, the second dragged,
    // with the tool parked between them.
    QTest::qWait(200);
    const QPoint centre(view()->width() / 2, view()->height() / 2);
    QVERIFY(view()->pickSkin(centre));
    QTest::mousePress(view(), Qt::LeftButton, {}, centre);
    QTRY_VERIFY_WITH_TIMEOUT(probe->shownFrame().toolActive, 3000);
    QTest::qWait(200);
    QTest::mouseRelease(view(), Qt::LeftButton, {}, centre);
    QTRY_VERIFY_WITH_TIMEOUT(!probe->shownFrame().toolActive, 3000);
    QTest::qWait(150);
    QTest::mousePress(view(), Qt::LeftButton, {}, centre);
    QTRY_VERIFY_WITH_TIMEOUT(probe->shownFrame().toolActive, 3000);
    QTest::qWait(200);
    for (int i = 1; i <= 10; ++i) {
        QTest::mouseMove(view(), centre + QPoint(4 * i, 0));
        QTest::qWait(20);
    }
    QTest::mouseRelease(view(), Qt::LeftButton, {}, centre + QPoint(40, 0));
    QTest::qWait(200); // parked: not kept
    click("recordProbe");
    QVERIFY(!probe->recording());
    QCOMPARE(recorded.count(), 1); // Stop adds it at once
    QCOMPARE(recorded.first().first().toInt(), 2);
    QCOMPARE(project().trajectories.size(), std::size_t(2)); // one per press
    const double diagonal = project().skin.bounds().diagonal();
    for (const Trajectory& t : project().trajectories) {
        QCOMPARE(t.source, TrajectorySource::Recorded);
        QCOMPARE(t.frameSeconds, project().coarse->settings.timeStep);
        QCOMPARE(t.toolRadius, probe->toolRadius());
        QVERIFY2(t.frameCount() > 10, qPrintable(QString::number(t.frameCount())));
        // Every step of the simulation, none skipped and none parked: the tool never moves
        // faster than its top speed (2 object diagonals a second) between two poses.
        const double maxStep = 2.0 * diagonal * t.frameSeconds;
        for (std::size_t i = 1; i < t.poses.size(); ++i)
            QVERIFY2((t.poses[i].position - t.poses[i - 1].position).norm() <= maxStep * (1 + 1e-9),
                     qPrintable(QString("%1 step %2").arg(QString::fromStdString(t.name)).arg(i)));
        // It starts where the tool first touched, one radius out from the skin.
        const Eigen::Vector3d centreOfBall = 0.5 * (project().skin.bounds().min + project().skin.bounds().max);
        QVERIFY(std::abs((t.poses.front().position - centreOfBall).norm() - (0.05 + t.toolRadius)) < 0.01);
    }
    window_->document()->undoStack()->undo(); // both, in one step
    QVERIFY(snapshot() == before);

    // Stopping the probe while recording keeps what was recorded.
    click("recordProbe");
    QTest::mousePress(view(), Qt::LeftButton, {}, centre);
    QTRY_VERIFY_WITH_TIMEOUT(probe->shownFrame().toolActive, 3000);
    QTest::qWait(200);
    window_->coarseTools()->probeAction()->trigger(); // the probe off, the button pressed
    QTest::mouseRelease(view(), Qt::LeftButton, {}, centre);
    QVERIFY(!probe->recording());
    QVERIFY(!window_->findChild<QPushButton*>("recordProbe")->isChecked());
    QTRY_COMPARE_WITH_TIMEOUT(recorded.count(), 2, 2000); // a moment later
    QCOMPARE(project().trajectories.size(), std::size_t(1));
    window_->document()->undoStack()->undo();

    // A recording whose project is closed is dropped, not added to the next one.
    click("recordProbe");
    QTest::mousePress(view(), Qt::LeftButton, {}, centre);
    QTRY_VERIFY_WITH_TIMEOUT(probe->shownFrame().toolActive, 3000);
    QTest::qWait(200);
    QTest::mouseRelease(view(), Qt::LeftButton, {}, centre);
    const QString other = dir_.filePath("other.sfproj");
    saveProject(test::heldBall(), other.toStdString());
    QVERIFY(window_->openProject(other)); // asks nothing: setInteractive(false)
    QTest::qWait(100);
    QVERIFY(project().trajectories.empty());
    QVERIFY(!probe->recording());
}

// gui.md's keys: Space plays and pauses, the arrows step, wherever the focus is
// but in a field that takes them.
void TestPathTools::playbackKeys() {
    click("generateTrajectories");
    auto* list = paths()->findChild<QTreeWidget*>("trajectoryList");
    list->setCurrentItem(list->topLevelItem(0));
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    view()->setFocus();
    QCOMPARE(paths()->playbackFrame(), 0);
    QTest::keyClick(view(), Qt::Key_Right);
    QTest::keyClick(view(), Qt::Key_Right);
    QCOMPARE(paths()->playbackFrame(), 2);
    QTest::keyClick(view(), Qt::Key_Left);
    QCOMPARE(paths()->playbackFrame(), 1);
    QTest::keyClick(view(), Qt::Key_Space);
    QVERIFY(paths()->playing());
    QTest::keyClick(view(), Qt::Key_Space);
    QVERIFY(!paths()->playing());
    // The first frame is as far back as it goes.
    for (int i = 0; i < 5; ++i)
        QTest::keyClick(view(), Qt::Key_Left);
    QCOMPARE(paths()->playbackFrame(), 0);
}

QTEST_MAIN(TestPathTools)
#include "tst_pathtools.moc"
