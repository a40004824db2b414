#pragma once
// A numeric parameter declared once, next to the code that uses it: name, unit,
// range, default and tooltip. The property panels, the CLI options and the
// project file all read these declarations instead of repeating them.

#include "common/Error.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace sf {

struct ParameterInfo {
    const char* key;      // stable id: CLI option (--key), project-file field
    const char* label;    // for the GUI
    const char* unit;     // SI unit, "" if none
    double minimum;
    double maximum;
    bool minimumIncluded; // is `minimum` itself allowed?
    bool maximumIncluded;
    double defaultValue;
    const char* tooltip;

    bool accepts(double v) const {
        return std::isfinite(v) && (minimumIncluded ? v >= minimum : v > minimum) &&
               (maximumIncluded ? v <= maximum : v < maximum);
    }
    // Throws InvalidParameter("key", "... must be in [min, max)") when out of range.
    void check(double v) const {
        if (accepts(v))
            return;
        char text[160];
        std::snprintf(text, sizeof text, "%g is out of range: must be in %c%g, %g%c%s%s", v,
                      minimumIncluded ? '[' : '(', minimum, maximum, maximumIncluded ? ']' : ')',
                      *unit ? " " : "", unit);
        throw InvalidParameter(key, text);
    }
};

} // namespace sf
