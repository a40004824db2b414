#include "io/AtomicFile.h"

#include "common/Error.h"

#include <QFileInfo>
#include <QSaveFile>
#include <cerrno>
#include <fcntl.h>
#include <system_error>
#include <unistd.h>

namespace sf::io {

namespace {

[[noreturn]] void fail(const std::string& path, const QString& reason) {
    throw ProjectFormatError(path, "cannot save: " + reason.toStdString());
}

// A rename is durable only once the folder holding the new entry is synced.
// Filesystems that cannot sync a folder say EINVAL; they get what they offer.
void syncFolder(const std::string& path) {
    const QString folder =
        QFileInfo(QFileInfo(QString::fromStdString(path)).canonicalFilePath()).absolutePath();
    const int fd =
        ::open(QFile::encodeName(folder).constData(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    int error = fd < 0 ? errno : 0;
    if (fd >= 0) {
        if (::fsync(fd) != 0 && errno != EINVAL)
            error = errno;
        ::close(fd);
    }
    if (error != 0)
        throw ProjectFormatError(path, "saved, but the folder could not be synced to disk: " +
                                           std::generic_category().message(error));
}

} // namespace

void writeFileAtomically(const std::string& path, const QByteArray& bytes) {
    QSaveFile file(QString::fromStdString(path));
    file.setDirectWriteFallback(false);
    if (!file.open(QIODevice::WriteOnly))
        fail(path, file.errorString());
    // The file engine reports an error only for a write that wrote nothing, so a
    // short write (the disk filling up) is followed by one that names the cause.
    for (qsizetype done = 0; done < bytes.size();) {
        const qint64 written = file.write(bytes.constData() + done, bytes.size() - done);
        if (written <= 0)
            fail(path, file.errorString());
        done += qsizetype(written);
    }
    // commit() flushes, fsyncs and renames; on any error it removes the temporary.
    if (!file.commit())
        fail(path, file.errorString());
    syncFolder(path);
}

} // namespace sf::io
