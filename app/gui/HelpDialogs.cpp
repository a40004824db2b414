#include "HelpDialogs.h"

#include <QAction>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFile>
#include <QHeaderView>
#include <QTableWidget>
#include <QTextBrowser>
#include <QVBoxLayout>

#include <algorithm>

namespace sf::gui {
namespace {

QDialog* pageDialog(QWidget* parent, const QString& title, QWidget* content) {
    auto* dialog = new QDialog(parent);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowTitle(title);
    auto* layout = new QVBoxLayout(dialog);
    content->setParent(dialog);
    layout->addWidget(content);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
    QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::reject);
    layout->addWidget(buttons);
    dialog->resize(560, 520);
    return dialog;
}

} // namespace

QList<QPair<QString, QString>> shortcutRows(const QList<QAction*>& actions) {
    QList<QPair<QString, QString>> rows;
    for (const QAction* action : actions) {
        QStringList keys;
        for (const QKeySequence& key : action->shortcuts())
            keys << key.toString(QKeySequence::NativeText);
        if (keys.isEmpty())
            continue;
        QString name = action->text();
        name.remove('&');
        name.remove(QChar(0x2026)); // "…"
        const QPair<QString, QString> row{name.trimmed(), keys.join(", ")};
        if (!rows.contains(row))
            rows << row;
    }
    std::sort(rows.begin(), rows.end());
    return rows;
}

void showShortcuts(QWidget* parent, const QList<QAction*>& actions) {
    const auto rows = shortcutRows(actions);
    auto* table = new QTableWidget(int(rows.size()), 2);
    table->setObjectName("shortcutTable");
    table->setHorizontalHeaderLabels({QObject::tr("Action"), QObject::tr("Keys")});
    for (int r = 0; r < int(rows.size()); ++r) {
        table->setItem(r, 0, new QTableWidgetItem(rows[r].first));
        table->setItem(r, 1, new QTableWidgetItem(rows[r].second));
    }
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->verticalHeader()->hide();
    table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    pageDialog(parent, QObject::tr("Keyboard Shortcuts"), table)->show();
}

QString gettingStartedHtml() {
    QFile file(":/help/getting-started.html");
    return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

void showGettingStarted(QWidget* parent) {
    auto* page = new QTextBrowser;
    page->setObjectName("gettingStarted");
    page->setHtml(gettingStartedHtml());
    pageDialog(parent, QObject::tr("Getting Started"), page)->show();
}

} // namespace sf::gui
