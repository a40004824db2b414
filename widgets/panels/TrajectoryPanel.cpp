#include "TrajectoryPanel.h"

#include "ParameterSpinBox.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace sf::widgets {
namespace {

QString sourceText(const Trajectory& t) {
    QString source = QString::fromLatin1(kTrajectorySource.labels[std::size_t(t.source)]);
    if (!t.sourceDetail.empty())
        source += ": " + QString::fromStdString(t.sourceDetail);
    return source;
}

} // namespace

TrajectoryPanel::TrajectoryPanel(QWidget* parent) : QWidget(parent) {
    setObjectName("trajectoryPanel");
    auto* column = new QVBoxLayout(this);
    list_ = new QTreeWidget(this);
    list_->setObjectName("trajectoryList");
    list_->setHeaderLabels({tr("Name"), tr("Role"), tr("Frames"), tr("Source")});
    list_->setRootIsDecorated(false);
    list_->setUniformRowHeights(true);
    list_->setMinimumHeight(140);
    list_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    list_->setToolTip(tr("The probe trajectories: training ones are trained on, test ones are held "
                         "out for the evaluation"));
    column->addWidget(list_);
    auto* rowButtons = new QHBoxLayout;
    remove_ = new QPushButton(tr("Remove"), this);
    remove_->setObjectName("removeTrajectory");
    remove_->setToolTip(tr("Remove the selected trajectory (undoable)"));
    toggleRole_ = new QPushButton(tr("Training ↔ Test"), this);
    toggleRole_->setObjectName("toggleTrajectoryRole");
    toggleRole_->setToolTip(tr("Hold the selected trajectory out of training, or train on it again"));
    rowButtons->addWidget(remove_);
    rowButtons->addWidget(toggleRole_);
    column->addLayout(rowButtons);

    auto* form = new QFormLayout;
    column->addLayout(form);
    kind_ = new QComboBox(this);
    kind_->setObjectName("generateKind");
    kind_->addItem(tr("Grid over a region"), "grid");
    kind_->addItem(tr("Press at the top"), "press");
    kind_->addItem(tr("Slide at the top"), "slide");
    kind_->setToolTip(tr("A press goes in along the inward normal, holds and comes out; a slide "
                         "moves along the surface while pressed in"));
    form->addRow(tr("Generate"), kind_);
    move_ = new QComboBox(this);
    move_->setObjectName("generateMove");
    move_->addItem(tr("Presses"), int(GeneratedMove::Press));
    move_->addItem(tr("Slides"), int(GeneratedMove::Slide));
    form->addRow(tr("Grid of"), move_);
    count_ = new QSpinBox(this);
    count_->setObjectName("generateCount");
    count_->setRange(int(kGridCount.minimum), int(kGridCount.maximum));
    count_->setValue(int(kGridCount.defaultValue));
    count_->setToolTip(tr(kGridCount.tooltip));
    form->addRow(tr(kGridCount.label), count_);
    depth_ = new ParameterSpinBox(kPressDepth, this);
    depth_->setObjectName("generateDepth");
    form->addRow(tr(kPressDepth.label), depth_);
    seed_ = new QSpinBox(this);
    seed_->setObjectName("generateSeed");
    seed_->setRange(0, 1 << 30);
    seed_->setValue(1);
    seed_->setToolTip(tr("The same seed gives the same points and slide directions"));
    form->addRow(tr("Seed"), seed_);
    region_ = new QLineEdit("up", this);
    region_->setObjectName("generateRegion");
    region_->setToolTip(tr("Where the grid's points lie: up (the skin facing up), all, "
                           "box:X0,Y0,Z0,X1,Y1,Z1 or facing:NX,NY,NZ,COS"));
    form->addRow(tr("Region"), region_);
    frames_ = new QSpinBox(this);
    frames_->setObjectName("generateFrames");
    frames_->setRange(int(kGeneratedFrames.minimum), 1000000);
    frames_->setValue(int(kGeneratedFrames.defaultValue));
    frames_->setToolTip(tr(kGeneratedFrames.tooltip));
    form->addRow(tr(kGeneratedFrames.label), frames_);
    test_ = new QCheckBox(tr("Held out for testing"), this);
    test_->setObjectName("generateTest");
    form->addRow(test_);
    generate_ = new QPushButton(tr("Generate"), this);
    generate_->setObjectName("generateTrajectories");
    generate_->setToolTip(tr("Add the generated trajectories to the project (undoable)"));
    column->addWidget(generate_);
    column->addStretch();

    connect(kind_, &QComboBox::currentIndexChanged, this, [this] {
        const bool grid = kind_->currentData().toString() == "grid";
        count_->setEnabled(grid);
        region_->setEnabled(grid);
        move_->setEnabled(grid);
        seed_->setEnabled(grid);
    });
    connect(generate_, &QPushButton::clicked, this, [this] { emit generateRequested(request()); });
    connect(remove_, &QPushButton::clicked, this, [this] {
        if (currentTrajectory() >= 0)
            emit removeRequested(currentTrajectory());
    });
    connect(toggleRole_, &QPushButton::clicked, this, [this] {
        if (currentTrajectory() >= 0)
            emit roleToggled(currentTrajectory());
    });
    connect(list_, &QTreeWidget::currentItemChanged, this, [this] {
        updateButtons();
        emit trajectorySelected(currentTrajectory());
    });
    updateButtons();
}

void TrajectoryPanel::showTrajectories(const std::vector<Trajectory>& trajectories) {
    const int current = currentTrajectory();
    const QSignalBlocker block(list_);
    list_->clear();
    for (const Trajectory& t : trajectories) {
        auto* item = new QTreeWidgetItem(list_);
        item->setText(0, QString::fromStdString(t.name));
        item->setText(1, t.role == TrajectoryRole::Test ? tr("test") : tr("training"));
        item->setText(2, QString::number(t.frameCount()));
        item->setText(3, sourceText(t));
        item->setToolTip(3, sourceText(t));
    }
    if (current >= 0 && current < list_->topLevelItemCount())
        list_->setCurrentItem(list_->topLevelItem(current));
    updateButtons();
}

int TrajectoryPanel::currentTrajectory() const {
    return list_->currentItem() ? list_->indexOfTopLevelItem(list_->currentItem()) : -1;
}

GenerateRequest TrajectoryPanel::request() const {
    GenerateRequest r;
    r.kind = kind_->currentData().toString();
    r.gridMove = GeneratedMove(move_->currentData().toInt());
    r.count = count_->value();
    r.depthFraction = depth_->value();
    r.seed = std::uint64_t(seed_->value());
    r.region = region_->text().trimmed();
    r.frames = frames_->value();
    r.test = test_->isChecked();
    return r;
}

void TrajectoryPanel::updateButtons() {
    const bool selected = currentTrajectory() >= 0;
    remove_->setEnabled(selected);
    toggleRole_->setEnabled(selected);
}

} // namespace sf::widgets
