#include "Settings.h"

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

} // namespace sf::gui::settings
