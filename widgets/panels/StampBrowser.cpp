#include "StampBrowser.h"

#include "StampImages.h"

#include "mesh/SurfaceRegion.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <functional>

namespace sf::widgets {
namespace {

constexpr int kThumbnail = 64;
constexpr int kTrajectoryRole = Qt::UserRole, kExampleRole = Qt::UserRole + 1;

struct Entry {
    StampRef ref;
    double extent = 0.0;
};

} // namespace

StampBrowser::StampBrowser(QWidget* parent) : QWidget(parent) {
    setObjectName("stampBrowser");
    auto* column = new QVBoxLayout(this);
    auto* filters = new QFormLayout;
    column->addLayout(filters);
    sort_ = new QComboBox(this);
    sort_->setObjectName("stampSort");
    sort_->addItem(tr("Largest first"));
    sort_->addItem(tr("By trajectory and frame"));
    filters->addRow(tr("Sort"), sort_);
    trajectory_ = new QComboBox(this);
    trajectory_->setObjectName("stampTrajectoryFilter");
    filters->addRow(tr("Trajectory"), trajectory_);
    minimum_ = new QDoubleSpinBox(this);
    minimum_->setObjectName("stampMinimum");
    minimum_->setRange(0.0, 1e3);
    minimum_->setDecimals(4);
    minimum_->setSuffix(tr(" mm"));
    minimum_->setToolTip(tr("Hide the stamps whose largest normal displacement is below this"));
    filters->addRow(tr("At least"), minimum_);
    region_ = new QLineEdit(this);
    region_->setObjectName("stampRegion");
    region_->setPlaceholderText(tr("all"));
    region_->setToolTip(tr("Only the stamps whose contact point lies in this region: up, all, "
                           "box:X0,Y0,Z0,X1,Y1,Z1 or facing:NX,NY,NZ,COS"));
    filters->addRow(tr("Region"), region_);
    coverage_ = new QCheckBox(tr("Coverage map"), this);
    coverage_->setObjectName("stampCoverage");
    coverage_->setToolTip(tr("Colour the skin by its distance to the nearest trained contact point: "
                             "light where the training set is thin and trajectories should be added"));
    filters->addRow(coverage_);
    legend_ = new QLabel(this);
    legend_->setObjectName("stampLegend");
    legend_->setToolTip(tr("The detail along each stamp's normal: blue in, red out; one scale for all"));
    column->addWidget(legend_);
    list_ = new QListWidget(this);
    list_->setObjectName("stampList");
    list_->setViewMode(QListView::IconMode);
    list_->setIconSize(QSize(kThumbnail, kThumbnail));
    list_->setResizeMode(QListView::Adjust);
    list_->setMovement(QListView::Static);
    list_->setUniformItemSizes(true);
    list_->setGridSize(QSize(kThumbnail + 24, kThumbnail + 34));
    list_->setMinimumHeight(2 * (kThumbnail + 34) + 8);
    column->addWidget(list_, 1);
    selectedText_ = new QLabel(tr("No stamp selected."), this);
    selectedText_->setObjectName("stampSelectedText");
    selectedText_->setWordWrap(true);
    column->addWidget(selectedText_);
    auto* editor = new QFormLayout;
    column->addLayout(editor);
    gain_ = new QDoubleSpinBox(this);
    gain_->setObjectName("stampGain");
    gain_->setRange(kStampGain.minimum, kStampGain.maximum);
    gain_->setSingleStep(0.1);
    gain_->setToolTip(tr(kStampGain.tooltip));
    editor->addRow(tr(kStampGain.label), gain_);
    smoothing_ = new QSpinBox(this);
    smoothing_->setObjectName("stampSmoothing");
    smoothing_->setRange(int(kStampSmoothing.minimum), int(kStampSmoothing.maximum));
    smoothing_->setToolTip(tr(kStampSmoothing.tooltip));
    editor->addRow(tr(kStampSmoothing.label), smoothing_);
    crop_ = new QDoubleSpinBox(this);
    crop_->setObjectName("stampCrop");
    crop_->setRange(0.0, 1e3);
    crop_->setDecimals(2);
    crop_->setSuffix(tr(" mm"));
    crop_->setSpecialValueText(tr("whole chart"));
    crop_->setToolTip(tr(kStampCrop.tooltip));
    editor->addRow(tr(kStampCrop.label), crop_);
    enabled_ = new QCheckBox(tr("Used at run time"), this);
    enabled_->setObjectName("stampEnabled");
    enabled_->setToolTip(tr("A disabled stamp is kept in the project but not blended"));
    editor->addRow(enabled_);
    delete_ = new QPushButton(tr("Delete Example"), this);
    delete_->setObjectName("deleteStamp");
    delete_->setToolTip(tr("Remove the example and its stamp from the trained data (undoable)"));
    column->addWidget(delete_);

    // Baking, for all stamps: what a training run bakes with, and a re-bake now.
    auto* baking = new QFormLayout;
    column->addLayout(baking);
    bakeRadius_ = new QDoubleSpinBox(this);
    bakeRadius_->setObjectName("bakeRadius");
    bakeRadius_->setRange(0.0, kStampRadius.maximum * 1e3);
    bakeRadius_->setDecimals(2);
    bakeRadius_->setSuffix(tr(" mm"));
    bakeRadius_->setSpecialValueText(tr("two tool radii"));
    bakeRadius_->setToolTip(tr(kStampRadius.tooltip));
    baking->addRow(tr(kStampRadius.label), bakeRadius_);
    bakeSamples_ = new QSpinBox(this);
    bakeSamples_->setObjectName("bakeSamples");
    bakeSamples_->setRange(int(kStampSamples.minimum), int(kStampSamples.maximum));
    bakeSamples_->setSpecialValueText(tr("from the skin"));
    bakeSamples_->setToolTip(tr(kStampSamples.tooltip));
    baking->addRow(tr(kStampSamples.label), bakeSamples_);
    rebake_ = new QPushButton(tr("Re-bake All Stamps"), this);
    rebake_->setObjectName("rebakeStamps");
    rebake_->setToolTip(tr("Bake every stamp again from its example with these settings; their gain, "
                           "smoothing, crop and enabled flag stay (undoable)"));
    column->addWidget(rebake_);
    connect(rebake_, &QPushButton::clicked, this, [this] {
        StampSettings s;
        // The field shows the radius to 0.01 mm: untouched, it stands for the exact one.
        const bool untouched = std::abs(bakeRadius_->value() - bakedRadius_ * 1e3) < 0.5e-2;
        s.radius = untouched ? bakedRadius_ : bakeRadius_->value() * 1e-3;
        s.samples = bakeSamples_->value();
        emit rebakeRequested(s);
    });

    connect(coverage_, &QCheckBox::toggled, this, &StampBrowser::coverageToggled);
    connect(sort_, &QComboBox::currentIndexChanged, this, &StampBrowser::rebuild);
    connect(trajectory_, &QComboBox::currentIndexChanged, this, &StampBrowser::rebuild);
    connect(minimum_, &QDoubleSpinBox::editingFinished, this, &StampBrowser::rebuild);
    connect(region_, &QLineEdit::editingFinished, this, &StampBrowser::rebuild);
    connect(list_, &QListWidget::currentItemChanged, this, [this] {
        showEditor();
        emit stampSelected(selected());
    });
    // Each field changes its own part of the edit only (the others keep their stored values).
    connect(gain_, &QDoubleSpinBox::editingFinished, this,
            [this] { requestEdit(tr("stamp gain"), [this](StampEdit& e) { e.gain = gain_->value(); }); });
    connect(smoothing_, &QSpinBox::editingFinished, this,
            [this] { requestEdit(tr("stamp smoothing"), [this](StampEdit& e) { e.smoothing = smoothing_->value(); }); });
    connect(crop_, &QDoubleSpinBox::editingFinished, this,
            [this] { requestEdit(tr("stamp crop radius"), [this](StampEdit& e) { e.cropRadius = crop_->value() * 1e-3; }); });
    connect(enabled_, &QCheckBox::clicked, this, [this] {
        requestEdit(enabled_->isChecked() ? tr("enable stamp") : tr("disable stamp"),
                    [this](StampEdit& e) { e.enabled = enabled_->isChecked(); });
    });
    connect(delete_, &QPushButton::clicked, this, [this] {
        if (selected().valid())
            emit deleteRequested(selected());
    });
    showStamps(nullptr, up_);
}

void StampBrowser::showStamps(const TrainingSet* set, UpAxis up) {
    set_ = set;
    up_ = up;
    const QString chosen = trajectory_->currentData().toString();
    const QSignalBlocker block(trajectory_);
    trajectory_->clear();
    trajectory_->addItem(tr("All"), QString());
    if (set)
        for (const TrajectoryTraining& t : set->trajectories)
            trajectory_->addItem(QString::fromStdString(t.trajectory), QString::fromStdString(t.trajectory));
    trajectory_->setCurrentIndex(std::max(0, trajectory_->findData(chosen)));
    // The settings the stamps were baked with.
    const StampSettings baked = set ? set->stampSettings : StampSettings{};
    bakedRadius_ = baked.radius;
    bakeRadius_->setValue(baked.radius * 1e3);
    bakeSamples_->setValue(baked.samples);
    rebake_->setEnabled(bakingEnabled_ && set && !set->trajectories.empty());
    rebuild();
}

void StampBrowser::rebuild() {
    const StampRef before = selected();
    std::vector<Entry> entries;
    std::string why;
    const std::optional<SurfaceRegion> region =
        region_->text().trimmed().isEmpty() ? std::nullopt
                                            : parseSurfaceRegion(region_->text().trimmed().toStdString(), why);
    region_->setStyleSheet(region_->text().trimmed().isEmpty() || region ? QString() : "color: #b00020");
    region_->setToolTip(region || region_->text().trimmed().isEmpty() ? region_->toolTip()
                                                                      : QString::fromStdString(why));
    const QString only = trajectory_->currentData().toString();
    if (set_)
        for (std::size_t t = 0; t < set_->trajectories.size(); ++t) {
            const TrajectoryTraining& tr = set_->trajectories[t];
            if (!only.isEmpty() && QString::fromStdString(tr.trajectory) != only)
                continue;
            for (std::size_t i = 0; i < tr.stamps.size() && i < tr.examples.size(); ++i) {
                const double extent = stampNormalExtent(tr.stamps[i]);
                if (extent * 1e3 < minimum_->value())
                    continue;
                const TrainingExample& e = tr.examples[i];
                if (region && !regionContains(*region, up_, e.contactPoint, e.contactNormal))
                    continue;
                entries.push_back({{int(t), int(i)}, extent});
            }
        }
    if (sort_->currentIndex() == 0)
        std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.extent > b.extent; });
    scale_ = 0.0;
    for (const Entry& e : entries)
        scale_ = std::max(scale_, e.extent);
    const QSignalBlocker block(list_);
    list_->clear();
    for (const Entry& e : entries) {
        const TrajectoryTraining& t = set_->trajectories[std::size_t(e.ref.trajectory)];
        const Stamp& stamp = t.stamps[std::size_t(e.ref.example)];
        auto* item = new QListWidgetItem(QIcon(QPixmap::fromImage(stampImage(stamp, scale_, kThumbnail))),
                                         QString("%1 #%2").arg(QString::fromStdString(t.trajectory))
                                             .arg(t.examples[std::size_t(e.ref.example)].frame),
                                         list_);
        item->setData(kTrajectoryRole, e.ref.trajectory);
        item->setData(kExampleRole, e.ref.example);
        item->setToolTip(tr("%1, frame %2: up to %3 mm along the normal%4")
                             .arg(QString::fromStdString(t.trajectory))
                             .arg(t.examples[std::size_t(e.ref.example)].frame)
                             .arg(e.extent * 1e3, 0, 'g', 3)
                             .arg(stamp.edit.enabled ? QString() : tr(" (disabled)")));
        if (e.ref == before)
            list_->setCurrentItem(item);
    }
    legend_->setPixmap(divergingLegend(scale_, 260, 18));
    legend_->setVisible(!entries.empty());
    showEditor();
    if (!(selected() == before))
        emit stampSelected(selected());
}

StampRef StampBrowser::selected() const {
    const QListWidgetItem* item = list_->currentItem();
    if (!item)
        return {};
    return {item->data(kTrajectoryRole).toInt(), item->data(kExampleRole).toInt()};
}

void StampBrowser::select(const StampRef& stamp) {
    for (int i = 0; i < list_->count(); ++i) {
        QListWidgetItem* item = list_->item(i);
        if (item->data(kTrajectoryRole).toInt() == stamp.trajectory && item->data(kExampleRole).toInt() == stamp.example) {
            list_->setCurrentItem(item);
            return;
        }
    }
}

int StampBrowser::listedCount() const { return list_->count(); }

bool StampBrowser::coverageShown() const { return coverage_->isChecked(); }

void StampBrowser::setCoverageShown(bool shown) { coverage_->setChecked(shown); }

void StampBrowser::showEditor() {
    const StampRef ref = selected();
    const bool has = ref.valid() && set_;
    for (QWidget* w : std::initializer_list<QWidget*>{gain_, smoothing_, crop_, enabled_, delete_})
        w->setEnabled(has);
    if (!has) {
        selectedText_->setText(set_ ? tr("%n stamp(s); select one to see and edit it.", "", list_->count())
                                    : tr("No stamps yet: train the project."));
        return;
    }
    const TrajectoryTraining& t = set_->trajectories[std::size_t(ref.trajectory)];
    const TrainingExample& e = t.examples[std::size_t(ref.example)];
    const Stamp& s = t.stamps[std::size_t(ref.example)];
    selectedText_->setText(tr("%1, frame %2: chart %3 mm across, %4 × %4 samples, contact at (%5, %6, %7)")
                               .arg(QString::fromStdString(t.trajectory))
                               .arg(e.frame)
                               .arg(2e3 * s.radius, 0, 'g', 3)
                               .arg(s.samples)
                               .arg(e.contactPoint.x(), 0, 'g', 4)
                               .arg(e.contactPoint.y(), 0, 'g', 4)
                               .arg(e.contactPoint.z(), 0, 'g', 4));
    const QSignalBlocker b1(gain_), b2(smoothing_), b3(crop_), b4(enabled_);
    gain_->setValue(s.edit.gain);
    smoothing_->setValue(s.edit.smoothing);
    crop_->setMaximum(2e3 * s.radius);
    crop_->setValue(s.edit.cropRadius * 1e3);
    enabled_->setChecked(s.edit.enabled);
}

void StampBrowser::requestEdit(const QString& what, const std::function<void(StampEdit&)>& change) {
    const StampRef ref = selected();
    if (!ref.valid() || !set_)
        return;
    const StampEdit& now = set_->trajectories[std::size_t(ref.trajectory)].stamps[std::size_t(ref.example)].edit;
    StampEdit edit = now;
    change(edit);
    if (edit == now)
        return;
    emit editRequested(ref, edit, what);
}

void StampBrowser::setBakingEnabled(bool enabled) {
    bakingEnabled_ = enabled;
    rebake_->setEnabled(enabled && set_ && !set_->trajectories.empty());
    rebake_->setToolTip(enabled ? tr("Bake every stamp again from its example with these settings; their gain, "
                                     "smoothing, crop and enabled flag stay (undoable)")
                                : tr("Not while training runs"));
}

} // namespace sf::widgets
