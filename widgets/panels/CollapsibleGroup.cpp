#include "CollapsibleGroup.h"

#include <QFormLayout>
#include <QSettings>
#include <QToolButton>
#include <QVBoxLayout>

namespace sf::widgets {
namespace {

QString settingsKey(const QString& key) { return "panels/open/" + key; }

} // namespace

CollapsibleGroup::CollapsibleGroup(const QString& title, const QString& key, bool open,
                                   QWidget* parent)
    : QWidget(parent), title_(title), key_(key) {
    setObjectName(key);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 4, 0, 0);
    layout->setSpacing(2);
    header_ = new QToolButton(this);
    header_->setObjectName(key + "Header");
    header_->setCheckable(true);
    header_->setAutoRaise(true);
    header_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    // Never what makes the dock wide: a long summary is cut, not the dock widened.
    header_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    QFont bold = header_->font();
    bold.setBold(true);
    header_->setFont(bold);
    header_->setToolTip(tr("Show or hide these fields"));
    body_ = new QWidget(this);
    form_ = new QFormLayout(body_);
    form_->setContentsMargins(12, 0, 0, 0);
    layout->addWidget(header_);
    layout->addWidget(body_);
    header_->setChecked(QSettings().value(settingsKey(key_), open).toBool());
    body_->setVisible(header_->isChecked());
    connect(header_, &QToolButton::toggled, this, [this](bool on) {
        body_->setVisible(on);
        QSettings().setValue(settingsKey(key_), on);
        updateHeader();
    });
    updateHeader();
}

bool CollapsibleGroup::isOpen() const { return header_->isChecked(); }

void CollapsibleGroup::setOpen(bool open) { header_->setChecked(open); }

void CollapsibleGroup::setSummary(const QString& summary) {
    summary_ = summary;
    updateHeader();
}

void CollapsibleGroup::setPending(bool pending) {
    pending_ = pending;
    updateHeader();
}

void CollapsibleGroup::updateHeader() {
    header_->setArrowType(isOpen() ? Qt::DownArrow : Qt::RightArrow);
    const QString title = pending_ ? title_ + " •" : title_;
    header_->setText(isOpen() || summary_.isEmpty() ? title : title + " — " + summary_);
}

} // namespace sf::widgets
