#include "WorkflowPanel.h"

#include <QApplication>
#include <QIcon>
#include <QPixmap>
#include <QStyle>

namespace sf::widgets {
namespace {

struct StageText {
    const char* name;
    const char* tooltip;
};

constexpr StageText kStages[] = {
    {"1  Mesh", "Import the skin: the high-resolution surface shown to the user."},
    {"2  Coarse", "Build the coarse hexahedral grid, its embedding, supports and material."},
    {"3  Accurate", "Build the fine grid and the non-linear material of the accurate model."},
    {"4  Paths", "Author probe trajectories for training and testing."},
    {"5  Train", "Run the coarse and accurate models in tandem and collect examples."},
    {"6  Stamps", "Browse and edit the stamps baked from the examples."},
    {"7  Preview", "Drive the enriched run time and compare it with the accurate model."},
};

constexpr int kStateRole = Qt::UserRole + 1;
// The stages from here on are not in this build yet (the run time).
constexpr WorkflowPanel::Stage kFirstUnavailable = WorkflowPanel::Stage::Preview;

} // namespace

WorkflowPanel::WorkflowPanel(QWidget* parent) : QListWidget(parent) {
    setObjectName("workflowPanel");
    setIconSize(QSize(16, 16));
    setSelectionMode(QAbstractItemView::SingleSelection);
    for (const StageText& s : kStages) {
        auto* item = new QListWidgetItem(tr(s.name), this);
        item->setToolTip(tr(s.tooltip));
    }
    for (int i = 0; i < count(); ++i)
        setState(static_cast<Stage>(i), static_cast<Stage>(i) >= kFirstUnavailable
                                            ? State::Unavailable
                                            : State::NotStarted);
    connect(this, &QListWidget::currentRowChanged, this, [this](int row) {
        if (row >= 0)
            emit stageSelected(static_cast<Stage>(row));
    });
}

void WorkflowPanel::setState(Stage stage, State state, const QString& detail) {
    QListWidgetItem* it = item(static_cast<int>(stage));
    const StageText& s = kStages[static_cast<int>(stage)];
    QStyle* style = QApplication::style();
    QString status;
    switch (state) {
    case State::Done:
        it->setIcon(style->standardIcon(QStyle::SP_DialogApplyButton));
        status = tr("done");
        break;
    case State::Stale:
        it->setIcon(style->standardIcon(QStyle::SP_MessageBoxWarning));
        status = tr("stale");
        break;
    case State::NotStarted:
        it->setIcon(style->standardIcon(QStyle::SP_DialogNoButton));
        status = tr("not started");
        break;
    case State::Unavailable: {
        QPixmap blank(iconSize()); // keeps the names in line with the others
        blank.fill(Qt::transparent);
        it->setIcon(QIcon(blank));
        status = tr("not yet"); // short: the dock is narrow; the tooltip says more
        break;
    }
    }
    it->setData(kStateRole, static_cast<int>(state));
    it->setText(tr(s.name) + "  —  " + status);
    it->setForeground(palette().brush(state == State::Unavailable ? QPalette::Disabled : QPalette::Normal,
                                      QPalette::Text));
    const QString note = state == State::Unavailable
                             ? tr("Not in this build yet: it comes with the run-time stage.")
                             : detail;
    it->setToolTip(tr(s.tooltip) + (note.isEmpty() ? QString() : "\n" + note));
}

WorkflowPanel::State WorkflowPanel::state(Stage stage) const {
    return static_cast<State>(item(static_cast<int>(stage))->data(kStateRole).toInt());
}

} // namespace sf::widgets
