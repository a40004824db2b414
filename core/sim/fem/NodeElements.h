#pragma once
// The elements around each node of a hexahedral mesh, in compressed rows: built
// once from the element list, then read without allocating. The coarse model
// averages the rotations of a node's elements with it; the accurate model and
// the Hessian's colouring walk from a node to its neighbours through it.

#include <array>
#include <span>
#include <vector>

namespace sf {

class NodeElements {
public:
    NodeElements() = default; // empty(): not built yet
    NodeElements(const std::vector<std::array<int, 8>>& elements, int nodeCount);

    bool empty() const { return start_.empty(); }
    // The elements with `node` as a corner, in ascending order.
    std::span<const int> of(int node) const {
        const std::size_t n = std::size_t(node);
        return {elements_.data() + start_[n], elements_.data() + start_[n + 1]};
    }

private:
    std::vector<int> start_;    // node n's elements begin at start_[n]; nodeCount + 1 entries
    std::vector<int> elements_; // all nodes' elements, node by node
};

} // namespace sf
