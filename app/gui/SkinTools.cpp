#include "SkinTools.h"

#include "ProjectDocument.h"
#include "mesh/MeshStats.h"
#include "panels/SkinPanel.h"
#include "viewport/Viewport.h"

#include <QtConcurrent>

namespace sf::gui {
namespace {

widgets::SkinFigures figuresOf(const IndexedMesh& mesh) {
    const MeshStats stats = computeStats(buildSurfaceMesh(mesh));
    return {stats.vertices, stats.faces, stats.meanEdgeLength};
}

} // namespace

SkinTools::SkinTools(ProjectDocument* document, widgets::Viewport* viewport,
                     widgets::SkinPanel* panel, QObject* parent)
    : QObject(parent), document_(document), viewport_(viewport), panel_(panel) {
    connect(panel_, &widgets::SkinPanel::previewRequested, this, &SkinTools::preview);
    connect(panel_, &widgets::SkinPanel::applyRequested, this, &SkinTools::apply);
    connect(panel_, &widgets::SkinPanel::cancelRequested, this, &SkinTools::cancel);
    connect(panel_, &widgets::SkinPanel::recipeChanged, this, &SkinTools::dropPreview);
    connect(&watcher_, &QFutureWatcher<SkinBuildResult>::finished, this, &SkinTools::built);
    refresh();
}

SkinTools::~SkinTools() {
    shutDown();
}

void SkinTools::shutDown() {
    cancel_ = true;
    watcher_.waitForFinished();
}

void SkinTools::refresh() {
    if (busy()) {
        cancel_ = true; // its source may be gone; built() drops the result
        applyWhenBuilt_ = false;
    }
    preview_.reset();
    previewShown_ = false; // the window has just shown the project's own skin
    panel_->setBusy(busy());
    if (!document_->hasProject()) {
        panel_->clearProject();
        return;
    }
    const Project& p = document_->project();
    panel_->showProject(figuresOf(p.sourceMesh()), figuresOf(p.skin), p.skinRecipe);
}

void SkinTools::dropPreview() {
    preview_.reset();
    if (previewShown_ && document_->hasProject())
        viewport_->setSkin(document_->project().skin);
    previewShown_ = false;
}

void SkinTools::preview() {
    start(false);
}

void SkinTools::apply() {
    if (preview_ && preview_->recipe == panel_->recipe()) {
        applyBuilt(*preview_);
        return;
    }
    start(true);
}

void SkinTools::cancel() {
    cancel_ = true;
}

void SkinTools::start(bool applyWhenBuilt) {
    if (!document_->hasProject() || busy())
        return;
    dropPreview();
    cancel_ = false;
    applyWhenBuilt_ = applyWhenBuilt;
    const SkinRecipe recipe = panel_->recipe();
    panel_->setBusy(true);
    emit logged(tr("Building the skin: %1 …").arg(QString::fromStdString(describe(recipe))));
    // The panel is the context: a queued progress report after it is gone is dropped.
    auto progress = [panel = panel_](double fraction) {
        QMetaObject::invokeMethod(
            panel, [panel, fraction] { panel->showProgress(fraction); }, Qt::QueuedConnection);
    };
    watcher_.setFuture(
        QtConcurrent::run([this, source = document_->project().sourceMesh(), recipe, progress] {
            return buildSkinResult(source, recipe, cancel_, progress);
        }));
}

void SkinTools::built() {
    panel_->setBusy(false);
    const bool dropped = cancel_.load();
    SkinBuildResult result = watcher_.result();
    if (dropped || (!result.skin && result.error.empty())) {
        panel_->showProblem(tr("cancelled"));
        emit logged(tr("Skin build cancelled; nothing changed"));
        emit finished(false);
        return;
    }
    if (!result.skin) {
        const QString message = QString::fromStdString(result.error);
        panel_->showProblem(message);
        if (applyWhenBuilt_)
            emit failed(tr("Cannot build the skin"), message);
        emit logged(tr("Cannot build the skin: %1").arg(message));
        emit finished(false);
        return;
    }
    emit logged(tr("Built the skin: %1 vertices, %2 faces, Hausdorff %3% of the diagonal")
                    .arg(result.skin->positions.size())
                    .arg(result.faces)
                    .arg(100.0 * result.hausdorffRelative, 0, 'g', 3));
    if (applyWhenBuilt_) {
        applyBuilt(result);
        return;
    }
    panel_->showPreview({result.skin->positions.size(), result.faces, result.meanEdgeLength},
                        result.hausdorffRelative);
    viewport_->setSkin(*result.skin);
    previewShown_ = true;
    preview_ = std::move(result);
    emit finished(true);
}

void SkinTools::applyBuilt(const SkinBuildResult& result) {
    const Project& p = document_->project();
    SkinStage after = withSkin(p, *result.skin, result.recipe);
    if (after == skinStageOf(p)) {
        emit logged(tr("The skin is already %1; nothing changed")
                        .arg(QString::fromStdString(describe(result.recipe))));
        emit finished(true);
        return;
    }
    const bool removesGrids = (p.coarse && !after.coarse) || (p.accurate && !after.accurate);
    document_->undoStack()->push(new SetSkinCommand(document_, std::move(after)));
    emit logged(removesGrids ? tr("Applied the skin; the coarse and accurate grids were removed: "
                                  "build them again from the new skin")
                             : tr("Applied the skin"));
    emit finished(true);
}

} // namespace sf::gui
