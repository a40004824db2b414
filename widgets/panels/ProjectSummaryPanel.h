#pragma once
// The properties of the mesh stage: what the skin is, where it came from, and
// which way is up (the one editable property, chosen from a list).

#include "mesh/UpAxis.h"

#include <QWidget>

class QComboBox;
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
    QComboBox* upAxisBox() const { return upAxis_; }

signals:
    // The user picked another up axis (not emitted while showProject fills the box).
    void upAxisChosen(sf::UpAxis up);

private:
    void setField(const QString& field, const QString& text, const QString& tooltip = {});

    QFormLayout* form_;
    QComboBox* upAxis_;
    bool refreshing_ = false;
};

} // namespace sf::widgets
