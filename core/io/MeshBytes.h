#pragma once
// The skin's arrays as CBOR byte strings: positions as little-endian float64
// x, y, z per vertex, triangles as little-endian uint32 a, b, c per triangle.
// Packed arrays keep the file compact and the doubles bit-exact.

#include "mesh/IndexedMesh.h"

#include <QByteArray>
#include <QCborStreamWriter>
#include <cstdint>
#include <string>

namespace sf::io {

inline constexpr std::uint64_t kPositionBytes = 3 * sizeof(double);
inline constexpr std::uint64_t kTriangleBytes = 3 * sizeof(std::uint32_t);

QByteArray packPositions(const std::vector<Eigen::Vector3d>& positions);
QByteArray packTriangles(const std::vector<std::array<int, 3>>& triangles);

class FieldReader;

// Both fail through `section` for a non-finite coordinate or an index that is
// not below `vertexCount`. The byte counts are the caller's to have checked.
std::vector<Eigen::Vector3d> unpackPositions(const QByteArray& bytes, const FieldReader& section);
std::vector<std::array<int, 3>> unpackTriangles(const QByteArray& bytes, std::uint64_t vertexCount,
                                                const FieldReader& section);

// A mesh as four entries of the map being written: vertex_count, triangle_count,
// positions, triangles (the `skin` section's fields, docs/project-format.md).
void appendMeshFields(QCborStreamWriter& out, const IndexedMesh& mesh);
// Those four fields of `section`; fails through it for anything malformed.
IndexedMesh readMeshFields(const FieldReader& section);

// Why `mesh` would not load again (empty when it would): the loader's checks,
// run before saving so that a save never writes a file that cannot be opened.
std::string meshProblem(const IndexedMesh& mesh);

} // namespace sf::io
