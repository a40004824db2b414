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

// Area-weighted vertex normals: smooth shading without vtkPolyDataNormals (FiltersCore)
// and without splitting vertices, so point ids stay those of the IndexedMesh.
void writeVertexNormals(const IndexedMesh& mesh, vtkFloatArray* normals) {
    std::vector<Eigen::Vector3d> sum(mesh.positions.size(), Eigen::Vector3d::Zero());
    const int pointCount = static_cast<int>(mesh.positions.size());
    for (const std::array<int, 3>& t : mesh.triangles) {
        if (!validTriangle(t, pointCount))
            continue;
        const Eigen::Vector3d& a = mesh.positions[t[0]];
        const Eigen::Vector3d n = (mesh.positions[t[1]] - a).cross(mesh.positions[t[2]] - a);
        for (int i : t)
            sum[i] += n;
    }
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(pointCount);
    for (int i = 0; i < pointCount; ++i) {
        const double length = sum[i].norm();
        const Eigen::Vector3d n =
            length > 0.0 ? Eigen::Vector3d(sum[i] / length) : Eigen::Vector3d::UnitZ();
        normals->SetTypedTuple(i, n.cast<float>().eval().data());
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

vtkSmartPointer<vtkCellArray> makeTriangles(const IndexedMesh& mesh) {
    vtkNew<vtkIdTypeArray> offsets;
    vtkNew<vtkIdTypeArray> connectivity;
    offsets->Allocate(static_cast<vtkIdType>(mesh.triangles.size() + 1));
    connectivity->Allocate(static_cast<vtkIdType>(3 * mesh.triangles.size()));
    offsets->InsertNextValue(0);
    const int pointCount = static_cast<int>(mesh.positions.size());
    for (const std::array<int, 3>& t : mesh.triangles) {
        if (!validTriangle(t, pointCount))
            continue;
        for (int i : t)
            connectivity->InsertNextValue(i);
        offsets->InsertNextValue(connectivity->GetNumberOfValues());
    }
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    cells->SetData(offsets, connectivity);
    return cells;
}

} // namespace

void writeSkinGeometry(const IndexedMesh& mesh, vtkPolyData* skin) {
    vtkNew<vtkFloatArray> normals;
    writeVertexNormals(mesh, normals);
    skin->Initialize();
    skin->SetPoints(makePoints(mesh));
    skin->SetPolys(makeTriangles(mesh));
    skin->GetPointData()->SetNormals(normals);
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
