// The authoring window driven as a user would: open, look, rotate, reset,
// save as, reopen; bad files leave the open work intact; crash recovery.
#include "../core/MeshFixtures.h"

#include "AccurateTools.h"
#include "CoarseTools.h"
#include "HelpDialogs.h"
#include "MainWindow.h"
#include "ProjectDocument.h"
#include "RecoveryStore.h"
#include "UpAxisChoice.h"

#include "io/ProjectFile.h"
#include "panels/WorkflowPanel.h"
#include "viewport/Viewport.h"

#include <QAction>
#include <QComboBox>
#include <QInputDialog>
#include <QTimer>
#include <QApplication>
#include <QDockWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QToolBar>
#include <QtTest>

#include <sys/wait.h>
#include <unistd.h>

using namespace sf;

namespace {

// A closed box of 2x2 quads per side: enough triangles to shade.
Project boxProject(const std::string& name) {
    Project p;
    p.name = name;
    const double s[2] = {-1, 1};
    for (double x : s)
        for (double y : s)
            for (double z : s)
                p.skin.positions.push_back({x * 1.5, y, z * 0.5});
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        p.skin.triangles.push_back({q[0], q[1], q[2]});
        p.skin.triangles.push_back({q[0], q[2], q[3]});
    }
    p.skinSource.fileName = "box.obj";
    p.skinSource.format = "obj";
    return p;
}

double imageDifference(const QImage& a, const QImage& b) {
    if (a.size() != b.size())
        return 1.0;
    double sum = 0;
    for (int y = 0; y < a.height(); y += 2)
        for (int x = 0; x < a.width(); x += 2) {
            const QColor p = a.pixelColor(x, y), q = b.pixelColor(x, y);
            sum += std::abs(p.red() - q.red()) + std::abs(p.green() - q.green()) +
                   std::abs(p.blue() - q.blue());
        }
    return sum / (3.0 * 255.0 * (a.width() / 2) * (a.height() / 2));
}

} // namespace

class TestMainWindow : public QObject {
    Q_OBJECT

private:
    QTemporaryDir dir_;
    std::unique_ptr<gui::MainWindow> window_;
    QString projectFile(const std::string& name) {
        const QString path = dir_.filePath(QString::fromStdString(name) + ".sfproj");
        saveProject(boxProject(name), path.toStdString());
        return path;
    }
    QImage frame() { return window_->viewport()->grabFramebuffer(); }

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init();
    void cleanup() { window_.reset(); }
    void testDefaults();
    void openProjectShowsTheMesh();
    void cameraRotateAndReset();
    void corruptProjectLeavesWorkIntact();
    void saveAsWritesAFileThatReopens();
    void importMeshRunsInAHelperProcess();
    void importOfACrashingFileLeavesWorkIntact();
    void recoveryFindsACrashedSession();
    void buildCoarseGridIsUndoable();
    void coarseBuildErrorLeavesProjectIntact();
    void upAxisEditIsUndoable();
    void importTakesTheDeclaredOrChosenUpAxis();
    void importUpAxisQuestion_data();
    void importUpAxisQuestion();
    void firstLaunchShowsTheFirstOpenStage();
    void wordsFitTheSituation();
    void helpListsShortcutsAndGetsOneStarted();
    void openOnAMeshImportsIt();
    void disabledActionsSayWhy();
    void saveAsStartsInAWritableProjectFolder();
};

void TestMainWindow::init() {
    window_ = std::make_unique<gui::MainWindow>();
    window_->setInteractive(false);
    window_->resize(1000, 700);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
}

void TestMainWindow::testDefaults() {
    QVERIFY(!window_->document()->hasProject());
    QVERIFY(window_->document()->undoStack());
    QVERIFY(window_->findChild<QAction*>("undoAction"));
    QVERIFY(window_->findChild<QAction*>("redoAction"));
    for (const char* dock : {"workflowDock", "propertiesDock", "logDock"})
        QVERIFY2(window_->findChild<QDockWidget*>(dock), dock);
    QVERIFY(window_->windowTitle().contains("no project"));
    // Stages this build does not have do not look like stages one can do.
    auto* workflow = window_->findChild<widgets::WorkflowPanel*>();
    QCOMPARE(workflow->state(widgets::WorkflowPanel::Stage::Preview), widgets::WorkflowPanel::State::Unavailable);
    QVERIFY(workflow->item(6)->text().endsWith("not yet"));
    QVERIFY(workflow->item(6)->toolTip().contains("Not in this build yet"));
    for (auto stage : {widgets::WorkflowPanel::Stage::Paths, widgets::WorkflowPanel::Stage::Train,
                       widgets::WorkflowPanel::Stage::Stamps})
        QCOMPARE(workflow->state(stage), widgets::WorkflowPanel::State::NotStarted);
    QCOMPARE(workflow->state(widgets::WorkflowPanel::Stage::Coarse),
             widgets::WorkflowPanel::State::NotStarted);
}

void TestMainWindow::openProjectShowsTheMesh() {
    const QImage empty = frame();
    QVERIFY(window_->openProject(projectFile("shown")));
    QCOMPARE(window_->document()->project().skin.triangles.size(), std::size_t(12));
    QVERIFY(window_->windowTitle().contains("shown.sfproj"));
    auto* workflow = window_->findChild<widgets::WorkflowPanel*>();
    QCOMPARE(workflow->state(widgets::WorkflowPanel::Stage::Mesh),
             widgets::WorkflowPanel::State::Done);
    const QImage shown = frame();
    const QPoint centre(shown.width() / 2, shown.height() / 2);
    QVERIFY(shown.pixelColor(centre) != empty.pixelColor(centre));
    QVERIFY(imageDifference(empty, shown) > 0.02);
}

void TestMainWindow::cameraRotateAndReset() {
    QVERIFY(window_->openProject(projectFile("camera")));
    const QImage before = frame();
    widgets::Viewport* vp = window_->viewport();
    const QPoint c(vp->width() / 2, vp->height() / 2);
    QTest::mousePress(vp, Qt::LeftButton, {}, c);
    for (int i = 1; i <= 10; ++i) {
        QMouseEvent move(QEvent::MouseMove, c + QPoint(15 * i, 6 * i), vp->mapToGlobal(c),
                         Qt::NoButton, Qt::LeftButton, {});
        QApplication::sendEvent(vp, &move);
    }
    QTest::mouseRelease(vp, Qt::LeftButton, {}, c + QPoint(150, 60));
    const QImage rotated = frame();
    QVERIFY2(imageDifference(before, rotated) > 0.01, "a drag did not rotate the view");
    vp->resetCamera();
    const QImage reset = frame();
    QVERIFY2(imageDifference(before, reset) < 0.01, "reset did not restore the view");
}

void TestMainWindow::corruptProjectLeavesWorkIntact() {
    QVERIFY(window_->openProject(projectFile("intact")));
    const Project before = window_->document()->project();
    const QString good = projectFile("tobreak");
    QFile f(good);
    QVERIFY(f.open(QIODevice::ReadWrite));
    const QByteArray bytes = f.readAll();
    f.resize(bytes.size() / 2);
    f.close();
    QVERIFY(!window_->openProject(good));
    QVERIFY(window_->lastError().startsWith(good));
    QVERIFY(window_->document()->project() == before);
    QVERIFY(window_->windowTitle().contains("intact.sfproj"));
}

void TestMainWindow::saveAsWritesAFileThatReopens() {
    QVERIFY(window_->openProject(projectFile("original")));
    const QString copy = dir_.filePath("copy.sfproj");
    QVERIFY(window_->saveProjectAs(copy));
    QVERIFY(window_->windowTitle().contains("copy.sfproj"));
    QVERIFY(!window_->document()->isModified());
    QVERIFY(loadProject(copy.toStdString()) == window_->document()->project());
    gui::MainWindow second;
    second.setInteractive(false);
    QVERIFY(second.openProject(copy));
    QVERIFY(second.document()->project() == window_->document()->project());
}

void TestMainWindow::importMeshRunsInAHelperProcess() {
    const QString mesh = dir_.filePath("imported.obj");
    QVERIFY(test::writeFile(mesh, test::cubeObj()));
    QSignalSpy done(window_.get(), &gui::MainWindow::importFinished);
    window_->importMesh(mesh);
    QVERIFY(done.wait(30000));
    QCOMPARE(done.first().first().toBool(), true);
    QCOMPARE(window_->document()->project().skin.positions.size(), std::size_t(8));
    QCOMPARE(window_->document()->project().name, std::string("imported"));
    QVERIFY(window_->document()->isModified()); // never saved yet
}

void TestMainWindow::importOfACrashingFileLeavesWorkIntact() {
    QVERIFY(window_->openProject(projectFile("keep")));
    const Project before = window_->document()->project();
    const QString mesh = dir_.filePath("crash.ply");
    QVERIFY(test::writeFile(mesh, test::plyThatAbortsAssimp()));
    QSignalSpy done(window_.get(), &gui::MainWindow::importFinished);
    window_->importMesh(mesh);
    QVERIFY(done.wait(30000));
    QCOMPARE(done.first().first().toBool(), false);
    QVERIFY2(window_->lastError().contains("the importer failed on this file"),
             qPrintable(window_->lastError()));
    QVERIFY(window_->lastError().startsWith(mesh));
    QVERIFY(window_->document()->project() == before);
    QVERIFY(!window_->document()->isModified());
}

void TestMainWindow::recoveryFindsACrashedSession() {
    const QString folder = dir_.filePath("recovery");
    // A child session autosaves and dies without cleaning up, as in a crash.
    const pid_t child = fork();
    if (child == 0) {
        gui::RecoveryStore crashed(folder);
        crashed.save(boxProject("lost work"), "/somewhere/lost.sfproj");
        _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    QVERIFY(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    gui::RecoveryStore store(folder);
    const QStringList orphans = store.orphans();
    QCOMPARE(orphans.size(), 1);
    const gui::RecoveredProject r = store.load(orphans.first());
    QCOMPARE(r.project, boxProject("lost work"));
    QCOMPARE(r.originalPath, QString("/somewhere/lost.sfproj"));
    store.remove(orphans.first());
    QVERIFY(store.orphans().isEmpty());
    // Our own live session is never offered.
    store.save(boxProject("live"), {});
    QVERIFY(store.orphans().isEmpty());
    QVERIFY(store.hasOwnRecovery());
    store.discard();
    QVERIFY(!store.hasOwnRecovery());
}

void TestMainWindow::buildCoarseGridIsUndoable() {
    QVERIFY(window_->openProject(projectFile("coarse")));
    const QImage before = frame();
    auto* cells = window_->findChild<QSpinBox*>("cells");
    QVERIFY(cells);
    cells->setValue(4);
    QSignalSpy built(window_.get(), &gui::MainWindow::coarseBuilt);
    QTest::mouseClick(window_->findChild<QPushButton*>("buildGrid"), Qt::LeftButton);
    QVERIFY(built.wait(30000));
    QCOMPARE(built.first().first().toBool(), true);
    const auto& coarse = window_->document()->project().coarse;
    QVERIFY(coarse);
    QVERIFY(coarse->grid.elementCount() > 0);
    QVERIFY(!coarse->settings.fixedNodes.empty()); // "fix the bottom" is on by default
    QVERIFY(window_->viewport()->hasGrid());
    QVERIFY(window_->document()->isModified());
    auto* workflow = window_->findChild<widgets::WorkflowPanel*>();
    QCOMPARE(workflow->state(widgets::WorkflowPanel::Stage::Coarse),
             widgets::WorkflowPanel::State::Done);
    QVERIFY(imageDifference(before, frame()) > 0.001); // the grid is drawn
    window_->document()->undoStack()->undo();
    QVERIFY(!window_->document()->project().coarse);
    QVERIFY(!window_->viewport()->hasGrid());
    QVERIFY(!window_->document()->isModified());
    QCOMPARE(workflow->state(widgets::WorkflowPanel::Stage::Coarse),
             widgets::WorkflowPanel::State::NotStarted);
    window_->document()->undoStack()->redo();
    QVERIFY(window_->document()->project().coarse);
    // Saved and reopened, the coarse stage is the same.
    const QString saved = dir_.filePath("coarse-saved.sfproj");
    QVERIFY(window_->saveProjectAs(saved));
    QVERIFY(loadProject(saved.toStdString()).coarse == window_->document()->project().coarse);
}

void TestMainWindow::coarseBuildErrorLeavesProjectIntact() {
    // An open sheet encloses no volume: the build fails with a message.
    Project sheet = boxProject("sheet");
    sheet.skin.triangles.resize(2);
    const QString path = dir_.filePath("sheet.sfproj");
    saveProject(sheet, path.toStdString());
    QVERIFY(window_->openProject(path));
    const Project before = window_->document()->project();
    QSignalSpy built(window_.get(), &gui::MainWindow::coarseBuilt);
    window_->buildCoarse();
    QVERIFY(built.wait(30000));
    QCOMPARE(built.first().first().toBool(), false);
    QVERIFY2(window_->lastError().contains("encloses no volume"), qPrintable(window_->lastError()));
    QVERIFY(window_->document()->project() == before);
    QCOMPARE(window_->document()->undoStack()->count(), 0);
}

// The mesh properties' up axis: the bottom support, gravity and the view turn
// with it, and undo gives back exactly the project that was there.
void TestMainWindow::upAxisEditIsUndoable() {
    QVERIFY(window_->openProject(projectFile("turned")));
    window_->findChild<QSpinBox*>("cells")->setValue(4);
    QSignalSpy built(window_.get(), &gui::MainWindow::coarseBuilt);
    window_->buildCoarse();
    QVERIFY(built.wait(30000));
    QVERIFY(built.first().first().toBool());
    window_->document()->undoStack()->setClean();
    const Project before = window_->document()->project();
    QCOMPARE(before.up, UpAxis::PlusZ);
    const QImage zUp = frame();

    auto* box = window_->findChild<QComboBox*>("upAxisBox");
    QVERIFY(box);
    QCOMPARE(box->currentText(), "+z");
    box->setCurrentIndex(box->findText("+y"));
    const Project& turned = window_->document()->project();
    QCOMPARE(turned.up, UpAxis::PlusY);
    const HexGrid& grid = turned.coarse->grid;
    double lowest = HUGE_VAL;
    for (const Eigen::Vector3d& n : grid.nodes)
        lowest = std::min(lowest, n.y());
    QVERIFY(!turned.coarse->settings.fixedNodes.empty());
    for (int i : turned.coarse->settings.fixedNodes) // the bottom slab: one cell along y
        QVERIFY(grid.nodes[i].y() < lowest + (1.0 + 1e-6) * grid.cellSize);
    QCOMPARE(turned.coarse->settings.gravity, Eigen::Vector3d(0, -9.81, 0));
    QCOMPARE(window_->viewport()->upAxis(), UpAxis::PlusY);
    QVERIFY(window_->document()->isModified());
    QVERIFY(imageDifference(zUp, frame()) > 0.01); // the view stands the box on y

    window_->document()->undoStack()->undo();
    QVERIFY(window_->document()->project() == before);
    QCOMPARE(box->currentText(), "+z");
    QCOMPARE(window_->viewport()->upAxis(), UpAxis::PlusZ);
    QVERIFY(!window_->document()->isModified());
    window_->document()->undoStack()->redo();
    QCOMPARE(window_->document()->project().up, UpAxis::PlusY);
    QCOMPARE(box->currentText(), "+y");
    const QString saved = dir_.filePath("turned-saved.sfproj");
    QVERIFY(window_->saveProjectAs(saved));
    QVERIFY(loadProject(saved.toStdString()) == window_->document()->project());
}

void TestMainWindow::importTakesTheDeclaredOrChosenUpAxis() {
    const QString mesh = dir_.filePath("declared.dae");
    QVERIFY(test::writeFile(mesh, test::colladaBox(1, 2, 3, "Y_UP")));
    QSignalSpy done(window_.get(), &gui::MainWindow::importFinished);
    window_->importMesh(mesh);
    QVERIFY(done.wait(30000));
    QCOMPARE(window_->document()->project().up, UpAxis::PlusY);
    QCOMPARE(window_->findChild<QComboBox*>("upAxisBox")->currentText(), "+y");
    window_->importMesh(mesh, UpAxis::MinusX);
    QVERIFY(done.wait(30000));
    QCOMPARE(window_->document()->project().up, UpAxis::MinusX);
    QCOMPARE(window_->viewport()->upAxis(), UpAxis::MinusX);
}

void TestMainWindow::importUpAxisQuestion_data() {
    QTest::addColumn<QString>("pick"); // empty: cancel
    QTest::addColumn<bool>("accepted");
    QTest::addColumn<QString>("up");   // empty: as the file declares
    QTest::newRow("as declared") << "As the file declares (+Z if it says nothing)" << true << "";
    QTest::newRow("+y") << "+y" << true << "+y";
    QTest::newRow("-z") << "-z" << true << "-z";
    QTest::newRow("cancel") << "" << false << "";
}

// New from Mesh's question, answered as a user would in the dialog.
void TestMainWindow::importUpAxisQuestion() {
    QFETCH(QString, pick);
    QFETCH(bool, accepted);
    QFETCH(QString, up);
    QTimer::singleShot(0, this, [&] {
        auto* dialog = qobject_cast<QInputDialog*>(QApplication::activeModalWidget());
        QVERIFY(dialog);
        if (pick.isEmpty()) {
            dialog->reject();
            return;
        }
        QVERIFY(dialog->comboBoxItems().contains(pick));
        dialog->setTextValue(pick);
        dialog->accept();
    });
    const gui::ImportUpAxisAnswer answer = gui::askImportUpAxis(window_.get());
    QCOMPARE(answer.accepted, accepted);
    QCOMPARE(answer.up ? QString::fromStdString(formatUpAxis(*answer.up)) : QString(), up);
}

namespace {

// Shown, not hidden behind another tab of its dock area.
bool dockShown(gui::MainWindow* window, const char* name) {
    QCoreApplication::processEvents();
    auto* dock = window->findChild<QDockWidget*>(name);
    return dock && !dock->visibleRegion().isEmpty();
}

} // namespace

// The docks open at the first stage that is not done: the Skin dock with no
// project, the Coarse dock for a project without a grid, then the Accurate one.
void TestMainWindow::firstLaunchShowsTheFirstOpenStage() {
    QVERIFY(dockShown(window_.get(), "skinDock"));
    QVERIFY(!dockShown(window_.get(), "accurateDock"));
    QVERIFY(window_->openProject(projectFile("stages")));
    QVERIFY(!window_->document()->project().coarse);
    QVERIFY(dockShown(window_.get(), "coarseDock"));
    QVERIFY(!dockShown(window_.get(), "accurateDock"));
}

// An error or a question names the situation as it is.
void TestMainWindow::wordsFitTheSituation() {
    const QString bad = dir_.filePath("bad.sfproj");
    QVERIFY(test::writeFile(bad, "not a project"));
    QVERIFY(!window_->openProject(bad));
    QVERIFY2(window_->lastErrorAdvice().startsWith("No project was open; nothing has changed."),
             qPrintable(window_->lastErrorAdvice()));
    QVERIFY(window_->openProject(projectFile("words")));
    QVERIFY(!window_->openProject(bad));
    QVERIFY2(window_->lastErrorAdvice().startsWith("The project that was open is unchanged."),
             qPrintable(window_->lastErrorAdvice()));
    QCOMPARE(window_->unsavedChangesQuestion(),
             QString("“words.sfproj” has changes that are not saved. Save them first?"));
    Project fresh = boxProject("fresh");
    window_->document()->reset(fresh, {});
    QCOMPARE(window_->unsavedChangesQuestion(),
             QString("The new project “fresh” has not been saved. Save it first?"));
}

// Help: a getting-started page (compiled in from resources/help) and the list
// of shortcuts made from the window's own actions; the toolbar's actions have
// icons beside their text.
void TestMainWindow::helpListsShortcutsAndGetsOneStarted() {
    const QString page = gui::gettingStartedHtml();
    QVERIFY(page.contains("Getting started with StampForge"));
    QVERIFY(page.contains("Solve Accurate"));
    const auto rows = gui::shortcutRows(window_->findChildren<QAction*>());
    const auto has = [&](const QString& action, const QString& keys) {
        return rows.contains({action, keys});
    };
    QVERIFY(has("Probe", "P"));
    QVERIFY(has("Fix Nodes in Box", "B"));
    QVERIFY(has("Set Stiffness in Box", "K"));
    QVERIFY(has("Solve Accurate", "A"));
    QVERIFY(has("Save As", "Ctrl+Shift+S"));
    QVERIFY(has("Show Coarse Grid", "G"));
    QVERIFY(has("Show Heat Map", "H"));
    for (const auto& row : rows)
        QVERIFY2(!row.first.isEmpty() && !row.second.isEmpty(), qPrintable(row.first));
    auto* toolbar = window_->findChild<QToolBar*>("mainToolBar");
    QCOMPARE(toolbar->toolButtonStyle(), Qt::ToolButtonTextBesideIcon);
    for (QAction* action : toolbar->actions())
        QVERIFY2(action->isSeparator() || !action->icon().isNull(), qPrintable(action->text()));
}

// File > Open on a mesh imports it as a new project (the question is asked
// when the window is interactive).
void TestMainWindow::openOnAMeshImportsIt() {
    const QString mesh = dir_.filePath("chosen.obj");
    QVERIFY(test::writeFile(mesh, test::cubeObj()));
    QSignalSpy done(window_.get(), &gui::MainWindow::importFinished);
    window_->openChosen(mesh);
    QVERIFY(done.wait(30000));
    QVERIFY(done.first().first().toBool());
    QVERIFY(window_->document()->hasProject());
    QCOMPARE(window_->document()->project().skinSource.fileName, std::string("chosen.obj"));
}

// A disabled tool says why, in its tooltip and its status tip, and says
// nothing once it can be used; Save As, Close and the views have shortcuts.
void TestMainWindow::disabledActionsSayWhy() {
    QAction* probe = window_->coarseTools()->probeAction();
    QAction* solve = window_->accurateTools()->solveAction();
    QVERIFY(!probe->isEnabled() && !solve->isEnabled());
    QVERIFY2(probe->statusTip().startsWith("Needs a project"), qPrintable(probe->statusTip()));
    QVERIFY(probe->toolTip().contains(probe->statusTip()));
    QVERIFY(window_->openProject(projectFile("why")));
    QVERIFY2(probe->statusTip().startsWith("Needs a coarse grid"), qPrintable(probe->statusTip()));
    QVERIFY2(solve->statusTip().startsWith("Needs a coarse grid"), qPrintable(solve->statusTip()));
    QSignalSpy built(window_.get(), &gui::MainWindow::coarseBuilt);
    window_->buildCoarse();
    QVERIFY(built.wait(30000));
    QVERIFY(probe->isEnabled());
    QVERIFY(probe->statusTip().isEmpty());
    QVERIFY2(!probe->toolTip().contains("Needs"), qPrintable(probe->toolTip()));
    QVERIFY2(probe->toolTip().endsWith("(P)"), qPrintable(probe->toolTip()));
    QVERIFY2(solve->statusTip().startsWith("Needs an accurate grid") || solve->isEnabled(),
             qPrintable(solve->statusTip()));
    QStringList missing;
    for (const QString& text : {QString("Save &As…"), QString("&Close Project"), QString("&Front")}) {
        bool found = false;
        for (QAction* a : window_->findChildren<QAction*>())
            found = found || (a->text() == text && !a->shortcut().isEmpty());
        if (!found)
            missing << text;
    }
    QVERIFY2(missing.isEmpty(), qPrintable(missing.join(", ")));
}

// A mesh imported from a folder the user cannot write to does not make that
// folder Save As's proposal; a project saved somewhere does.
void TestMainWindow::saveAsStartsInAWritableProjectFolder() {
    QSettings().remove("lastProjectFolder");
    QSignalSpy done(window_.get(), &gui::MainWindow::importFinished);
    window_->importMesh(STAMPFORGE_SOURCE_DIR "/resources/samples/bumpy-capsule.obj");
    QVERIFY(done.wait(30000));
    const QString proposed = window_->saveFolder();
    QVERIFY2(QFileInfo(proposed).isWritable(), qPrintable(proposed));
    QVERIFY2(!proposed.startsWith(STAMPFORGE_SOURCE_DIR "/resources"), qPrintable(proposed));
    const QString saved = dir_.filePath("kept.sfproj");
    QVERIFY(window_->saveProjectAs(saved));
    QCOMPARE(window_->saveFolder(), QFileInfo(saved).absolutePath());
}

int main(int argc, char** argv) {
    widgets::Viewport::prepareSurfaceFormat();
    qputenv("STAMPFORGE_CLI", STAMPFORGE_BINARY_DIR "/bin/stampforge-cli");
    QApplication app(argc, argv);
    QApplication::setOrganizationName("StampForgeTests");
    TestMainWindow test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_mainwindow.moc"
