#pragma once
// The panels' edit model, the same in every stage's panel: a field edit is
// pending until the stage's Build applies it to the project (an undoable
// command, which marks the project modified), or Revert puts back the
// project's value. Nothing typed is dropped without a word:
// - a pending field shows it (its label in bold, with a "•"), and a line under
//   the fields names every pending one, with a Revert button;
// - a refresh from the project (an undo elsewhere, a build) keeps the pending
//   values; only discard() (a project closed or replaced, after the window has
//   asked) drops them.
// Why pending and not applied at once: most of a stage's fields (resolution,
// material) only mean something through the stage's build, which runs off the
// GUI thread; applying one field at a time would rebuild the grid per keystroke.

#include <QObject>
#include <QString>
#include <QStringList>
#include <QVariant>

#include <vector>

class QFormLayout;
class QLabel;
class QPushButton;
class QWidget;

namespace sf::widgets {

class PendingEdits : public QObject {
    Q_OBJECT
public:
    // `panel` holds the watched fields (their labels in its form layouts);
    // `applyWord` names the button that applies them ("Build").
    PendingEdits(QWidget* panel, const QString& applyWord);

    // Watches a QSpinBox, QDoubleSpinBox, QCheckBox or QComboBox of the panel.
    void watch(QWidget* field, const QString& name);
    // The line and the Revert button, to be placed under the fields.
    QWidget* bar() const { return bar_; }

    // Around a refresh from the project: remember the pending values, then
    // take the fields' new values as the project's and put the pending ones
    // back where they still differ.
    void beginRefresh();
    void endRefresh();

    QStringList pending() const;
    // Whether any field inside `container` is pending.
    bool pendingWithin(const QWidget* container) const;
    void revert();  // every field back to the project's value
    void discard(); // the same, for a project that is going away

signals:
    void pendingChanged(const QStringList& names);

private:
    struct Field {
        QWidget* widget;
        QString name;
        QVariant applied;
        QVariant kept; // during a refresh: the pending value, or invalid
        QLabel* label; // the form's label, or nullptr (a check box is its own)
        QString labelText;
        QString toolTip; // its own, without the pending sentence
    };
    static QVariant valueOf(const QWidget* field);
    static void setValue(QWidget* field, const QVariant& value);
    void update();

    QWidget* panel_;
    QString applyWord_;
    std::vector<Field> fields_;
    QWidget* bar_;
    QLabel* line_;
    QPushButton* revert_;
    bool refreshing_ = false;
    QStringList last_;
};

} // namespace sf::widgets
