#pragma once
// The colour map of magnitudes (a value from 0 up, never negative): viridis
// (van der Walt and Smith, matplotlib 2015), sequential and perceptually even,
// its lightness rising from dark purple at 0 to yellow at the top, so that
// more always reads as lighter, also in grey print and to colour-blind eyes.
// A diverging map (white in the middle) would suggest a sign a magnitude does
// not have. One definition for the skin's heat map and its legend.

#include <array>

namespace sf::widgets {

// Red, green, blue in [0, 1] at `t` in [0, 1] (clamped).
std::array<double, 3> sequentialColour(double t);

} // namespace sf::widgets
