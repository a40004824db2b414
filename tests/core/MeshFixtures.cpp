#include "MeshFixtures.h"

#include <QDataStream>
#include <QFile>
#include <QStringList>
#include <array>
#include <cstring>

namespace sf::test {
namespace {

// Unit cube corners and outward-facing triangles (counter-clockwise seen from outside).
constexpr std::array<std::array<float, 3>, 8> kCorners = {
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
constexpr std::array<std::array<int, 4>, 6> kQuads = {
    {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}}};

std::array<std::array<int, 3>, 12> cubeTriangles() {
    std::array<std::array<int, 3>, 12> tris{};
    for (int q = 0; q < 6; ++q) {
        tris[2 * q] = {kQuads[q][0], kQuads[q][1], kQuads[q][2]};
        tris[2 * q + 1] = {kQuads[q][0], kQuads[q][2], kQuads[q][3]};
    }
    return tris;
}

QByteArray corner(int i) {
    return QByteArray::number(kCorners[i][0]) + " " + QByteArray::number(kCorners[i][1]) + " " +
           QByteArray::number(kCorners[i][2]);
}

} // namespace

bool writeFile(const QString& path, const QByteArray& data) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(data) == data.size();
}

QByteArray cubeObj() {
    QByteArray out = "# unit cube, one normal per face\n";
    for (int q = 0; q < 6; ++q)
        for (int k = 0; k < 4; ++k)
            out += "v " + corner(kQuads[q][k]) + "\n";
    out += "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 0 1 0\nvn 1 0 0\nvn -1 0 0\n";
    for (int q = 0; q < 6; ++q) {
        const int b = 4 * q + 1;
        out += QByteArray("f ") + QByteArray::number(b) + "//" + QByteArray::number(q + 1) + " " +
               QByteArray::number(b + 1) + "//" + QByteArray::number(q + 1) + " " +
               QByteArray::number(b + 2) + "//" + QByteArray::number(q + 1) + " " +
               QByteArray::number(b + 3) + "//" + QByteArray::number(q + 1) + "\n";
    }
    return out;
}

QByteArray cubeStlAscii() {
    QByteArray out = "solid cube\n";
    for (const auto& t : cubeTriangles()) {
        out += "facet normal 0 0 0\n outer loop\n";
        for (int v : t)
            out += "  vertex " + corner(v) + "\n";
        out += " endloop\nendfacet\n";
    }
    return out + "endsolid cube\n";
}

QByteArray stlBinary(int triangles, float firstCoordinate, float scale, float offset) {
    QByteArray out(80, ' ');
    out.replace(0, 10, "binary stl");
    QDataStream s(&out, QIODevice::Append);
    s.setByteOrder(QDataStream::LittleEndian);
    s.setFloatingPointPrecision(QDataStream::SinglePrecision);
    s << quint32(triangles);
    const auto tris = cubeTriangles();
    for (int f = 0; f < triangles; ++f) {
        s << 0.f << 0.f << 0.f;
        for (int v : tris[f % 12])
            for (int c = 0; c < 3; ++c)
                s << ((f == 0 && v == tris[0][0] && c == 0) ? firstCoordinate
                                                            : kCorners[v][c] * scale + offset);
        s << quint16(0);
    }
    return out;
}

QByteArray cubeStlBinary() {
    return stlBinary(12, 0.f, 1.f, 0.f);
}

QByteArray cubePlyAscii() {
    QByteArray out = "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
                     "property float z\nelement face 6\nproperty list uchar int vertex_indices\n"
                     "end_header\n";
    for (int i = 0; i < 8; ++i)
        out += corner(i) + "\n";
    for (const auto& q : kQuads)
        out += "4 " + QByteArray::number(q[0]) + " " + QByteArray::number(q[1]) + " " +
               QByteArray::number(q[2]) + " " + QByteArray::number(q[3]) + "\n";
    return out;
}

QByteArray cubePlyBinary() {
    QByteArray out = "ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\n"
                     "property float y\nproperty float z\nelement face 12\n"
                     "property list uchar int vertex_indices\nend_header\n";
    QDataStream s(&out, QIODevice::Append);
    s.setByteOrder(QDataStream::LittleEndian);
    s.setFloatingPointPrecision(QDataStream::SinglePrecision);
    for (const auto& c : kCorners)
        s << c[0] << c[1] << c[2];
    for (const auto& t : cubeTriangles())
        s << quint8(3) << qint32(t[0]) << qint32(t[1]) << qint32(t[2]);
    return out;
}

QByteArray plyThatAbortsAssimp() {
    // A zero byte slipped in before the first face's corner count: the reader
    // makes a face with no corners and its triangulation step asserts.
    QByteArray ply = cubePlyBinary();
    ply.insert(ply.indexOf("end_header\n") + 11 + 8 * 12, '\0');
    return ply;
}

QByteArray cubeOff() {
    QByteArray out = "OFF\n8 12 0\n";
    for (int i = 0; i < 8; ++i)
        out += corner(i) + "\n";
    for (const auto& t : cubeTriangles())
        out += "3 " + QByteArray::number(t[0]) + " " + QByteArray::number(t[1]) + " " +
               QByteArray::number(t[2]) + "\n";
    return out;
}

QByteArray cubeGltf() {
    QByteArray buffer;
    for (const auto& c : kCorners)
        buffer.append(reinterpret_cast<const char*>(c.data()), 12);
    for (const auto& t : cubeTriangles())
        for (int v : t) {
            const quint16 i = static_cast<quint16>(v);
            buffer.append(reinterpret_cast<const char*>(&i), 2);
        }
    const QByteArray uri = "data:application/octet-stream;base64," + buffer.toBase64();
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"mode":4}]}],
"buffers":[{"byteLength":168,"uri":")" +
           uri + R"("}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":96,"target":34962},
               {"buffer":0,"byteOffset":96,"byteLength":72,"target":34963}],
"accessors":[{"bufferView":0,"componentType":5126,"count":8,"type":"VEC3","min":[0,0,0],"max":[1,1,1]},
             {"bufferView":1,"componentType":5123,"count":36,"type":"SCALAR"}]})";
}

QByteArray cubeCollada() {
    return colladaBox(1, 1, 1, "Y_UP");
}

QByteArray colladaBox(double sx, double sy, double sz, const QByteArray& upAxis) {
    QList<double> xyz;
    for (int i = 0; i < 8; ++i)
        xyz << sx * kCorners[i][0] << sy * kCorners[i][1] << sz * kCorners[i][2];
    QList<int> triangles;
    for (const auto& t : cubeTriangles())
        triangles << t[0] << t[1] << t[2];
    return colladaMesh(xyz, triangles, upAxis);
}

QByteArray colladaMesh(const QList<double>& xyz, const QList<int>& triangles,
                       const QByteArray& upAxis) {
    QByteArray positions, indices;
    for (double c : xyz)
        positions += QByteArray::number(c, 'g', 17) + " ";
    for (int v : triangles)
        indices += QByteArray::number(v) + " ";
    const QByteArray counts[3] = {QByteArray::number(xyz.size()),
                                  QByteArray::number(xyz.size() / 3),
                                  QByteArray::number(triangles.size() / 3)};
    return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
 <asset><unit name="meter" meter="1"/>)" +
           (upAxis.isEmpty() ? QByteArray() : "<up_axis>" + upAxis + "</up_axis>") +
           R"(</asset>
 <library_geometries><geometry id="cube" name="cube"><mesh>
  <source id="cube-pos"><float_array id="cube-pos-array" count=")" + counts[0] + R"(">)" +
           positions + R"(</float_array>
   <technique_common><accessor source="#cube-pos-array" count=")" + counts[1] + R"(" stride="3">
    <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
   </accessor></technique_common></source>
  <vertices id="cube-vtx"><input semantic="POSITION" source="#cube-pos"/></vertices>
  <triangles count=")" + counts[2] +
           R"("><input semantic="VERTEX" source="#cube-vtx" offset="0"/><p>)" +
           indices + R"(</p></triangles>
 </mesh></geometry></library_geometries>
 <library_visual_scenes><visual_scene id="scene"><node id="n"><instance_geometry url="#cube"/></node>
 </visual_scene></library_visual_scenes>
 <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
}

} // namespace sf::test
