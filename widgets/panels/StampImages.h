#pragma once
// A stamp drawn as an image of its normal displacement (the detail along the
// chart's normal, edits applied) on a diverging scale: blue in, white zero,
// red out (Moreland's cool-warm map), one scale shared by every thumbnail so
// that they compare; and the legend of that scale.

#include "train/Stamp.h"

#include <QColor>
#include <QImage>
#include <QPixmap>

namespace sf::widgets {

// t in [-1, 1]: -1 blue, 0 light grey-white, 1 red; clamped.
QColor divergingColour(double t);

// The largest |normal displacement| of the stamp's chart, edits applied.
double stampNormalExtent(const Stamp& stamp);

// `size` x `size` pixels, the chart's tangent x to the right and y up; `scale`
// (m) maps to the ends of the colour scale. A disabled stamp is drawn faded.
QImage stampImage(const Stamp& stamp, double scale, int size);

// A horizontal bar of the scale, `width` x `height`, labelled "-S" and "+S" in mm.
QPixmap divergingLegend(double scale, int width, int height);

} // namespace sf::widgets
