// The training stages in the window: presses generated from the Trajectories
// dock (undoable), a tiny project trained from the Training dock with every
// progress bar reaching 100%, the stamps listed in the Stamps dock, a stamp
// selected drawing its detail on the skin (the image changes near its
// contact point), a stamp edit undone, the coverage map, a trajectory played
// back (the tool moves along it), and a cancelled run keeping the
// trajectories it finished.
#include "BallWindow.h"

#include "MainWindow.h"
#include "ProjectDocument.h"
#include "TrainingJob.h"
#include "TrainingTools.h"

#include "io/ProjectFile.h"
#include "io/TrainingDigest.h"
#include "panels/StampBrowser.h"
#include "panels/TrainingPanel.h"
#include "panels/TrajectoryPanel.h"
#include "viewport/Viewport.h"

#include <QComboBox>
#include <QLabel>
#include <QSlider>
#include <QTreeWidget>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace sf;

namespace {

int stampCount(const Project& p) {
    int n = 0;
    if (p.training)
        for (const TrajectoryTraining& t : p.training->trajectories)
            n += int(t.stamps.size());
    return n;
}

} // namespace

class TestTrainingTools : public QObject {
    Q_OBJECT

private:
    QTemporaryDir dir_;
    std::unique_ptr<gui::MainWindow> window_;
    widgets::TrajectoryPanel* paths() { return window_->trajectoryPanel(); }
    widgets::TrainingPanel* panel() { return window_->trainingPanel(); }
    widgets::StampBrowser* stamps() { return window_->stampBrowser(); }
    const Project& project() { return window_->document()->project(); }
    // Grid presses from the panel: `count` of `frames` frames.
    void generate(int count, int frames) {
        paths()->findChild<QSpinBox*>("generateCount")->setValue(count);
        paths()->findChild<QSpinBox*>("generateFrames")->setValue(frames);
        paths()->findChild<QDoubleSpinBox*>("generateDepth")->setValue(0.08);
        QTest::mouseClick(paths()->findChild<QPushButton*>("generateTrajectories"), Qt::LeftButton);
    }
    void saveShot(const QString& name) {
        const QString shots = qEnvironmentVariable("STAMPFORGE_TEST_SHOTS");
        if (!shots.isEmpty())
            window_->grab().save(shots + "/" + name + ".png");
    }

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init() {
        window_ = test::ballWindow(dir_.path());
        QVERIFY(window_);
    }
    void cleanup() { window_.reset(); }

    void generateTrainBrowseAndEdit() {
        generate(2, 24);
        QCOMPARE(project().trajectories.size(), std::size_t(2));
        QCOMPARE(project().trajectories[0].frameCount(), 24);
        window_->document()->undoStack()->undo();
        QVERIFY(project().trajectories.empty());
        window_->document()->undoStack()->redo();
        QCOMPARE(project().trajectories.size(), std::size_t(2));

        QSignalSpy trained(window_->trainingTools(), &gui::TrainingTools::trained);
        QTest::mouseClick(panel()->findChild<QPushButton*>("startTraining"), Qt::LeftButton);
        QVERIFY(panel()->running());
        QVERIFY(trained.wait(240000));
        // The viewport followed the run (cancelKeepsFinishedTrajectories) and let go when
        // it was done (no trajectory is selected in the Paths dock).
        QVERIFY(!window_->viewport()->trajectoryPathShown());
        QVERIFY(panel()->followedText().isEmpty());
        QVERIFY(trained.first().first().toBool());
        QVERIFY(!panel()->running());
        QCOMPARE(panel()->overallPercent(), 100);
        QCOMPARE(panel()->trajectoryPercents(), (std::vector<int>{100, 100}));
        QVERIFY(project().training);
        QCOMPARE(project().training->trajectories.size(), std::size_t(2));
        const int stamped = stampCount(project());
        QVERIFY(stamped > 0);
        QCOMPARE(stamps()->listedCount(), stamped);
        QVERIFY(stamps()->sharedScale() > 0.0);
        QVERIFY(panel()->summary().contains("stamps"));

        // Selecting a stamp draws its detail on the skin, near its contact point.
        widgets::Viewport* view = window_->viewport();
        const QImage before = view->grabFramebuffer();
        auto* list = stamps()->findChild<QListWidget*>("stampList");
        list->setCurrentRow(0);
        const widgets::StampRef chosen = stamps()->selected();
        QVERIFY(chosen.valid());
        QVERIFY(view->heatMapShown());
        QCOMPARE(view->frameGlyphCount(), 1); // its chart's frame at its contact point
        const QImage after = view->grabFramebuffer();
        const TrainingExample& e =
            project().training->trajectories[std::size_t(chosen.trajectory)].examples[std::size_t(chosen.example)];
        const std::optional<QPointF> at = view->projectToWidget(e.contactPoint);
        QVERIFY(at);
        const double ratio = double(after.width()) / view->width();
        int changed = 0;
        for (int dy = -20; dy <= 20; ++dy)
            for (int dx = -20; dx <= 20; ++dx) {
                const QPoint p(int(at->x() * ratio) + dx, int(at->y() * ratio) + dy);
                if (after.rect().contains(p) && before.pixel(p) != after.pixel(p))
                    ++changed;
            }
        QVERIFY2(changed > 100, qPrintable(QString::number(changed)));
        saveShot("stamps");

        // An edit, undone.
        auto* gain = stamps()->findChild<QDoubleSpinBox*>("stampGain");
        gain->setValue(2.5);
        emit gain->editingFinished();
        const auto stampOf = [&] {
            return project().training->trajectories[std::size_t(chosen.trajectory)].stamps[std::size_t(chosen.example)];
        };
        QCOMPARE(stampOf().edit.gain, 2.5);
        window_->document()->undoStack()->undo();
        QCOMPARE(stampOf().edit.gain, 1.0);
        QCOMPARE(stamps()->selected(), chosen); // the selection stays on its stamp
        // Re-baked with a chart of 12 mm half side: every stamp, its edit kept; undone.
        gain->setValue(2.5);
        emit gain->editingFinished();
        const StampSettings baked = project().training->stampSettings;
        auto* bakeRadius = stamps()->findChild<QDoubleSpinBox*>("bakeRadius");
        QCOMPARE(bakeRadius->value(), baked.radius * 1e3);
        bakeRadius->setValue(12.0);
        QTest::mouseClick(stamps()->findChild<QPushButton*>("rebakeStamps"), Qt::LeftButton);
        QCOMPARE(project().training->stampSettings.radius, 0.012);
        QCOMPARE(bakeRadius->value(), 12.0); // the field shows what the stamps are baked with
        for (const TrajectoryTraining& t : project().training->trajectories)
            for (const Stamp& st : t.stamps)
                QCOMPARE(st.radius, 0.012);
        QCOMPARE(stampOf().edit.gain, 2.5);
        QVERIFY(!io::trainingIsStale(project())); // the same training, only baked anew
        window_->document()->undoStack()->undo();
        QVERIFY(project().training->stampSettings == baked);
        QVERIFY(stampOf().radius != 0.012);
        QCOMPARE(stampOf().edit.gain, 2.5);
        window_->document()->undoStack()->undo();
        QCOMPARE(stampOf().edit.gain, 1.0);
        // Deleting the example, undone.
        const std::size_t examples = project().training->trajectories[std::size_t(chosen.trajectory)].examples.size();
        QTest::mouseClick(stamps()->findChild<QPushButton*>("deleteStamp"), Qt::LeftButton);
        QCOMPARE(project().training->trajectories[std::size_t(chosen.trajectory)].examples.size(), examples - 1);
        window_->document()->undoStack()->undo();
        QCOMPARE(project().training->trajectories[std::size_t(chosen.trajectory)].examples.size(), examples);

        // The coverage map: the skin coloured by the distance to the trained contacts.
        list->setCurrentRow(-1);
        QVERIFY(!stamps()->selected().valid());
        QVERIFY(!view->heatMapShown());
        stamps()->setCoverageShown(true);
        QVERIFY(view->heatMapShown());
        // A glyph per kept example (its tangent frame) at its contact point: the image
        // with the glyphs differs from the one without them next to every contact point.
        QCOMPARE(view->frameGlyphCount(), stamped);
        const QImage covered = view->grabFramebuffer();
        saveShot("coverage");
        view->setFrameGlyphs({});
        const QImage bare = view->grabFramebuffer();
        for (const TrajectoryTraining& t : project().training->trajectories)
            for (const TrainingExample& ex : t.examples) {
                const std::optional<QPointF> c = view->projectToWidget(ex.contactPoint);
                QVERIFY(c);
                int drawn = 0;
                for (int dy = -4; dy <= 4; ++dy)
                    for (int dx = -4; dx <= 4; ++dx) {
                        const QPoint p(int(c->x() * ratio) + dx, int(c->y() * ratio) + dy);
                        drawn += covered.rect().contains(p) && covered.pixel(p) != bare.pixel(p);
                    }
                QVERIFY2(drawn > 0, qPrintable(QString("no glyph at %1 #%2")
                                                   .arg(QString::fromStdString(t.trajectory))
                                                   .arg(ex.frame)));
            }
        stamps()->setCoverageShown(false);
        QVERIFY(!view->heatMapShown());
        QCOMPARE(view->frameGlyphCount(), 0);

        // Playback: the tool where the trajectory has it.
        auto* paths_list = paths()->findChild<QTreeWidget*>("trajectoryList");
        paths_list->setCurrentItem(paths_list->topLevelItem(0));
        auto* timeline = paths()->findChild<QSlider*>("trajectoryTimeline");
        QCOMPARE(timeline->maximum(), 23);
        const Trajectory& played = project().trajectories[0];
        timeline->setValue(5); // coming down, clear of the skin
        const QImage early = view->grabFramebuffer();
        timeline->setValue(12); // pressed in
        const QImage deep = view->grabFramebuffer();
        const std::optional<QPointF> tool = view->projectToWidget(played.poses[12].position);
        QVERIFY(tool);
        int moved = 0;
        for (int dy = -10; dy <= 10; ++dy)
            for (int dx = -10; dx <= 10; ++dx) {
                const QPoint p(int(tool->x() * ratio) + dx, int(tool->y() * ratio) + dy);
                if (deep.rect().contains(p) && early.pixel(p) != deep.pixel(p))
                    ++moved;
            }
        QVERIFY2(moved > 20, qPrintable(QString::number(moved)));
        QCOMPARE(paths()->findChild<QLabel*>("trajectoryFrame")->text(), QString("13 / 24"));
        paths()->setPlaying(true);
        QTRY_VERIFY_WITH_TIMEOUT(!paths()->playing(), 5000); // plays to the end and stops
        QCOMPARE(timeline->value(), 23);

        // Saved and opened again: the same trained data.
        const QString saved = dir_.filePath("trained.sfproj");
        QVERIFY(window_->saveProjectAs(saved));
        QVERIFY(loadProject(saved.toStdString()).training == project().training);

        // Discarded, and back with undo.
        const TrainingSet trainedSet = *project().training;
        QTest::mouseClick(panel()->findChild<QPushButton*>("discardTraining"), Qt::LeftButton);
        QVERIFY(!project().training);
        QCOMPARE(stamps()->listedCount(), 0);
        QVERIFY(!panel()->findChild<QPushButton*>("discardTraining")->isEnabled());
        window_->document()->undoStack()->undo();
        QVERIFY(project().training == trainedSet);
    }

    void cancelKeepsFinishedTrajectories() {
        // Slow presses: the coarse pass alone takes long enough to be seen and cancelled.
        generate(3, 6000);
        panel()->findChild<QSpinBox*>("trainThreads")->setValue(1);
        QSignalSpy trained(window_->trainingTools(), &gui::TrainingTools::trained);
        QTest::mouseClick(panel()->findChild<QPushButton*>("startTraining"), Qt::LeftButton);
        // One thread: once the second trajectory has begun, the first has finished.
        gui::TrainingJob* job = window_->trainingTools()->job();
        QTRY_VERIFY_WITH_TIMEOUT(job->framesDone().size() == 3 && job->framesDone()[1] > 0, 240000);
        // The viewport follows the trajectory being trained: its path, and the tool at the
        // frame reached.
        QVERIFY(window_->viewport()->trajectoryPathShown());
        QVERIFY2(panel()->followedText().startsWith("Training " + QString::fromStdString(project().trajectories[1].name)),
                 qPrintable(panel()->followedText()));
        // "Training NAME: frame F of N": a frame of that trajectory, not a share of its work.
        const QRegularExpression followed("^Training (\\S+): frame (\\d+) of (\\d+)$");
        const QRegularExpressionMatch m = followed.match(panel()->followedText());
        QVERIFY(m.hasMatch());
        QCOMPARE(m.captured(3).toInt(), 6000);
        QVERIFY(m.captured(2).toInt() >= 1 && m.captured(2).toInt() <= 6000);
        QTest::mouseClick(panel()->findChild<QPushButton*>("cancelTraining"), Qt::LeftButton);
        QVERIFY(trained.wait(30000));
        QVERIFY(project().training);
        // The first is kept; the one running may have finished before the cancel reached
        // it, the last had not begun.
        const std::size_t kept = project().training->trajectories.size();
        QVERIFY2(kept >= 1 && kept < 3, qPrintable(QString::number(kept)));
        for (std::size_t i = 0; i < kept; ++i)
            QCOMPARE(project().training->trajectories[i].trajectory, project().trajectories[i].name);
        // Trained again (resume): only the unfinished ones.
        trained.clear();
        QTest::mouseClick(panel()->findChild<QPushButton*>("startTraining"), Qt::LeftButton);
        for (std::size_t i = 0; i < 3; ++i)
            QCOMPARE(job->frames()[i], i < kept ? 0 : 6000);
        QVERIFY(trained.wait(240000));
        QCOMPARE(project().training->trajectories.size(), std::size_t(3));
    }
};

QTEST_MAIN(TestTrainingTools)
#include "tst_trainingtools.moc"
