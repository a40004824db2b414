#include "Settings.h"

#include "train/PressPoint.h"

#include <QSettings>

#include <algorithm>

namespace sf::gui::settings {

int value(const IntSetting& s) {
    bool ok = false;
    const int v = QSettings().value(s.key, s.defaultValue).toInt(&ok);
    return ok ? std::clamp(v, s.minimum, s.maximum) : s.defaultValue;
}

void setValue(const IntSetting& s, int v) {
    QSettings().setValue(s.key, std::clamp(v, s.minimum, s.maximum));
}

double pressDepth() {
    bool ok = false;
    const double v = QSettings().value("probe/pressDepth", kPressDepth.defaultValue).toDouble(&ok);
    return ok && kPressDepth.accepts(v) ? v : kPressDepth.defaultValue;
}

void setPressDepth(double fraction) {
    if (kPressDepth.accepts(fraction))
        QSettings().setValue("probe/pressDepth", fraction);
}

} // namespace sf::gui::settings
