#pragma once
// A group of a panel's fields under a header that folds it away, so that a
// dock fits a small screen (1280 x 800) without scrolling its main controls.
// Folded, the header can show a summary of the values inside ("30000 Pa,
// 0.45, h 0.01 s"). Whether it is open is remembered across sessions.

#include <QString>
#include <QWidget>

class QFormLayout;
class QToolButton;

namespace sf::widgets {

class CollapsibleGroup : public QWidget {
    Q_OBJECT
public:
    // `key` names it in the settings (and is its object name); `open` by default.
    CollapsibleGroup(const QString& title, const QString& key, bool open, QWidget* parent);

    QFormLayout* form() const { return form_; }
    bool isOpen() const;
    void setOpen(bool open);
    // Shown after the title while the group is folded.
    void setSummary(const QString& summary);
    // Marks the header (bold "•", as a pending field's label) while fields
    // inside have edits not yet applied, so that folding does not hide them.
    void setPending(bool pending);

private:
    void updateHeader();

    QString title_, summary_, key_;
    bool pending_ = false;
    QToolButton* header_;
    QWidget* body_;
    QFormLayout* form_;
};

} // namespace sf::widgets
