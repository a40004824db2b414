// The tools on a built coarse grid, driven as a user would: the interactive probe
// (press on the skin, drag, release; the model runs on its own thread and the skin
// moves, then comes back to rest), fixing nodes and setting stiffness in a box
// dragged on screen, each an undoable edit that a bad selection cannot half-apply.
#include "../core/ShapeFixtures.h"

#include "CoarseEdit.h"
#include "CoarseTools.h"
#include "GridPreview.h"
#include "InteractiveProbe.h"
#include "MainWindow.h"
#include "ProjectDocument.h"

#include "io/ProjectFile.h"
#include "panels/CoarsePanel.h"
#include "viewport/Viewport.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalSpy>
#include <QSpinBox>
#include <QToolButton>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QElapsedTimer>
#include <QtTest>

using namespace sf;

namespace {

// A ball of radius 1 m on a coarse grid of 5 cells across, held at the bottom.
Project ballProject() {
    Project p;
    p.name = "ball";
    p.skin = test::icosphere(3);
    p.skinSource.fileName = "ball.obj";
    p.skinSource.format = "obj";
    gui::CoarseRequest request;
    request.skin = p.skin;
    request.gridOptions.cellsAlongLongestAxis = 5;
    const gui::CoarseResult built = gui::buildCoarseSetup(request);
    if (!built.setup)
        qFatal("cannot build the test grid: %s", built.error.c_str());
    p.coarse = built.setup;
    return p;
}

double maxDistance(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
    double m = 0.0;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
        m = std::max(m, (a[i] - b[i]).norm());
    return m;
}

void dragTo(QWidget* widget, const QPoint& from, const QPoint& to, int steps) {
    for (int i = 1; i <= steps; ++i) {
        const QPoint p = from + (to - from) * i / steps;
        QMouseEvent move(QEvent::MouseMove, p, widget->mapToGlobal(p), Qt::NoButton,
                         Qt::LeftButton, {});
        QApplication::sendEvent(widget, &move);
        QTest::qWait(20);
    }
}

} // namespace

class TestCoarseTools : public QObject {
    Q_OBJECT

private:
    QTemporaryDir dir_;
    std::unique_ptr<gui::MainWindow> window_;
    gui::CoarseTools* tools() { return window_->coarseTools(); }
    widgets::Viewport* viewport() { return window_->viewport(); }
    const CoarseSetup& coarse() { return *window_->document()->project().coarse; }
    QPoint centre() { return {viewport()->width() / 2, viewport()->height() / 2}; }
    // With STAMPFORGE_TEST_SHOTS=DIR set, the window as it looks, for a person to check.
    void saveShot(const QString& name) {
        const QString shots = qEnvironmentVariable("STAMPFORGE_TEST_SHOTS");
        if (!shots.isEmpty())
            window_->grab().save(shots + "/" + name + ".png");
    }

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init();
    void cleanup() { window_.reset(); }
    void toolsNeedAGrid();
    void probePressesTheSkinOffTheGuiThread();
    void probeSlidesWithTheMouse();
    void fixNodesInBoxIsUndoable();
    void boxFramingEveryNodeIsRefused();
    void stiffnessInBoxIsUndoable();
    void rebuildKeepsTheSupports();
    void resolutionChangeIsPreviewedNotApplied();
    void volumeIntegrationIsBuiltAndShown();
    void toolShortcutsWorkWhileAFieldHasFocus();
    void fieldEditsArePendingUntilBuilt();
    void coarseDockFitsASmallScreen();
};

void TestCoarseTools::init() {
    window_ = std::make_unique<gui::MainWindow>();
    window_->setInteractive(false);
    window_->resize(1000, 700);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    const QString path = dir_.filePath("ball.sfproj");
    saveProject(ballProject(), path.toStdString());
    QVERIFY(window_->openProject(path));
    viewport()->setStandardView(widgets::Viewport::StandardView::Front);
    viewport()->grabFramebuffer(); // a frame, so that the fit is applied
}

void TestCoarseTools::toolsNeedAGrid() {
    QVERIFY(tools()->probeAction()->isEnabled());
    window_->document()->undoStack()->push(new gui::SetCoarseCommand(window_->document(), {}));
    QVERIFY(!tools()->probeAction()->isEnabled());
    QVERIFY(!tools()->fixBoxAction()->isEnabled());
    window_->document()->undoStack()->undo();
    QVERIFY(tools()->probeAction()->isEnabled());
}

void TestCoarseTools::probePressesTheSkinOffTheGuiThread() {
    const Project before = window_->document()->project();
    tools()->probeAction()->trigger();
    gui::InteractiveProbe* probe = tools()->probe();
    QVERIFY(probe->running());
    QCOMPARE(viewport()->interaction(), widgets::Viewport::Interaction::Probe);
    QVERIFY(probe->workerThread() != QThread::currentThread());
    QVERIFY(probe->workerThread()->isRunning());

    QSignalSpy frames(probe, &gui::InteractiveProbe::frameShown);
    QTest::mousePress(viewport(), Qt::LeftButton, {}, centre());
    // The front of the ball faces the camera: pressed for half a second of real
    // time, or until the skin has moved 2 cm and a few frames were shown if a
    // loaded machine runs it slower.
    int maxContacts = 0;
    double maxForce = 0.0;
    QElapsedTimer pressing;
    pressing.start();
    while (pressing.elapsed() < 500 ||
           ((maxDistance(probe->shownFrame().skin, before.skin.positions) <= 0.02 ||
             frames.count() <= 5) &&
            pressing.elapsed() < 10000)) {
        QTest::qWait(20);
        maxContacts = std::max(maxContacts, probe->shownFrame().probe.contactVertices);
        maxForce = std::max(maxForce, probe->shownFrame().probe.toolForce.norm());
    }
    QVERIFY(frames.count() > 5);
    QVERIFY2(maxContacts > 0, "the probe never touched the skin");
    QVERIFY(maxForce > 0.0);
    QVERIFY(probe->shownFrame().toolActive);
    const double pressed = maxDistance(probe->shownFrame().skin, before.skin.positions);
    saveShot("probe-pressed");
    QVERIFY2(pressed > 0.02, qPrintable(QString("skin moved %1 m").arg(pressed)));

    QTest::mouseRelease(viewport(), Qt::LeftButton, {}, centre());
    // Back to rest once the tool has left. The worker steps in real time when
    // it can and falls behind when the machine is loaded (it took 8.1 s of wall
    // time beside a sanitizer build): the timeout is generous, the check is
    // that the skin does come back.
    QTRY_VERIFY_WITH_TIMEOUT(!probe->shownFrame().toolActive, 2000);
    QTRY_VERIFY_WITH_TIMEOUT(maxDistance(probe->shownFrame().skin, before.skin.positions) < 1e-3,
                             30000);
    tools()->probeAction()->trigger(); // off
    QVERIFY(!probe->running());
    QCOMPARE(viewport()->interaction(), widgets::Viewport::Interaction::Camera);
    // Driving the model never edits the project.
    QVERIFY(window_->document()->project() == before);
    QCOMPARE(window_->document()->undoStack()->count(), 0);
}

void TestCoarseTools::probeSlidesWithTheMouse() {
    tools()->probeAction()->trigger();
    gui::InteractiveProbe* probe = tools()->probe();
    const auto pick = viewport()->pickSkin(centre()); // what the press picks
    QVERIFY(pick.has_value());
    QTest::mousePress(viewport(), Qt::LeftButton, {}, centre());
    QTRY_VERIFY_WITH_TIMEOUT(probe->shownFrame().toolActive, 2000);
    // The tool goes in along the normal first: wait until it has arrived.
    Eigen::Vector3d start = probe->shownFrame().toolCentre;
    QElapsedTimer settling;
    settling.start();
    for (bool moving = true; moving && settling.elapsed() < 5000;) {
        const Eigen::Vector3d last = start;
        QTest::qWait(100);
        start = probe->shownFrame().toolCentre;
        moving = (start - last).norm() > 1e-12;
    }
    dragTo(viewport(), centre(), centre() + QPoint(60, 0), 10);
    // Front view: screen right is +x; the tool slid that way, in the tangent
    // plane at the picked point (the surface may curve away under it).
    QTRY_VERIFY_WITH_TIMEOUT(probe->shownFrame().toolCentre.x() - start.x() > 0.05, 5000);
    const Eigen::Vector3d moved = probe->shownFrame().toolCentre;
    const double offPlane = std::abs((moved - start).dot(pick->normal));
    QVERIFY2(offPlane < 1e-6 * (moved - start).norm(), qPrintable(QString::number(offPlane)));
    QTest::mouseRelease(viewport(), Qt::LeftButton, {}, centre() + QPoint(60, 0));
    tools()->probeAction()->trigger();
}

void TestCoarseTools::fixNodesInBoxIsUndoable() {
    const std::size_t fixedBefore = coarse().settings.fixedNodes.size();
    const std::size_t supportsBefore = coarse().supports.size();
    tools()->fixBoxAction()->trigger();
    QCOMPARE(viewport()->interaction(), widgets::Viewport::Interaction::BoxSelect);
    // Drag a box over the left quarter of the view, as the user would.
    const QPoint from(2, 2), to(viewport()->width() * 2 / 5, viewport()->height() - 2);
    QTest::mousePress(viewport(), Qt::LeftButton, {}, from);
    dragTo(viewport(), from, to, 4);
    QTest::mouseRelease(viewport(), Qt::LeftButton, {}, to);
    QCOMPARE(coarse().supports.size(), supportsBefore + 1);
    QCOMPARE(coarse().supports.back().kind, SupportRegion::Kind::Box);
    const std::size_t fixedAfter = coarse().settings.fixedNodes.size();
    QVERIFY2(fixedAfter > fixedBefore, qPrintable(QString("%1 -> %2").arg(fixedBefore).arg(fixedAfter)));
    for (int n : coarse().settings.fixedNodes) // the new ones are all on the left
        QVERIFY(coarse().grid.nodes[std::size_t(n)].x() < 0.0 ||
                worldRegion(coarse().supports.front(), coarse().grid, UpAxis::PlusZ)
                    .contains(coarse().grid.nodes[std::size_t(n)], 1e-9));
    QVERIFY(window_->document()->isModified());
    // The undo label and the support list state the counts the user sees.
    const QString label = window_->document()->undoStack()->undoText();
    QVERIFY2(label.endsWith(QString("(%1 fixed in all)").arg(fixedAfter)), qPrintable(label));
    std::size_t inBox = 0;
    for (const Eigen::Vector3d& n : coarse().grid.nodes)
        inBox += coarse().supports.back().contains(n, 1e-6 * coarse().grid.cellSize);
    QVERIFY2(label.startsWith(QString("Fix a box of %1 nodes").arg(inBox)), qPrintable(label));
    auto* list = window_->findChild<QListWidget*>("supports");
    QCOMPARE(list->count(), int(supportsBefore + 1));
    QCOMPARE(list->item(list->count() - 1)->text(), QString("box: %1 nodes").arg(inBox));
    QVERIFY(list->item(0)->text().startsWith("bottom slab, one coarse cell: "));
    window_->document()->undoStack()->undo();
    QCOMPARE(coarse().settings.fixedNodes.size(), fixedBefore);
    QCOMPARE(coarse().supports.size(), supportsBefore);
}

void TestCoarseTools::boxFramingEveryNodeIsRefused() {
    const Project before = window_->document()->project();
    tools()->fixBoxAction()->trigger();
    tools()->fixNodesInBox(viewport()->rect());
    QVERIFY2(window_->lastError().contains("every grid node is fixed"), qPrintable(window_->lastError()));
    // The dialog says what is kept and what to do.
    QCOMPARE(window_->lastErrorAdvice(),
             QString("The project is unchanged. Frame another region, or change what the message "
                     "names in the Coarse Model dock, and try again."));
    QVERIFY(window_->document()->project() == before);
    QCOMPARE(window_->document()->undoStack()->count(), 0);
}

void TestCoarseTools::stiffnessInBoxIsUndoable() {
    QVERIFY(coarse().settings.youngsModuli.empty());
    const QRect right(viewport()->width() / 2, 0, viewport()->width() / 2, viewport()->height());
    tools()->setStiffnessInBox(right, 2e5);
    const auto& moduli = coarse().settings.youngsModuli;
    QCOMPARE(int(moduli.size()), coarse().grid.elementCount());
    int stiff = 0;
    for (std::size_t e = 0; e < moduli.size(); ++e) {
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (int n : coarse().grid.elements[e])
            c += coarse().grid.nodes[std::size_t(n)] / 8.0;
        const bool isStiff = moduli[e] == 2e5;
        stiff += isStiff;
        QCOMPARE(isStiff, c.x() > 0.0); // right half of the front view
    }
    QVERIFY(stiff > 0);
    QVERIFY(viewport()->stiffnessRegionsShown()); // outlined in the view
    saveShot("stiffness-regions");
    // Saved and reopened exactly.
    const QString path = dir_.filePath("stiff.sfproj");
    QVERIFY(window_->saveProjectAs(path));
    QVERIFY(loadProject(path.toStdString()).coarse == window_->document()->project().coarse);
    window_->document()->undoStack()->undo();
    QVERIFY(coarse().settings.youngsModuli.empty());
}

void TestCoarseTools::rebuildKeepsTheSupports() {
    const QRect left(0, 0, viewport()->width() * 2 / 5, viewport()->height());
    tools()->fixNodesInBox(left);
    const std::vector<SupportRegion> supports = coarse().supports;
    QCOMPARE(supports.size(), std::size_t(2)); // the bottom slab and the box
    QCOMPARE(supports[0].kind, SupportRegion::Kind::Bottom);
    // Selecting a support highlights its nodes in the view, and only its.
    auto* list = window_->findChild<QListWidget*>("supports");
    QCOMPARE(viewport()->highlightedGridNodes(), 0);
    list->setCurrentRow(1);
    QCOMPARE(viewport()->highlightedGridNodes(),
             int(heldNodes(coarse().grid, {supports[1]}, coarse().grid, UpAxis::PlusZ).size()));
    list->setCurrentRow(0);
    QCOMPARE(viewport()->highlightedGridNodes(),
             int(heldNodes(coarse().grid, {supports[0]}, coarse().grid, UpAxis::PlusZ).size()));
    saveShot("support-selected");
    QSignalSpy built(window_.get(), &gui::MainWindow::coarseBuilt);
    window_->buildCoarse();
    QVERIFY(built.wait(30000));
    QVERIFY(built.first().first().toBool());
    QCOMPARE(coarse().supports.size(), std::size_t(2));
    QVERIFY(coarse().supports[1] == supports[1]);
    // The bottom slab removed stays removed through a rebuild: its box unticks.
    auto* fixBottom = window_->findChild<QCheckBox*>("fixBottom");
    QVERIFY(fixBottom->isChecked());
    window_->findChild<QListWidget*>("supports")->setCurrentRow(0);
    window_->findChild<QPushButton*>("removeSupport")->click();
    QCOMPARE(coarse().supports.size(), std::size_t(1));
    QVERIFY(!fixBottom->isChecked());
    QCOMPARE(window_->document()->undoStack()->undoText(),
             QString("Remove the bottom slab, one coarse cell (%1 fixed in all)")
                 .arg(coarse().settings.fixedNodes.size()));
    window_->buildCoarse();
    QVERIFY(built.wait(30000));
    QCOMPARE(coarse().supports.size(), std::size_t(1));
    QVERIFY(coarse().supports[0] == supports[1]);
    // The fixed nodes are the box's alone.
    QCOMPARE(coarse().settings.fixedNodes,
             heldNodes(coarse().grid, {supports[1]}, coarse().grid, UpAxis::PlusZ));
}

void TestCoarseTools::resolutionChangeIsPreviewedNotApplied() {
    const Project before = window_->document()->project();
    auto* panel = window_->findChild<widgets::CoarsePanel*>();
    auto* cells = panel->findChild<QSpinBox*>("cells");
    QSignalSpy previewed(window_->gridPreview(), &gui::GridPreview::previewed);
    cells->setValue(9);
    QVERIFY(previewed.wait(10000));
    QVERIFY(previewed.first().first().toBool());
    QVERIFY(window_->gridPreview()->showing());
    const gui::GridPreviewResult expected = gui::previewGrid(before.skin, panel->gridOptions());
    QVERIFY2(panel->preview().contains(QString("%1 elements").arg(expected.grid->elementCount())),
             qPrintable(panel->preview()));
    QVERIFY(expected.grid->elementCount() > coarse().grid.elementCount());
    QVERIFY(window_->document()->project() == before); // a preview changes nothing
    QCOMPARE(window_->document()->undoStack()->count(), 0);
    // Back to the project's resolution: its own grid, no preview line.
    cells->setValue(before.coarse->gridOptions.cellsAlongLongestAxis);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->gridPreview()->showing(), 5000);
    QVERIFY(panel->preview().isEmpty());
}

// The panel's volume integration reaches the built model (an undoable edit),
// and the panel shows the project's.
void TestCoarseTools::volumeIntegrationIsBuiltAndShown() {
    auto* panel = window_->findChild<widgets::CoarsePanel*>();
    auto* rule = panel->findChild<QComboBox*>("coarseVolumeIntegration");
    QVERIFY(rule);
    QCOMPARE(coarse().settings.volumeIntegration, VolumeIntegration::SelectiveReduced);
    QCOMPARE(rule->currentIndex(), int(VolumeIntegration::SelectiveReduced));
    rule->setCurrentIndex(int(VolumeIntegration::Full));
    QSignalSpy built(window_.get(), &gui::MainWindow::coarseBuilt);
    window_->buildCoarse();
    QVERIFY(built.wait(30000));
    QVERIFY(built.first().first().toBool());
    QCOMPARE(coarse().settings.volumeIntegration, VolumeIntegration::Full);
    window_->document()->undoStack()->undo();
    QCOMPARE(coarse().settings.volumeIntegration, VolumeIntegration::SelectiveReduced);
    QCOMPARE(rule->currentIndex(), int(VolumeIntegration::SelectiveReduced));
}

// The window's letter shortcuts (P probe, B fix in a box, K stiffness in a box)
// work while a number field of the panel has the focus, and their tooltips say them.
void TestCoarseTools::toolShortcutsWorkWhileAFieldHasFocus() {
    window_->findChild<QDockWidget*>("coarseDock")->raise();
    QApplication::setActiveWindow(window_.get());
    auto* field = window_->findChild<QDoubleSpinBox*>("mass_damping");
    QVERIFY(field);
    field->setFocus();
    QTRY_VERIFY(field->hasFocus());
    const double value = field->value();
    QTest::keyClick(field, Qt::Key_B);
    QVERIFY(tools()->fixBoxAction()->isChecked());
    QTest::keyClick(field, Qt::Key_K);
    QVERIFY(tools()->stiffnessBoxAction()->isChecked());
    QTest::keyClick(field, Qt::Key_P);
    QVERIFY(tools()->probeAction()->isChecked());
    QTest::keyClick(field, Qt::Key_P);
    QVERIFY(!tools()->probeAction()->isChecked());
    QCOMPARE(field->value(), value);
    QVERIFY2(tools()->probeAction()->toolTip().endsWith("(P)"),
             qPrintable(tools()->probeAction()->toolTip()));
}

// The edit model (PendingEdits): a typed value is pending, shown as such and
// named, until Build applies it as one undoable edit or Revert puts back the
// project's value; a refresh from the project (another edit, an undo) keeps it,
// and the question before the project goes names it. A double, an integer and
// a check box alike.
void TestCoarseTools::fieldEditsArePendingUntilBuilt() {
    auto* panel = window_->findChild<widgets::CoarsePanel*>();
    auto* damping = panel->findChild<QDoubleSpinBox*>("mass_damping");
    auto* cells = panel->findChild<QSpinBox*>("cells");
    QCheckBox* gravity = nullptr;
    for (QCheckBox* box : panel->findChildren<QCheckBox*>())
        if (box->text() == "Gravity")
            gravity = box;
    QVERIFY(damping && cells && gravity);
    auto* bar = panel->findChild<QWidget*>("pendingEdits");
    auto* revert = panel->findChild<QPushButton*>("revertEdits");
    const double alpha = coarse().settings.damping.alpha;
    const int resolution = coarse().gridOptions.cellsAlongLongestAxis;
    QVERIFY(panel->pendingEdits().isEmpty());
    QVERIFY(bar->isHidden());
    damping->setValue(alpha + 0.5);
    cells->setValue(resolution + 1);
    gravity->setChecked(!coarse().settings.gravityEnabled);
    QCOMPARE(panel->pendingEdits(),
             QStringList({"Cells along longest axis", "Mass damping (alpha)", "Gravity"}));
    // The material group folded: its header still says that fields inside are pending.
    auto* materialHeader = panel->findChild<QToolButton*>("coarseMaterialGroupHeader");
    QVERIFY(!materialHeader->isChecked());
    QVERIFY2(materialHeader->text().startsWith("Material •"), qPrintable(materialHeader->text()));
    QVERIFY(!bar->isHidden());
    window_->findChild<QDockWidget*>("coarseDock")->raise();
    if (auto* scroll = qobject_cast<QScrollArea*>(panel->parentWidget()->parentWidget()))
        scroll->ensureWidgetVisible(bar);
    saveShot("pending-edits");
    QVERIFY(!window_->document()->isModified()); // not in the project yet, and it says so
    QVERIFY2(window_->unsavedChangesQuestion().contains("Coarse: Mass damping (alpha)"),
             qPrintable(window_->unsavedChangesQuestion()));
    revert->click();
    QVERIFY(panel->pendingEdits().isEmpty());
    QVERIFY(bar->isHidden());
    QVERIFY2(!materialHeader->text().contains("•"), qPrintable(materialHeader->text()));
    QCOMPARE(damping->value(), alpha);
    QCOMPARE(cells->value(), resolution);
    QCOMPARE(gravity->isChecked(), coarse().settings.gravityEnabled);
    // Pending through another edit's refresh.
    damping->setValue(alpha + 0.5);
    tools()->fixNodesInBox(QRect(0, 0, viewport()->width() * 2 / 5, viewport()->height()));
    QCOMPARE(window_->document()->undoStack()->count(), 1);
    QCOMPARE(panel->pendingEdits(), QStringList({"Mass damping (alpha)"}));
    QCOMPARE(damping->value(), alpha + 0.5);
    // Build applies it: one undoable edit, the project modified, nothing pending.
    QSignalSpy built(window_.get(), &gui::MainWindow::coarseBuilt);
    window_->buildCoarse();
    QVERIFY(built.wait(30000));
    QVERIFY(built.first().first().toBool());
    QCOMPARE(coarse().settings.damping.alpha, alpha + 0.5);
    QVERIFY(panel->pendingEdits().isEmpty());
    QVERIFY(window_->document()->isModified());
    QVERIFY(window_->isWindowModified());
    // Undone, the field shows the project's value again, and redone the new one.
    window_->document()->undoStack()->undo();
    QCOMPARE(coarse().settings.damping.alpha, alpha);
    QCOMPARE(damping->value(), alpha);
    QVERIFY(panel->pendingEdits().isEmpty());
    window_->document()->undoStack()->redo();
    QCOMPARE(damping->value(), alpha + 0.5);
    // A project replaced drops what was pending (the window asked first).
    damping->setValue(alpha + 1.0);
    QVERIFY(!panel->pendingEdits().isEmpty());
    window_->document()->close();
    QVERIFY(panel->pendingEdits().isEmpty());
}

// At 1280 x 800, the Coarse dock shows its main controls without scrolling:
// the grid's resolution, Build, the supports and the probe (the material folds
// into its header, which shows its values).
void TestCoarseTools::coarseDockFitsASmallScreen() {
    window_->resize(1280, 800);
    window_->findChild<QDockWidget*>("coarseDock")->raise();
    QTest::qWait(50);
    auto* panel = window_->findChild<widgets::CoarsePanel*>();
    auto* scroll = qobject_cast<QScrollArea*>(panel->parentWidget()->parentWidget());
    QVERIFY(scroll);
    const auto inView = [&](QWidget* w) {
        const QRect shown(w->mapTo(scroll->viewport(), QPoint(0, 0)), w->size());
        return scroll->viewport()->rect().contains(shown);
    };
    for (const char* name : {"cells", "buildGrid", "supports", "removeSupport"})
        QVERIFY2(inView(panel->findChild<QWidget*>(name)), name);
    QPushButton* probe = nullptr;
    for (QPushButton* b : panel->findChildren<QPushButton*>())
        if (b->text() == tools()->probeAction()->text().remove('&'))
            probe = b;
    QVERIFY(probe && inView(probe));
    auto* header = panel->findChild<QToolButton*>("coarseMaterialGroupHeader");
    QVERIFY(header && !header->isChecked());
    QVERIFY2(header->text().contains("30 kPa, ν 0.45, h 0.01 s"), qPrintable(header->text()));
    saveShot("coarse-dock-1280x800");
}

int main(int argc, char** argv) {
    widgets::Viewport::prepareSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("StampForgeTests");
    TestCoarseTools test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_coarsetools.moc"
