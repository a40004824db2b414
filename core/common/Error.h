#pragma once
// One error vocabulary for StampForge. Every failure a user can cause (a bad file,
// a bad parameter) is one of these; internal invariants use assert instead.
// The message is always "WHAT: WHY", naming the file or the parameter.

#include <stdexcept>
#include <string>

namespace sf {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A mesh file could not be imported. what() is "FILE: reason".
class ImportError : public Error {
public:
    ImportError(const std::string& file, const std::string& reason)
        : Error(file + ": " + reason), file_(file), reason_(reason) {}
    const std::string& file() const { return file_; }
    const std::string& reason() const { return reason_; }

private:
    std::string file_;
    std::string reason_;
};

// A project file is missing, truncated, corrupt or from a newer version.
class ProjectFormatError : public Error {
public:
    ProjectFormatError(const std::string& file, const std::string& reason)
        : Error(file + ": " + reason), file_(file), reason_(reason) {}
    const std::string& file() const { return file_; }
    const std::string& reason() const { return reason_; }

private:
    std::string file_;
    std::string reason_;
};

// A parameter (option, setting) is out of range. what() is "NAME: reason".
class InvalidParameter : public Error {
public:
    InvalidParameter(const std::string& name, const std::string& reason)
        : Error(name + ": " + reason) {}
};

} // namespace sf
