#pragma once
// Coloured polylines over the scene: probe paths (the selected trajectory's,
// a generator's preview, the one being trained) and the coverage glyphs (each
// example's tangent frame). Like the grid, each is drawn twice: depth-tested
// in the scene, and faintly in the renderer layered on top, so that a path
// that goes into the skin still shows where it goes.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

class vtkRenderer;

namespace sf::widgets {

struct LineStrip {
    std::vector<Eigen::Vector3d> points; // joined in order; fewer than two draw nothing
    std::array<unsigned char, 3> colour{255, 255, 255};
};

class LineOverlay {
public:
    // Adds its (hidden) actors to `scene` and `xray`. Width in logical pixels.
    LineOverlay(vtkRenderer* scene, vtkRenderer* xray, double lineWidth, double xrayOpacity);
    ~LineOverlay();
    LineOverlay(const LineOverlay&) = delete;
    LineOverlay& operator=(const LineOverlay&) = delete;

    // Replaces what is drawn; an empty list hides the overlay.
    void set(const std::vector<LineStrip>& strips);
    void clear();
    // The strips drawn (those with two points or more).
    int stripCount() const;
    void setPixelRatio(double ratio);

private:
    struct Parts;
    std::unique_ptr<Parts> p;
};

} // namespace sf::widgets
