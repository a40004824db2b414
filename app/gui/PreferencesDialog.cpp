#include "PreferencesDialog.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QSpinBox>

namespace sf::gui {

PreferencesDialog::PreferencesDialog(QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Preferences"));
    auto* form = new QFormLayout(this);
    for (const settings::IntSetting* s : {&settings::kAutosaveInterval, &settings::kImportTimeout}) {
        auto* box = new QSpinBox(this);
        box->setRange(s->minimum, s->maximum);
        box->setSuffix(tr(s->unit));
        box->setValue(settings::value(*s));
        box->setToolTip(tr(s->tooltip));
        form->addRow(tr(s->label), box);
        fields_.emplace_back(s, box);
    }
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
}

void PreferencesDialog::accept() {
    for (auto [setting, box] : fields_)
        settings::setValue(*setting, box->value());
    QDialog::accept();
}

} // namespace sf::gui
