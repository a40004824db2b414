#pragma once
// What the accurate model adds, drawn over the coarse skin: the accurate skin sa
// as a translucent ghost, and a heat map of a per-vertex value (|sa - sc|) on the
// skin with a colour bar. Both follow the skin's topology; setSkin clears them.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderer;

namespace sf::widgets {

class DetailOverlay {
public:
    // `skin` and `skinMapper` are the viewport's skin; the ghost and the colour bar
    // go into `scene`.
    DetailOverlay(vtkRenderer* scene, vtkPolyData* skin, vtkPolyDataMapper* skinMapper);
    ~DetailOverlay();
    DetailOverlay(const DetailOverlay&) = delete;
    DetailOverlay& operator=(const DetailOverlay&) = delete;

    // False (nothing shown) when the count is not the skin's point count.
    bool setGhost(const std::vector<Eigen::Vector3d>& positions);
    // Values per skin vertex coloured from 0 to `maximum` (blue to red).
    bool setHeatMap(const std::vector<double>& values, double maximum, const std::string& title);
    void clear();
    bool ghostShown() const;
    bool heatMapShown() const;

private:
    struct Parts;
    std::unique_ptr<Parts> p;
};

} // namespace sf::widgets
