#include "MainWindow.h"

#include "HelpDialogs.h"
#include "ToolIcons.h"

#include "AccurateTools.h"
#include "ActionHint.h"
#include "CoarseTools.h"
#include "GridPreview.h"
#include "InteractiveProbe.h"
#include "MeshImportJob.h"
#include "PreferencesDialog.h"
#include "ProjectDocument.h"
#include "RecoveryStore.h"
#include "Settings.h"
#include "UpAxisChoice.h"
#include "UpAxisEdit.h"
#include "SkinTools.h"
#include "PathTools.h"
#include "TrainingTools.h"

#include "common/Error.h"
#include "panels/AccuratePanel.h"
#include "panels/CoarsePanel.h"
#include "panels/FieldGuard.h"
#include "panels/ProjectSummaryPanel.h"
#include "panels/SkinPanel.h"
#include "panels/StampBrowser.h"
#include "panels/TrainingPanel.h"
#include "panels/TrajectoryPanel.h"
#include "panels/WorkflowPanel.h"
#include "viewport/Viewport.h"

#include <QAction>
#include <QStyle>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QProgressDialog>
#include <QScrollArea>
#include <QStandardPaths>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <QtConcurrent>
#include <QUndoStack>

namespace sf::gui {
namespace {

constexpr int kMaxRecentFiles = 8;
const char* const kMeshFilter =
    "Meshes (*.obj *.stl *.ply *.off *.gltf *.glb *.fbx *.dae *.3ds);;All files (*)";
const char* const kProjectFilter = "StampForge projects (*.sfproj);;All files (*)";

bool isProjectFile(const QString& path) {
    return QFileInfo(path).suffix().compare("sfproj", Qt::CaseInsensitive) == 0;
}

} // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), document_(new ProjectDocument(this)),
      viewport_(new widgets::Viewport(this)), importJob_(new MeshImportJob(this)),
      recovery_(std::make_unique<RecoveryStore>()) {
    setObjectName("mainWindow");
    setCentralWidget(viewport_);
    setAcceptDrops(true);
    createActions();
    createDocks();
    coarseTools_ = new CoarseTools(document_, viewport_, coarsePanel_, this);
    gridPreview_ = new GridPreview(document_, viewport_, coarsePanel_, this);
    accurateTools_ =
        new AccurateTools(document_, viewport_, accuratePanel_, coarseTools_->probe(), this);
    skinTools_ = new SkinTools(document_, viewport_, skinPanel_, this);
    pathTools_ = new PathTools(document_, viewport_, workflow_, trajectoryPanel_, coarseTools_->probe(),
                               [this] {
                                   if (!coarseTools_->probeAction()->isChecked())
                                       coarseTools_->probeAction()->trigger();
                               },
                               this);
    trainingTools_ = new TrainingTools(document_, viewport_, workflow_, trainingPanel_, stampBrowser_, this);
    createMenus();
    statusCounts_ = new QLabel(this);
    statusProbe_ = new QLabel(this);
    statusProbe_->setObjectName("statusProbe");
    statusFrame_ = new QLabel(this);
    statusBar()->addWidget(statusCounts_, 1);
    statusBar()->addPermanentWidget(statusProbe_);
    statusBar()->addPermanentWidget(statusFrame_);
    connect(coarseTools_, &CoarseTools::logged, this, &MainWindow::log);
    connect(accurateTools_, &AccurateTools::logged, this, &MainWindow::log);
    connect(accurateTools_, &AccurateTools::failed, this, [this](const QString& t, const QString& m) {
        showError(t, m, tr("The project is unchanged. Change what the message names in the "
                           "Accurate Model dock and try again."));
    });
    connect(accurateTools_, &AccurateTools::solved, this,
            [this](const QString& summary) { statusBar()->showMessage(summary, 15000); });
    connect(document_, &ProjectDocument::accurateChanged, this, &MainWindow::refreshAccurate);
    connect(document_, &ProjectDocument::skinChanged, this, &MainWindow::refreshFromDocument);
    connect(skinTools_, &SkinTools::logged, this, &MainWindow::log);
    connect(trainingTools_, &TrainingTools::logged, this, &MainWindow::log);
    connect(pathTools_, &PathTools::logged, this, &MainWindow::log);
    connect(trainingTools_, &TrainingTools::trained, pathTools_, &PathTools::redrawSelectedPath);
    connect(pathTools_, &PathTools::failed, this, [this](const QString& t, const QString& m) {
        showError(t, m, tr("The project is unchanged. Do what the message says and try again."));
    });
    connect(trainingTools_, &TrainingTools::failed, this, [this](const QString& t, const QString& m) {
        showError(t, m, tr("The project is unchanged. Do what the message says and try again."));
    });
    connect(skinTools_, &SkinTools::failed, this, [this](const QString& t, const QString& m) {
        showError(t, m, tr("The project is unchanged. Change the setting named in the message."));
    });
    connect(coarseTools_, &CoarseTools::failed, this, [this](const QString& title, const QString& m) {
        showError(title, m, tr("The project is unchanged. Frame another region, or change what "
                               "the message names in the Coarse Model dock, and try again."));
    });
    connect(coarseTools_->probe(), &InteractiveProbe::frameShown, this, [this](const ProbeFrame& f) {
        statusProbe_->setText(f.step.asleep ? tr("coarse: at rest")
                                            : tr("coarse step %1 ms · %2 in contact · force %3 N")
                                                  .arg(f.milliseconds, 0, 'f', 2)
                                                  .arg(f.contactVertices)
                                                  .arg(f.toolForce.norm(), 0, 'g', 3));
    });
    connect(coarseTools_->probe(), &InteractiveProbe::stopped, statusProbe_, &QLabel::clear);
    connect(viewport_, &widgets::Viewport::frameRendered, this, [this](double ms) {
        statusFrame_->setText(tr("frame %1 ms").arg(ms, 0, 'f', 1));
    });
    connect(document_, &ProjectDocument::projectReplaced, this, &MainWindow::refreshFromDocument);
    connect(document_, &ProjectDocument::stateChanged, this, &MainWindow::refreshTitle);
    connect(document_, &ProjectDocument::coarseChanged, this, &MainWindow::refreshCoarse);
    connect(document_, &ProjectDocument::upAxisChanged, this, [this] {
        viewport_->setUpAxis(document_->project().up);
        summary_->showProject(&document_->project());
    });
    coarseWatcher_ = new QFutureWatcher<CoarseResult>(this);
    connect(coarseWatcher_, &QFutureWatcher<CoarseResult>::finished, this, [this] {
        coarsePanel_->setBusy(false);
        const CoarseResult result = coarseWatcher_->result();
        if (document_->generation() != coarseGeneration_) {
            refreshCoarse();
            log(tr("The coarse grid built was dropped: the project changed meanwhile"));
            emit coarseBuilt(false);
            return;
        }
        if (!result.setup) {
            refreshCoarse();
            showError(tr("Cannot build the coarse grid"), QString::fromStdString(result.error),
                      tr("The project is unchanged. Change the setting named in the message "
                         "and build again."));
            emit coarseBuilt(false);
            return;
        }
        if (!result.warning.empty())
            log(tr("Warning: %1").arg(QString::fromStdString(result.warning)));
        document_->undoStack()->push(
            new SetCoarseCommand(document_, result.setup, result.accurate));
        log(tr("Built the coarse grid: %1 elements, %2 nodes")
                .arg(result.setup->grid.elementCount())
                .arg(result.setup->grid.nodeCount()));
        emit coarseBuilt(true);
    });
    connect(importJob_, &MeshImportJob::finished, this, [this](const Project& project) {
        if (importProgress_)
            importProgress_->reset();
        document_->reset(project, {});
        log(tr("Imported %1: %2 vertices, %3 faces")
                .arg(QString::fromStdString(project.skinSource.fileName))
                .arg(project.skin.positions.size())
                .arg(project.skin.triangles.size()));
        emit importFinished(true);
    });
    connect(importJob_, &MeshImportJob::failed, this, [this](const QString& message) {
        if (importProgress_)
            importProgress_->reset();
        showError(tr("Import failed"), message,
                  (document_->hasProject() ? tr("Your open project is unchanged.")
                                           : tr("No project was open; nothing has changed.")) +
                      " " + tr("Check the file in the program that wrote it, or export it "
                               "again as OBJ, STL or PLY."));
        emit importFinished(false);
    });
    connect(&autosaveTimer_, &QTimer::timeout, this, &MainWindow::autosave);
    restoreSettings();
    refreshFromDocument();
    showFirstOpenStage();
    connect(document_, &ProjectDocument::projectReplaced, this, &MainWindow::showFirstOpenStage);
    // The window asked before the project went (maybeSave): what was pending goes with it.
    connect(document_, &ProjectDocument::projectReplaced, this, [this] {
        coarsePanel_->discardPendingEdits();
        accuratePanel_->discardPendingEdits();
    });
}

void MainWindow::showFirstOpenStage() {
    const Project& p = document_->project();
    int training = 0;
    for (const Trajectory& t : p.trajectories)
        training += t.role == TrajectoryRole::Training;
    const char* dock = !document_->hasProject() ? "skinDock"
                       : !p.coarse              ? "coarseDock"
                       : !p.accurate            ? "accurateDock"
                       : training == 0          ? "trajectoryDock"
                       : !p.training            ? "trainingDock"
                                                : "stampDock";
    findChild<QDockWidget*>(dock)->raise();
}

MainWindow::~MainWindow() {
    // While the viewport still exists: the probe hands it back at rest, solves end.
    pathTools_->shutDown();
    coarseTools_->probe()->stop();
    accurateTools_->shutDown();
    skinTools_->shutDown();
    trainingTools_->shutDown();
}

void MainWindow::createActions() {
    QUndoStack* undo = document_->undoStack();
    QAction* undoAction = undo->createUndoAction(this, tr("&Undo"));
    undoAction->setShortcut(QKeySequence::Undo);
    undoAction->setObjectName("undoAction");
    QAction* redoAction = undo->createRedoAction(this, tr("&Redo"));
    redoAction->setShortcuts({QKeySequence::Redo, QKeySequence(tr("Ctrl+Y"))});
    redoAction->setObjectName("redoAction");
    addActions({undoAction, redoAction});
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* newAction = file->addAction(tr("&New from Mesh…"), this, &MainWindow::newFromMesh);
    newAction->setShortcut(QKeySequence::New);
    newAction->setToolTip(tr("Import a mesh file (OBJ, STL, PLY, OFF, glTF, FBX, Collada) as the "
                             "skin of a new project"));
    QAction* openAction = file->addAction(tr("&Open…"), this, &MainWindow::open);
    openAction->setShortcut(QKeySequence::Open);
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    file->addSeparator();
    saveAction_ = file->addAction(tr("&Save"), this, &MainWindow::save);
    saveAction_->setShortcut(QKeySequence::Save);
    saveAsAction_ = file->addAction(tr("Save &As…"), this, &MainWindow::saveAs);
    // Not every platform theme defines Save As: Ctrl+Shift+S then.
    saveAsAction_->setShortcuts(QKeySequence::keyBindings(QKeySequence::SaveAs).isEmpty()
                                    ? QList<QKeySequence>{QKeySequence(tr("Ctrl+Shift+S"))}
                                    : QKeySequence::keyBindings(QKeySequence::SaveAs));
    closeAction_ = file->addAction(tr("&Close Project"), this, [this] {
        if (maybeSave()) {
            document_->close();
            recovery_->discard();
        }
    });
    closeAction_->setShortcut(QKeySequence(tr("Ctrl+W")));
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->addActions(actions());
    edit->addSeparator();
    edit->addAction(tr("&Preferences…"), this, &MainWindow::showPreferences)
        ->setShortcut(QKeySequence::Preferences);

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    QAction* reset = viewMenu_->addAction(tr("&Reset Camera"), viewport_,
                                          &widgets::Viewport::resetCamera);
    reset->setShortcut(Qt::Key_R);
    QAction* fit = viewMenu_->addAction(tr("&Fit View"), viewport_, &widgets::Viewport::fitView);
    fit->setShortcut(Qt::Key_F);
    using SV = widgets::Viewport::StandardView;
    QMenu* views = viewMenu_->addMenu(tr("Standard &Views"));
    struct Named {
        QString name;
        SV view;
        const char* keys;
    };
    for (const Named& v : {Named{tr("&Front"), SV::Front, "Ctrl+1"}, Named{tr("&Back"), SV::Back, "Ctrl+2"},
                           Named{tr("&Left"), SV::Left, "Ctrl+3"}, Named{tr("&Right"), SV::Right, "Ctrl+4"},
                           Named{tr("&Top"), SV::Top, "Ctrl+5"}, Named{tr("B&ottom"), SV::Bottom, "Ctrl+6"},
                           Named{tr("&Isometric"), SV::Isometric, "Ctrl+0"}})
        views->addAction(v.name, viewport_, [this, view = v.view] { viewport_->setStandardView(view); })
            ->setShortcut(QKeySequence(v.keys));
    // Playback of the trajectory selected in the Paths dock (gui.md: Space, arrows), while
    // the viewport or the Paths dock has the focus: elsewhere Space presses the focused
    // button and the arrows move in the focused field.
    QMenu* playback = viewMenu_->addMenu(tr("&Playback"));
    QAction* play = playback->addAction(tr("&Play / Pause"), trajectoryPanel_, &widgets::TrajectoryPanel::togglePlaying);
    play->setShortcut(Qt::Key_Space);
    play->setObjectName("playPauseAction");
    QAction* forward = playback->addAction(tr("Step &Forward"), trajectoryPanel_, [this] { trajectoryPanel_->stepBy(1); });
    forward->setShortcut(Qt::Key_Right);
    QAction* back = playback->addAction(tr("Step &Back"), trajectoryPanel_, [this] { trajectoryPanel_->stepBy(-1); });
    back->setShortcut(Qt::Key_Left);
    for (QAction* a : {play, forward, back}) {
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        viewport_->addAction(a);
        trajectoryPanel_->addAction(a);
    }
    viewMenu_->addSeparator();
    auto toggle = [this](const QString& name, bool on, auto slot) {
        QAction* a = viewMenu_->addAction(name);
        a->setCheckable(true);
        a->setChecked(on);
        connect(a, &QAction::toggled, viewport_, slot);
        return a;
    };
    toggle(tr("Show &Skin"), true, &widgets::Viewport::setSkinVisible);
    toggle(tr("Show &Edges"), false, &widgets::Viewport::setEdgesVisible);
    toggle(tr("Show &Axes"), true, &widgets::Viewport::setAxesVisible);
    toggle(tr("Show Frame &Time"), false, &widgets::Viewport::setFrameTimeVisible);
    viewMenu_->addSeparator();
    toggle(tr("Show Coarse &Grid"), true, &widgets::Viewport::setGridVisible)
        ->setShortcut(Qt::Key_G);
    toggle(tr("Show Fixed &Nodes"), true, &widgets::Viewport::setFixedNodesVisible);
    toggle(tr("Show Stiffness &Regions"), true, &widgets::Viewport::setStiffnessRegionsVisible);
    toggle(tr("Show A&ccurate Grid"), false, &widgets::Viewport::setAccurateGridVisible);
    viewport_->setAccurateGridVisible(false); // dense: on request
    toggle(tr("Show &Heat Map"), true, &widgets::Viewport::setHeatMapVisible)
        ->setShortcut(Qt::Key_H);
    viewMenu_->addSeparator();
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        viewMenu_->addAction(dock->toggleViewAction());

    QMenu* toolsMenu = menuBar()->addMenu(tr("&Tools"));
    const QList<QAction*> coarseActions = {coarseTools_->probeAction(), coarseTools_->fixBoxAction(),
                                           coarseTools_->stiffnessBoxAction()};
    toolsMenu->addActions(coarseActions);
    toolsMenu->addSeparator();
    toolsMenu->addAction(accurateTools_->solveAction());

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&Getting Started"), this, [this] { showGettingStarted(this); })
        ->setShortcut(QKeySequence::HelpContents);
    help->addAction(tr("&Keyboard Shortcuts"), this,
                    [this] { showShortcuts(this, findChildren<QAction*>()); });
    help->addSeparator();
    help->addAction(tr("&About StampForge"), this, [this] {
        QMessageBox::about(this, tr("About StampForge"),
                           tr("<b>StampForge %1</b><p>Data-driven deformation detail for coarse "
                              "interactive elastic objects, after Seiler, Spillmann and Harders "
                              "(SCA 2012).</p>")
                               .arg(QApplication::applicationVersion()));
    });

    QToolBar* tools = addToolBar(tr("Main"));
    tools->setObjectName("mainToolBar");
    tools->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    newAction->setIcon(style()->standardIcon(QStyle::SP_FileIcon));
    openAction->setIcon(style()->standardIcon(QStyle::SP_DialogOpenButton));
    saveAction_->setIcon(style()->standardIcon(QStyle::SP_DialogSaveButton));
    reset->setIcon(style()->standardIcon(QStyle::SP_BrowserReload));
    fit->setIcon(fitIcon());
    coarseTools_->probeAction()->setIcon(probeIcon());
    coarseTools_->fixBoxAction()->setIcon(fixNodesIcon());
    coarseTools_->stiffnessBoxAction()->setIcon(stiffnessIcon());
    accurateTools_->solveAction()->setIcon(solveIcon());
    tools->addActions({newAction, openAction, saveAction_});
    tools->addSeparator();
    tools->addActions({reset, fit});
    tools->addSeparator();
    tools->addActions(coarseActions);
    tools->addAction(accurateTools_->solveAction());
    // Every action's tooltip names its shortcut.
    for (QAction* action : findChildren<QAction*>()) {
        const QString keys = action->shortcut().toString(QKeySequence::NativeText);
        const QString named = QStringLiteral("(%1)").arg(keys);
        if (!keys.isEmpty() && !ownToolTip(action).endsWith(named))
            setOwnToolTip(action, ownToolTip(action) + " " + named);
    }
    updateRecentMenu();
}

void MainWindow::createDocks() {
    auto addDock = [this](const QString& title, const char* name, QWidget* content,
                          Qt::DockWidgetArea area) {
        auto* dock = new QDockWidget(title, this);
        dock->setObjectName(name);
        dock->setWidget(content);
        addDockWidget(area, dock);
    };
    workflow_ = new widgets::WorkflowPanel(this);
    addDock(tr("Workflow"), "workflowDock", workflow_, Qt::LeftDockWidgetArea);
    summary_ = new widgets::ProjectSummaryPanel(this);
    addDock(tr("Properties"), "propertiesDock", summary_, Qt::RightDockWidgetArea);
    connect(summary_, &widgets::ProjectSummaryPanel::upAxisChosen, this, &MainWindow::changeUpAxis);
    widgets::guardFields(summary_);
    // A stage's panel scrolls in its dock; its fields follow the panels' rules (FieldGuard.h).
    auto scrolled = [this](QWidget* panel) {
        widgets::guardFields(panel);
        auto* scroll = new QScrollArea(this);
        scroll->setWidget(panel);
        scroll->setWidgetResizable(true);
        scroll->setFrameShape(QFrame::NoFrame);
        return scroll;
    };
    skinPanel_ = new widgets::SkinPanel(this);
    addDock(tr("Skin"), "skinDock", scrolled(skinPanel_), Qt::RightDockWidgetArea);
    coarsePanel_ = new widgets::CoarsePanel(this);
    addDock(tr("Coarse Model"), "coarseDock", scrolled(coarsePanel_), Qt::RightDockWidgetArea);
    accuratePanel_ = new widgets::AccuratePanel(this);
    addDock(tr("Accurate Model"), "accurateDock", scrolled(accuratePanel_), Qt::RightDockWidgetArea);
    tabifyDockWidget(findChild<QDockWidget*>("propertiesDock"), findChild<QDockWidget*>("skinDock"));
    tabifyDockWidget(findChild<QDockWidget*>("skinDock"), findChild<QDockWidget*>("coarseDock"));
    trajectoryPanel_ = new widgets::TrajectoryPanel(this);
    addDock(tr("Paths"), "trajectoryDock", scrolled(trajectoryPanel_), Qt::RightDockWidgetArea);
    trainingPanel_ = new widgets::TrainingPanel(this);
    addDock(tr("Train"), "trainingDock", scrolled(trainingPanel_), Qt::RightDockWidgetArea);
    stampBrowser_ = new widgets::StampBrowser(this);
    addDock(tr("Stamps"), "stampDock", scrolled(stampBrowser_), Qt::RightDockWidgetArea);
    tabifyDockWidget(findChild<QDockWidget*>("coarseDock"), findChild<QDockWidget*>("accurateDock"));
    tabifyDockWidget(findChild<QDockWidget*>("accurateDock"), findChild<QDockWidget*>("trajectoryDock"));
    tabifyDockWidget(findChild<QDockWidget*>("trajectoryDock"), findChild<QDockWidget*>("trainingDock"));
    tabifyDockWidget(findChild<QDockWidget*>("trainingDock"), findChild<QDockWidget*>("stampDock"));
    connect(coarsePanel_, &widgets::CoarsePanel::buildRequested, this, &MainWindow::buildCoarse);
    // A support picked in the list shows its nodes in the view.
    connect(coarsePanel_, &widgets::CoarsePanel::supportSelected, this, [this](int index) {
        const auto& coarse = document_->project().coarse;
        if (!coarse || index < 0 || index >= int(coarse->supports.size())) {
            viewport_->highlightGridNodes({});
            return;
        }
        try {
            viewport_->highlightGridNodes(heldNodes(coarse->grid, {coarse->supports[std::size_t(index)]},
                                                    coarse->grid, document_->project().up));
        } catch (const Error&) {
            viewport_->highlightGridNodes({});
        }
    });
    connect(workflow_, &widgets::WorkflowPanel::stageSelected, this,
            [this](widgets::WorkflowPanel::Stage stage) {
                using Stage = widgets::WorkflowPanel::Stage;
                const char* dock = stage == Stage::Mesh       ? "skinDock"
                                   : stage == Stage::Coarse   ? "coarseDock"
                                   : stage == Stage::Accurate ? "accurateDock"
                                   : stage == Stage::Paths    ? "trajectoryDock"
                                   : stage == Stage::Train    ? "trainingDock"
                                   : stage == Stage::Stamps   ? "stampDock"
                                                              : "propertiesDock";
                findChild<QDockWidget*>(dock)->raise();
            });
    log_ = new QPlainTextEdit(this);
    log_->setObjectName("logView");
    log_->setReadOnly(true);
    log_->setMaximumBlockCount(2000);
    addDock(tr("Log"), "logDock", log_, Qt::BottomDockWidgetArea);
}

void MainWindow::restoreSettings() {
    QSettings settings;
    if (!restoreGeometry(settings.value("window/geometry").toByteArray()))
        resize(1280, 800);
    if (!restoreState(settings.value("window/state").toByteArray())) {
        // First start: the viewport gets the room, the docks what they need.
        const auto docks = findChildren<QDockWidget*>();
        for (QDockWidget* dock : docks) {
            if (dockWidgetArea(dock) == Qt::BottomDockWidgetArea)
                resizeDocks({dock}, {140}, Qt::Vertical);
            else
                resizeDocks({dock}, {dock->objectName() == "workflowDock" ? 200 : 300},
                            Qt::Horizontal);
        }
    }
    autosaveTimer_.start(settings::autosaveIntervalSeconds() * 1000);
}

void MainWindow::refreshFromDocument() {
    // Before the skin is replaced: the probe puts the old one back at rest.
    coarseTools_->probe()->stop();
    const bool has = document_->hasProject();
    if (has) {
        viewport_->setUpAxis(document_->project().up);
        viewport_->setSkin(document_->project().skin);
    } else {
        viewport_->clearSkin();
    }
    summary_->showProject(has ? &document_->project() : nullptr);
    skinTools_->refresh();
    workflow_->setState(widgets::WorkflowPanel::Stage::Mesh,
                        has ? widgets::WorkflowPanel::State::Done
                            : widgets::WorkflowPanel::State::NotStarted,
                        has ? QString::fromStdString(describe(document_->project().skinRecipe))
                            : QString());
    const QLocale locale;
    statusCounts_->setText(
        has ? tr("Mesh: %1 vertices, %2 faces")
                  .arg(locale.toString(qulonglong(document_->project().skin.positions.size())),
                       locale.toString(qulonglong(document_->project().skin.triangles.size())))
            : tr("No project — File ▸ New from Mesh (Ctrl+N), or drop a mesh file here"));
    saveAsAction_->setEnabled(has);
    closeAction_->setEnabled(has);
    refreshCoarse();
    refreshTitle();
}

// A grid stage: done when built; stale when a skin edit removed its grid.
widgets::WorkflowPanel::State MainWindow::stageState(bool built) const {
    using State = widgets::WorkflowPanel::State;
    if (built)
        return State::Done;
    return document_->hasProject() && document_->gridsStale() ? State::Stale : State::NotStarted;
}

QString MainWindow::stageDetail() const {
    return document_->hasProject() && document_->gridsStale()
               ? tr("the skin changed: build again")
               : QString();
}

void MainWindow::refreshCoarse() {
    const bool has = document_->hasProject();
    const auto& coarse = document_->project().coarse;
    // First, while the viewport still shows the grid the probe ran on.
    coarseTools_->refresh();
    gridPreview_->cancel();
    if (has && coarse) {
        viewport_->setGrid(coarse->grid, coarse->settings.fixedNodes);
        viewport_->setStiffnessRegions(coarse->grid, coarse->settings.elementsWithOwnModulus());
    } else {
        viewport_->clearGrid();
    }
    coarsePanel_->showSetup(has && coarse ? &*coarse : nullptr, document_->project().up);
    coarsePanel_->setEnabled(has);
    if (!coarseTools_->probe()->running())
        statusProbe_->clear();
    workflow_->setState(widgets::WorkflowPanel::Stage::Coarse, stageState(has && coarse),
                        has && coarse ? tr("%1 elements").arg(coarse->grid.elementCount())
                                      : stageDetail());
    refreshAccurate();
}

void MainWindow::refreshAccurate() {
    const auto& accurate = document_->project().accurate;
    const bool has = document_->hasProject() && accurate;
    accurateTools_->refresh();
    if (has)
        viewport_->setAccurateGrid(accurate->grid);
    else
        viewport_->clearAccurateGrid();
    workflow_->setState(widgets::WorkflowPanel::Stage::Accurate, stageState(has),
                        has ? tr("%1 elements").arg(accurate->grid.elementCount())
                            : stageDetail());
}

void MainWindow::changeUpAxis(UpAxis up) {
    if (!document_->hasProject() || document_->project().up == up)
        return;
    try {
        document_->undoStack()->push(new SetUpAxisCommand(document_, up));
        log(tr("Up axis set to %1").arg(QString::fromStdString(formatUpAxis(up))));
    } catch (const Error& e) {
        showError(tr("Cannot change the up axis"), QString::fromUtf8(e.what()),
                  tr("The project is unchanged. Move or remove that support first."));
        summary_->showProject(&document_->project()); // the box back on the project's axis
    }
}

void MainWindow::buildCoarse() {
    if (!document_->hasProject() || coarseWatcher_->isRunning())
        return;
    CoarseRequest request{document_->project().skin, document_->project().up,
                          coarsePanel_->gridOptions(), coarsePanel_->settings(),
                          coarsePanel_->fixBottom(), document_->project().coarse,
                          document_->project().accurate};
    coarsePanel_->setBusy(true);
    coarseGeneration_ = document_->generation();
    log(tr("Building the coarse grid (%1 cells along the longest axis) …")
            .arg(request.gridOptions.cellsAlongLongestAxis));
    coarseWatcher_->setFuture(QtConcurrent::run(buildCoarseSetup, std::move(request)));
}

void MainWindow::refreshTitle() {
    saveAction_->setEnabled(document_->hasProject());
    const QString name = document_->hasProject() ? document_->displayName() : tr("no project");
    setWindowTitle(name + "[*] — StampForge");
    setWindowModified(document_->isModified());
}

void MainWindow::updateRecentMenu() {
    recentMenu_->clear();
    const QStringList files = QSettings().value("recentFiles").toStringList();
    for (const QString& f : files)
        recentMenu_->addAction(QFileInfo(f).fileName(), this, [this, f] {
            if (maybeSave())
                openProject(f);
        })->setToolTip(f);
    if (!files.isEmpty()) {
        recentMenu_->addSeparator();
        recentMenu_->addAction(tr("Clear List"), this, [this] {
            QSettings().remove("recentFiles");
            updateRecentMenu();
        });
    }
    recentMenu_->setEnabled(!files.isEmpty());
}

void MainWindow::addRecentFile(const QString& path) {
    QSettings settings;
    QStringList files = settings.value("recentFiles").toStringList();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    files.removeAll(absolute);
    files.prepend(absolute);
    while (files.size() > kMaxRecentFiles)
        files.removeLast();
    settings.setValue("recentFiles", files);
    updateRecentMenu();
}

bool MainWindow::openPath(const QString& path) {
    if (isProjectFile(path))
        return openProject(path);
    importMesh(path);
    return true;
}

bool MainWindow::openProject(const QString& path) {
    try {
        document_->open(path);
    } catch (const Error& e) {
        const QString kept = document_->hasProject()
                                 ? tr("The project that was open is unchanged.")
                                 : tr("No project was open; nothing has changed.");
        showError(tr("Cannot open project"), QString::fromUtf8(e.what()),
                  kept + " " + tr("If the file was damaged, look for a recovery file or an "
                                  "earlier copy."));
        return false;
    }
    recovery_->discard();
    addRecentFile(path);
    setLastFolder(path);
    setProjectFolder(path);
    log(tr("Opened %1").arg(path));
    return true;
}

void MainWindow::importMesh(const QString& path, std::optional<UpAxis> up) {
    if (importJob_->isRunning())
        importJob_->cancel();
    setLastFolder(path);
    log(tr("Importing %1 …").arg(path));
    const int timeoutMs = settings::importTimeoutSeconds() * 1000;
    importJob_->start(path, timeoutMs, up);
    if (!interactive_)
        return;
    if (!importProgress_) {
        importProgress_ = new QProgressDialog(this);
        importProgress_->setWindowTitle(tr("Importing"));
        importProgress_->setRange(0, 0); // the importer reports no progress: a busy bar
        importProgress_->setMinimumDuration(300);
        importProgress_->setAutoReset(false);
        connect(importProgress_, &QProgressDialog::canceled, this, [this] {
            importJob_->cancel();
            log(tr("Import cancelled"));
            emit importFinished(false);
        });
    }
    importProgress_->setLabelText(tr("Importing %1 …").arg(QFileInfo(path).fileName()));
    importProgress_->open();
}

bool MainWindow::saveProjectAs(const QString& path) {
    try {
        document_->saveAs(path);
    } catch (const Error& e) {
        showError(tr("Cannot save project"), QString::fromUtf8(e.what()),
                  tr("Nothing was overwritten. Choose another folder or free some disk space, "
                     "then save again."));
        return false;
    }
    recovery_->discard();
    addRecentFile(path);
    setLastFolder(path);
    setProjectFolder(path);
    log(tr("Saved %1").arg(path));
    return true;
}

bool MainWindow::save() {
    if (!document_->hasProject())
        return false;
    if (document_->filePath().isEmpty())
        return saveAs();
    return saveProjectAs(document_->filePath());
}

bool MainWindow::saveAs() {
    if (!document_->hasProject())
        return false;
    const QString suggested =
        saveFolder() + "/" + QString::fromStdString(document_->project().name) + ".sfproj";
    QString path = QFileDialog::getSaveFileName(this, tr("Save Project"), suggested,
                                                tr(kProjectFilter));
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += ".sfproj";
    return saveProjectAs(path);
}

void MainWindow::newFromMesh() {
    if (!maybeSave())
        return;
    const QString path =
        QFileDialog::getOpenFileName(this, tr("New Project from Mesh"), lastFolder(), tr(kMeshFilter));
    if (path.isEmpty())
        return;
    const ImportUpAxisAnswer answer = askImportUpAxis(this);
    if (answer.accepted)
        importMesh(path, answer.up);
}

void MainWindow::open() {
    if (!maybeSave())
        return;
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open Project"), lastFolder(), tr(kProjectFilter));
    if (!path.isEmpty())
        openChosen(path);
}

// What Open does with the file chosen: a project opens; a mesh is offered for
// import as a new project (a project's own errors say what is wrong with it).
void MainWindow::openChosen(const QString& path) {
    if (isProjectFile(path)) {
        openProject(path);
        return;
    }
    if (!interactive_) {
        importMesh(path);
        return;
    }
    const auto answer = QMessageBox::question(
        this, tr("Import a mesh?"),
        tr("“%1” is not a StampForge project. Import it as a mesh into a new project?")
            .arg(QFileInfo(path).fileName()),
        QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Yes);
    if (answer != QMessageBox::Yes)
        return;
    const ImportUpAxisAnswer up = askImportUpAxis(this);
    if (up.accepted)
        importMesh(path, up.up);
}

// The panels' edits that no build has applied yet, "Stage: field" each.
QStringList MainWindow::pendingEdits() const {
    QStringList edits;
    for (const QString& name : coarsePanel_->pendingEdits())
        edits << tr("Coarse: %1").arg(name);
    for (const QString& name : accuratePanel_->pendingEdits())
        edits << tr("Accurate: %1").arg(name);
    return edits;
}

QString MainWindow::pendingEditsWarning() const {
    const QStringList edits = pendingEdits();
    return edits.isEmpty() ? QString()
                           : tr("The edits no build has applied (%1) will be lost.")
                                 .arg(edits.join("; "));
}

QString MainWindow::unsavedChangesQuestion() const {
    const QString pending = pendingEditsWarning();
    const QString question =
        document_->filePath().isEmpty()
            ? tr("The new project “%1” has not been saved. Save it first?")
                  .arg(QString::fromStdString(document_->project().name))
            : tr("“%1” has changes that are not saved. Save them first?")
                  .arg(document_->displayName());
    return pending.isEmpty() ? question : question + "\n\n" + pending;
}

bool MainWindow::maybeSave() {
    // A recording in progress becomes a trajectory first, so that the question covers it.
    pathTools_->setRecording(false);
    if (!interactive_)
        return true;
    if (!document_->isModified()) {
        if (pendingEdits().isEmpty())
            return true;
        return QMessageBox::warning(this, tr("Edits not applied"),
                                    pendingEditsWarning() + " " + tr("Discard them?"),
                                    QMessageBox::Discard | QMessageBox::Cancel,
                                    QMessageBox::Cancel) == QMessageBox::Discard;
    }
    const auto answer = QMessageBox::warning(
        this, tr("Unsaved changes"),
        unsavedChangesQuestion(),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::autosave() {
    if (!document_->isModified())
        return;
    try {
        recovery_->save(document_->project(), document_->filePath());
        statusBar()->showMessage(tr("Recovery copy saved"), 2000);
    } catch (const Error& e) {
        log(tr("Autosave failed: %1").arg(e.what()));
    }
}

void MainWindow::offerRecovery() {
    for (const QString& path : recovery_->orphans()) {
        RecoveredProject recovered;
        try {
            recovered = recovery_->load(path);
        } catch (const Error& e) {
            log(tr("Unreadable recovery file removed: %1").arg(e.what()));
            recovery_->remove(path);
            continue;
        }
        const QString name = QString::fromStdString(recovered.project.name);
        const auto answer =
            !interactive_ ? QMessageBox::No
                          : QMessageBox::question(
                                this, tr("Recover unsaved work?"),
                                tr("StampForge did not close properly. Unsaved work on “%1” was "
                                   "kept from %2. Recover it?")
                                    .arg(name, QFileInfo(path).lastModified().toString()),
                                QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
        if (answer == QMessageBox::Yes) {
            document_->reset(std::move(recovered.project), {});
            log(tr("Recovered unsaved work on %1").arg(name));
        }
        recovery_->remove(path);
        if (answer == QMessageBox::Yes)
            break; // one document per window
    }
}

void MainWindow::showPreferences() {
    PreferencesDialog dialog(this);
    if (dialog.exec() == QDialog::Accepted)
        autosaveTimer_.start(settings::autosaveIntervalSeconds() * 1000);
}

void MainWindow::showError(const QString& title, const QString& message, const QString& advice) {
    lastError_ = message;
    lastErrorAdvice_ = advice;
    log(title + ": " + message);
    if (!interactive_)
        return;
    QMessageBox box(QMessageBox::Critical, title, message, QMessageBox::Ok, this);
    box.setInformativeText(advice);
    box.exec();
}

void MainWindow::log(const QString& line) {
    log_->appendPlainText(QDateTime::currentDateTime().toString("HH:mm:ss  ") + line);
}

// Where Save As starts: the folder of the last project saved or opened, else
// the user's documents; never a folder the user cannot write to (a mesh's
// folder, say /usr/share/..., is not a project folder).
QString MainWindow::saveFolder() const {
    for (const QString& folder :
         {QSettings().value("lastProjectFolder").toString(),
          QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation), QDir::homePath()}) {
        const QFileInfo info(folder);
        if (!folder.isEmpty() && info.isDir() && info.isWritable())
            return info.absoluteFilePath();
    }
    return QDir::homePath();
}

void MainWindow::setProjectFolder(const QString& projectFile) {
    QSettings().setValue("lastProjectFolder", QFileInfo(projectFile).absolutePath());
}

QString MainWindow::lastFolder() const {
    return QSettings().value("lastFolder", QDir::homePath()).toString();
}

void MainWindow::setLastFolder(const QString& fileOrFolder) {
    const QFileInfo info(fileOrFolder);
    QSettings().setValue("lastFolder", info.isDir() ? info.absoluteFilePath() : info.absolutePath());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    importJob_->cancel();
    coarseWatcher_->waitForFinished();
    pathTools_->shutDown();
    coarseTools_->probe()->stop();
    accurateTools_->shutDown();
    skinTools_->shutDown();
    trainingTools_->shutDown();
    recovery_->discard();
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls() && event->mimeData()->urls().first().isLocalFile())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    const QString path = event->mimeData()->urls().first().toLocalFile();
    event->acceptProposedAction();
    if (maybeSave())
        openPath(path);
}

} // namespace sf::gui
