#include "GridPreview.h"

#include "ProjectDocument.h"

#include "common/Error.h"
#include "mesh/Embedding.h"
#include "panels/CoarsePanel.h"
#include "viewport/Viewport.h"

#include <QtConcurrent>

namespace sf::gui {
namespace {

// Long enough that a spin box held down previews once, short enough to feel live.
constexpr int kPreviewDelayMs = 250;

} // namespace

GridPreviewResult previewGrid(const IndexedMesh& skin, const HexGridOptions& options) {
    GridPreviewResult result;
    result.options = options;
    try {
        HexGridResult built = buildHexGrid(skin, options);
        result.unembedded = embedPoints(skin.positions, built.grid).outsideCount;
        result.report = built.report;
        result.grid = std::move(built.grid);
    } catch (const Error& e) {
        result.error = e.what();
    }
    return result;
}

GridPreview::GridPreview(ProjectDocument* document, widgets::Viewport* viewport,
                         widgets::CoarsePanel* panel, QObject* parent)
    : QObject(parent), document_(document), viewport_(viewport), panel_(panel) {
    delay_.setSingleShot(true);
    delay_.setInterval(kPreviewDelayMs);
    connect(&delay_, &QTimer::timeout, this, &GridPreview::start);
    connect(&watcher_, &QFutureWatcher<GridPreviewResult>::finished, this, &GridPreview::finished);
    connect(panel_, &widgets::CoarsePanel::gridOptionsChanged, this, &GridPreview::schedule);
}

GridPreview::~GridPreview() {
    watcher_.waitForFinished();
}

void GridPreview::schedule() {
    if (document_->hasProject())
        delay_.start();
}

void GridPreview::cancel() {
    delay_.stop();
    rerun_ = false;
    ++generation_;
    showing_ = false;
    panel_->showPreview({});
}

void GridPreview::start() {
    if (!document_->hasProject())
        return;
    if (watcher_.isRunning()) {
        rerun_ = true;
        return;
    }
    const auto& coarse = document_->project().coarse;
    if (coarse && coarse->gridOptions == panel_->gridOptions()) {
        // Back to what the project has: show its grid, not a preview.
        if (showing_) {
            viewport_->setGrid(coarse->grid, coarse->settings.fixedNodes);
            viewport_->setStiffnessRegions(coarse->grid, coarse->settings.elementsWithOwnModulus());
        }
        cancel();
        return;
    }
    panel_->showPreview(tr("Previewing…"));
    started_ = generation_;
    watcher_.setFuture(QtConcurrent::run(previewGrid, document_->project().skin, panel_->gridOptions()));
}

void GridPreview::finished() {
    const GridPreviewResult result = watcher_.result();
    if (started_ != generation_)
        return; // the project or its grid changed meanwhile
    if (rerun_ || !(result.options == panel_->gridOptions())) {
        rerun_ = false;
        start(); // the options moved on while this one ran
        return;
    }
    if (!result.grid) {
        panel_->showPreview(tr("Preview: %1").arg(QString::fromStdString(result.error)));
        emit previewed(false);
        return;
    }
    viewport_->setGrid(*result.grid, {}); // the project's stiffness regions go with its grid
    showing_ = true;
    panel_->showPreview(tr("Preview: %1 elements, %2 nodes; %3 skin vertices outside the grid. "
                           "Build to apply.")
                            .arg(result.grid->elementCount())
                            .arg(result.grid->nodeCount())
                            .arg(result.unembedded));
    emit previewed(true);
}

} // namespace sf::gui
