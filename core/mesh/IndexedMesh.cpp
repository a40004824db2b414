#include "mesh/IndexedMesh.h"

namespace sf {

BoundingBox IndexedMesh::bounds() const {
    BoundingBox box;
    if (positions.empty())
        return box;
    box.min = box.max = positions.front();
    for (const Eigen::Vector3d& p : positions) {
        box.min = box.min.cwiseMin(p);
        box.max = box.max.cwiseMax(p);
    }
    return box;
}

} // namespace sf
