#pragma once
// What the accurate model adds, drawn over the coarse skin: the accurate skin sa
// as a translucent ghost, and a heat map of a per-vertex value (|sa - sc|) on the
// skin in the sequential map (its legend is the viewport's ColourLegend). Both
// follow the skin's topology; setSkin clears them.

#include <Eigen/Core>
#include <memory>
#include <vector>

class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderer;

namespace sf::widgets {

class DetailOverlay {
public:
    // `skin` and `skinMapper` are the viewport's skin; the ghost goes into `scene`.
    DetailOverlay(vtkRenderer* scene, vtkPolyData* skin, vtkPolyDataMapper* skinMapper);
    ~DetailOverlay();
    DetailOverlay(const DetailOverlay&) = delete;
    DetailOverlay& operator=(const DetailOverlay&) = delete;

    // False (nothing shown) when the count is not the skin's point count.
    bool setGhost(const std::vector<Eigen::Vector3d>& positions);
    // Values per skin vertex coloured from 0 to `maximum` (sequentialColour).
    bool setHeatMap(const std::vector<double>& values, double maximum);
    void clear();
    // Hides the heat map's colours (the skin's own show) without forgetting them.
    void setHeatMapVisible(bool visible);
    bool ghostShown() const;
    bool heatMapShown() const;

private:
    struct Parts;
    std::unique_ptr<Parts> p;
};

} // namespace sf::widgets
