#pragma once
// The properties of the coarse stage: grid resolution, supports, material and
// time step, and the grid's counts once built; then the tools that work on the
// built grid (supports picked in a box, stiffer or softer regions, the
// interactive probe). The panel only edits values; the window builds the grid
// off the GUI thread and applies every change as an undoable edit.

#include "mesh/UpAxis.h"
#include "mesh/Voxeliser.h"
#include "sim/coarse/CoarseModel.h"

#include <QStringList>
#include <QWidget>

#include <vector>

class QAction;
class QCheckBox;
class QComboBox;
class QFormLayout;
class QLabel;
class QListWidget;
class QPushButton;
class QSpinBox;

namespace sf {
struct CoarseSetup;
}

namespace sf::widgets {

class ParameterSpinBox;
class PendingEdits;
class CollapsibleGroup;

class CoarsePanel : public QWidget {
    Q_OBJECT
public:
    explicit CoarsePanel(QWidget* parent = nullptr);

    // Shows `setup` (nullptr: no grid yet, the defaults).
    // The stage as the project has it (`up` places the bottom slab's nodes).
    void showSetup(const sf::CoarseSetup* setup, sf::UpAxis up = sf::kDefaultUpAxis);
    HexGridOptions gridOptions() const;
    CoarseSettings settings() const; // material, integration, damping, time step, gravity
    bool fixBottom() const;
    void setBusy(bool busy);
    // The summary line shown under the button (for tests).
    QString summary() const;
    // A line about the grid the current options would give (empty: hidden).
    void showPreview(const QString& text);
    QString preview() const;

    // The window's tool actions, shown as buttons here: probe the model, fix the nodes
    // in a box, set the stiffness of the elements in a box.
    void setToolActions(QAction* probe, QAction* fixBox, QAction* stiffnessBox);
    // The modulus that "set stiffness in a box" gives the framed elements.
    double regionModulus() const;
    double pressDepth() const; // fraction of the thickness
    void setPressDepth(double fraction);
    // The support selected in the list, or -1.
    int selectedSupport() const;
    // The fields edited and not yet applied by a build (PendingEdits), by label.
    QStringList pendingEdits() const;
    void discardPendingEdits();

signals:
    void buildRequested();
    // The user changed the resolution or a voxeliser option (not showSetup).
    void gridOptionsChanged();
    void removeSupportRequested(int index);
    void resetStiffnessRequested();
    void pressDepthChanged(double fraction);
    void pendingEditsChanged(const QStringList& names);
    // The support picked in the list (-1: none), for the view to highlight.
    void supportSelected(int index);

private:
    void addSupportRows(QFormLayout* form);
    void addStiffnessRows(QFormLayout* form);
    void addProbeRows(QFormLayout* form);
    void summariseMaterial();

    QSpinBox* cells_;
    QCheckBox* surfaceCells_;
    QCheckBox* dropWeak_;
    QCheckBox* fixBottom_;
    QCheckBox* gravity_;
    std::vector<ParameterSpinBox*> parameters_;
    QComboBox* volumeIntegration_;
    PendingEdits* pending_;
    CollapsibleGroup* material_;
    CollapsibleGroup* stiffness_;
    QPushButton* build_;
    QLabel* summary_;
    QLabel* preview_;
    bool refreshing_ = false; // showSetup is writing the widgets
    QListWidget* supports_;
    QPushButton* removeSupport_;
    QPushButton* fixBox_;
    ParameterSpinBox* regionModulus_;
    QPushButton* stiffnessBox_;
    QPushButton* resetStiffness_;
    QLabel* stiffnessSummary_;
    ParameterSpinBox* pressDepth_;
    QPushButton* probe_;
};

} // namespace sf::widgets
