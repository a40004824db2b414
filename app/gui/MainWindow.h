#pragma once
// The authoring window: viewport in the middle, workflow on the left,
// properties on the right, log at the bottom (../shared/design/gui.md).

#include "CoarseEdit.h"

#include "panels/WorkflowPanel.h"

#include <QFutureWatcher>
#include <QMainWindow>
#include <QStringList>
#include <QTimer>

#include <cstdint>
#include <memory>

class QAction;
class QLabel;
class QMenu;
class QPlainTextEdit;
class QProgressDialog;

namespace sf::widgets {
class AccuratePanel;
class CoarsePanel;
class ProjectSummaryPanel;
class SkinPanel;
class StampBrowser;
class TrainingPanel;
class TrajectoryPanel;
class Viewport;
} // namespace sf::widgets

namespace sf::gui {

class AccurateTools;
class CoarseTools;
class GridPreview;
class MeshImportJob;
class ProjectDocument;
class RecoveryStore;
class SkinTools;
class PathTools;
class TrainingTools;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    ProjectDocument* document() const { return document_; }
    widgets::Viewport* viewport() const { return viewport_; }
    RecoveryStore* recovery() const { return recovery_.get(); }
    CoarseTools* coarseTools() const { return coarseTools_; }
    GridPreview* gridPreview() const { return gridPreview_; }
    AccurateTools* accurateTools() const { return accurateTools_; }
    SkinTools* skinTools() const { return skinTools_; }
    widgets::SkinPanel* skinPanel() const { return skinPanel_; }
    TrainingTools* trainingTools() const { return trainingTools_; }
    PathTools* pathTools() const { return pathTools_; }
    widgets::TrajectoryPanel* trajectoryPanel() const { return trajectoryPanel_; }
    widgets::TrainingPanel* trainingPanel() const { return trainingPanel_; }
    widgets::StampBrowser* stampBrowser() const { return stampBrowser_; }

    // Opens a project or imports a mesh, by extension. Errors are shown in a
    // dialog (unless `quiet`, then only logged); returns whether it worked.
    bool openPath(const QString& path);
    bool openProject(const QString& path);
    // File > Open's choice: a project opens, a mesh is offered for import.
    void openChosen(const QString& path);
    // `up`: the user's choice over the up axis the file declares (nullopt: keep it).
    void importMesh(const QString& path, std::optional<UpAxis> up = std::nullopt);
    bool saveProjectAs(const QString& path);
    // Offers what crashed sessions left behind (call once the window is shown).
    void offerRecovery();
    // No dialogs: errors are only logged (tests, --screenshot).
    void setInteractive(bool interactive) { interactive_ = interactive; }
    QString lastError() const { return lastError_; }
    QString lastErrorAdvice() const { return lastErrorAdvice_; }
    // The question asked before unsaved changes would be lost, naming the
    // document, and the panels' edits not applied that would go with it.
    QString unsavedChangesQuestion() const;
    QStringList pendingEdits() const; // "Coarse: Time step", ...
    QString pendingEditsWarning() const;
    // Shows the dock of the first stage that is not done (the Skin dock with no project).
    void showFirstOpenStage();
    // Where Save As proposes to save (see MainWindow.cpp).
    QString saveFolder() const;

    // Builds the coarse stage from the coarse panel's values, off the GUI thread.
    void buildCoarse();
    // The mesh properties' up-axis edit, through the undo stack; a support that
    // would hold nothing along the new axis is refused with a dialog.
    void changeUpAxis(UpAxis up);

signals:
    // A mesh import finished, successfully or not.
    void importFinished(bool ok);
    // A coarse build finished, successfully or not.
    void coarseBuilt(bool ok);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createActions();
    void createMenus();
    void createDocks();
    void restoreSettings();
    void refreshFromDocument();
    void refreshCoarse();
    void refreshAccurate();
    widgets::WorkflowPanel::State stageState(bool built) const;
    QString stageDetail() const;
    void refreshTitle();
    void updateRecentMenu();
    void addRecentFile(const QString& path);
    bool maybeSave();
    bool save();
    bool saveAs();
    void newFromMesh();
    void open();
    void autosave();
    void showPreferences();
    void showError(const QString& title, const QString& message, const QString& advice);
    void log(const QString& line);
    QString lastFolder() const;
    void setLastFolder(const QString& fileOrFolder);
    void setProjectFolder(const QString& projectFile);

    ProjectDocument* document_;
    widgets::Viewport* viewport_;
    widgets::WorkflowPanel* workflow_ = nullptr;
    widgets::ProjectSummaryPanel* summary_ = nullptr;
    widgets::SkinPanel* skinPanel_ = nullptr;
    SkinTools* skinTools_ = nullptr;
    widgets::CoarsePanel* coarsePanel_ = nullptr;
    QFutureWatcher<CoarseResult>* coarseWatcher_ = nullptr;
    std::uint64_t coarseGeneration_ = 0; // the project generation the running build started from
    CoarseTools* coarseTools_ = nullptr;
    widgets::AccuratePanel* accuratePanel_ = nullptr;
    AccurateTools* accurateTools_ = nullptr;
    GridPreview* gridPreview_ = nullptr;
    widgets::TrajectoryPanel* trajectoryPanel_ = nullptr;
    widgets::TrainingPanel* trainingPanel_ = nullptr;
    widgets::StampBrowser* stampBrowser_ = nullptr;
    TrainingTools* trainingTools_ = nullptr;
    PathTools* pathTools_ = nullptr;
    QLabel* statusProbe_ = nullptr;
    QPlainTextEdit* log_ = nullptr;
    QLabel* statusCounts_ = nullptr;
    QLabel* statusFrame_ = nullptr;
    MeshImportJob* importJob_;
    QProgressDialog* importProgress_ = nullptr;
    std::unique_ptr<RecoveryStore> recovery_;
    QTimer autosaveTimer_;
    QMenu* recentMenu_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    QAction* saveAction_ = nullptr;
    QAction* saveAsAction_ = nullptr;
    QAction* closeAction_ = nullptr;
    bool interactive_ = true;
    QString lastError_, lastErrorAdvice_;
};

} // namespace sf::gui
