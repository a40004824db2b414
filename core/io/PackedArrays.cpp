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
