#pragma once
// The keyframe table of a trajectory: one row a keyframe (time, the tool's
// centre, an optional turn as a quaternion), the interpolation between them,
// the trajectory's name and role. A track that does not hold (a cell that is
// not a number, a time that does not increase, fewer than two rows) is refused
// with the row and column named, and the dialog stays open.

#include "train/Keyframes.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QTableWidget;

namespace sf::widgets {

class KeyframeDialog : public QDialog {
    Q_OBJECT
public:
    explicit KeyframeDialog(QWidget* parent = nullptr);

    // Fills the table; `frameSeconds` is the simulation's frame time the track is sampled at.
    void setTrack(const KeyframeTrack& track, const QString& name, bool test, double frameSeconds);
    // The track as edited and checked (validateKeyframes). Throws InvalidParameter naming
    // the row (1-based) and the column of the first cell that does not hold.
    KeyframeTrack track() const;
    QString name() const;
    bool test() const;
    // Whether anything changed since setTrack.
    bool edited() const { return edited_; }
    // Why the last OK was refused (empty: it was not).
    QString error() const;
    // Reads a tool track or keyframe CSV into the table (Tools CSV rules); false and the
    // reason shown when the file does not hold, the table unchanged.
    bool importCsv(const QString& path);

    void accept() override;

private:
    void setRows(const std::vector<Keyframe>& keyframes);
    void addRow();
    void removeRows();
    void showError(const QString& text);
    void updateFrameCount();

    QLineEdit* name_;
    QComboBox* interpolation_;
    QCheckBox* test_;
    QTableWidget* table_;
    QLabel* frames_;
    QLabel* error_;
    KeyframeTrack original_;
    double frameSeconds_ = 0.01;
    bool edited_ = false;
};

} // namespace sf::widgets
