#include "mesh/TriangleGeometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace sf {

ClosestPoint closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0)
        return {a, {1, 0, 0}};
    const Eigen::Vector3d bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3)
        return {b, {0, 1, 0}};
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
        const double v = d1 / (d1 - d3);
        return {a + v * ab, {1 - v, v, 0}};
    }
    const Eigen::Vector3d cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6)
        return {c, {0, 0, 1}};
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
        const double w = d2 / (d2 - d6);
        return {a + w * ac, {1 - w, 0, w}};
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {b + w * (c - b), {0, 1 - w, w}};
    }
    const double denominator = va + vb + vc;
    if (!(denominator > 0.0)) // degenerate triangle: its nearest vertex
        return (p - a).squaredNorm() <= (p - b).squaredNorm() ? ClosestPoint{a, {1, 0, 0}}
                                                               : ClosestPoint{b, {0, 1, 0}};
    const double v = vb / denominator, w = vc / denominator;
    return {a + v * ab + w * ac, {1 - v - w, v, w}};
}

namespace {

// The signed area and first moment of the disc (radius r, at the origin)
// intersected with the triangle (origin, p, q), 2D. The segment pq splits into
// the part inside the disc (a triangle with the origin) and the parts outside
// (circular sectors).
struct Cut {
    double area = 0.0;
    Eigen::Vector2d moment = Eigen::Vector2d::Zero();
};

Cut sectorOrTriangle(const Eigen::Vector2d& p, const Eigen::Vector2d& q, double r) {
    auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
        return u.x() * v.y() - u.y() * v.x();
    };
    // Sector from direction u to v: area r^2 phi / 2; moment, the integral of
    // (x, y) over it, r^3 / 3 (sin phi1 - sin phi0, cos phi0 - cos phi1).
    auto sector = [&](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
        Cut cut;
        if (!(u.squaredNorm() > 0.0) || !(v.squaredNorm() > 0.0))
            return cut;
        const Eigen::Vector2d a = u.normalized(), b = v.normalized();
        cut.area = 0.5 * r * r * std::atan2(cross(u, v), u.dot(v));
        cut.moment = r * r * r / 3.0 * Eigen::Vector2d(b.y() - a.y(), a.x() - b.x());
        return cut;
    };
    auto triangle = [&](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
        const double area = 0.5 * cross(u, v);
        return Cut{area, area * (u + v) / 3.0};
    };
    auto plus = [](Cut x, const Cut& y) {
        x.area += y.area;
        x.moment += y.moment;
        return x;
    };
    const Eigen::Vector2d d = q - p;
    const double a = d.squaredNorm();
    if (!(a > 0.0))
        return {};
    // Where |p + t d| = r: t^2 a + 2 t (p.d) + |p|^2 - r^2 = 0.
    const double b = p.dot(d), c = p.squaredNorm() - r * r;
    const double disc = b * b - a * c;
    if (disc <= 0.0)
        return sector(p, q); // the line misses the disc
    const double s = std::sqrt(disc);
    const double t0 = std::clamp((-b - s) / a, 0.0, 1.0), t1 = std::clamp((-b + s) / a, 0.0, 1.0);
    // An end inside the disc has no sector beyond it.
    const Eigen::Vector2d e0 = t0 > 0.0 ? Eigen::Vector2d(p + t0 * d) : p;
    const Eigen::Vector2d e1 = t1 < 1.0 ? Eigen::Vector2d(p + t1 * d) : q;
    Cut cut = triangle(e0, e1);
    if (t0 > 0.0)
        cut = plus(sector(p, e0), cut);
    if (t1 < 1.0)
        cut = plus(cut, sector(e1, q));
    return cut;
}

} // namespace

DiscCut triangleDiscCut(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                        const Eigen::Vector3d& centre, double radius) {
    DiscCut result;
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double twiceArea = n.norm();
    if (!(twiceArea > 0.0)) { // no plane: nothing of it is inside
        result.centroid = centre;
        return result;
    }
    const Eigen::Vector3d unit = n / twiceArea;
    const Eigen::Vector3d onPlane = centre - (centre - a).dot(unit) * unit;
    result.centroid = onPlane;
    // The triangle wholly inside the disc: all of it.
    const double r2 = radius * radius;
    if (radius > 0.0 && (a - onPlane).squaredNorm() <= r2 && (b - onPlane).squaredNorm() <= r2 &&
        (c - onPlane).squaredNorm() <= r2) {
        result.area = 0.5 * twiceArea;
        result.centroid = (a + b + c) / 3.0;
        return result;
    }
    // An orthonormal frame of the plane, counter-clockwise for abc, the disc's centre at the origin.
    const Eigen::Vector3d e1 = (b - a).normalized(), e2 = unit.cross(e1);
    auto planar = [&](const Eigen::Vector3d& v) {
        const Eigen::Vector3d d = v - onPlane;
        return Eigen::Vector2d(d.dot(e1), d.dot(e2));
    };
    const Eigen::Vector2d pa = planar(a), pb = planar(b), pc = planar(c);
    // Barycentric weights of a point of the plane from the planar corners
    // (their signed areas are positive inside: the frame turns as abc does),
    // over twice the area from 3D, which a sliver's planar corners would lose
    // to cancellation.
    auto weightsOf = [&](const Eigen::Vector2d& q) {
        auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
            return u.x() * v.y() - u.y() * v.x();
        };
        const double u = cross(pb - q, pc - q) / twiceArea, v = cross(pc - q, pa - q) / twiceArea;
        return Eigen::Vector3d(u, v, 1.0 - u - v);
    };
    result.weights = weightsOf(Eigen::Vector2d::Zero());
    if (!(radius > 0.0))
        return result;
    Cut cut = sectorOrTriangle(pa, pb, radius);
    for (const Cut& more : {sectorOrTriangle(pb, pc, radius), sectorOrTriangle(pc, pa, radius)}) {
        cut.area += more.area;
        cut.moment += more.moment;
    }
    if (!(cut.area > 0.0))
        return result;
    result.area = std::min(cut.area, 0.5 * twiceArea);
    const Eigen::Vector2d c2 = cut.moment / cut.area;
    result.centroid = onPlane + c2.x() * e1 + c2.y() * e2;
    result.weights = weightsOf(c2);
    return result;
}

} // namespace sf
