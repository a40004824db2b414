#pragma once
// Tiny mesh files written by the tests themselves, one per format, all of the
// same unit cube (8 corners, 12 triangles) so every importer can be checked alike.

#include <QByteArray>
#include <QList>
#include <QString>

namespace sf::test {

// Writes `data` to `path`; returns false on failure.
bool writeFile(const QString& path, const QByteArray& data);

QByteArray cubeObj();           // per-face normals: 24 distinct vertices before welding
QByteArray cubeStlAscii();
QByteArray cubeStlBinary();
QByteArray cubePlyAscii();      // quads, so triangulation is exercised
QByteArray cubePlyBinary();
QByteArray cubeOff();
QByteArray cubeGltf();          // glTF 2 with an embedded base64 buffer
QByteArray cubeCollada();       // declares Y_UP
// A box from the origin to (sx, sy, sz) declaring `upAxis` ("Z_UP", ...; empty: no
// <up_axis> element).
QByteArray colladaBox(double sx, double sy, double sz, const QByteArray& upAxis);
// Any triangle mesh as Collada: x, y, z per vertex, three vertex indices per triangle.
QByteArray colladaMesh(const QList<double>& xyz, const QList<int>& triangles,
                       const QByteArray& upAxis);

// A binary STL of the cube (scaled, offset) with `triangles` facets (12 per
// cube, repeated), whose very first coordinate is replaced by `firstCoordinate`.
QByteArray stlBinary(int triangles, float firstCoordinate, float scale, float offset);

// Files that Debian's assimp 5.2 cannot survive (found by mutating the above).
QByteArray plyThatAbortsAssimp();                       // SIGABRT in triangulation
inline QByteArray plyThatHangsAssimp() { return "ply\nformat ascii 1"; } // loops forever

} // namespace sf::test
