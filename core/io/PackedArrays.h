#pragma once
// Numeric arrays of the stage sections as CBOR byte strings: little-endian
// float64, float32 or int32, so large arrays stay compact and doubles stay bit-exact.

#include <QByteArray>

#include <cstdint>
#include <string>
#include <vector>

namespace sf::io {

class FieldReader;

QByteArray packDoubles(const double* values, std::size_t count);
QByteArray packInts(const int* values, std::size_t count);
QByteArray packFloats(const float* values, std::size_t count);

// `count` values from the byte string `key` of `section`, which must hold
// exactly that many; doubles must be finite, ints within [min, max].
std::vector<double> readDoubles(const FieldReader& section, const char* key, std::uint64_t count);
std::vector<int> readInts(const FieldReader& section, const char* key, std::uint64_t count,
                          int min, int max);
std::vector<float> readFloats(const FieldReader& section, const char* key, std::uint64_t count);

} // namespace sf::io
