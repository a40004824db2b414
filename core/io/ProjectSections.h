#pragma once
// The payload's sections and how each maps onto the Project. A later stage adds
// its section to the table in ProjectSections.cpp; docs/project-format.md says
// which additions keep old files and old readers working.

#include "project/Project.h"

#include <QCborMap>
#include <QCborStreamWriter>
#include <string>

namespace sf::io {

void encodeProject(const Project& project, QCborStreamWriter& out);

// About the size of the encoded payload, to reserve the file's buffer at once.
qsizetype payloadSizeHint(const Project& project);

// What the trained data takes in the file: the encoded bytes of the
// "examples" and "stamps" sections.
qsizetype trainedDataBytes(const Project& project);

// Throws PayloadError for a missing required section, a wrongly typed or
// inconsistent field, or an unknown section that is not marked optional.
Project decodeProject(const QCborMap& payload);

// Why `project` could not be saved so that it opens again; empty when it can.
std::string unsavableReason(const Project& project);

} // namespace sf::io
