#pragma once
// The accurate stage in the window: building its grid from the accurate panel
// (off the GUI thread, undoable) and "solve accurate" for the probe's current
// state, whose result the viewport shows as the accurate skin sa (a ghost over
// sc) and a heat map of |sa - sc| on the skin.

#include "AccurateEdit.h"
#include "AccurateSolveJob.h"

#include <QFutureWatcher>
#include <QObject>

#include <cstdint>

class QAction;

namespace sf::widgets {
class AccuratePanel;
class Viewport;
} // namespace sf::widgets

namespace sf::gui {

class InteractiveProbe;
class ProjectDocument;

class AccurateTools : public QObject {
    Q_OBJECT
public:
    AccurateTools(ProjectDocument* document, widgets::Viewport* viewport,
                  widgets::AccuratePanel* panel, InteractiveProbe* probe, QObject* parent);
    ~AccurateTools() override;

    QAction* solveAction() const { return solve_; }
    AccurateSolveJob* solveJob() const { return job_; }

    // The project or a stage changed: the panel shows it, stale results go.
    void refresh();
    void build();
    // Solves for the probe's frame on screen, or for the object at rest.
    void solve();
    // Before the window closes.
    void shutDown();

signals:
    void logged(const QString& line);
    void failed(const QString& title, const QString& message);
    void built(bool ok);
    // A solve ended (converged, failed or cancelled), with the status-bar text.
    void solved(const QString& summary);

private:
    void showResult(const AccurateSolveResult& result);
    void updateSolveAction();

    ProjectDocument* document_;
    widgets::Viewport* viewport_;
    widgets::AccuratePanel* panel_;
    InteractiveProbe* probe_;
    QAction* solve_;
    AccurateSolveJob* job_;
    QFutureWatcher<AccurateBuildResult> buildWatcher_;
    // The project generations the running solve and build started from
    // (ProjectDocument::generation): an edit meanwhile cancels the solve, and
    // a result from an older generation is dropped, never shown.
    std::uint64_t solveGeneration_ = 0, buildGeneration_ = 0;
};

} // namespace sf::gui
