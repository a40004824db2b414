#pragma once
// The coarse hex grid over the skin: the unique edges of its cells as lines and its fixed
// nodes as round dots. Each is drawn twice: depth-tested in the scene, and faintly in a
// renderer layered on top, so that the parts inside the (opaque) skin still show through it.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

class vtkRenderer;

namespace sf {
struct HexGrid;
}

namespace sf::widgets {

// Every edge of the grid's cells once (neighbours share theirs), as node indices, lower first.
std::vector<std::array<int, 2>> uniqueCellEdges(const HexGrid& grid);

class GridOverlay {
public:
    // How its edges are drawn: colour, width in logical pixels, and the opacity of the
    // parts seen through the skin.
    struct Look {
        std::array<double, 3> colour;
        double lineWidth;
        double xrayOpacity;
    };
    static const Look kCoarse;            // light cyan
    static const Look kAccurate;          // thin, faint white: the fine lattice inside
    static const Look kStiffnessRegions;  // magenta, wider: cells of their own modulus

    // Adds its (hidden) actors to `scene` and to `xray`, the renderer layered on top of it.
    GridOverlay(vtkRenderer* scene, vtkRenderer* xray, const Look& look = kCoarse);
    ~GridOverlay();
    GridOverlay(const GridOverlay&) = delete;
    GridOverlay& operator=(const GridOverlay&) = delete;

    // Fixed node indices outside the grid are ignored.
    void set(const HexGrid& grid, const std::vector<int>& fixedNodes);
    void clear();
    bool loaded() const;
    void setVisible(bool visible);
    bool shown() const; // loaded and visible
    void setFixedNodesVisible(bool visible);
    // Larger yellow dots on `nodes` (a selected support's), until the next set or clear.
    void highlightNodes(const std::vector<int>& nodes);
    int highlightedCount() const;
    // The nodes as drawn (3 x nodes), for framing the view.
    Eigen::Matrix3Xd nodePositions() const;
    // Writes `positions` (x, y, z per node) into the points VTK already has. False, and
    // nothing moves, unless there are three per node.
    bool moveNodes(const Eigen::VectorXd& positions);
    // Line width and dot size are in logical pixels; this scales them to device pixels.
    void setPixelRatio(double ratio);

private:
    struct Parts;
    void updateVisibility();

    std::unique_ptr<Parts> p;
};

} // namespace sf::widgets
