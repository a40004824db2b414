#include "io/PackedArrays.h"

#include "io/CborFields.h"

#include <QtEndian>
#include <cmath>

namespace sf::io {

QByteArray packDoubles(const double* values, std::size_t count) {
    QByteArray bytes(qsizetype(count * sizeof(double)), Qt::Uninitialized);
    for (std::size_t i = 0; i < count; ++i)
        qToLittleEndian<double>(values[i], bytes.data() + i * sizeof(double));
    return bytes;
}

QByteArray packInts(const int* values, std::size_t count) {
    QByteArray bytes(qsizetype(count * sizeof(qint32)), Qt::Uninitialized);
    for (std::size_t i = 0; i < count; ++i)
        qToLittleEndian<qint32>(qint32(values[i]), bytes.data() + i * sizeof(qint32));
    return bytes;
}

QByteArray packFloats(const float* values, std::size_t count) {
    QByteArray bytes(qsizetype(count * sizeof(float)), Qt::Uninitialized);
    for (std::size_t i = 0; i < count; ++i)
        qToLittleEndian<float>(values[i], bytes.data() + i * sizeof(float));
    return bytes;
}

QByteArray packInt16s(const std::int16_t* values, std::size_t count) {
    QByteArray bytes(qsizetype(count * sizeof(qint16)), Qt::Uninitialized);
    for (std::size_t i = 0; i < count; ++i)
        qToLittleEndian<qint16>(values[i], bytes.data() + i * sizeof(qint16));
    return bytes;
}

QByteArray packBits(const std::vector<bool>& bits) {
    QByteArray bytes(qsizetype((bits.size() + 7) / 8), '\0');
    for (std::size_t i = 0; i < bits.size(); ++i)
        if (bits[i])
            bytes[qsizetype(i / 8)] = char(quint8(bytes[qsizetype(i / 8)]) | (1u << (i % 8)));
    return bytes;
}

std::vector<std::int16_t> readInt16s(const FieldReader& section, const char* key, std::uint64_t count) {
    const QByteArray bytes = section.bytes(key, count * sizeof(qint16));
    std::vector<std::int16_t> values(count);
    for (std::size_t i = 0; i < count; ++i) {
        values[i] = qFromLittleEndian<qint16>(bytes.constData() + i * sizeof(qint16));
        if (values[i] == -32768)
            section.fail(std::string("the field '") + key + "' holds -32768, outside [-32767, 32767]");
    }
    return values;
}

std::vector<bool> readBits(const FieldReader& section, const char* key, std::uint64_t count) {
    const QByteArray bytes = section.bytes(key, (count + 7) / 8);
    std::vector<bool> bits(count);
    for (std::size_t i = 0; i < count; ++i)
        bits[i] = (quint8(bytes[qsizetype(i / 8)]) >> (i % 8)) & 1u;
    if (count % 8 != 0 && (quint8(bytes.back()) >> (count % 8)) != 0)
        section.fail(std::string("the field '") + key + "' sets bits beyond its " + std::to_string(count));
    return bits;
}

std::vector<float> readFloats(const FieldReader& section, const char* key, std::uint64_t count) {
    const QByteArray bytes = section.bytes(key, count * sizeof(float));
    std::vector<float> values(count);
    for (std::size_t i = 0; i < count; ++i) {
        values[i] = qFromLittleEndian<float>(bytes.constData() + i * sizeof(float));
        if (!std::isfinite(values[i]))
            section.fail(std::string("the field '") + key + "' holds a value that is not finite");
    }
    return values;
}

std::vector<double> readDoubles(const FieldReader& section, const char* key, std::uint64_t count) {
    const QByteArray bytes = section.bytes(key, count * sizeof(double));
    std::vector<double> values(count);
    for (std::size_t i = 0; i < count; ++i) {
        values[i] = qFromLittleEndian<double>(bytes.constData() + i * sizeof(double));
        if (!std::isfinite(values[i]))
            section.fail(std::string("the field '") + key + "' holds a value that is not finite");
    }
    return values;
}

std::vector<int> readInts(const FieldReader& section, const char* key, std::uint64_t count,
                          int min, int max) {
    const QByteArray bytes = section.bytes(key, count * sizeof(qint32));
    std::vector<int> values(count);
    for (std::size_t i = 0; i < count; ++i) {
        values[i] = qFromLittleEndian<qint32>(bytes.constData() + i * sizeof(qint32));
        if (values[i] < min || values[i] > max)
            section.fail(std::string("the field '") + key + "' holds " +
                         std::to_string(values[i]) + ", outside [" + std::to_string(min) + ", " +
                         std::to_string(max) + "]");
    }
    return values;
}

} // namespace sf::io
