#include "io/Envelope.h"

#include "io/PayloadError.h"
#include "io/ProjectFile.h"

#include <QCryptographicHash>
#include <QtEndian>
#include <algorithm>
#include <string>

namespace sf::io {

namespace {

// "\r\n" makes a text-mode transfer that rewrites line ends fail the signature.
constexpr QByteArrayView kSignature = "SFPROJ\r\n";
constexpr qsizetype kVersionOffset = 8;
constexpr qsizetype kLengthOffset = 16;
constexpr qint64 kFramingSize = kHeaderSize + kChecksumSize;

// BLAKE2b-256 rather than SHA-256: as strong, and with Qt's implementations
// 2.7 times faster (500 against 180 MB/s here), which a large project feels on
// every save and open. `b2sum -l 256` computes it too.
QByteArray checksum(QByteArrayView headerAndPayload) {
    return QCryptographicHash::hash(headerAndPayload, QCryptographicHash::Blake2b_256);
}

void checkSignature(QByteArrayView head) {
    if (head.isEmpty())
        throw PayloadError("the file is empty, not a StampForge project");
    const qsizetype n = std::min(head.size(), kSignature.size());
    if (head.first(n) != kSignature.first(n))
        throw PayloadError("not a StampForge project (the file does not start with the .sfproj "
                           "signature)");
    if (head.size() < kHeaderSize)
        throw PayloadError("truncated: the file has " + std::to_string(head.size()) +
                           " bytes, less than the " + std::to_string(kHeaderSize) + "-byte header");
}

void checkVersion(std::uint32_t version) {
    if (version == 0)
        throw PayloadError("invalid format version 0");
    if (version > kProjectFormatVersion)
        throw PayloadError("written by a newer StampForge (format " + std::to_string(version) +
                           ", this build reads up to " + std::to_string(kProjectFormatVersion) +
                           ")");
}

} // namespace

QByteArray startFile(qsizetype payloadSizeHint) {
    QByteArray file(kHeaderSize, '\0');
    file.reserve(kHeaderSize + payloadSizeHint + kChecksumSize);
    file.replace(0, kSignature.size(), kSignature);
    qToLittleEndian<quint32>(kProjectFormatVersion, file.data() + kVersionOffset);
    return file;
}

void finishFile(QByteArray& file) {
    qToLittleEndian<quint64>(quint64(file.size() - kHeaderSize), file.data() + kLengthOffset);
    file += checksum(file);
}

qsizetype checkHeader(QByteArrayView head, qint64 fileSize) {
    checkSignature(head);
    checkVersion(qFromLittleEndian<quint32>(head.data() + kVersionOffset));
    // The reserved word (offset 12) is deliberately not checked: see the format notes.
    const quint64 announced = qFromLittleEndian<quint64>(head.data() + kLengthOffset);
    const quint64 available = quint64(std::max<qint64>(fileSize - kFramingSize, 0));
    if (fileSize < kFramingSize || announced > available)
        throw PayloadError("truncated: the header announces a payload of " +
                           std::to_string(announced) + " bytes, the file holds " +
                           std::to_string(available));
    if (announced < available)
        throw PayloadError("corrupt: " + std::to_string(available - announced) +
                           " bytes of unexpected data after the checksum");
    return qsizetype(announced);
}

QByteArray verifiedPayload(const QByteArray& file) {
    const qsizetype payloadLength = checkHeader(file, file.size());
    const QByteArrayView covered = QByteArrayView(file).first(kHeaderSize + payloadLength);
    if (checksum(covered) != QByteArrayView(file).sliced(covered.size()))
        throw PayloadError("checksum mismatch: the file is corrupt");
    return QByteArray::fromRawData(file.constData() + kHeaderSize, payloadLength);
}

} // namespace sf::io
