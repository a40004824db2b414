#pragma once
// The toolbar's icons for StampForge's own tools, drawn (no image files, no
// image-format plugin), in the colours the viewport gives the same things:
// the probe's blue sphere, the fixed nodes' orange, the stiffness regions'
// magenta, the accurate ghost's green. File actions use the style's icons.

#include <QIcon>

namespace sf::gui {

QIcon probeIcon();
QIcon fixNodesIcon();
QIcon stiffnessIcon();
QIcon solveIcon();
QIcon fitIcon();

} // namespace sf::gui
