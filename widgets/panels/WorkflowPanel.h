#pragma once
// The workflow down the left of the window: the seven stages of the pipeline,
// each done, stale or not started. Clicking a stage selects it.

#include <QListWidget>

namespace sf::widgets {

class WorkflowPanel : public QListWidget {
    Q_OBJECT
public:
    enum class Stage { Mesh, Coarse, Accurate, Paths, Train, Stamps, Preview };
    enum class State { NotStarted, Done, Stale };

    explicit WorkflowPanel(QWidget* parent = nullptr);

    void setState(Stage stage, State state, const QString& detail = {});
    State state(Stage stage) const;

signals:
    void stageSelected(sf::widgets::WorkflowPanel::Stage stage);
};

} // namespace sf::widgets
