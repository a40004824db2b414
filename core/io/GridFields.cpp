#include "io/GridFields.h"

#include "io/MeshBytes.h"
#include "io/PackedArrays.h"

#include <QCborValue>
#include <climits>

namespace sf::io {

Eigen::Vector3d readVector3(const FieldReader& section, const char* key) {
    const FieldReader v = section.map(key, "vector '" + std::string(key) + "'");
    return {v.number("x"), v.number("y"), v.number("z")};
}

QCborMap xyz(const Eigen::Vector3d& v) {
    return QCborMap{{"x", v.x()}, {"y", v.y()}, {"z", v.z()}};
}

void write(QCborStreamWriter& out, const QCborMap& map) { QCborValue(map).toCbor(out); }

QCborMap gridOptionsMap(const HexGridOptions& o) {
    return QCborMap{{"cells_along_longest_axis", o.cellsAlongLongestAxis},
                    {"cell_size", o.cellSize},
                    {"keep_surface_cells", o.keepSurfaceCells},
                    {"drop_weak_connections", o.dropWeakConnections},
                    {"keep_largest_component", o.keepLargestComponent}};
}

HexGridOptions readGridOptions(const FieldReader& s) {
    HexGridOptions o;
    o.cellsAlongLongestAxis = int(s.count("cells_along_longest_axis", 1000000));
    o.cellSize = s.number("cell_size");
    o.keepSurfaceCells = s.flag("keep_surface_cells", true);
    o.dropWeakConnections = s.flag("drop_weak_connections", false);
    o.keepLargestComponent = s.flag("keep_largest_component", true);
    return o;
}

QCborMap gridMap(const HexGrid& g) {
    std::vector<int> cells, elements;
    for (const Eigen::Vector3i& c : g.cells)
        cells.insert(cells.end(), c.data(), c.data() + 3);
    for (const auto& e : g.elements)
        elements.insert(elements.end(), e.begin(), e.end());
    return QCborMap{{"origin", xyz(g.origin)},
                    {"cell_size", g.cellSize},
                    {"cell_counts", QCborMap{{"x", g.cellCounts.x()},
                                             {"y", g.cellCounts.y()},
                                             {"z", g.cellCounts.z()}}},
                    {"element_count", qint64(g.elements.size())},
                    {"node_count", qint64(g.nodes.size())},
                    {"cells", packInts(cells.data(), cells.size())},
                    {"elements", packInts(elements.data(), elements.size())},
                    {"nodes", packPositions(g.nodes)}};
}

HexGrid readGrid(const FieldReader& s) {
    HexGrid g;
    g.origin = readVector3(s, "origin");
    g.cellSize = s.number("cell_size");
    if (!(g.cellSize > 0.0))
        s.fail("the field 'cell_size' must be positive");
    const FieldReader counts = s.map("cell_counts", "map 'cell_counts'");
    for (int k = 0; k < 3; ++k)
        g.cellCounts[k] = int(counts.count(QString(QChar('x' + k)), 1 << 20));
    const std::uint64_t elements = s.count("element_count", INT_MAX / 8);
    const std::uint64_t nodes = s.count("node_count", INT_MAX / 3);
    const std::vector<int> cells = readInts(s, "cells", 3 * elements, 0, INT_MAX);
    const std::vector<int> corners = readInts(s, "elements", 8 * elements, 0, int(nodes) - 1);
    g.nodes = unpackPositions(s.bytes("nodes", nodes * kPositionBytes), s);
    for (std::size_t e = 0; e < elements; ++e) {
        g.cells.emplace_back(cells[3 * e], cells[3 * e + 1], cells[3 * e + 2]);
        if ((g.cells.back().array() >= g.cellCounts.array()).any())
            s.fail("element " + std::to_string(e) + " lies outside the lattice");
        std::array<int, 8> element;
        std::copy_n(corners.begin() + 8 * e, 8, element.begin());
        g.elements.push_back(element);
    }
    return g;
}

} // namespace sf::io
