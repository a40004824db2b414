#pragma once
// The mesh stage in the window: the skin panel's recipe built from the imported
// mesh off the GUI thread (with progress and cancel), previewed in the viewport
// in place of the project's skin, and applied as one undoable edit.

#include "SkinEdit.h"

#include <QFutureWatcher>
#include <QObject>
#include <atomic>
#include <optional>

namespace sf::widgets {
class SkinPanel;
class Viewport;
} // namespace sf::widgets

namespace sf::gui {

class ProjectDocument;

class SkinTools : public QObject {
    Q_OBJECT
public:
    SkinTools(ProjectDocument* document, widgets::Viewport* viewport, widgets::SkinPanel* panel,
              QObject* parent);
    ~SkinTools() override;

    // The project or its skin changed: the panel shows it, a preview or a running
    // build (made from the old source) is dropped.
    void refresh();
    // Builds the panel's recipe and shows the result (not applied).
    void preview();
    // Applies the previewed skin, or builds the panel's recipe and applies it.
    void apply();
    void cancel();
    bool busy() const { return watcher_.isRunning(); }
    bool previewShown() const { return previewShown_; }
    // Before the window closes.
    void shutDown();

signals:
    void logged(const QString& line);
    void failed(const QString& title, const QString& message);
    // A build ended: previewed or applied (ok), refused, failed or cancelled (not ok).
    void finished(bool ok);

private:
    void start(bool applyWhenBuilt);
    void built();
    void applyBuilt(const SkinBuildResult& result);
    void dropPreview();

    ProjectDocument* document_;
    widgets::Viewport* viewport_;
    widgets::SkinPanel* panel_;
    QFutureWatcher<SkinBuildResult> watcher_;
    std::atomic<bool> cancel_{false};
    std::optional<SkinBuildResult> preview_; // built from the current source
    bool previewShown_ = false;
    bool applyWhenBuilt_ = false;
};

} // namespace sf::gui
