#include "viewport/SkinGeometry.h"

#include "mesh/IndexedMesh.h"

#include <algorithm>
#include <cassert>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace sf::widgets {

namespace {

bool validTriangle(const std::array<int, 3>& t, int pointCount) {
    return std::all_of(t.begin(), t.end(), [&](int i) { return i >= 0 && i < pointCount; });
}

SkinTopology validTriangles(const IndexedMesh& mesh) {
    SkinTopology topology;
    const int pointCount = static_cast<int>(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        if (!validTriangle(mesh.triangles[i], pointCount))
            continue;
        topology.triangles.push_back(mesh.triangles[i]);
        topology.cellTriangle.push_back(static_cast<int>(i));
    }
    topology.normalSums.resize(mesh.positions.size());
    return topology;
}

// Area-weighted vertex normals: smooth shading without vtkPolyDataNormals (FiltersCore)
// and without splitting vertices, so point ids stay those of the IndexedMesh. `normals`
// already has one tuple per point.
void writeVertexNormals(const std::vector<Eigen::Vector3d>& positions, SkinTopology& topology,
                        vtkFloatArray* normals) {
    std::vector<Eigen::Vector3d>& sum = topology.normalSums;
    std::fill(sum.begin(), sum.end(), Eigen::Vector3d::Zero());
    for (const std::array<int, 3>& t : topology.triangles) {
        const Eigen::Vector3d& a = positions[t[0]];
        const Eigen::Vector3d n = (positions[t[1]] - a).cross(positions[t[2]] - a);
        for (int i : t)
            sum[i] += n;
    }
    for (std::size_t i = 0; i < sum.size(); ++i) {
        const double length = sum[i].norm();
        const Eigen::Vector3f n = length > 0.0 ? Eigen::Vector3f((sum[i] / length).cast<float>())
                                               : Eigen::Vector3f::UnitZ();
        normals->SetTypedTuple(static_cast<vtkIdType>(i), n.data());
    }
}

vtkSmartPointer<vtkPoints> makePoints(const IndexedMesh& mesh) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    // Doubles, so that skinPositions can map them as they are.
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.positions.size()));
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const Eigen::Vector3d& p = mesh.positions[i];
        points->SetPoint(static_cast<vtkIdType>(i), p.x(), p.y(), p.z());
    }
    return points;
}

vtkSmartPointer<vtkCellArray> makeTriangles(const SkinTopology& topology) {
    vtkNew<vtkIdTypeArray> offsets;
    vtkNew<vtkIdTypeArray> connectivity;
    const auto count = static_cast<vtkIdType>(topology.triangles.size());
    offsets->SetNumberOfValues(count + 1);
    connectivity->SetNumberOfValues(3 * count);
    for (vtkIdType c = 0; c <= count; ++c)
        offsets->SetValue(c, 3 * c);
    for (vtkIdType c = 0; c < count; ++c)
        for (int k = 0; k < 3; ++k)
            connectivity->SetValue(3 * c + k, topology.triangles[c][k]);
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    cells->SetData(offsets, connectivity);
    return cells;
}

} // namespace

SkinTopology writeSkinGeometry(const IndexedMesh& mesh, vtkPolyData* skin) {
    SkinTopology topology = validTriangles(mesh);
    vtkNew<vtkFloatArray> normals;
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(static_cast<vtkIdType>(mesh.positions.size()));
    writeVertexNormals(mesh.positions, topology, normals);
    skin->Initialize();
    skin->SetPoints(makePoints(mesh));
    skin->SetPolys(makeTriangles(topology));
    skin->GetPointData()->SetNormals(normals);
    return topology;
}

bool moveSkinPoints(const std::vector<Eigen::Vector3d>& positions, vtkPolyData* skin,
                    SkinTopology& topology) {
    vtkPoints* points = skin->GetPoints();
    auto* normals = vtkFloatArray::SafeDownCast(skin->GetPointData()->GetNormals());
    if (points == nullptr || normals == nullptr ||
        positions.size() != static_cast<std::size_t>(points->GetNumberOfPoints()))
        return false;
    auto* data = vtkDoubleArray::SafeDownCast(points->GetData());
    assert(data != nullptr);
    double* xyz = data->GetPointer(0);
    for (const Eigen::Vector3d& p : positions)
        xyz = std::copy_n(p.data(), 3, xyz);
    writeVertexNormals(positions, topology, normals);
    // The mapper re-uploads, and the bounds are recomputed, when these modification times move.
    data->Modified();
    points->Modified();
    normals->Modified();
    return true;
}

Eigen::Map<const Eigen::Matrix3Xd> skinPositions(vtkPolyData* skin) {
    // x, y, z interleaved in one array of doubles: the layout of a column-major Matrix3Xd.
    auto* data = vtkDoubleArray::SafeDownCast(skin->GetPoints()->GetData());
    assert(data != nullptr && data->GetNumberOfComponents() == 3);
    return {data->GetPointer(0), 3, data->GetNumberOfTuples()};
}

Eigen::AlignedBox3d skinBounds(vtkPolyData* skin) {
    double b[6];
    skin->GetBounds(b);
    return {Eigen::Vector3d(b[0], b[2], b[4]), Eigen::Vector3d(b[1], b[3], b[5])};
}

} // namespace sf::widgets
