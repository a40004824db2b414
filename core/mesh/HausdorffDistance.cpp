#include "mesh/HausdorffDistance.h"

#include "mesh/TriangleTree.h"

#include <algorithm>
#include <cmath>

namespace sf {

double directedHausdorffDistance(const IndexedMesh& from, const IndexedMesh& to) {
    const TriangleTree tree(to);
    double worst = 0.0;
    for (const Eigen::Vector3d& p : from.positions)
        worst = std::max(worst, tree.squaredDistance(p));
    return std::sqrt(worst);
}

double hausdorffDistance(const IndexedMesh& a, const IndexedMesh& b) {
    return std::max(directedHausdorffDistance(a, b), directedHausdorffDistance(b, a));
}

} // namespace sf
