#include "AccuratePanel.h"

#include "ParameterSpinBox.h"
#include "PendingEdits.h"

#include <QAction>
#include <QCheckBox>
#include <QFormLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>

namespace sf::widgets {
namespace {

// The solver's own settings (tolerance, iterations) stay at their defaults here, as in
// the coarse panel; the CLI sets them.
const ParameterInfo* const kPanelParameters[] = {&kShellThickness, &kShellStiffness,
                                                 &kYoungsModulus, &kPoissonRatio, &kDensity};

} // namespace

AccuratePanel::AccuratePanel(QWidget* parent) : QWidget(parent) {
    setObjectName("accuratePanel");
    // Parameters in a form; the buttons, progress and wrapped result lines in a
    // column below it, which skips hidden rows and gives wrapped text its height.
    auto* column = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    column->addLayout(form);
    cells_ = new QSpinBox(this);
    cells_->setObjectName("accurateCells");
    cells_->setRange(int(kAccurateCells.minimum), 400);
    cells_->setToolTip(tr(kAccurateCells.tooltip));
    form->addRow(tr("Cells along longest axis"), cells_);
    for (const ParameterInfo* p : kPanelParameters) {
        auto* box = new ParameterSpinBox(*p, this);
        box->setObjectName(QString("accurate_") + p->key);
        parameters_.push_back(box);
        form->addRow(tr(p->label), box);
    }
    reducedVolume_ = new QCheckBox(tr("Reduced volumetric integration"), this);
    reducedVolume_->setToolTip(tr("Integrates the volume term at the element centre, so that "
                                  "nearly incompressible material (Poisson ratio near 0.5) does "
                                  "not lock"));
    form->addRow(reducedVolume_);
    pending_ = new PendingEdits(this, tr("Build"));
    pending_->watch(cells_, tr("Cells along longest axis"));
    for (std::size_t i = 0; i < parameters_.size(); ++i)
        pending_->watch(parameters_[i], tr(kPanelParameters[i]->label));
    pending_->watch(reducedVolume_, reducedVolume_->text());
    column->addWidget(pending_->bar());
    connect(pending_, &PendingEdits::pendingChanged, this, &AccuratePanel::pendingEditsChanged);
    build_ = new QPushButton(tr("Build Accurate Grid"), this);
    build_->setObjectName("buildAccurate");
    build_->setToolTip(tr("Voxelise the skin finely, carry the coarse supports over and apply "
                          "the material (undoable)"));
    column->addWidget(build_);
    summary_ = new QLabel(this);
    summary_->setWordWrap(true);
    column->addWidget(summary_);
    solve_ = new QPushButton(this);
    column->addWidget(solve_);
    progress_ = new QProgressBar(this);
    progress_->setRange(0, 0);
    progress_->setVisible(false);
    cancel_ = new QPushButton(tr("Cancel"), this);
    cancel_->setObjectName("cancelSolve");
    cancel_->setVisible(false);
    column->addWidget(progress_);
    column->addWidget(cancel_);
    solveResult_ = new QLabel(this);
    solveResult_->setWordWrap(true);
    column->addWidget(solveResult_);
    column->addStretch();
    connect(build_, &QPushButton::clicked, this, &AccuratePanel::buildRequested);
    connect(cancel_, &QPushButton::clicked, this, &AccuratePanel::cancelSolveRequested);
    showSetup(nullptr, {});
}

void AccuratePanel::showSetup(const AccurateSetup* setup, const ElasticMaterial& coarseMaterial) {
    const AccurateRequest defaults;
    pending_->beginRefresh();
    const double cells = setup ? setup->gridOptions.cellsAlongLongestAxis
                               : defaults.gridOptions.cellsAlongLongestAxis;
    cells_->setValue(int(cells));
    const ElasticMaterial& m = setup ? setup->settings.material : coarseMaterial;
    const AccurateSettings& s = setup ? setup->settings : defaults.settings;
    const double values[] = {setup ? setup->shellThickness : defaults.shellThickness,
                             setup ? setup->shellStiffness : defaults.shellStiffness,
                             m.youngsModulus, m.poissonRatio, m.density};
    for (std::size_t i = 0; i < parameters_.size(); ++i)
        parameters_[i]->setValue(values[i]);
    reducedVolume_->setChecked(s.volumeIntegration == VolumeIntegration::SelectiveReduced);
    pending_->endRefresh();
    if (!setup) {
        summary_->setText(tr("No accurate grid yet."));
        return;
    }
    const auto shell = std::count_if(s.youngsModuli.begin(), s.youngsModuli.end(),
                                     [&](double e) { return e != m.youngsModulus; });
    summary_->setText(tr("%1 elements, %2 nodes, %3 in the shell, %4 fixed")
                          .arg(setup->grid.elementCount())
                          .arg(setup->grid.nodeCount())
                          .arg(shell)
                          .arg(s.fixedNodes.size()));
}

AccurateRequest AccuratePanel::request(AccurateRequest base) const {
    AccurateRequest r = std::move(base);
    r.gridOptions.cellsAlongLongestAxis = cells_->value();
    r.shellThickness = parameters_[0]->value();
    r.shellStiffness = parameters_[1]->value();
    r.settings.material = {parameters_[2]->value(), parameters_[3]->value(),
                           parameters_[4]->value()};
    r.settings.volumeIntegration = reducedVolume_->isChecked() ? VolumeIntegration::SelectiveReduced
                                                               : VolumeIntegration::Full;
    return r;
}

void AccuratePanel::setBusy(bool busy) {
    build_->setEnabled(!busy);
    if (busy)
        summary_->setText(tr("Building the accurate grid…"));
}

QString AccuratePanel::summary() const { return summary_->text(); }

QStringList AccuratePanel::pendingEdits() const { return pending_->pending(); }

void AccuratePanel::discardPendingEdits() { pending_->discard(); }

void AccuratePanel::setSolveAction(QAction* solve) {
    solve_->setText(solve->text().remove('&'));
    solve_->setToolTip(solve->toolTip());
    solve_->setEnabled(solve->isEnabled());
    connect(solve_, &QPushButton::clicked, solve, &QAction::trigger);
    connect(solve, &QAction::changed, solve_, [this, solve] { solve_->setEnabled(solve->isEnabled()); });
}

void AccuratePanel::showSolveProgress(int iterations, double residual) {
    progress_->setVisible(true);
    cancel_->setVisible(true);
    progress_->setFormat(tr("Newton %1, residual %2").arg(iterations).arg(residual, 0, 'g', 2));
    progress_->setTextVisible(true);
    solveResult_->setText(tr("Solving: %1 Newton iterations, residual %2")
                              .arg(iterations)
                              .arg(residual, 0, 'g', 2));
}

void AccuratePanel::showSolveIdle(const QString& result) {
    progress_->setVisible(false);
    cancel_->setVisible(false);
    solveResult_->setText(result);
}

QString AccuratePanel::solveResult() const { return solveResult_->text(); }

} // namespace sf::widgets
