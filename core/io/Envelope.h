#pragma once
// The envelope around the payload: a fixed 24-byte header (signature, format
// version, reserved word, payload length) before it and a BLAKE2b-256 checksum
// of header and payload after it. The layout is in docs/project-format.md.

#include <QByteArray>
#include <QByteArrayView>

namespace sf::io {

inline constexpr qsizetype kHeaderSize = 24;
inline constexpr qsizetype kChecksumSize = 32;

// A file of the current format version holding only the header, with room for
// a payload of about `payloadSizeHint` bytes: the caller appends the payload
// (through a QBuffer in append mode) and then calls finishFile().
QByteArray startFile(qsizetype payloadSizeHint);

// Records the payload's length in the header and appends the checksum.
void finishFile(QByteArray& file);

// Checks the header (the first bytes of a file of `fileSize` bytes, possibly
// fewer than kHeaderSize) and returns the payload length it announces, which is
// known to fit the file. Throws PayloadError.
qsizetype checkHeader(QByteArrayView head, qint64 fileSize);

// Checks the header and the checksum of a whole file and returns the payload, a
// view into `file`. Throws PayloadError.
QByteArray verifiedPayload(const QByteArray& file);

} // namespace sf::io
