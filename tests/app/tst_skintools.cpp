// The mesh stage's skin builder, driven as a user would: a recipe chosen in the
// skin panel is previewed (built off the GUI thread, shown, not applied), applied
// as one undoable edit that removes the grids it invalidates (the workflow shows
// them stale), saved and reopened exactly, undone exactly; a long build can be
// cancelled and a bad recipe is refused with the project unchanged.
#include "../core/ShapeFixtures.h"
#include "CoarseEdit.h"
#include "MainWindow.h"
#include "ProjectDocument.h"
#include "SkinTools.h"
#include "io/ProjectFile.h"
#include "panels/SkinPanel.h"
#include "panels/WorkflowPanel.h"

#include <QComboBox>
#include <QDockWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

using namespace sf;

namespace {

// A ball of radius 1 m (642 vertices) with a coarse grid of 5 cells across.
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

// The combo box's rows, as SkinPanel lists them.
enum Row { Imported, Loop, Sqrt3, EdgeLength, Decimate };

} // namespace

class TestSkinTools : public QObject {
    Q_OBJECT

private:
    QTemporaryDir dir_;
    std::unique_ptr<gui::MainWindow> window_;
    Project original_;
    gui::SkinTools* tools() { return window_->skinTools(); }
    const Project& project() { return window_->document()->project(); }
    template <class T> T* child(const char* name) {
        T* w = window_->skinPanel()->findChild<T*>(name);
        if (!w)
            qFatal("no %s in the skin panel", name);
        return w;
    }
    void choose(Row row, int value) {
        child<QComboBox>("skinMethod")->setCurrentIndex(row);
        if (row == Loop || row == Sqrt3)
            child<QSpinBox>("levels")->setValue(value);
        if (row == Decimate)
            child<QSpinBox>("target_vertices")->setValue(value);
    }
    // Clicks `button` and waits for the build it starts; returns whether it worked.
    bool clickAndWait(const char* button) {
        QSignalSpy finished(tools(), &gui::SkinTools::finished);
        QTest::mouseClick(child<QPushButton>(button), Qt::LeftButton);
        if (finished.isEmpty() && !finished.wait(30000))
            qFatal("the skin build did not finish");
        return finished.first().first().toBool();
    }
    // With STAMPFORGE_TEST_SHOTS=DIR set, the window as it looks, for a person to check.
    void saveShot(const QString& name) {
        const QString shots = qEnvironmentVariable("STAMPFORGE_TEST_SHOTS");
        if (shots.isEmpty())
            return;
        window_->resize(1400, 800);
        window_->findChild<QDockWidget*>("skinDock")->raise();
        QTest::qWait(200);
        window_->grab().save(shots + "/" + name + ".png");
    }
    widgets::WorkflowPanel::State stateOf(widgets::WorkflowPanel::Stage stage) {
        return window_->findChild<widgets::WorkflowPanel*>()->state(stage);
    }

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init();
    void cleanup() { window_.reset(); }
    void previewIsShownNotApplied();
    void applyIsUndoableAndReopensExactly();
    void repeatingARecipeDoesNotCompound();
    void cancelStopsALongBuild();
    void badRecipeIsRefused();
};

void TestSkinTools::init() {
    window_ = std::make_unique<gui::MainWindow>();
    window_->setInteractive(false);
    window_->resize(1000, 700);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    const QString path = dir_.filePath("ball.sfproj");
    saveProject(ballProject(), path.toStdString());
    original_ = loadProject(path.toStdString());
    QVERIFY(window_->openProject(path));
}

void TestSkinTools::previewIsShownNotApplied() {
    choose(Loop, 1);
    QVERIFY(clickAndWait("previewSkin"));
    QVERIFY(tools()->previewShown());
    QVERIFY(window_->skinPanel()->previewText().contains("2,562 vertices"));
    QVERIFY(window_->skinPanel()->previewText().contains("Hausdorff"));
    saveShot("skin-preview");
    QVERIFY(project() == original_);
    QVERIFY(!window_->document()->isModified());
    // Another recipe drops the preview: the project's own skin is shown again.
    choose(Decimate, 300);
    QVERIFY(!tools()->previewShown());
}

void TestSkinTools::applyIsUndoableAndReopensExactly() {
    choose(Decimate, 300);
    QVERIFY(clickAndWait("previewSkin"));
    QVERIFY(clickAndWait("applySkin")); // applies the preview, no second build
    QCOMPARE(project().skin.positions.size(), std::size_t(300));
    QCOMPARE(project().skinRecipe.method, SkinMethod::Decimate);
    QCOMPARE(project().skinRecipe.targetVertices, std::size_t(300));
    QVERIFY(project().importedMesh == original_.skin);
    QVERIFY(!project().coarse); // voxelised from the old skin: rebuilt on the next build
    using Stage = widgets::WorkflowPanel::Stage;
    QCOMPARE(stateOf(Stage::Coarse), widgets::WorkflowPanel::State::Stale);
    QVERIFY(window_->document()->isModified());
    const Project applied = project();

    const QString path = dir_.filePath("decimated.sfproj");
    QVERIFY(window_->saveProjectAs(path));
    QVERIFY(window_->openProject(path));
    QVERIFY(project() == applied);
    QCOMPARE(project().skinRecipe.targetVertices, std::size_t(300));

    // A new edit on the reopened project, undone: exactly the reopened project again.
    choose(Loop, 1);
    QVERIFY(clickAndWait("applySkin")); // built and applied in one go
    QCOMPARE(project().skin.triangles.size(), std::size_t(4 * 1280));
    QVERIFY(project().importedMesh == original_.skin); // from the source, not the decimated skin
    window_->document()->undoStack()->undo();
    QVERIFY(project() == applied);
    window_->document()->undoStack()->redo();
    QCOMPARE(project().skin.triangles.size(), std::size_t(4 * 1280));
    window_->document()->undoStack()->undo();
    QVERIFY(!window_->document()->isModified());

    // And on the original: undo puts the skin and the coarse grid back.
    QVERIFY(window_->openProject(dir_.filePath("ball.sfproj")));
    choose(Sqrt3, 1);
    QVERIFY(clickAndWait("applySkin"));
    QVERIFY(!project().coarse);
    window_->document()->undoStack()->undo();
    QVERIFY(project() == original_);
    QCOMPARE(stateOf(Stage::Coarse), widgets::WorkflowPanel::State::Done);
    QVERIFY(!window_->document()->isModified());
}

void TestSkinTools::repeatingARecipeDoesNotCompound() {
    choose(Loop, 1);
    QVERIFY(clickAndWait("applySkin"));
    const Project once = project();
    QVERIFY(clickAndWait("applySkin"));
    QVERIFY(project() == once);
    QCOMPARE(window_->document()->undoStack()->count(), 1); // nothing changed: no edit
}

void TestSkinTools::cancelStopsALongBuild() {
    choose(Loop, 5); // 1280 x 4^5 = 1.3M faces: seconds of work
    QSignalSpy finished(tools(), &gui::SkinTools::finished);
    QTest::mouseClick(child<QPushButton>("previewSkin"), Qt::LeftButton);
    QVERIFY(tools()->busy());
    QTest::mouseClick(child<QPushButton>("cancelSkin"), Qt::LeftButton);
    QVERIFY(finished.wait(30000));
    QCOMPARE(finished.first().first().toBool(), false);
    QVERIFY(!tools()->previewShown());
    QVERIFY(project() == original_);
    QCOMPARE(window_->skinPanel()->previewText(), QString("cancelled"));
}

void TestSkinTools::badRecipeIsRefused() {
    choose(Loop, 8); // 1280 x 4^8 = 84M faces: over the budget, refused before any work
    QVERIFY(!clickAndWait("applySkin"));
    QVERIFY(window_->skinPanel()->previewText().contains("above the budget"));
    QVERIFY(window_->lastError().contains("levels"));
    QVERIFY(project() == original_);
    QCOMPARE(window_->document()->undoStack()->count(), 0);
}

QTEST_MAIN(TestSkinTools)
#include "tst_skintools.moc"
