#pragma once
// The documented .sfproj envelope, rebuilt independently of core/io so that the
// tests can write files with any payload (malformed ones included) and a
// correct checksum: signature, version, reserved, length, payload, BLAKE2b-256.

#include <QByteArray>
#include <QCborMap>
#include <QCborValue>
#include <QCryptographicHash>
#include <QtEndian>

namespace sf::test {

constexpr qsizetype kHeaderSize = 24;
constexpr qsizetype kChecksumSize = 32;

inline QByteArray frame(const QByteArray& payload, quint32 version = 1) {
    QByteArray file("SFPROJ\r\n");
    file.resize(kHeaderSize, '\0');
    qToLittleEndian<quint32>(version, file.data() + 8);
    qToLittleEndian<quint64>(quint64(payload.size()), file.data() + 16);
    file += payload;
    return file + QCryptographicHash::hash(file, QCryptographicHash::Blake2b_256);
}

inline QCborMap payloadOf(const QByteArray& file) {
    const QByteArray payload = file.mid(kHeaderSize, file.size() - kHeaderSize - kChecksumSize);
    return QCborValue::fromCbor(payload).toMap();
}

} // namespace sf::test
