#include "CoarsePanel.h"

#include "ParameterSpinBox.h"

#include "project/Project.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>

namespace sf::widgets {
namespace {

const ParameterInfo* const kPanelParameters[] = {&kYoungsModulus,    &kPoissonRatio, &kDensity,
                                                 &kMassDamping,      &kStiffnessDamping,
                                                 &kTimeStep};

QCheckBox* checkBox(const QString& text, const QString& tooltip, bool on, QWidget* parent) {
    auto* box = new QCheckBox(text, parent);
    box->setToolTip(tooltip);
    box->setChecked(on);
    return box;
}

} // namespace

CoarsePanel::CoarsePanel(QWidget* parent) : QWidget(parent) {
    setObjectName("coarsePanel");
    auto* form = new QFormLayout(this);
    cells_ = new QSpinBox(this);
    cells_->setObjectName("cells");
    cells_->setRange(int(kCellsAlongLongestAxis.minimum), 200);
    cells_->setValue(int(kCellsAlongLongestAxis.defaultValue));
    cells_->setToolTip(tr(kCellsAlongLongestAxis.tooltip));
    form->addRow(tr(kCellsAlongLongestAxis.label), cells_);
    const HexGridOptions defaults;
    surfaceCells_ = checkBox(tr("Keep cells the skin crosses"),
                             tr("So that every skin vertex lies inside a cell"),
                             defaults.keepSurfaceCells, this);
    dropWeak_ = checkBox(tr("Drop cells joined by an edge or corner only"),
                         tr("Such hinges make the coarse model floppy"),
                         defaults.dropWeakConnections, this);
    fixBottom_ = checkBox(tr("Fix the bottom node layer"),
                          tr("Holds the lowest nodes (along z) in place"), true, this);
    fixBottom_->setObjectName("fixBottom");
    form->addRow(surfaceCells_);
    form->addRow(dropWeak_);
    form->addRow(fixBottom_);
    for (const ParameterInfo* p : kPanelParameters) {
        auto* box = new ParameterSpinBox(*p, this);
        parameters_.push_back(box);
        form->addRow(tr(p->label), box);
    }
    gravity_ = checkBox(tr("Gravity"), tr("9.81 m/s² along -z"), false, this);
    form->addRow(gravity_);
    build_ = new QPushButton(tr("Build Coarse Grid"), this);
    build_->setObjectName("buildGrid");
    build_->setToolTip(tr("Voxelise the skin, embed it and apply supports and material "
                          "(undoable)"));
    form->addRow(build_);
    summary_ = new QLabel(this);
    summary_->setWordWrap(true);
    form->addRow(summary_);
    connect(build_, &QPushButton::clicked, this, &CoarsePanel::buildRequested);
    showSetup(nullptr);
}

void CoarsePanel::showSetup(const CoarseSetup* setup) {
    const CoarseSetup defaults;
    const CoarseSetup& s = setup ? *setup : defaults;
    cells_->setValue(s.gridOptions.cellsAlongLongestAxis);
    surfaceCells_->setChecked(s.gridOptions.keepSurfaceCells);
    dropWeak_->setChecked(s.gridOptions.dropWeakConnections);
    const double values[] = {s.settings.material.youngsModulus, s.settings.material.poissonRatio,
                             s.settings.material.density,       s.settings.damping.alpha,
                             s.settings.damping.beta,           s.settings.timeStep};
    for (std::size_t i = 0; i < parameters_.size(); ++i)
        parameters_[i]->setValue(values[i]);
    gravity_->setChecked(s.settings.gravityEnabled);
    summary_->setText(setup ? tr("%1 elements, %2 nodes, %3 fixed")
                                  .arg(s.grid.elementCount())
                                  .arg(s.grid.nodeCount())
                                  .arg(s.settings.fixedNodes.size())
                            : tr("No coarse grid yet."));
}

HexGridOptions CoarsePanel::gridOptions() const {
    HexGridOptions o;
    o.cellsAlongLongestAxis = cells_->value();
    o.keepSurfaceCells = surfaceCells_->isChecked();
    o.dropWeakConnections = dropWeak_->isChecked();
    return o;
}

CoarseSettings CoarsePanel::settings() const {
    CoarseSettings c;
    c.material = {parameters_[0]->value(), parameters_[1]->value(), parameters_[2]->value()};
    c.damping = {parameters_[3]->value(), parameters_[4]->value()};
    c.timeStep = parameters_[5]->value();
    c.gravityEnabled = gravity_->isChecked();
    return c;
}

bool CoarsePanel::fixBottom() const { return fixBottom_->isChecked(); }

void CoarsePanel::setBusy(bool busy) {
    build_->setEnabled(!busy);
    if (busy)
        summary_->setText(tr("Building the grid…"));
}

QString CoarsePanel::summary() const { return summary_->text(); }

} // namespace sf::widgets
