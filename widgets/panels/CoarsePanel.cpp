#include "CoarsePanel.h"

#include "CollapsibleGroup.h"
#include "ParameterSpinBox.h"
#include "PendingEdits.h"

#include "common/Error.h"
#include "project/Project.h"
#include "train/PressPoint.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>

namespace sf::widgets {
namespace {

const ParameterInfo* const kPanelParameters[] = {&kYoungsModulus,    &kPoissonRatio, &kDensity,
                                                 &kMassDamping,      &kStiffnessDamping,
                                                 &kTimeStep};

QWidget* buttonRow(std::initializer_list<QPushButton*> buttons, QWidget* parent) {
    auto* row = new QWidget(parent);
    auto* layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    for (QPushButton* b : buttons)
        layout->addWidget(b);
    return row;
}

QCheckBox* checkBox(const QString& text, const QString& tooltip, bool on, QWidget* parent) {
    auto* box = new QCheckBox(text, parent);
    box->setToolTip(tooltip);
    box->setChecked(on);
    return box;
}

} // namespace

// Groups that fold away (CollapsibleGroup), so that the dock fits 1280 x 800:
// the grid, the material with damping, time step and gravity (folded by
// default, its values in the header), then Build and the pending edits, always in view, then the
// supports, the stiffness regions (folded, their count in the header) and the
// probe.
CoarsePanel::CoarsePanel(QWidget* parent) : QWidget(parent) {
    setObjectName("coarsePanel");
    auto* column = new QVBoxLayout(this);
    auto* gridGroup = new CollapsibleGroup(tr("Grid"), "coarseGridGroup", true, this);
    column->addWidget(gridGroup);
    QFormLayout* form = gridGroup->form();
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
    fixBottom_ = checkBox(tr("Hold the bottom slab"),
                          tr("Holds the lowest coarse cell layer along the project's up axis, "
                             "in both models alike"),
                          true, this);
    fixBottom_->setObjectName("fixBottom");
    form->addRow(surfaceCells_);
    form->addRow(dropWeak_);
    preview_ = new QLabel(this);
    preview_->setObjectName("gridPreview");
    preview_->setWordWrap(true);
    preview_->setVisible(false);
    form->addRow(preview_);
    auto optionsChanged = [this] {
        if (!refreshing_)
            emit gridOptionsChanged();
    };
    connect(cells_, &QSpinBox::valueChanged, this, optionsChanged);
    connect(surfaceCells_, &QCheckBox::toggled, this, optionsChanged);
    connect(dropWeak_, &QCheckBox::toggled, this, optionsChanged);
    form->addRow(fixBottom_);
    material_ = new CollapsibleGroup(tr("Material"), "coarseMaterialGroup", false, this);
    column->addWidget(material_);
    form = material_->form();
    for (const ParameterInfo* p : kPanelParameters) {
        auto* box = new ParameterSpinBox(*p, this);
        parameters_.push_back(box);
        form->addRow(tr(p->label), box);
    }
    volumeIntegration_ = new QComboBox(this);
    volumeIntegration_->setObjectName("coarseVolumeIntegration");
    for (const char* label : kVolumeIntegration.labels)
        volumeIntegration_->addItem(tr(label));
    volumeIntegration_->setToolTip(tr(kVolumeIntegration.tooltip));
    form->addRow(tr(kVolumeIntegration.label), volumeIntegration_);
    gravity_ = checkBox(tr("Gravity"), tr("9.81 m/s² against the project's up axis"), false, this);
    form->addRow(gravity_);
    pending_ = new PendingEdits(this, tr("Build"));
    pending_->watch(cells_, tr(kCellsAlongLongestAxis.label));
    pending_->watch(surfaceCells_, surfaceCells_->text());
    pending_->watch(dropWeak_, dropWeak_->text());
    pending_->watch(fixBottom_, fixBottom_->text());
    for (std::size_t i = 0; i < parameters_.size(); ++i)
        pending_->watch(parameters_[i], tr(kPanelParameters[i]->label));
    pending_->watch(volumeIntegration_, tr(kVolumeIntegration.label));
    pending_->watch(gravity_, gravity_->text());
    column->addWidget(pending_->bar());
    connect(pending_, &PendingEdits::pendingChanged, this, &CoarsePanel::pendingEditsChanged);
    connect(pending_, &PendingEdits::pendingChanged, this, &CoarsePanel::summariseMaterial);
    // A folded group says when fields inside it are pending.
    connect(pending_, &PendingEdits::pendingChanged, this, [this, gridGroup] {
        gridGroup->setPending(pending_->pendingWithin(gridGroup));
        material_->setPending(pending_->pendingWithin(material_));
    });
    build_ = new QPushButton(tr("Build Coarse Grid"), this);
    build_->setObjectName("buildGrid");
    build_->setToolTip(tr("Voxelise the skin, embed it and apply supports and material "
                          "(undoable)"));
    column->addWidget(build_);
    summary_ = new QLabel(this);
    summary_->setWordWrap(true);
    column->addWidget(summary_);
    connect(build_, &QPushButton::clicked, this, &CoarsePanel::buildRequested);
    auto* supports = new CollapsibleGroup(tr("Supports"), "coarseSupportsGroup", true, this);
    column->addWidget(supports);
    addSupportRows(supports->form());
    stiffness_ = new CollapsibleGroup(tr("Stiffness regions"), "coarseStiffnessGroup", false, this);
    column->addWidget(stiffness_);
    addStiffnessRows(stiffness_->form());
    auto* probe = new CollapsibleGroup(tr("Interactive probe"), "coarseProbeGroup", true, this);
    column->addWidget(probe);
    addProbeRows(probe->form());
    column->addStretch();
    showSetup(nullptr);
}

// The folded material group's header: its values, short ("30 kPa, ν 0.45, h 0.01 s").
void CoarsePanel::summariseMaterial() {
    const double E = parameters_[0]->value();
    const QString modulus = E < 1e6   ? tr("%1 kPa").arg(E / 1e3, 0, 'g', 3)
                            : E < 1e9 ? tr("%1 MPa").arg(E / 1e6, 0, 'g', 3)
                                      : tr("%1 GPa").arg(E / 1e9, 0, 'g', 3);
    material_->setSummary(tr("%1, ν %2, h %3 s")
                              .arg(modulus)
                              .arg(parameters_[1]->value(), 0, 'g', 3)
                              .arg(parameters_[5]->value(), 0, 'g', 3));
}

void CoarsePanel::addSupportRows(QFormLayout* form) {
    supports_ = new QListWidget(this);
    supports_->setObjectName("supports");
    supports_->setToolTip(tr("The regions whose grid nodes are held in place"));
    supports_->setMaximumHeight(72);
    form->addRow(supports_);
    fixBox_ = new QPushButton(this);
    removeSupport_ = new QPushButton(tr("Remove"), this);
    removeSupport_->setObjectName("removeSupport");
    removeSupport_->setToolTip(tr("Remove the selected support (undoable)"));
    form->addRow(buttonRow({fixBox_, removeSupport_}, this));
    connect(supports_, &QListWidget::currentRowChanged, this, &CoarsePanel::supportSelected);
    connect(removeSupport_, &QPushButton::clicked, this, [this] {
        if (selectedSupport() >= 0)
            emit removeSupportRequested(selectedSupport());
    });
}

void CoarsePanel::addStiffnessRows(QFormLayout* form) {
    regionModulus_ = new ParameterSpinBox(kYoungsModulus, this);
    regionModulus_->setObjectName("regionModulus");
    regionModulus_->setValue(10.0 * kYoungsModulus.defaultValue);
    regionModulus_->setToolTip(tr("Young's modulus given to the elements framed with “Set "
                                  "Stiffness in Box”"));
    form->addRow(tr("Region modulus"), regionModulus_);
    stiffnessBox_ = new QPushButton(this);
    resetStiffness_ = new QPushButton(tr("Reset"), this);
    resetStiffness_->setObjectName("resetStiffness");
    resetStiffness_->setToolTip(tr("Every element back to the material's modulus (undoable)"));
    form->addRow(buttonRow({stiffnessBox_, resetStiffness_}, this));
    stiffnessSummary_ = new QLabel(this);
    stiffnessSummary_->setObjectName("stiffnessSummary");
    form->addRow(stiffnessSummary_);
    connect(resetStiffness_, &QPushButton::clicked, this, &CoarsePanel::resetStiffnessRequested);
}

void CoarsePanel::addProbeRows(QFormLayout* form) {
    pressDepth_ = new ParameterSpinBox(kPressDepth, this);
    pressDepth_->setObjectName("pressDepth");
    form->addRow(tr(kPressDepth.label), pressDepth_);
    probe_ = new QPushButton(this);
    form->addRow(probe_);
    connect(pressDepth_, &QDoubleSpinBox::valueChanged, this, &CoarsePanel::pressDepthChanged);
}

void CoarsePanel::setToolActions(QAction* probe, QAction* fixBox, QAction* stiffnessBox) {
    // A checkable button that mirrors its action both ways.
    auto mirror = [](QPushButton* button, QAction* action) {
        button->setText(action->text().remove('&'));
        button->setToolTip(action->toolTip());
        button->setCheckable(true);
        button->setChecked(action->isChecked());
        button->setEnabled(action->isEnabled());
        connect(button, &QPushButton::clicked, action, &QAction::trigger);
        connect(action, &QAction::toggled, button, &QPushButton::setChecked);
        connect(action, &QAction::changed, button,
                [button, action] { button->setEnabled(action->isEnabled()); });
    };
    mirror(probe_, probe);
    mirror(fixBox_, fixBox);
    mirror(stiffnessBox_, stiffnessBox);
}

double CoarsePanel::regionModulus() const { return regionModulus_->value(); }

double CoarsePanel::pressDepth() const { return pressDepth_->value(); }

void CoarsePanel::setPressDepth(double fraction) { pressDepth_->setValue(fraction); }

int CoarsePanel::selectedSupport() const { return supports_->currentRow(); }

QStringList CoarsePanel::pendingEdits() const { return pending_->pending(); }

void CoarsePanel::discardPendingEdits() { pending_->discard(); }

void CoarsePanel::showSetup(const CoarseSetup* setup, UpAxis up) {
    const CoarseSetup defaults;
    const CoarseSetup& s = setup ? *setup : defaults;
    pending_->beginRefresh();
    refreshing_ = true;
    cells_->setValue(s.gridOptions.cellsAlongLongestAxis);
    surfaceCells_->setChecked(s.gridOptions.keepSurfaceCells);
    dropWeak_->setChecked(s.gridOptions.dropWeakConnections);
    // Ticked while the supports hold the bottom slab, so that a removed one stays removed.
    if (setup)
        fixBottom_->setChecked(std::any_of(s.supports.begin(), s.supports.end(), [](const auto& r) {
            return r.kind == SupportRegion::Kind::Bottom;
        }));
    refreshing_ = false;
    const double values[] = {s.settings.material.youngsModulus, s.settings.material.poissonRatio,
                             s.settings.material.density,       s.settings.damping.alpha,
                             s.settings.damping.beta,           s.settings.timeStep};
    for (std::size_t i = 0; i < parameters_.size(); ++i)
        parameters_[i]->setValue(values[i]);
    volumeIntegration_->setCurrentIndex(int(s.settings.volumeIntegration));
    gravity_->setChecked(s.settings.gravityEnabled);
    pending_->endRefresh();
    summariseMaterial();
    summary_->setText(setup ? tr("%1 elements, %2 nodes, %3 fixed")
                                  .arg(s.grid.elementCount())
                                  .arg(s.grid.nodeCount())
                                  .arg(s.settings.fixedNodes.size())
                            : tr("No coarse grid yet."));
    // Each support in words, with the nodes it holds on its own; its coordinates in the tooltip.
    supports_->clear();
    for (const SupportRegion& region : s.supports) {
        QString nodes;
        try {
            nodes = tr("%1 nodes").arg(heldNodes(s.grid, {region}, s.grid, up).size());
        } catch (const Error& e) {
            nodes = QString::fromStdString(e.what());
        }
        auto* item = new QListWidgetItem(
            tr("%1: %2").arg(QString::fromStdString(region.name()), nodes), supports_);
        item->setToolTip(QString::fromStdString(region.describe()));
    }
    removeSupport_->setEnabled(setup && !s.supports.empty());
    const std::size_t own = s.settings.elementsWithOwnModulus().size();
    stiffnessSummary_->setText(setup ? tr("%1 elements with their own modulus").arg(own)
                                     : QString());
    stiffness_->setSummary(setup ? tr("%1 elements").arg(own) : QString());
    resetStiffness_->setEnabled(setup && !s.settings.youngsModuli.empty());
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
    c.volumeIntegration = VolumeIntegration(volumeIntegration_->currentIndex());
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

void CoarsePanel::showPreview(const QString& text) {
    preview_->setText(text);
    preview_->setVisible(!text.isEmpty());
}

QString CoarsePanel::preview() const { return preview_->text(); }

} // namespace sf::widgets
