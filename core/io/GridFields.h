#pragma once
// CBOR fields that more than one section of the project file writes: vectors,
// hexahedral grids and their voxeliser options, and the way a stage's own
// validation is reported as a malformed section.

#include "common/Error.h"
#include "io/CborFields.h"
#include "mesh/HexGrid.h"
#include "mesh/Voxeliser.h"

#include <QCborMap>
#include <QCborStreamWriter>

namespace sf::io {

Eigen::Vector3d readVector3(const FieldReader& section, const char* key);
QCborMap xyz(const Eigen::Vector3d& v);
// Writes `map` as the section's value.
void write(QCborStreamWriter& out, const QCborMap& map);

QCborMap gridOptionsMap(const HexGridOptions& options);
HexGridOptions readGridOptions(const FieldReader& section);
// The grid exactly (nodes as doubles), checked for indices in range.
QCborMap gridMap(const HexGrid& grid);
HexGrid readGrid(const FieldReader& section);

// Runs `check` (a stage's validate()); an InvalidParameter becomes a malformed section.
template <typename F>
void validated(const FieldReader& section, F&& check) {
    try {
        check();
    } catch (const InvalidParameter& e) {
        section.fail(e.what());
    }
}

} // namespace sf::io
