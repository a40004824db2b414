#include "PendingEdits.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>

namespace sf::widgets {

PendingEdits::PendingEdits(QWidget* panel, const QString& applyWord)
    : QObject(panel), panel_(panel), applyWord_(applyWord) {
    bar_ = new QWidget(panel);
    bar_->setObjectName("pendingEdits");
    auto* layout = new QHBoxLayout(bar_);
    layout->setContentsMargins(0, 0, 0, 0);
    line_ = new QLabel(bar_);
    line_->setWordWrap(true);
    revert_ = new QPushButton(tr("Revert"), bar_);
    revert_->setObjectName("revertEdits");
    revert_->setToolTip(tr("Put back the project's values of the fields in bold"));
    layout->addWidget(line_, 1);
    layout->addWidget(revert_);
    bar_->setVisible(false);
    connect(revert_, &QPushButton::clicked, this, &PendingEdits::revert);
}

void PendingEdits::watch(QWidget* field, const QString& name) {
    QLabel* label = nullptr;
    for (const QFormLayout* form : panel_->findChildren<QFormLayout*>())
        if (!label)
            label = qobject_cast<QLabel*>(form->labelForField(field));
    fields_.push_back({field, name, valueOf(field), {}, label, label ? label->text() : QString(),
                       field->toolTip()});
    const auto changed = [this] {
        if (!refreshing_)
            update();
    };
    if (auto* spin = qobject_cast<QSpinBox*>(field))
        connect(spin, &QSpinBox::valueChanged, this, changed);
    else if (auto* real = qobject_cast<QDoubleSpinBox*>(field))
        connect(real, &QDoubleSpinBox::valueChanged, this, changed);
    else if (auto* check = qobject_cast<QCheckBox*>(field))
        connect(check, &QCheckBox::toggled, this, changed);
    else if (auto* combo = qobject_cast<QComboBox*>(field))
        connect(combo, &QComboBox::currentIndexChanged, this, changed);
}

QVariant PendingEdits::valueOf(const QWidget* field) {
    if (auto* spin = qobject_cast<const QSpinBox*>(field))
        return spin->value();
    if (auto* real = qobject_cast<const QDoubleSpinBox*>(field))
        return real->value();
    if (auto* check = qobject_cast<const QCheckBox*>(field))
        return check->isChecked();
    if (auto* combo = qobject_cast<const QComboBox*>(field))
        return combo->currentIndex();
    return {};
}

void PendingEdits::setValue(QWidget* field, const QVariant& value) {
    if (auto* spin = qobject_cast<QSpinBox*>(field))
        spin->setValue(value.toInt());
    else if (auto* real = qobject_cast<QDoubleSpinBox*>(field))
        real->setValue(value.toDouble());
    else if (auto* check = qobject_cast<QCheckBox*>(field))
        check->setChecked(value.toBool());
    else if (auto* combo = qobject_cast<QComboBox*>(field))
        combo->setCurrentIndex(value.toInt());
}

void PendingEdits::beginRefresh() {
    for (Field& f : fields_) {
        const QVariant now = valueOf(f.widget);
        f.kept = now != f.applied ? now : QVariant();
    }
    refreshing_ = true;
}

void PendingEdits::endRefresh() {
    for (Field& f : fields_) {
        f.applied = valueOf(f.widget);
        if (f.kept.isValid())
            setValue(f.widget, f.kept);
        f.kept = {};
    }
    refreshing_ = false;
    update();
}

QStringList PendingEdits::pending() const {
    QStringList names;
    for (const Field& f : fields_)
        if (valueOf(f.widget) != f.applied)
            names << f.name;
    return names;
}

bool PendingEdits::pendingWithin(const QWidget* container) const {
    for (const Field& f : fields_)
        if (valueOf(f.widget) != f.applied && container->isAncestorOf(f.widget))
            return true;
    return false;
}

void PendingEdits::revert() {
    refreshing_ = true;
    for (const Field& f : fields_)
        setValue(f.widget, f.applied);
    refreshing_ = false;
    update();
}

void PendingEdits::discard() { revert(); }

void PendingEdits::update() {
    for (const Field& f : fields_) {
        const bool pending = valueOf(f.widget) != f.applied;
        QWidget* shown = f.label ? static_cast<QWidget*>(f.label) : f.widget;
        QFont font = shown->font();
        font.setBold(pending);
        shown->setFont(font);
        if (f.label)
            f.label->setText(pending ? f.labelText + " •" : f.labelText);
        f.widget->setToolTip(f.toolTip +
                             (pending ? tr("\n\nNot applied yet: %1 applies it, Revert puts "
                                           "back the project's value.").arg(applyWord_)
                                      : QString()));
    }
    const QStringList names = pending();
    line_->setText(tr("Not applied: %1. %2 applies %3.")
                       .arg(names.join(", "), applyWord_,
                            names.size() == 1 ? tr("it") : tr("them")));
    bar_->setVisible(!names.isEmpty());
    if (names != last_) {
        last_ = names;
        emit pendingChanged(names);
    }
}

} // namespace sf::widgets
