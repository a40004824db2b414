#pragma once
// The command line of stampforge-cli: COMMAND, positional arguments, and
// --name VALUE / --flag options. Parsing only; each command says what it accepts.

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
    std::optional<std::string> value(const std::string& name) const;
    // A number option in [min, max]; throws InvalidParameter naming the option.
    double number(const std::string& name, double fallback, double min, double max) const;

private:
    std::vector<std::string> positional_;
    std::set<std::string> flags_;
    std::map<std::string, std::string> values_;
};

// Bad usage: exit status 2, message "error: WHAT: WHY".
struct UsageError {
    std::string message;
};

} // namespace sf::cli
