#include "CliArgs.h"

#include "common/Error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sf::cli {
namespace {

std::string shortNumber(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

} // namespace

CliArgs::CliArgs(const std::vector<std::string>& args, const std::set<std::string>& valueOptions,
                 const std::set<std::string>& flags) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a.rfind("--", 0) != 0 || a == "--") {
            positional_.push_back(a);
            continue;
        }
        std::string name = a.substr(2), inlineValue;
        const bool hasInline = name.find('=') != std::string::npos;
        if (hasInline) {
            inlineValue = name.substr(name.find('=') + 1);
            name = name.substr(0, name.find('='));
        }
        if (flags.count(name) && !hasInline) {
            flags_.insert(name);
        } else if (valueOptions.count(name)) {
            if (!hasInline && i + 1 >= args.size())
                throw UsageError{"--" + name + ": needs a value"};
            values_.emplace(name, hasInline ? inlineValue : args[++i]);
        } else {
            throw UsageError{a + ": unknown option (see --help)"};
        }
    }
}

std::optional<std::string> CliArgs::value(const std::string& name) const {
    const auto [first, last] = values_.equal_range(name);
    if (first == last)
        return std::nullopt;
    return std::prev(last)->second;
}

std::vector<std::string> CliArgs::values(const std::string& name) const {
    std::vector<std::string> out;
    const auto [first, last] = values_.equal_range(name);
    for (auto it = first; it != last; ++it)
        out.push_back(it->second);
    return out;
}

namespace {

std::string dashedName(const char* key, const std::string& prefix) {
    std::string name = key;
    std::replace(name.begin(), name.end(), '_', '-');
    return prefix.empty() ? name : prefix + "-" + name;
}

} // namespace

std::string optionName(const ParameterInfo& info, const std::string& prefix) {
    return dashedName(info.key, prefix);
}

std::string optionName(const ChoiceInfo& info, const std::string& prefix) {
    return dashedName(info.key, prefix);
}

int CliArgs::wholeParameter(const ParameterInfo& info, int current, const std::string& prefix) const {
    const double v = parameter(info, current, prefix);
    if (v != std::floor(v))
        throw InvalidParameter("--" + optionName(info, prefix), "'" + *value(optionName(info, prefix)) +
                                                                    "' is not a whole number");
    return int(v);
}

int CliArgs::choice(const ChoiceInfo& info, int current, const std::string& prefix) const {
    const std::string name = optionName(info, prefix);
    const auto text = value(name);
    if (!text)
        return current;
    const int v = info.find(*text, '-');
    if (v < 0)
        throw InvalidParameter("--" + name, "'" + *text + "' is not " + info.alternatives('-'));
    return v;
}

double CliArgs::parameter(const ParameterInfo& info, double current,
                          const std::string& prefix) const {
    const std::string name = optionName(info, prefix);
    const double v = number(name, current, -HUGE_VAL, HUGE_VAL);
    ParameterInfo asOption = info;
    const std::string option = "--" + name;
    asOption.key = option.c_str();
    asOption.check(v);
    return v;
}

double CliArgs::number(const std::string& name, double fallback, double min, double max) const {
    const auto text = value(name);
    if (!text)
        return fallback;
    char* end = nullptr;
    const double v = std::strtod(text->c_str(), &end);
    if (text->empty() || *end != '\0' || !std::isfinite(v))
        throw InvalidParameter("--" + name, "'" + *text + "' is not a number");
    if (v < min || v > max)
        throw InvalidParameter("--" + name, "'" + *text + "' is out of range [" + shortNumber(min) +
                                                ", " + shortNumber(max) + "]");
    return v;
}

} // namespace sf::cli
