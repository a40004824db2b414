#pragma once
// The .sfproj file: one self-contained, versioned, checksummed file per project.
// The interface is Qt-free so that callers need not see QtCore; the format is in
// docs/project-format.md.

#include "project/Project.h"

#include <cstdint>
#include <string>

namespace sf {

// Bumped only when an older reader would misread a file; new sections need no
// bump (docs/project-format.md, "Compatibility").
inline constexpr std::uint32_t kProjectFormatVersion = 1;

// Writes atomically: the previous file at `path` survives any crash, kill or full
// disk during the save. Throws ProjectFormatError (naming the file) on failure,
// and before touching the disk if the project would not load again (a position
// that is not finite, an index out of range, text that is not UTF-8).
void saveProject(const Project& project, const std::string& path);

// Throws ProjectFormatError naming the file and the reason (missing, truncated,
// checksum mismatch, wrong magic, newer version, malformed section).
Project loadProject(const std::string& path);

} // namespace sf
