#include "UpAxisChoice.h"

#include <QInputDialog>
#include <QObject>

namespace sf::gui {

ImportUpAxisAnswer askImportUpAxis(QWidget* parent) {
    QStringList items = {QObject::tr("As the file declares (+Z if it says nothing)")};
    for (int i = 0; i < 6; ++i)
        items << QString::fromStdString(formatUpAxis(static_cast<UpAxis>(i)));
    bool ok = false;
    const QString choice = QInputDialog::getItem(
        parent, QObject::tr("New Project from Mesh"),
        QObject::tr("Up axis of the mesh (gravity, the bottom support, the generated press and "
                    "the standard views follow it; it can be changed later in the mesh "
                    "properties):"),
        items, 0, false, &ok);
    ImportUpAxisAnswer answer;
    answer.accepted = ok;
    const int index = int(items.indexOf(choice));
    if (ok && index > 0)
        answer.up = static_cast<UpAxis>(index - 1);
    return answer;
}

} // namespace sf::gui
