#include "io/MeshBytes.h"

#include "io/CborFields.h"

#include <QLatin1StringView>
#include <QtEndian>
#include <climits>
#include <cmath>

namespace sf::io {

namespace {

// The loader's and the saver's complaints, worded once.
std::string nonFinite(std::size_t vertex) {
    return "vertex " + std::to_string(vertex) + " has a coordinate that is not a finite number";
}

std::string badIndex(std::size_t triangle, std::int64_t vertex, std::uint64_t vertexCount) {
    return "triangle " + std::to_string(triangle) + " refers to vertex " + std::to_string(vertex) +
           ", but there are " + std::to_string(vertexCount) + " vertices";
}

} // namespace

QByteArray packPositions(const std::vector<Eigen::Vector3d>& positions) {
    QByteArray bytes(qsizetype(positions.size() * kPositionBytes), Qt::Uninitialized);
    char* out = bytes.data();
    for (const Eigen::Vector3d& p : positions) {
        for (int k = 0; k < 3; ++k, out += sizeof(double))
            qToLittleEndian<double>(p[k], out);
    }
    return bytes;
}

QByteArray packTriangles(const std::vector<std::array<int, 3>>& triangles) {
    QByteArray bytes(qsizetype(triangles.size() * kTriangleBytes), Qt::Uninitialized);
    char* out = bytes.data();
    for (const std::array<int, 3>& t : triangles) {
        for (int k = 0; k < 3; ++k, out += sizeof(quint32))
            qToLittleEndian<quint32>(quint32(t[k]), out);
    }
    return bytes;
}

std::vector<Eigen::Vector3d> unpackPositions(const QByteArray& bytes, const FieldReader& section) {
    std::vector<Eigen::Vector3d> positions(std::size_t(bytes.size()) / kPositionBytes);
    const char* in = bytes.constData();
    for (std::size_t i = 0; i < positions.size(); ++i) {
        for (int k = 0; k < 3; ++k, in += sizeof(double))
            positions[i][k] = qFromLittleEndian<double>(in);
        if (!positions[i].allFinite())
            section.fail(nonFinite(i));
    }
    return positions;
}

std::vector<std::array<int, 3>> unpackTriangles(const QByteArray& bytes, std::uint64_t vertexCount,
                                                const FieldReader& section) {
    std::vector<std::array<int, 3>> triangles(std::size_t(bytes.size()) / kTriangleBytes);
    const char* in = bytes.constData();
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        for (int k = 0; k < 3; ++k, in += sizeof(quint32)) {
            const quint32 v = qFromLittleEndian<quint32>(in);
            if (v >= vertexCount)
                section.fail(badIndex(t, v, vertexCount));
            triangles[t][k] = int(v);
        }
    }
    return triangles;
}

std::string meshProblem(const IndexedMesh& mesh) {
    const std::size_t n = mesh.positions.size();
    if (n > std::size_t(INT_MAX))
        return "more than " + std::to_string(INT_MAX) + " vertices";
    for (std::size_t i = 0; i < n; ++i) {
        if (!mesh.positions[i].allFinite())
            return nonFinite(i);
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        for (int v : mesh.triangles[t]) {
            if (v < 0 || std::size_t(v) >= n)
                return badIndex(t, v, n);
        }
    }
    return {};
}

void appendMeshFields(QCborStreamWriter& out, const IndexedMesh& mesh) {
    out.append(QLatin1StringView("vertex_count"));
    out.append(quint64(mesh.positions.size()));
    out.append(QLatin1StringView("triangle_count"));
    out.append(quint64(mesh.triangles.size()));
    out.append(QLatin1StringView("positions"));
    out.append(packPositions(mesh.positions));
    out.append(QLatin1StringView("triangles"));
    out.append(packTriangles(mesh.triangles));
}

IndexedMesh readMeshFields(const FieldReader& section) {
    // Indices are int in memory, so neither count may pass INT_MAX; that also
    // keeps the byte sizes below from overflowing.
    const std::uint64_t vertices = section.count("vertex_count", INT_MAX);
    const std::uint64_t triangles = section.count("triangle_count", INT_MAX);
    const QByteArray positionBytes = section.bytes("positions", vertices * kPositionBytes);
    const QByteArray triangleBytes = section.bytes("triangles", triangles * kTriangleBytes);
    IndexedMesh mesh;
    mesh.positions = unpackPositions(positionBytes, section);
    mesh.triangles = unpackTriangles(triangleBytes, vertices, section);
    return mesh;
}

} // namespace sf::io
