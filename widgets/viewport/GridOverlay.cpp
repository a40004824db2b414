#include "viewport/GridOverlay.h"

#include "mesh/HexGrid.h"

#include <algorithm>
#include <cassert>
#include <cstdlib>
#include <cstring>
#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace sf::widgets {

namespace {

// Warm red-orange: reads as "held in place" and stands out against both as well.
constexpr double kFixedColour[3] = {1.0, 0.34, 0.14};
// Bright yellow, larger: the nodes of the support selected in the panel.
constexpr double kHighlightColour[3] = {1.0, 0.92, 0.2};
// In logical pixels.
constexpr double kDotSize = 9.0;
constexpr double kHighlightSize = 13.0;
// Edges hidden by the skin show through it faintly. Hidden fixed nodes show as smaller
// opaque dots instead: translucent ones would let the x-ray edges (which meet at every node)
// streak across the visible dots; opaque ones hide them there, and keep their colour.
constexpr double kXrayDotSize = 5.0;

// The 12 edges of a hex as pairs of kHexCorners indices: corners one lattice step apart.
std::vector<std::array<int, 2>> hexEdgeCorners() {
    std::vector<std::array<int, 2>> edges;
    for (int a = 0; a < 8; ++a)
        for (int b = a + 1; b < 8; ++b) {
            int steps = 0;
            for (int k = 0; k < 3; ++k)
                steps += std::abs(kHexCorners[a][k] - kHexCorners[b][k]);
            if (steps == 1)
                edges.push_back({a, b});
        }
    return edges;
}

// Cells of `perCell` consecutive ids each.
vtkSmartPointer<vtkCellArray> makeCells(const std::vector<int>& ids, int perCell) {
    vtkNew<vtkIdTypeArray> offsets;
    vtkNew<vtkIdTypeArray> connectivity;
    const auto count = static_cast<vtkIdType>(ids.size()) / perCell;
    offsets->SetNumberOfValues(count + 1);
    for (vtkIdType c = 0; c <= count; ++c)
        offsets->SetValue(c, perCell * c);
    connectivity->SetNumberOfValues(perCell * count);
    for (vtkIdType i = 0; i < perCell * count; ++i)
        connectivity->SetValue(i, ids[static_cast<std::size_t>(i)]);
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    cells->SetData(offsets, connectivity);
    return cells;
}

std::vector<int> validFixedNodes(std::vector<int> fixed, int nodeCount) {
    std::erase_if(fixed, [&](int i) { return i < 0 || i >= nodeCount; });
    std::sort(fixed.begin(), fixed.end());
    fixed.erase(std::unique(fixed.begin(), fixed.end()), fixed.end());
    return fixed;
}

void styleLines(vtkProperty* property, const std::array<double, 3>& colour, double opacity) {
    property->SetColor(colour[0], colour[1], colour[2]);
    // Flat colour: lit lines without normals only get darker, and dimmer lines read worse.
    property->LightingOff();
    property->SetOpacity(opacity);
}

void styleDots(vtkProperty* property, const double (&colour)[3] = kFixedColour) {
    property->SetColor(colour[0], colour[1], colour[2]);
    property->RenderPointsAsSpheresOn();
    property->SetAmbient(0.35);
    property->SetDiffuse(0.75);
}

} // namespace

// Light cyan: far in hue from the clay skin and lighter than the blue-grey background.
const GridOverlay::Look GridOverlay::kCoarse{{0.42, 0.90, 0.98}, 1.5, 0.3};
// The accurate lattice is several times denser: thin and faint, so the coarse one reads over it.
const GridOverlay::Look GridOverlay::kAccurate{{0.92, 0.92, 0.92}, 1.0, 0.12};
// Magenta: apart from the cyan grid, the orange supports and the clay.
const GridOverlay::Look GridOverlay::kStiffnessRegions{{0.95, 0.25, 0.85}, 2.5, 0.55};

std::vector<std::array<int, 2>> uniqueCellEdges(const HexGrid& grid) {
    static const std::vector<std::array<int, 2>> corners = hexEdgeCorners();
    std::vector<std::array<int, 2>> edges;
    edges.reserve(corners.size() * grid.elements.size());
    for (const std::array<int, 8>& element : grid.elements)
        for (const auto& [a, b] : corners)
            edges.push_back({std::min(element[a], element[b]), std::max(element[a], element[b])});
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    return edges;
}

struct GridOverlay::Parts {
    // One set of points for the edges and the dots, so that a move writes them once.
    vtkNew<vtkPoints> nodes;
    vtkNew<vtkPolyData> edges;
    vtkNew<vtkPolyData> fixed;
    vtkNew<vtkPolyDataMapper> edgeMapper;
    vtkNew<vtkPolyDataMapper> fixedMapper;
    vtkNew<vtkActor> edgeActor;
    vtkNew<vtkActor> fixedActor;
    vtkNew<vtkActor> edgeXray;
    vtkNew<vtkActor> fixedXray;
    vtkNew<vtkPolyData> highlighted;
    vtkNew<vtkPolyDataMapper> highlightMapper;
    vtkNew<vtkActor> highlightActor;
    vtkNew<vtkActor> highlightXray;
    vtkIdType highlightedCount = 0;
    bool loaded = false;
    bool visible = true;
    bool fixedVisible = true;
    Look look;
};

GridOverlay::GridOverlay(vtkRenderer* scene, vtkRenderer* xray, const Look& look)
    : p(std::make_unique<Parts>()) {
    p->look = look;
    p->nodes->SetDataTypeToDouble(); // the layout moveNodes copies into
    p->edges->SetPoints(p->nodes);
    p->fixed->SetPoints(p->nodes);
    p->edgeMapper->SetInputData(p->edges);
    p->fixedMapper->SetInputData(p->fixed);
    p->edgeActor->SetMapper(p->edgeMapper);
    p->edgeXray->SetMapper(p->edgeMapper);
    p->fixedActor->SetMapper(p->fixedMapper);
    p->fixedXray->SetMapper(p->fixedMapper);
    styleLines(p->edgeActor->GetProperty(), look.colour, 1.0);
    styleLines(p->edgeXray->GetProperty(), look.colour, look.xrayOpacity);
    styleDots(p->fixedActor->GetProperty());
    styleDots(p->fixedXray->GetProperty());
    // The x-ray copies are not pickable: picks are meant for what is in the scene.
    p->edgeXray->PickableOff();
    p->fixedXray->PickableOff();
    p->highlighted->SetPoints(p->nodes);
    p->highlightMapper->SetInputData(p->highlighted);
    for (vtkActor* actor : {p->highlightActor.Get(), p->highlightXray.Get()}) {
        actor->SetMapper(p->highlightMapper);
        styleDots(actor->GetProperty(), kHighlightColour);
    }
    p->highlightXray->PickableOff();
    scene->AddActor(p->edgeActor);
    scene->AddActor(p->fixedActor);
    scene->AddActor(p->highlightActor);
    xray->AddActor(p->edgeXray);
    xray->AddActor(p->fixedXray);
    xray->AddActor(p->highlightXray);
    setPixelRatio(1.0);
    updateVisibility();
}

GridOverlay::~GridOverlay() = default;

void GridOverlay::set(const HexGrid& grid, const std::vector<int>& fixedNodes) {
    p->nodes->SetNumberOfPoints(grid.nodeCount());
    for (int i = 0; i < grid.nodeCount(); ++i)
        p->nodes->SetPoint(i, grid.nodes[i].data());
    p->nodes->Modified();
    std::vector<int> edgeIds;
    for (const auto& [a, b] : uniqueCellEdges(grid))
        edgeIds.insert(edgeIds.end(), {a, b});
    p->edges->SetLines(makeCells(edgeIds, 2));
    p->fixed->SetVerts(makeCells(validFixedNodes(fixedNodes, grid.nodeCount()), 1));
    p->highlighted->SetVerts(vtkNew<vtkCellArray>());
    p->highlightedCount = 0;
    p->loaded = !grid.empty();
    updateVisibility();
}

void GridOverlay::clear() {
    p->edges->SetLines(vtkNew<vtkCellArray>());
    p->fixed->SetVerts(vtkNew<vtkCellArray>());
    p->highlighted->SetVerts(vtkNew<vtkCellArray>());
    p->highlightedCount = 0;
    p->nodes->SetNumberOfPoints(0);
    p->nodes->Modified();
    p->loaded = false;
    updateVisibility();
}

bool GridOverlay::loaded() const {
    return p->loaded;
}

void GridOverlay::setVisible(bool visible) {
    p->visible = visible;
    updateVisibility();
}

void GridOverlay::highlightNodes(const std::vector<int>& nodes) {
    const std::vector<int> valid = validFixedNodes(nodes, int(p->nodes->GetNumberOfPoints()));
    p->highlighted->SetVerts(makeCells(valid, 1));
    p->highlightedCount = vtkIdType(valid.size());
    updateVisibility();
}

int GridOverlay::highlightedCount() const {
    return int(p->highlightedCount);
}

bool GridOverlay::shown() const {
    return p->loaded && p->visible;
}

void GridOverlay::setFixedNodesVisible(bool visible) {
    p->fixedVisible = visible;
    updateVisibility();
}

Eigen::Matrix3Xd GridOverlay::nodePositions() const {
    Eigen::Matrix3Xd nodes(3, p->nodes->GetNumberOfPoints());
    for (vtkIdType i = 0; i < p->nodes->GetNumberOfPoints(); ++i)
        p->nodes->GetPoint(i, nodes.col(i).data());
    return nodes;
}

bool GridOverlay::moveNodes(const Eigen::VectorXd& positions) {
    if (!p->loaded || positions.size() != 3 * p->nodes->GetNumberOfPoints())
        return false;
    auto* data = vtkDoubleArray::SafeDownCast(p->nodes->GetData());
    assert(data != nullptr);
    // x, y, z interleaved per node: the layout of `positions`, so one copy moves them all.
    std::memcpy(data->GetPointer(0), positions.data(), sizeof(double) * positions.size());
    data->Modified();
    p->nodes->Modified();
    return true;
}

void GridOverlay::setPixelRatio(double ratio) {
    for (vtkActor* actor : {p->edgeActor.Get(), p->edgeXray.Get()})
        actor->GetProperty()->SetLineWidth(static_cast<float>(p->look.lineWidth * ratio));
    p->fixedActor->GetProperty()->SetPointSize(static_cast<float>(kDotSize * ratio));
    p->fixedXray->GetProperty()->SetPointSize(static_cast<float>(kXrayDotSize * ratio));
    for (vtkActor* actor : {p->highlightActor.Get(), p->highlightXray.Get()})
        actor->GetProperty()->SetPointSize(static_cast<float>(kHighlightSize * ratio));
}

void GridOverlay::updateVisibility() {
    const bool on = p->loaded && p->visible;
    for (vtkActor* actor : {p->edgeActor.Get(), p->edgeXray.Get()})
        actor->SetVisibility(on);
    for (vtkActor* actor : {p->fixedActor.Get(), p->fixedXray.Get()})
        actor->SetVisibility(on && p->fixedVisible);
    for (vtkActor* actor : {p->highlightActor.Get(), p->highlightXray.Get()})
        actor->SetVisibility(on && p->highlightedCount > 0);
}

} // namespace sf::widgets
