#include "io/ProjectFile.h"

#include "common/Error.h"
#include "io/AtomicFile.h"
#include "io/CborFields.h"
#include "io/Envelope.h"
#include "io/PayloadError.h"
#include "io/ProjectSections.h"

#include <QBuffer>
#include <QCborStreamWriter>
#include <QFile>
#include <QFileInfo>

namespace sf {

namespace {

// The whole file, read only once its header has shown it to be a project of a
// readable version whose announced length matches the real size: neither a
// corrupt length field nor a large stray file makes this allocate much.
QByteArray readProjectFile(const std::string& path) {
    const QFileInfo info(QString::fromStdString(path));
    if (!info.exists())
        throw ProjectFormatError(path, "the file does not exist");
    if (info.isDir())
        throw ProjectFormatError(path, "is a folder, not a project file");
    if (!info.isFile())
        throw ProjectFormatError(path, "is not a regular file");
    QFile file(info.filePath());
    if (!file.open(QIODevice::ReadOnly))
        throw ProjectFormatError(path, "cannot open: " + file.errorString().toStdString());
    const qsizetype payloadLength = io::checkHeader(file.peek(io::kHeaderSize), file.size());
    QByteArray bytes = file.read(io::kHeaderSize + payloadLength + io::kChecksumSize);
    if (file.error() != QFileDevice::NoError)
        throw ProjectFormatError(path, "cannot read: " + file.errorString().toStdString());
    return bytes;
}

} // namespace

void saveProject(const Project& project, const std::string& path) {
    if (const std::string reason = io::unsavableReason(project); !reason.empty())
        throw ProjectFormatError(path, "cannot save: " + reason);
    QByteArray file = io::startFile(io::payloadSizeHint(project));
    {
        // QCborStreamWriter(QByteArray*) overwrites from the start in Qt 6.4,
        // whatever its documentation says; a buffer in append mode appends.
        QBuffer buffer(&file);
        buffer.open(QIODevice::WriteOnly | QIODevice::Append);
        QCborStreamWriter payload(&buffer);
        io::encodeProject(project, payload);
    }
    io::finishFile(file);
    io::writeFileAtomically(path, file);
}

Project loadProject(const std::string& path) {
    try {
        const QByteArray file = readProjectFile(path);
        return io::decodeProject(io::decodePayloadMap(io::verifiedPayload(file)));
    } catch (const io::PayloadError& e) {
        throw ProjectFormatError(path, e.what());
    }
}

} // namespace sf
