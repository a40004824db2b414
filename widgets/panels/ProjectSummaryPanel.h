#pragma once
// The properties of the mesh stage: what the skin is and where it came from.

#include <QWidget>

class QFormLayout;
class QLabel;

namespace sf {
struct Project;
}

namespace sf::widgets {

class ProjectSummaryPanel : public QWidget {
    Q_OBJECT
public:
    explicit ProjectSummaryPanel(QWidget* parent = nullptr);

    // nullptr: no project open.
    void showProject(const sf::Project* project);
    // The text shown for `field` (for tests), empty if absent.
    QString fieldText(const QString& field) const;

private:
    void setField(const QString& field, const QString& text, const QString& tooltip = {});

    QFormLayout* form_;
};

} // namespace sf::widgets
