#pragma once
// Help's pages: a getting-started page (resources/help/getting-started.html)
// and the list of every keyboard shortcut, made from the window's actions so
// that it cannot fall out of step with them.

#include <QList>
#include <QString>

class QAction;
class QWidget;

namespace sf::gui {

// "Action<TAB>Keys" rows, sorted by the menu text, of the actions that have a shortcut.
QList<QPair<QString, QString>> shortcutRows(const QList<QAction*>& actions);
void showShortcuts(QWidget* parent, const QList<QAction*>& actions);
QString gettingStartedHtml();
void showGettingStarted(QWidget* parent);

} // namespace sf::gui
