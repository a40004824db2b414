#pragma once
// The workflow down the left of the window: the seven stages of the pipeline,
// each done, stale, not started, or not available in this build (greyed, and
// saying so, so that it does not look like a stage one can do). Clicking a
// stage selects it.

#include <QListWidget>

namespace sf::widgets {

class WorkflowPanel : public QListWidget {
    Q_OBJECT
public:
    enum class Stage { Mesh, Coarse, Accurate, Paths, Train, Stamps, Preview };
    enum class State { NotStarted, Done, Stale, Unavailable };

    explicit WorkflowPanel(QWidget* parent = nullptr);

    void setState(Stage stage, State state, const QString& detail = {});
    State state(Stage stage) const;

signals:
    void stageSelected(sf::widgets::WorkflowPanel::Stage stage);
};

} // namespace sf::widgets
