#pragma once
// The probe as the viewport shows it: a translucent sphere. Its geometry is a unit sphere
// built once; a pose only moves and scales the actor.

#include <Eigen/Core>
#include <memory>

class vtkRenderer;

namespace sf::widgets {

class ToolSphere {
public:
    // Adds its (hidden) actor to `scene`.
    explicit ToolSphere(vtkRenderer* scene);
    ~ToolSphere();
    ToolSphere(const ToolSphere&) = delete;
    ToolSphere& operator=(const ToolSphere&) = delete;

    // Hidden as well when `radius` is not positive.
    void set(const Eigen::Vector3d& centre, double radius, bool visible);

private:
    struct Parts;
    std::unique_ptr<Parts> p;
};

} // namespace sf::widgets
