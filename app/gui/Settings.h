#pragma once
// The GUI's remembered settings (QSettings), each declared once with its
// default and range, for the preferences dialog and the code that uses it.

#include <QString>

namespace sf::gui::settings {

struct IntSetting {
    const char* key;
    int defaultValue;
    int minimum;
    int maximum;
    const char* label;
    const char* unit;
    const char* tooltip;
};

inline constexpr IntSetting kAutosaveInterval = {
    "autosave/intervalSeconds", 60, 5, 3600, "Autosave every", " s",
    "How often unsaved work is copied to a recovery file, offered after a crash."};

inline constexpr IntSetting kImportTimeout = {
    "import/timeoutSeconds", 120, 5, 3600, "Import time limit", " s",
    "A mesh import that takes longer is stopped: the importer is hung on a malformed file."};

int value(const IntSetting& setting);
void setValue(const IntSetting& setting, int value);

inline int autosaveIntervalSeconds() { return value(kAutosaveInterval); }
// The interactive probe's press depth (core's kPressDepth), as last set.
double pressDepth();
void setPressDepth(double fraction);
inline int importTimeoutSeconds() { return value(kImportTimeout); }

} // namespace sf::gui::settings
