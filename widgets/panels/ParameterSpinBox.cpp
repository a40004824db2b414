#include "ParameterSpinBox.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sf::widgets {

ParameterSpinBox::ParameterSpinBox(const ParameterInfo& info, QWidget* parent)
    : QDoubleSpinBox(parent), info_(info) {
    setObjectName(info.key);
    // Moduli in pascals read best whole; ratios, damping and steps with four places.
    setDecimals(info.maximum > 1e4 ? 0 : 4);
    // An open bound is approached by the smallest step the box can show.
    const double step = std::pow(10.0, -decimals());
    setRange(info.minimumIncluded ? info.minimum : info.minimum + step,
             info.maximumIncluded ? std::min(info.maximum, 1e15)
                                  : std::min(info.maximum - step, 1e15));
    setValue(info.defaultValue);
    if (*info.unit)
        setSuffix(QString(" ") + info.unit);
    setToolTip(QString("%1\n(%2)").arg(tr(info.tooltip), info.key));
    setKeyboardTracking(false);
}

// The range's longest text ("1000000000000 Pa") would make the box, and the
// dock, far wider than any value it shows: a width for 12 characters is
// asked for, and the form widens the box when the dock is wider.
QSize ParameterSpinBox::sizeHint() const {
    QSize size = QDoubleSpinBox::sizeHint();
    size.setWidth(std::min(size.width(), fontMetrics().horizontalAdvance(QString(12, '0')) + 40));
    return size;
}

QSize ParameterSpinBox::minimumSizeHint() const {
    QSize size = QDoubleSpinBox::minimumSizeHint();
    size.setWidth(std::min(size.width(), sizeHint().width()));
    return size;
}

void ParameterSpinBox::stepBy(int steps) {
    // Quantities that span decades (moduli, damping) step by +-10%.
    if (info_.maximum / std::max(std::abs(info_.minimum), 1e-12) > 1e4 && value() > 0)
        setValue(value() * std::pow(1.1, steps));
    else
        QDoubleSpinBox::stepBy(steps);
}

} // namespace sf::widgets
