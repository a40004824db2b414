#pragma once
// A numeric parameter declared once, next to the code that uses it: name, unit,
// range, default and tooltip. The property panels, the CLI options and the
// project file all read these declarations instead of repeating them. A
// choice among named values (an enum) is declared the same way (ChoiceInfo).

#include "common/Error.h"

#include <cmath>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>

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

// A setting whose values are those of an enum class (0, 1, ...), each with a
// stable name (the project file's; the CLI spells it with dashes for the
// underscores) and a label for the GUI.
struct ChoiceInfo {
    const char* key; // as ParameterInfo::key
    const char* label;
    const char* tooltip;
    std::span<const char* const> names;  // per value
    std::span<const char* const> labels; // per value
    int defaultValue;

    // Value v's name with `underscore` for its underscores.
    std::string name(int v, char underscore = '_') const {
        std::string out = names[std::size_t(v)];
        for (char& c : out)
            c = c == '_' ? underscore : c;
        return out;
    }
    // The value so named, or -1.
    int find(std::string_view text, char underscore = '_') const {
        for (std::size_t v = 0; v < names.size(); ++v)
            if (text == name(int(v), underscore))
                return int(v);
        return -1;
    }
    // "'a', 'b' or 'c'", for errors.
    std::string alternatives(char underscore = '_') const {
        std::string out;
        for (std::size_t v = 0; v < names.size(); ++v) {
            if (v > 0)
                out += v + 1 == names.size() ? " or " : ", ";
            out.append(1, '\'').append(name(int(v), underscore)).append(1, '\'');
        }
        return out;
    }
};

} // namespace sf
