#pragma once
// Replacing a file so that a crash, a kill or a full disk at any moment leaves
// either the complete old file or the complete new one.

#include <QByteArray>
#include <string>

namespace sf::io {

// Writes a temporary file beside `path` (QSaveFile, never the direct-write
// fallback), flushes it to disk, renames it over `path`, then syncs the folder
// so that the rename itself survives a power cut. Throws ProjectFormatError
// naming `path`; on failure the old file is untouched.
void writeFileAtomically(const std::string& path, const QByteArray& bytes);

} // namespace sf::io
