#pragma once
// What an action's tooltip says: its own text (with its shortcut, once the
// window has named it) and, while it is disabled, why; the reason is also its
// status tip, so the status bar says it when the pointer is on the action.

#include <QAction>
#include <QString>

namespace sf::gui {

inline QString ownToolTip(const QAction* action) {
    const QVariant own = action->property("ownToolTip");
    return own.isValid() ? own.toString() : action->toolTip();
}

inline void showToolTip(QAction* action) {
    const QString own = ownToolTip(action), reason = action->statusTip();
    action->setToolTip(action->isEnabled() || reason.isEmpty() ? own : own + "\n" + reason);
}

inline void setOwnToolTip(QAction* action, const QString& own) {
    action->setProperty("ownToolTip", own);
    showToolTip(action);
}

inline void enableWithReason(QAction* action, bool enabled, const QString& reason) {
    if (!action->property("ownToolTip").isValid())
        action->setProperty("ownToolTip", action->toolTip());
    action->setEnabled(enabled);
    action->setStatusTip(enabled ? QString() : reason);
    showToolTip(action);
}

} // namespace sf::gui
