#pragma once
// The properties of the coarse stage: grid resolution, supports, material and
// time step, and the grid's counts once built. The panel only edits values;
// the window builds the grid off the GUI thread and applies it as an undoable
// edit of the project.

#include "mesh/Voxeliser.h"
#include "sim/CoarseModel.h"

#include <QWidget>

#include <vector>

class QCheckBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace sf {
struct CoarseSetup;
}

namespace sf::widgets {

class ParameterSpinBox;

class CoarsePanel : public QWidget {
    Q_OBJECT
public:
    explicit CoarsePanel(QWidget* parent = nullptr);

    // Shows `setup` (nullptr: no grid yet, the defaults).
    void showSetup(const sf::CoarseSetup* setup);
    HexGridOptions gridOptions() const;
    CoarseSettings settings() const; // material, damping, time step, gravity
    bool fixBottom() const;
    void setBusy(bool busy);
    // The summary line shown under the button (for tests).
    QString summary() const;

signals:
    void buildRequested();

private:
    QSpinBox* cells_;
    QCheckBox* surfaceCells_;
    QCheckBox* dropWeak_;
    QCheckBox* fixBottom_;
    QCheckBox* gravity_;
    std::vector<ParameterSpinBox*> parameters_;
    QPushButton* build_;
    QLabel* summary_;
};

} // namespace sf::widgets
