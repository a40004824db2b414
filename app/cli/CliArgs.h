#pragma once
// The command line of stampforge-cli: COMMAND, positional arguments, and
// --name VALUE / --flag options. Parsing only; each command says what it accepts.

#include "common/Parameter.h"

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace sf::cli {

class CliArgs {
public:
    // `valueOptions`: the options of this command that take a value. Throws
    // UsageError on an unknown option or a missing value.
    CliArgs(const std::vector<std::string>& args, const std::set<std::string>& valueOptions,
            const std::set<std::string>& flags);

    const std::vector<std::string>& positional() const { return positional_; }
    bool flag(const std::string& name) const { return flags_.count(name) > 0; }
    std::optional<std::string> value(const std::string& name) const; // the last one given
    std::vector<std::string> values(const std::string& name) const;  // every one, in order
    // A number option in [min, max]; throws InvalidParameter naming the option.
    double number(const std::string& name, double fallback, double min, double max) const;
    // The option --KEY (underscores as dashes) of a declared parameter, checked
    // against its range; `current` when absent. With a prefix: --PREFIX-KEY (a
    // parameter that two stages have, such as the accurate model's Poisson ratio).
    double parameter(const ParameterInfo& info, double current, const std::string& prefix = {}) const;
    // The same for a parameter that counts (cells, threads, frames): also
    // refused unless a whole number.
    int wholeParameter(const ParameterInfo& info, int current, const std::string& prefix = {}) const;
    // The option --KEY (or --PREFIX-KEY) of a declared choice, its value a
    // name with dashes for underscores ("selective-reduced"); `current` when
    // absent. Throws InvalidParameter naming the option for any other text.
    int choice(const ChoiceInfo& info, int current, const std::string& prefix = {}) const;

private:
    std::vector<std::string> positional_;
    std::set<std::string> flags_;
    std::multimap<std::string, std::string> values_;
};

// The option name of a declared parameter: its key with dashes ("time-step"),
// after "PREFIX-" if given.
std::string optionName(const ParameterInfo& info, const std::string& prefix = {});
std::string optionName(const ChoiceInfo& info, const std::string& prefix = {});

// Bad usage: exit status 2, message "error: WHAT: WHY".
struct UsageError {
    std::string message;
};

} // namespace sf::cli
