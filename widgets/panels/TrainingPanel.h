#pragma once
// Stage 5, Train: the tandem trainer's settings (threads, solve every k-th
// frame, resume, follow in the viewport), start and cancel, one progress bar
// per training trajectory and an overall one with the time left, and what the
// last run kept.

#include "train/TandemTrainer.h"

#include <QWidget>

#include <vector>

class QCheckBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTreeWidget;

namespace sf::widgets {

class TrainingPanel : public QWidget {
    Q_OBJECT
public:
    explicit TrainingPanel(QWidget* parent = nullptr);

    // The rows: one per trajectory to train (names and frame counts; 0 frames: not
    // trained in this run). Resets the bars.
    void showTrajectories(const std::vector<QString>& names, const std::vector<int>& frames);
    // Frames done per row, and the estimated seconds left (negative: not known yet).
    void showProgress(const std::vector<int>& done, double secondsLeft);
    void setRunning(bool running);
    bool running() const;
    void showSummary(const QString& text);
    // Whether there is trained data to discard.
    void setDiscardable(bool discardable);
    QString summary() const;

    // Whether the viewport follows the trajectory being trained, and which one it is.
    bool followShown() const;
    void showFollowed(const QString& name, int frame, int frames);
    QString followedText() const;

    TrainingOptions options() const;
    bool resume() const;
    int overallPercent() const;
    // Per row, its bar's percent.
    std::vector<int> trajectoryPercents() const;

signals:
    void startRequested();
    void cancelRequested();
    void discardRequested();

private:
    QSpinBox* threads_;
    QSpinBox* every_;
    QCheckBox* resume_;
    QCheckBox* follow_;
    QLabel* followed_;
    QPushButton* start_;
    QPushButton* cancel_;
    QPushButton* discard_;
    QProgressBar* overall_;
    QTreeWidget* rows_;
    std::vector<QProgressBar*> bars_;
    std::vector<int> frames_;
    QLabel* summary_;
};

} // namespace sf::widgets
