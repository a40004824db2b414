#include "TrainingPanel.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <thread>

namespace sf::widgets {
namespace {

QString duration(double seconds) {
    if (seconds < 0.0)
        return QObject::tr("estimating");
    if (seconds < 90.0)
        return QObject::tr("%1 s left").arg(int(std::ceil(seconds)));
    return QObject::tr("%1 min left").arg(int(std::ceil(seconds / 60.0)));
}

} // namespace

TrainingPanel::TrainingPanel(QWidget* parent) : QWidget(parent) {
    setObjectName("trainingPanel");
    auto* column = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    column->addLayout(form);
    threads_ = new QSpinBox(this);
    threads_->setObjectName("trainThreads");
    threads_->setRange(int(kTrainThreads.minimum), int(kTrainThreads.maximum));
    threads_->setSpecialValueText(tr("One per core (%1)").arg(std::max(1u, std::thread::hardware_concurrency())));
    threads_->setToolTip(tr(kTrainThreads.tooltip));
    form->addRow(tr(kTrainThreads.label), threads_);
    every_ = new QSpinBox(this);
    every_->setObjectName("trainEvery");
    every_->setRange(int(kTrainEvery.minimum), 1000);
    every_->setValue(int(kTrainEvery.defaultValue));
    every_->setSuffix(tr(" frames"));
    every_->setToolTip(tr(kTrainEvery.tooltip));
    form->addRow(tr(kTrainEvery.label), every_);
    resume_ = new QCheckBox(tr("Keep current results"), this);
    resume_->setObjectName("trainResume");
    resume_->setChecked(true);
    resume_->setToolTip(tr("Train only the trajectories without a current result (new, changed or "
                           "unfinished); off: train them all again"));
    form->addRow(resume_);
    follow_ = new QCheckBox(tr("Follow in the viewport"), this);
    follow_->setObjectName("trainFollow");
    follow_->setChecked(true);
    follow_->setToolTip(tr("While training, show the path and the tool of the trajectory being trained"));
    form->addRow(follow_);
    auto* buttons = new QHBoxLayout;
    start_ = new QPushButton(tr("Train"), this);
    start_->setObjectName("startTraining");
    start_->setToolTip(tr("Run the coarse and accurate models in tandem along the training "
                          "trajectories, on worker threads"));
    cancel_ = new QPushButton(tr("Cancel"), this);
    cancel_->setObjectName("cancelTraining");
    cancel_->setToolTip(tr("Stop within a frame; the trajectories already finished are kept"));
    buttons->addWidget(start_);
    buttons->addWidget(cancel_);
    column->addLayout(buttons);
    overall_ = new QProgressBar(this);
    overall_->setObjectName("trainingOverall");
    overall_->setRange(0, 100);
    overall_->setValue(0);
    column->addWidget(overall_);
    followed_ = new QLabel(this);
    followed_->setObjectName("trainingFollowed");
    column->addWidget(followed_);
    rows_ = new QTreeWidget(this);
    rows_->setObjectName("trainingRows");
    rows_->setHeaderLabels({tr("Trajectory"), tr("Progress")});
    rows_->setRootIsDecorated(false);
    rows_->setMinimumHeight(120);
    rows_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    rows_->header()->setStretchLastSection(true);
    column->addWidget(rows_);
    summary_ = new QLabel(this);
    summary_->setObjectName("trainingSummary");
    summary_->setWordWrap(true);
    column->addWidget(summary_);
    discard_ = new QPushButton(tr("Discard Trained Data"), this);
    discard_->setObjectName("discardTraining");
    discard_->setToolTip(tr("Remove the examples and stamps from the project (undoable), say when "
                            "they are stale and will not be trained again"));
    discard_->setEnabled(false);
    column->addWidget(discard_);
    column->addStretch();
    connect(start_, &QPushButton::clicked, this, &TrainingPanel::startRequested);
    connect(cancel_, &QPushButton::clicked, this, &TrainingPanel::cancelRequested);
    connect(discard_, &QPushButton::clicked, this, &TrainingPanel::discardRequested);
    setRunning(false);
}

void TrainingPanel::showTrajectories(const std::vector<QString>& names, const std::vector<int>& frames) {
    rows_->clear();
    bars_.clear();
    frames_ = frames;
    for (std::size_t i = 0; i < names.size(); ++i) {
        auto* item = new QTreeWidgetItem(rows_);
        item->setText(0, names[i]);
        auto* bar = new QProgressBar(rows_);
        bar->setRange(0, std::max(1, frames[i]));
        bar->setValue(0);
        bar->setTextVisible(true);
        if (frames[i] == 0) {
            bar->setFormat(tr("current"));
            bar->setValue(bar->maximum());
        }
        rows_->setItemWidget(item, 1, bar);
        bars_.push_back(bar);
    }
    overall_->setValue(0);
    overall_->setFormat("%p%");
}

void TrainingPanel::showProgress(const std::vector<int>& done, double secondsLeft) {
    double sum = 0.0, all = 0.0;
    for (std::size_t i = 0; i < bars_.size() && i < done.size(); ++i) {
        if (frames_[i] > 0)
            bars_[i]->setValue(std::min(done[i], frames_[i]));
        sum += std::min(done[i], frames_[i]);
        all += frames_[i];
    }
    overall_->setValue(all > 0.0 ? int(std::floor(100.0 * sum / all)) : 0);
    overall_->setFormat(running() ? "%p% — " + duration(secondsLeft) : "%p%");
}

void TrainingPanel::setRunning(bool running) {
    start_->setEnabled(!running);
    cancel_->setEnabled(running);
    threads_->setEnabled(!running);
    every_->setEnabled(!running);
    resume_->setEnabled(!running);
    if (running)
        discard_->setEnabled(false);
}

bool TrainingPanel::running() const { return cancel_->isEnabled(); }

void TrainingPanel::showSummary(const QString& text) { summary_->setText(text); }

void TrainingPanel::setDiscardable(bool discardable) { discard_->setEnabled(discardable && !running()); }

QString TrainingPanel::summary() const { return summary_->text(); }

TrainingOptions TrainingPanel::options() const {
    TrainingOptions o;
    o.threads = threads_->value();
    o.every = every_->value();
    return o;
}

bool TrainingPanel::resume() const { return resume_->isChecked(); }

int TrainingPanel::overallPercent() const { return overall_->value(); }

std::vector<int> TrainingPanel::trajectoryPercents() const {
    std::vector<int> out;
    for (const QProgressBar* bar : bars_)
        out.push_back(bar->maximum() > 0 ? int(100 * qint64(bar->value()) / bar->maximum()) : 0);
    return out;
}

bool TrainingPanel::followShown() const { return follow_->isChecked(); }

void TrainingPanel::showFollowed(const QString& name, int frame, int frames) {
    followed_->setText(name.isEmpty() ? QString() : tr("Training %1: frame %2 of %3").arg(name).arg(frame).arg(frames));
}

QString TrainingPanel::followedText() const { return followed_->text(); }

} // namespace sf::widgets
