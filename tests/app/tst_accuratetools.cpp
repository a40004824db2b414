// The accurate stage in the window: the grid built from the panel off the GUI
// thread and undone; "solve accurate" for a probe pressing the ball, whose skin
// shows as a ghost with a heat map of the detail, run off the GUI thread and
// summarised in the status bar (Newton iterations, time); a long solve cancelled.
#include "../core/ShapeFixtures.h"

#include "AccurateEdit.h"
#include "AccurateTools.h"
#include "CoarseEdit.h"
#include "CoarseTools.h"
#include "InteractiveProbe.h"
#include "MainWindow.h"
#include "ProjectDocument.h"

#include "io/ProjectFile.h"
#include "panels/AccuratePanel.h"
#include "viewport/ColourLegend.h"
#include "viewport/Viewport.h"

#include <QAction>
#include <QApplication>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QScopeGuard>
#include <QSemaphore>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QThreadPool>
#include <QtTest>

using namespace sf;

Q_DECLARE_METATYPE(sf::gui::AccurateSolveResult)

namespace {

double maxDisplacement(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
    double m = 0.0;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
        m = std::max(m, (a[i] - b[i]).norm());
    return m;
}

Project ballProject() {
    Project p;
    p.name = "ball";
    p.skin = test::icosphere(3);
    p.skinSource = {"ball.obj", "obj", {}};
    gui::CoarseRequest request;
    request.skin = p.skin;
    request.gridOptions.cellsAlongLongestAxis = 5;
    p.coarse = gui::buildCoarseSetup(request).setup;
    return p;
}

} // namespace

class TestAccurateTools : public QObject {
    Q_OBJECT

private:
    QTemporaryDir dir_;
    std::unique_ptr<gui::MainWindow> window_;
    gui::AccurateTools* tools() { return window_->accurateTools(); }
    widgets::AccuratePanel* panel() { return window_->findChild<widgets::AccuratePanel*>(); }
    widgets::Viewport* viewport() { return window_->viewport(); }
    bool buildAccurate(int cells);
    // Probe mode, pressed at the view's centre until the skin has moved 5 cm
    // (the accurate model then has work to do); returns where, for the release.
    QPoint pressIn() {
        window_->coarseTools()->probeAction()->trigger();
        gui::InteractiveProbe* probe = window_->coarseTools()->probe();
        const QPoint centre(viewport()->width() / 2, viewport()->height() / 2);
        QTest::mousePress(viewport(), Qt::LeftButton, {}, centre);
        const std::vector<Eigen::Vector3d>& rest = window_->document()->project().skin.positions;
        [&] {
            QTRY_VERIFY_WITH_TIMEOUT(!probe->shownFrame().contactSet.empty() &&
                                         maxDisplacement(probe->shownFrame().skin, rest) > 0.05,
                                     5000);
        }();
        return centre;
    }
    // With STAMPFORGE_TEST_SHOTS=DIR set, the window as it looks, for a person to check.
    void saveShot(const QString& name) {
        const QString shots = qEnvironmentVariable("STAMPFORGE_TEST_SHOTS");
        if (shots.isEmpty())
            return;
        QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest); // as the event loop would
        window_->grab().save(shots + "/" + name + ".png");
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        qRegisterMetaType<gui::AccurateSolveResult>();
    }
    void init();
    void cleanup() { window_.reset(); }
    void buildIsUndoableAndSaved();
    void coarseRebuildCarriesTheAccurateStage();
    void solveWhilePressingShowsTheDetail();
    void longSolveCanBeCancelled();
    void undoDuringASolveDropsItsResult();
    void solveAtRestShowsNoDetail();
};

void TestAccurateTools::init() {
    window_ = std::make_unique<gui::MainWindow>();
    window_->setInteractive(false);
    window_->resize(1000, 700);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    const QString path = dir_.filePath("ball.sfproj");
    saveProject(ballProject(), path.toStdString());
    QVERIFY(window_->openProject(path));
    viewport()->grabFramebuffer();
}

bool TestAccurateTools::buildAccurate(int cells) {
    panel()->findChild<QSpinBox*>("accurateCells")->setValue(cells);
    QSignalSpy built(tools(), &gui::AccurateTools::built);
    QTest::mouseClick(panel()->findChild<QPushButton*>("buildAccurate"), Qt::LeftButton);
    return built.wait(60000) && built.first().first().toBool();
}

void TestAccurateTools::buildIsUndoableAndSaved() {
    QVERIFY(!tools()->solveAction()->isEnabled()); // nothing to solve yet
    // The cells typed are pending (the panel's edit model, PendingEdits) until the build.
    panel()->findChild<QSpinBox*>("accurateCells")->setValue(10);
    QCOMPARE(window_->pendingEdits(), QStringList({"Accurate: Cells along longest axis"}));
    QVERIFY(buildAccurate(10));
    QVERIFY(window_->pendingEdits().isEmpty());
    const auto& accurate = window_->document()->project().accurate;
    QVERIFY(accurate);
    QVERIFY(accurate->grid.elementCount() > window_->document()->project().coarse->grid.elementCount());
    QVERIFY(!accurate->settings.fixedNodes.empty()); // the coarse bottom support, carried over
    QVERIFY(tools()->solveAction()->isEnabled());
    QVERIFY(panel()->summary().contains(QString("%1 elements").arg(accurate->grid.elementCount())));
    const QString saved = dir_.filePath("accurate.sfproj");
    QVERIFY(window_->saveProjectAs(saved));
    QVERIFY(loadProject(saved.toStdString()).accurate == accurate);
    window_->document()->undoStack()->undo();
    QVERIFY(!window_->document()->project().accurate);
    QVERIFY(!tools()->solveAction()->isEnabled());
}

// The accurate grid nests in the coarse one: a new coarse grid rebuilds it in
// the same edit, every setting kept (the panel shows only some), and one undo
// brings both back.
void TestAccurateTools::coarseRebuildCarriesTheAccurateStage() {
    QVERIFY(buildAccurate(10)); // 2 per coarse cell
    gui::ProjectDocument* document = window_->document();
    AccurateSetup tuned = *document->project().accurate;
    tuned.settings.tandemStiffness = 3e5;
    tuned.settings.newtonTolerance = 1e-8;
    document->undoStack()->push(new gui::SetAccurateCommand(document, tuned));
    const Project before = document->project();

    window_->findChild<QSpinBox*>("cells")->setValue(4);
    QSignalSpy built(window_.get(), &gui::MainWindow::coarseBuilt);
    window_->buildCoarse();
    QVERIFY(built.wait(30000));
    QVERIFY(built.first().first().toBool());
    const Project& after = document->project();
    QVERIFY(after.coarse->grid != before.coarse->grid);
    QVERIFY(after.accurate);
    QCOMPARE(after.accurate->grid.cellCounts, (3 * after.coarse->grid.cellCounts).eval()); // 10/4
    QCOMPARE(after.accurate->grid.origin, after.coarse->grid.origin);
    QCOMPARE(after.accurate->settings.tandemStiffness, 3e5);
    QCOMPARE(after.accurate->settings.newtonTolerance, 1e-8);
    QVERIFY(!after.accurate->settings.fixedNodes.empty());

    document->undoStack()->undo();
    QVERIFY(document->project().coarse == before.coarse);
    QVERIFY(document->project().accurate == before.accurate);
}

void TestAccurateTools::solveWhilePressingShowsTheDetail() {
    QVERIFY(buildAccurate(10));
    window_->coarseTools()->probeAction()->trigger();
    gui::InteractiveProbe* probe = window_->coarseTools()->probe();
    const QPoint centre(viewport()->width() / 2, viewport()->height() / 2);
    QTest::mousePress(viewport(), Qt::LeftButton, {}, centre);
    QTRY_VERIFY_WITH_TIMEOUT(probe->shownFrame().contactSet.size() >= 1, 3000);
    // Pressed in (by 2 cm, however slowly a loaded machine runs the probe),
    // so that the solve has something to do.
    const auto pressedBy = [&] {
        const std::vector<Eigen::Vector3d>& rest = window_->document()->project().skin.positions;
        const std::vector<Eigen::Vector3d>& now = probe->shownFrame().skin;
        double largest = 0.0;
        for (std::size_t i = 0; i < std::min(rest.size(), now.size()); ++i)
            largest = std::max(largest, (now[i] - rest[i]).norm());
        return largest;
    };
    QTRY_VERIFY_WITH_TIMEOUT(pressedBy() > 0.02 && !probe->shownFrame().contactSet.empty(), 10000);
    QSignalSpy done(tools()->solveJob(), &gui::AccurateSolveJob::finished);
    QSignalSpy progress(tools()->solveJob(), &gui::AccurateSolveJob::progressed);
    {
        // The solve is off the GUI thread: with the thread pool's one thread
        // held here, "solve" returns at once and the solve waits its turn. A
        // solve run in the action's slot would be over before trigger() returned.
        QThreadPool* pool = QThreadPool::globalInstance();
        const int threads = pool->maxThreadCount();
        QSemaphore held, release;
        const auto restore = qScopeGuard([&] {
            release.release();
            pool->setMaxThreadCount(threads);
        });
        pool->setMaxThreadCount(1);
        pool->start([&] {
            held.release();
            release.acquire();
        });
        QVERIFY(held.tryAcquire(1, 10000));
        tools()->solveAction()->trigger();
        QVERIFY(tools()->solveJob()->running());
        QVERIFY(!tools()->solveAction()->isEnabled()); // one solve at a time
    }
    QVERIFY(done.wait(60000));
    const auto result = done.first().first().value<gui::AccurateSolveResult>();
    QVERIFY2(result.ok(), result.error.c_str());
    QVERIFY(result.stats.converged);
    QVERIFY(result.stats.newtonIterations > 0);
    QVERIFY(progress.count() > 0);
    // The status bar gives the solve's own iteration count and time.
    const QString status = window_->statusBar()->currentMessage();
    const QRegularExpressionMatch m =
        QRegularExpression(R"((\d+) Newton iterations?, (\d+) ms)").match(status);
    QVERIFY2(m.hasMatch(), qPrintable(status));
    QCOMPARE(m.captured(1).toInt(), result.stats.newtonIterations);
    QVERIFY2(std::abs(m.captured(2).toDouble() - result.stats.milliseconds) <= 0.5 + 1e-9,
             qPrintable(status + " vs " + QString::number(result.stats.milliseconds)));
    double largest = 0.0;
    for (std::size_t i = 0; i < result.accurateSkin.size(); ++i) {
        QVERIFY(result.accurateSkin[i].allFinite());
        largest = std::max(largest, (result.accurateSkin[i] - result.coarseSkin[i]).norm());
    }
    QVERIFY2(largest > 1e-4, qPrintable(QString::number(largest))); // the models differ somewhere
    QVERIFY(viewport()->ghostSkinShown());
    QVERIFY(viewport()->heatMapShown());
    QVERIFY(panel()->solveResult().contains("converged"));
    saveShot("accurate-solved");
    QVERIFY(tools()->solveAction()->isEnabled());
    // Releasing makes the solve shown stale (the skin goes back): the detail goes.
    QTest::mouseRelease(viewport(), Qt::LeftButton, {}, centre);
    QVERIFY(!viewport()->ghostSkinShown());
    QVERIFY(!viewport()->heatMapShown());
    QVERIFY(!viewport()->legend()->isVisible());
    // Leaving the probe clears its status line; closing the project, the solve's line.
    auto* statusProbe = window_->findChild<QLabel*>("statusProbe");
    QTRY_VERIFY(!statusProbe->text().isEmpty());
    window_->coarseTools()->probeAction()->trigger();
    QVERIFY(!window_->coarseTools()->probe()->running());
    QVERIFY2(statusProbe->text().isEmpty(), qPrintable(statusProbe->text()));
    QVERIFY(!panel()->solveResult().isEmpty());
    window_->document()->close();
    QVERIFY2(panel()->solveResult().isEmpty(), qPrintable(panel()->solveResult()));
}

void TestAccurateTools::longSolveCanBeCancelled() {
    QVERIFY(buildAccurate(12));
    const QPoint centre = pressIn();
    QVERIFY(!QTest::currentTestFailed());
    const std::vector<Eigen::Vector3d>& rest = window_->document()->project().skin.positions;
    QSignalSpy done(tools()->solveJob(), &gui::AccurateSolveJob::finished);
    tools()->solveAction()->trigger();
    // Cancelled at once, as a user who clicked by mistake: the solver stops at its
    // next check, between Newton iterations, and keeps the state it started from
    // (the last converged one). On a loaded machine the worker may have done an
    // iteration before the click lands: how many is the scheduler's, not the solver's.
    QTest::mouseClick(panel()->findChild<QPushButton*>("cancelSolve"), Qt::LeftButton);
    QVERIFY(done.count() > 0 || done.wait(120000));
    const auto result = done.first().first().value<gui::AccurateSolveResult>();
    QVERIFY(result.ok());
    QVERIFY(result.stats.cancelled);
    QVERIFY(!result.stats.converged);
    QVERIFY2(result.stats.newtonIterations < 3, qPrintable(QString::number(result.stats.newtonIterations)));
    QVERIFY(maxDisplacement(result.accurateSkin, rest) < 1e-9); // still where it started: at rest
    QVERIFY(panel()->solveResult().contains("cancelled"));
    QVERIFY(!viewport()->heatMapShown()); // a cancelled solve is no result
    QVERIFY(!viewport()->ghostSkinShown());
    QVERIFY(tools()->solveAction()->isEnabled()); // ready for the next
    QTest::mouseRelease(viewport(), Qt::LeftButton, {}, centre);
}

// Undo while a solve runs: the solve is cancelled, and whatever it returns is
// for a project that is no longer there, so nothing of it is drawn. The undo
// lands before the worker's result can be delivered (both on this thread), so
// the order does not depend on the machine's speed.
void TestAccurateTools::undoDuringASolveDropsItsResult() {
    QVERIFY(buildAccurate(12));
    QVERIFY(window_->document()->project().accurate);
    // Pressed in, so that a result, if it were shown, would show detail.
    const QPoint centre = pressIn();
    QVERIFY(!QTest::currentTestFailed());
    QSignalSpy done(tools()->solveJob(), &gui::AccurateSolveJob::finished);
    QSignalSpy logs(tools(), &gui::AccurateTools::logged);
    tools()->solveAction()->trigger();
    QVERIFY(tools()->solveJob()->running());
    window_->document()->undoStack()->undo(); // the accurate grid goes
    QVERIFY(!window_->document()->project().accurate);
    QVERIFY(done.count() > 0 || done.wait(120000));
    QCoreApplication::processEvents();
    QVERIFY(!viewport()->heatMapShown());
    QVERIFY(!viewport()->ghostSkinShown());
    QStringList lines;
    for (const QList<QVariant>& l : logs)
        lines << l.first().toString();
    QVERIFY2(lines.join("\n").contains("the project changed"), qPrintable(lines.join("\n")));
    QVERIFY(!tools()->solveAction()->isEnabled()); // no accurate grid: nothing to solve
    QTest::mouseRelease(viewport(), Qt::LeftButton, {}, centre);
}

// At rest the two skins agree to round-off: "no detail", not a colour map of noise.
void TestAccurateTools::solveAtRestShowsNoDetail() {
    QVERIFY(buildAccurate(10));
    QSignalSpy done(tools()->solveJob(), &gui::AccurateSolveJob::finished);
    tools()->solveAction()->trigger();
    QVERIFY(done.wait(120000));
    QCoreApplication::processEvents();
    QVERIFY2(panel()->solveResult().contains("no detail"), qPrintable(panel()->solveResult()));
    QVERIFY(!viewport()->heatMapShown());
}

int main(int argc, char** argv) {
    widgets::Viewport::prepareSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("StampForgeTests");
    TestAccurateTools test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_accuratetools.moc"
