#pragma once
// Reading a CBOR payload defensively: first a structural walk that proves the
// bytes well formed before QCborValue allocates anything for them, then typed
// access to the fields of each map with errors that name the map and the field.

#include "common/Parameter.h"

#include <QAnyStringView>
#include <QByteArray>
#include <QCborMap>
#include <QString>
#include <cstdint>
#include <string>
#include <vector>

namespace sf::io {

// The payload as a CBOR map. Throws PayloadError for malformed CBOR, trailing
// bytes, nesting deeper than any section needs, or a top level that is no map.
QCborMap decodePayloadMap(const QByteArray& payload);

// The entries of one map, `where` naming it in errors ("section 'skin'") and
// `noun` its entries ("field", "section"). Keys must be distinct text strings.
// Entries not asked for are ignored, so that a later version may add fields
// that older readers can do without.
class FieldReader {
public:
    // Throws PayloadError.
    FieldReader(const QCborMap& map, std::string where, const char* noun = "field");

    bool has(QAnyStringView key) const;
    std::string text(QAnyStringView key) const;
    std::uint64_t count(QAnyStringView key, std::uint64_t max) const; // an integer in [0, max]
    QByteArray bytes(QAnyStringView key, std::uint64_t expectedSize) const;
    FieldReader map(QAnyStringView key, const std::string& where) const;
    bool flag(QAnyStringView key, bool absent) const; // a boolean, `absent` when missing
    // The value of a declared choice (field info.key, a text naming the value);
    // `absent` when missing, which is an error if `absent` < 0.
    int choice(const ChoiceInfo& info, int absent) const;
    double number(QAnyStringView key) const;          // a finite float or integer
    // An array of maps, each named "`where` [i]" in errors.
    std::vector<FieldReader> list(QAnyStringView key, const std::string& where) const;
    QStringList keys() const;

    [[noreturn]] void fail(const std::string& reason) const;

private:
    QCborValue field(QAnyStringView key) const;
    std::string entry(QAnyStringView key) const; // "the field 'name'"
    [[noreturn]] void wrongType(QAnyStringView key, const char* expected) const;

    QCborMap map_;
    std::string where_;
    const char* noun_;
};

// A 64-bit digest as the 16 lowercase hexadecimal digits the sections store,
// and read back (PayloadError unless it is exactly that).
QString digestText(std::uint64_t digest);
std::uint64_t readDigest(const FieldReader& map, const char* key);

} // namespace sf::io
