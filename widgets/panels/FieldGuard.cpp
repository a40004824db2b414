#include "FieldGuard.h"

#include <QAbstractScrollArea>
#include <QAbstractSpinBox>
#include <QCoreApplication>
#include <QComboBox>
#include <QEvent>
#include <QKeyEvent>
#include <QLineEdit>
#include <QWidget>

namespace sf::widgets {
namespace {

// The field an event target belongs to: a spin box's own line edit is part of it.
QWidget* fieldOf(QObject* watched) {
    auto* widget = qobject_cast<QWidget*>(watched);
    if (widget && qobject_cast<QLineEdit*>(widget) &&
        qobject_cast<QAbstractSpinBox*>(widget->parentWidget()))
        return widget->parentWidget();
    return widget;
}

bool isToolLetter(const QKeyEvent* key) {
    const int k = key->key();
    return (key->modifiers() & ~Qt::KeypadModifier) == Qt::NoModifier && k >= Qt::Key_A &&
           k <= Qt::Key_Z;
}

class Guard : public QObject {
    Q_OBJECT // so that findChild<Guard*> finds a Guard, not any child

public:
    using QObject::QObject;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        QWidget* field = fieldOf(watched);
        if (!field)
            return false;
        if (event->type() == QEvent::Wheel && !field->hasFocus()) {
            // To the dock's scroll area, as if the field were not there (Qt
            // passes an ignored wheel event on to the parents only when it
            // came from the window system).
            for (QWidget* up = field->parentWidget(); up; up = up->parentWidget())
                if (auto* area = qobject_cast<QAbstractScrollArea*>(up)) {
                    QCoreApplication::sendEvent(area->viewport(), event);
                    return true;
                }
            event->ignore();
            return true;
        }
        if (event->type() == QEvent::ShortcutOverride && qobject_cast<QAbstractSpinBox*>(field) &&
            isToolLetter(static_cast<QKeyEvent*>(event))) {
            event->ignore(); // the shortcut, not the number, gets the letter
            return true;
        }
        return false;
    }
};

Guard* guardFor(QWidget* root) {
    auto* guard = root->findChild<Guard*>(QString(), Qt::FindDirectChildrenOnly);
    return guard ? guard : new Guard(root);
}

} // namespace

void guardFields(QWidget* root) {
    Guard* guard = guardFor(root);
    auto watch = [&](QWidget* field) {
        field->setFocusPolicy(Qt::StrongFocus);
        field->installEventFilter(guard);
        for (QLineEdit* edit : field->findChildren<QLineEdit*>())
            edit->installEventFilter(guard);
    };
    for (QAbstractSpinBox* box : root->findChildren<QAbstractSpinBox*>())
        watch(box);
    for (QComboBox* box : root->findChildren<QComboBox*>())
        watch(box);
}

} // namespace sf::widgets

#include "FieldGuard.moc"
