#pragma once
// Point-triangle geometry for the probe's contact with the skin: the closest
// point of a triangle (with its barycentric weights, which carry a correction
// to the triangle's vertices) and the area of a triangle inside a disc in its
// plane (the touched area of a sphere cutting the triangle's plane).

#include <Eigen/Core>

namespace sf {

struct ClosestPoint {
    Eigen::Vector3d point;       // on the triangle
    Eigen::Vector3d barycentric; // weights of a, b, c: non-negative, sum 1
};

// Ericson, Real-Time Collision Detection, 5.1.5: the Voronoi region of p.
ClosestPoint closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c);

// The part of triangle abc inside the disc of `radius` about `centre`, all in
// the triangle's plane (centre is projected onto it): its area and centroid,
// and the centroid's barycentric weights in abc. Exact: the signed areas and
// first moments of the disc's intersections with the triangles (centre,
// edge), summed.
struct DiscCut {
    double area = 0.0;
    // In the plane; if area is 0, the centre projected onto it (the centre
    // itself for a triangle without a plane).
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    Eigen::Vector3d weights{1.0 / 3, 1.0 / 3, 1.0 / 3}; // of the centroid in a, b, c (a third each without a plane)
};
DiscCut triangleDiscCut(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                        const Eigen::Vector3d& centre, double radius);

} // namespace sf
