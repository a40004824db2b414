#include "io/CborFields.h"

#include "io/PayloadError.h"

#include <QCborArray>
#include <QCborStreamReader>
#include <QCborValue>
#include <QSet>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace sf::io {

namespace {

// The sections of format 1 nest three deep; the margin leaves later sections room
// while keeping the recursive walk (and QCborValue's) far from the stack's end.
constexpr int kMaxDepth = 32;

[[noreturn]] void failReader(QCborStreamReader& reader) {
    throw PayloadError("malformed payload: " + reader.lastError().toString().toStdString() +
                       " at byte " + std::to_string(reader.currentOffset()));
}

// QCborValue reserves room for a container's announced length before it reads
// the elements; a walk with the stream reader, which allocates nothing, first
// proves that every announced length is backed by real bytes.
void walk(QCborStreamReader& reader, int depth) {
    if (depth > kMaxDepth)
        throw PayloadError("malformed payload: nested deeper than " + std::to_string(kMaxDepth) +
                           " levels");
    if (!reader.isContainer()) {
        if (!reader.next())
            failReader(reader);
        return;
    }
    if (!reader.enterContainer())
        failReader(reader);
    while (reader.hasNext())
        walk(reader, depth + 1);
    if (reader.lastError() != QCborError::NoError || !reader.leaveContainer())
        failReader(reader);
}

void checkWellFormed(const QByteArray& payload) {
    QCborStreamReader reader(payload);
    walk(reader, 0);
    if (reader.currentOffset() != payload.size())
        throw PayloadError("malformed payload: unexpected bytes after the CBOR data item");
}

} // namespace

QCborMap decodePayloadMap(const QByteArray& payload) {
    checkWellFormed(payload);
    QCborParserError error;
    const QCborValue value = QCborValue::fromCbor(payload, &error);
    if (error.error != QCborError::NoError)
        throw PayloadError("malformed payload: " + error.errorString().toStdString());
    if (!value.isMap())
        throw PayloadError("malformed payload: the top level is not a CBOR map");
    return value.toMap();
}

FieldReader::FieldReader(const QCborMap& map, std::string where, const char* noun)
    : map_(map), where_(std::move(where)), noun_(noun) {
    QSet<QString> seen;
    for (auto it = map_.cbegin(); it != map_.cend(); ++it) {
        if (!it.key().isString())
            fail("a key is not a text string");
        if (seen.contains(it.key().toString()))
            fail("the key '" + it.key().toString().toStdString() + "' appears twice");
        seen.insert(it.key().toString());
    }
}

bool FieldReader::has(QAnyStringView key) const {
    return map_.contains(key.toString());
}

std::string FieldReader::text(QAnyStringView key) const {
    const QCborValue value = field(key);
    if (!value.isString())
        wrongType(key, "a text string");
    return value.toString().toStdString();
}

std::uint64_t FieldReader::count(QAnyStringView key, std::uint64_t max) const {
    const QCborValue value = field(key);
    if (!value.isInteger())
        wrongType(key, "an integer");
    const qint64 n = value.toInteger();
    if (n < 0 || std::uint64_t(n) > max)
        fail(entry(key) + " is " + std::to_string(n) + ", outside [0, " + std::to_string(max) +
             "]");
    return std::uint64_t(n);
}

QByteArray FieldReader::bytes(QAnyStringView key, std::uint64_t expectedSize) const {
    const QCborValue value = field(key);
    if (!value.isByteArray())
        wrongType(key, "a byte string");
    QByteArray bytes = value.toByteArray();
    if (std::uint64_t(bytes.size()) != expectedSize)
        fail(entry(key) + " holds " + std::to_string(bytes.size()) +
             " bytes, the counts call for " + std::to_string(expectedSize));
    return bytes;
}

FieldReader FieldReader::map(QAnyStringView key, const std::string& where) const {
    const QCborValue value = field(key);
    if (!value.isMap())
        wrongType(key, "a map");
    return FieldReader(value.toMap(), where);
}

bool FieldReader::flag(QAnyStringView key, bool absent) const {
    if (!has(key))
        return absent;
    const QCborValue value = field(key);
    if (!value.isBool())
        wrongType(key, "true or false");
    return value.toBool();
}

int FieldReader::choice(const ChoiceInfo& info, int absent) const {
    if (absent >= 0 && !has(info.key))
        return absent;
    const std::string name = text(info.key);
    const int value = info.find(name);
    if (value < 0) {
        std::string what = info.label;
        what[0] = char(std::tolower(static_cast<unsigned char>(what[0])));
        fail("the " + what + " '" + name + "' is not " + info.alternatives());
    }
    return value;
}

double FieldReader::number(QAnyStringView key) const {
    const QCborValue value = field(key);
    if (!value.isDouble() && !value.isInteger())
        wrongType(key, "a number");
    const double v = value.toDouble();
    if (!std::isfinite(v))
        fail(entry(key) + " is not finite");
    return v;
}

std::vector<FieldReader> FieldReader::list(QAnyStringView key, const std::string& where) const {
    const QCborValue value = field(key);
    if (!value.isArray())
        wrongType(key, "an array");
    std::vector<FieldReader> out;
    const QCborArray array = value.toArray();
    for (qsizetype i = 0; i < array.size(); ++i) {
        if (!array.at(i).isMap())
            fail(entry(key) + " must hold maps only");
        out.emplace_back(array.at(i).toMap(), where + " [" + std::to_string(i) + "]");
    }
    return out;
}

QStringList FieldReader::keys() const {
    QStringList keys;
    for (const QCborValue& key : map_.keys())
        keys += key.toString();
    return keys;
}

std::string FieldReader::entry(QAnyStringView key) const {
    return std::string("the ") + noun_ + " '" + key.toString().toStdString() + "'";
}

void FieldReader::fail(const std::string& reason) const {
    throw PayloadError("malformed " + where_ + ": " + reason);
}

QCborValue FieldReader::field(QAnyStringView key) const {
    if (!has(key))
        fail(entry(key) + " is missing");
    return map_.value(key.toString());
}

void FieldReader::wrongType(QAnyStringView key, const char* expected) const {
    fail(entry(key) + " must be " + expected);
}

QString digestText(std::uint64_t digest) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(digest));
    return QString::fromLatin1(text);
}

std::uint64_t readDigest(const FieldReader& map, const char* key) {
    const std::string text = map.text(key);
    std::uint64_t value = 0;
    if (text.size() != 16)
        map.fail(std::string("the field '") + key + "' is not 16 hexadecimal digits");
    for (char c : text) {
        const int digit = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
        if (digit < 0)
            map.fail(std::string("the field '") + key + "' is not 16 hexadecimal digits");
        value = value << 4 | std::uint64_t(digit);
    }
    return value;
}

} // namespace sf::io
