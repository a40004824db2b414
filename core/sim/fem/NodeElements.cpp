#include "sim/fem/NodeElements.h"

namespace sf {

NodeElements::NodeElements(const std::vector<std::array<int, 8>>& elements, int nodeCount) {
    start_.assign(std::size_t(nodeCount) + 1, 0);
    for (const std::array<int, 8>& nodes : elements)
        for (int node : nodes)
            ++start_[std::size_t(node) + 1];
    for (std::size_t n = 0; n < std::size_t(nodeCount); ++n)
        start_[n + 1] += start_[n];
    elements_.resize(std::size_t(start_.back()));
    std::vector<int> next(start_.begin(), start_.end() - 1);
    for (std::size_t e = 0; e < elements.size(); ++e)
        for (int node : elements[e])
            elements_[std::size_t(next[std::size_t(node)]++)] = int(e);
}

} // namespace sf
