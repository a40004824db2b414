#pragma once
// Numeric arrays of the stage sections as CBOR byte strings: little-endian
// float64, float32, int32 or int16, and sets of indices as bit masks, so large
// arrays stay compact and doubles stay bit-exact.

#include <QByteArray>

#include <cstdint>
#include <string>
#include <vector>

namespace sf::io {

class FieldReader;

QByteArray packDoubles(const double* values, std::size_t count);
QByteArray packInts(const int* values, std::size_t count);
QByteArray packFloats(const float* values, std::size_t count);
QByteArray packInt16s(const std::int16_t* values, std::size_t count);
// Bit i of byte i / 8 (least significant first) for i below the size; the
// bits that pad the last byte are 0.
QByteArray packBits(const std::vector<bool>& bits);

// `count` values from the byte string `key` of `section`, which must hold
// exactly that many; doubles must be finite, ints within [min, max].
std::vector<double> readDoubles(const FieldReader& section, const char* key, std::uint64_t count);
std::vector<int> readInts(const FieldReader& section, const char* key, std::uint64_t count,
                          int min, int max);
std::vector<float> readFloats(const FieldReader& section, const char* key, std::uint64_t count);
// int16s in [-32767, 32767] (-32768 is not a quantised value).
std::vector<std::int16_t> readInt16s(const FieldReader& section, const char* key, std::uint64_t count);
// `count` bits from the byte string `key`, whose size must be (count + 7) / 8
// with the padding bits 0.
std::vector<bool> readBits(const FieldReader& section, const char* key, std::uint64_t count);

} // namespace sf::io
