#pragma once
// The mesh stage's skin builder: the recipe (the imported mesh as is, Loop or
// sqrt(3) subdivision, splitting edges to a length, decimation to a vertex count),
// the source and the skin side by side (vertices, faces, mean edge length) with
// the Hausdorff distance between them, a preview, and apply. The panel only
// shows and asks; the window builds off the GUI thread and applies undoably.

#include "mesh/SkinRecipe.h"

#include <QWidget>
#include <cstddef>

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QStackedWidget;

namespace sf::widgets {

class ParameterSpinBox;

// What the panel shows of a mesh.
struct SkinFigures {
    std::size_t vertices = 0;
    std::size_t faces = 0;
    double meanEdgeLength = 0.0;
};

class SkinPanel : public QWidget {
    Q_OBJECT
public:
    explicit SkinPanel(QWidget* parent = nullptr);

    SkinRecipe recipe() const;
    void setRecipe(const SkinRecipe& recipe);
    // The imported mesh, and the skin the project has now (made by `recipe`).
    void showProject(const SkinFigures& source, const SkinFigures& skin, const SkinRecipe& recipe);
    void clearProject();
    // A built skin not applied yet, `hausdorffRelative` from the source.
    void showPreview(const SkinFigures& skin, double hausdorffRelative);
    // Why the recipe cannot be built (or that it was cancelled); no preview.
    void showProblem(const QString& text);
    // Working (progress in [0, 1]) or idle.
    void setBusy(bool busy);
    void showProgress(double fraction);
    // The preview row's text (for tests).
    QString previewText() const;

signals:
    void recipeChanged();
    void previewRequested();
    void applyRequested();
    void cancelRequested();

private:
    void recipeEdited();

    QComboBox* method_;
    QStackedWidget* settings_;
    QSpinBox* levels_;
    ParameterSpinBox* edgeLength_;
    QSpinBox* targetVertices_;
    QLabel* source_;
    QLabel* skin_;
    QLabel* preview_;
    QPushButton* previewButton_;
    QPushButton* apply_;
    QPushButton* cancel_;
    QProgressBar* progress_;
    bool updating_ = false; // setRecipe in progress: no recipeChanged
};

} // namespace sf::widgets
