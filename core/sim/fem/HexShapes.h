#pragma once
// Elements grouped by rest shape, their rest corners relative to corner 0 (a
// translation changes neither an element's stiffness nor its quadrature): what
// a model precomputes per element is computed and stored once per shape. Every
// cell of a voxel grid is the same cube, so there one entry serves all and
// stays in cache.

#include "sim/fem/HexElement.h"

#include <vector>

namespace sf {

// `Shape` is the model's per-shape data; it holds the shape's `HexNodes offsets`.
template <class Shape> class HexShapes {
public:
    // Gives the next element the shape of `offsets`: an earlier one equal to
    // round-off, else a new one, make(offsets). Elements are matched against
    // the first and the latest shape only: a voxel grid has one, and a general
    // mesh then costs one per element, never a search.
    template <class Make> void add(const HexNodes& offsets, Make make) {
        const double tolerance = 1e-12 * (1.0 + offsets.cwiseAbs().maxCoeff());
        for (std::size_t s : {std::size_t(0), shapes_.size() - 1})
            if (s < shapes_.size() &&
                (shapes_[s].offsets - offsets).cwiseAbs().maxCoeff() <= tolerance) {
                shapeOf_.push_back(int(s));
                return;
            }
        shapes_.push_back(make(offsets));
        shapeOf_.push_back(int(shapes_.size()) - 1);
    }

    int count() const { return int(shapes_.size()); }
    const Shape& ofElement(int e) const { return shapes_[std::size_t(shapeOf_[std::size_t(e)])]; }

private:
    std::vector<Shape> shapes_;
    std::vector<int> shapeOf_; // per element, in the order added
};

} // namespace sf
