#pragma once
// The properties of the accurate stage: its grid's resolution, the material
// (stable Neo-Hookean; homogeneous or a stiffer shell over a soft core), the
// volumetric integration that keeps nearly incompressible material from locking;
// the grid's counts once built; and solving the
// accurate model for the probe's current state, with progress and cancel.

#include "project/AccurateStage.h"

#include <QStringList>
#include <QWidget>

#include <vector>

class QAction;
class QCheckBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace sf::widgets {

class ParameterSpinBox;
class PendingEdits;

class AccuratePanel : public QWidget {
    Q_OBJECT
public:
    explicit AccuratePanel(QWidget* parent = nullptr);

    // Shows `setup` (nullptr: not built yet; the material defaults to `coarseMaterial`).
    void showSetup(const sf::AccurateSetup* setup, const sf::ElasticMaterial& coarseMaterial);
    // `base` with the panel's fields: the settings the panel does not show are kept.
    AccurateRequest request(AccurateRequest base) const;
    void setBusy(bool busy);
    QString summary() const;
    // The fields edited and not yet applied by a build (PendingEdits), by label.
    QStringList pendingEdits() const;
    void discardPendingEdits();

    // The window's "solve accurate" action, shown as a button.
    void setSolveAction(QAction* solve);
    // Progress of a running solve (Newton iterations so far, relative residual), or idle.
    void showSolveProgress(int iterations, double residual);
    void showSolveIdle(const QString& result);
    QString solveResult() const;

signals:
    void buildRequested();
    void cancelSolveRequested();
    void pendingEditsChanged(const QStringList& names);

private:
    QSpinBox* cells_;
    std::vector<ParameterSpinBox*> parameters_; // shell thickness, stiffness, E, nu, density
    QCheckBox* reducedVolume_;
    PendingEdits* pending_;
    QPushButton* build_;
    QLabel* summary_;
    QPushButton* solve_;
    QProgressBar* progress_;
    QPushButton* cancel_;
    QLabel* solveResult_;
};

} // namespace sf::widgets
