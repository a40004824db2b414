#include "TrajectoryPanel.h"

#include "ParameterSpinBox.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLineEdit>
#include <QPushButton>
#include <QLabel>
#include <QSlider>
#include <QSpinBox>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>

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
    editKeyframes_ = new QPushButton(tr("Edit Keyframes…"), this);
    editKeyframes_->setObjectName("editKeyframes");
    editKeyframes_->setToolTip(tr("Edit the keyframe table of the selected (keyframed) trajectory"));
    rowButtons->addWidget(remove_);
    rowButtons->addWidget(toggleRole_);
    rowButtons->addWidget(editKeyframes_);
    column->addLayout(rowButtons);
    column->addWidget(makeSourceButtons());
    // Playback: the tool along the selected trajectory, at its own pace.
    auto* playback = new QHBoxLayout;
    play_ = new QToolButton(this);
    play_->setObjectName("playTrajectory");
    play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    play_->setToolTip(tr("Play the selected trajectory in the viewport (the tool moves along it)"));
    step_ = new QToolButton(this);
    step_->setObjectName("stepTrajectory");
    step_->setIcon(style()->standardIcon(QStyle::SP_MediaSkipForward));
    step_->setToolTip(tr("One frame on"));
    timeline_ = new QSlider(Qt::Horizontal, this);
    timeline_->setObjectName("trajectoryTimeline");
    timeline_->setToolTip(tr("Drag to move the tool along the selected trajectory"));
    frameText_ = new QLabel(this);
    frameText_->setObjectName("trajectoryFrame");
    frameText_->setMinimumWidth(90);
    playback->addWidget(play_);
    playback->addWidget(step_);
    playback->addWidget(timeline_, 1);
    playback->addWidget(frameText_);
    column->addLayout(playback);
    player_ = new QTimer(this);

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
    preview_ = new QCheckBox(tr("Preview in the viewport"), this);
    preview_->setObjectName("previewPaths");
    preview_->setChecked(true);
    preview_->setToolTip(tr("Draw the paths Generate would add, in pink, as the fields change"));
    form->addRow(preview_);
    previewNote_ = new QLabel(this);
    previewNote_->setObjectName("previewNote");
    previewNote_->setWordWrap(true);
    form->addRow(previewNote_);
    generate_ = new QPushButton(tr("Generate"), this);
    generate_->setObjectName("generateTrajectories");
    generate_->setToolTip(tr("Add the generated trajectories to the project (undoable)"));
    column->addWidget(generate_);
    column->addStretch();
    // The preview follows the fields a moment after the last change, not every keystroke.
    previewDelay_ = new QTimer(this);
    previewDelay_->setSingleShot(true);
    previewDelay_->setInterval(250);
    connect(previewDelay_, &QTimer::timeout, this,
            [this] { emit previewRequested(request(), preview_->isChecked() && isEnabled()); });
    auto later = [this] { previewDelay_->start(); };
    connect(kind_, &QComboBox::currentIndexChanged, this, later);
    connect(move_, &QComboBox::currentIndexChanged, this, later);
    connect(count_, &QSpinBox::valueChanged, this, later);
    connect(depth_, &ParameterSpinBox::valueChanged, this, later);
    connect(seed_, &QSpinBox::valueChanged, this, later);
    connect(region_, &QLineEdit::textChanged, this, later);
    connect(frames_, &QSpinBox::valueChanged, this, later);
    connect(preview_, &QCheckBox::toggled, this, [this] { emit previewRequested(request(), preview_->isChecked()); });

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
    connect(editKeyframes_, &QPushButton::clicked, this, [this] {
        if (currentTrajectory() >= 0)
            emit keyframesRequested(currentTrajectory());
    });
    connect(toggleRole_, &QPushButton::clicked, this, [this] {
        if (currentTrajectory() >= 0)
            emit roleToggled(currentTrajectory());
    });
    connect(list_, &QTreeWidget::currentItemChanged, this, [this] {
        setPlaying(false);
        updateButtons();
        updateTimeline();
        emit trajectorySelected(currentTrajectory());
    });
    connect(timeline_, &QSlider::valueChanged, this, [this](int frame) {
        const int t = currentTrajectory();
        if (t < 0)
            return;
        frameText_->setText(tr("%1 / %2").arg(frame + 1).arg(trajectoryFrames_[std::size_t(t)]));
        emit frameShown(t, frame);
    });
    connect(play_, &QToolButton::clicked, this, [this] { setPlaying(!playing()); });
    connect(step_, &QToolButton::clicked, this, [this] { stepBy(1); });
    connect(player_, &QTimer::timeout, this, [this] {
        if (timeline_->value() >= timeline_->maximum())
            setPlaying(false);
        else
            timeline_->setValue(timeline_->value() + 1);
    });
    updateButtons();
    updateTimeline();
}

// Keyframes, a script, a tool track or a recording: the other ways to add a trajectory.
QWidget* TrajectoryPanel::makeSourceButtons() {
    auto* box = new QWidget(this);
    auto* row = new QHBoxLayout(box);
    row->setContentsMargins(0, 0, 0, 0);
    auto* keyframes = new QPushButton(tr("Keyframes…"), box);
    keyframes->setObjectName("newKeyframes");
    keyframes->setToolTip(tr("A new trajectory from a table of timed tool positions"));
    auto* script = new QPushButton(tr("Script…"), box);
    script->setObjectName("openScriptEditor");
    script->setToolTip(tr("Write trajectories in JavaScript (docs/scripting.md)"));
    auto* import = new QPushButton(tr("Import Track…"), box);
    import->setObjectName("importTrack");
    import->setToolTip(tr("A recorded tool track from CSV (t,x,y,z[,qx,qy,qz,qw]), resampled to the "
                          "frame time"));
    record_ = new QPushButton(tr("Record Probe"), box);
    record_->setObjectName("recordProbe");
    record_->setCheckable(true);
    record_->setToolTip(tr("Record the interactive probe (it turns on): press on the skin and drag; "
                           "click again to keep what was recorded as a trajectory"));
    for (QPushButton* b : {keyframes, script, import, record_})
        row->addWidget(b);
    connect(keyframes, &QPushButton::clicked, this, [this] { emit keyframesRequested(-1); });
    connect(script, &QPushButton::clicked, this, &TrajectoryPanel::scriptRequested);
    connect(import, &QPushButton::clicked, this, &TrajectoryPanel::importRequested);
    connect(record_, &QPushButton::toggled, this, &TrajectoryPanel::recordToggled);
    return box;
}

void TrajectoryPanel::setRecording(bool recording) {
    const QSignalBlocker block(record_);
    record_->setChecked(recording);
    record_->setText(recording ? tr("Stop Recording") : tr("Record Probe"));
}

bool TrajectoryPanel::previewWanted() const { return preview_->isChecked(); }

void TrajectoryPanel::showPreviewNote(const QString& text) { previewNote_->setText(text); }

QString TrajectoryPanel::previewNote() const { return previewNote_->text(); }

void TrajectoryPanel::stepBy(int frames) {
    setPlaying(false);
    if (timeline_->isEnabled())
        timeline_->setValue(std::clamp(timeline_->value() + frames, 0, timeline_->maximum()));
}

int TrajectoryPanel::playbackFrame() const { return timeline_->value(); }

bool TrajectoryPanel::playing() const { return player_->isActive(); }

void TrajectoryPanel::setPlaying(bool playing) {
    const int t = currentTrajectory();
    if (playing && t >= 0) {
        if (timeline_->value() >= timeline_->maximum())
            timeline_->setValue(0);
        player_->start(std::max(1, int(1000.0 * trajectoryFrameSeconds_[std::size_t(t)])));
    } else {
        player_->stop();
    }
    play_->setIcon(style()->standardIcon(player_->isActive() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

void TrajectoryPanel::updateTimeline() {
    const int t = currentTrajectory();
    const bool has = t >= 0 && trajectoryFrames_[std::size_t(t)] > 0;
    const QSignalBlocker block(timeline_);
    timeline_->setRange(0, has ? trajectoryFrames_[std::size_t(t)] - 1 : 0);
    timeline_->setValue(0);
    for (QWidget* w : std::initializer_list<QWidget*>{timeline_, play_, step_})
        w->setEnabled(has);
    frameText_->setText(has ? tr("1 / %1").arg(trajectoryFrames_[std::size_t(t)]) : QString());
}

void TrajectoryPanel::showTrajectories(const std::vector<Trajectory>& trajectories) {
    const int current = currentTrajectory();
    const QSignalBlocker block(list_);
    list_->clear();
    setPlaying(false);
    trajectoryFrames_.clear();
    trajectoryFrameSeconds_.clear();
    trajectorySources_.clear();
    for (const Trajectory& t : trajectories) {
        trajectorySources_.push_back(t.source);
        trajectoryFrames_.push_back(t.frameCount());
        trajectoryFrameSeconds_.push_back(t.frameSeconds);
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
    updateTimeline();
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
    editKeyframes_->setEnabled(selected &&
                               trajectorySources_[std::size_t(currentTrajectory())] == TrajectorySource::Keyframes);
}

} // namespace sf::widgets
