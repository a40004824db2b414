#include "mesh/SurfaceRegion.h"

#include "mesh/OutwardNormals.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace sf {
namespace {

// Comma-separated finite numbers, exactly `count` of them.
std::optional<std::vector<double>> numbers(std::string_view text, std::size_t count) {
    std::vector<double> out;
    std::string item;
    std::istringstream in{std::string(text)};
    while (std::getline(in, item, ',')) {
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v))
            return std::nullopt;
        out.push_back(v);
    }
    if (out.size() != count || (!text.empty() && text.back() == ','))
        return std::nullopt;
    return out;
}

std::string joined(std::initializer_list<double> values) {
    std::ostringstream out;
    out.precision(17);
    const char* separator = "";
    for (double v : values) {
        out << separator << v;
        separator = ",";
    }
    return out.str();
}

} // namespace

std::optional<SurfaceRegion> parseSurfaceRegion(std::string_view text, std::string& why) {
    SurfaceRegion region;
    if (text == "up")
        return region;
    if (text == "all") {
        region.kind = SurfaceRegion::Kind::All;
        return region;
    }
    if (text.substr(0, 4) == "box:") {
        const auto v = numbers(text.substr(4), 6);
        if (!v) {
            why = "a box is six numbers, X0,Y0,Z0,X1,Y1,Z1";
            return std::nullopt;
        }
        region.kind = SurfaceRegion::Kind::Box;
        region.box.min = Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
        region.box.max = Eigen::Vector3d((*v)[3], (*v)[4], (*v)[5]);
        if (!(region.box.min.array() <= region.box.max.array()).all()) {
            why = "the box's first corner must be below its second on every axis";
            return std::nullopt;
        }
        return region;
    }
    if (text.substr(0, 7) == "facing:") {
        const auto v = numbers(text.substr(7), 4);
        if (!v) {
            why = "facing is a direction and a cosine, NX,NY,NZ,COS";
            return std::nullopt;
        }
        const Eigen::Vector3d n((*v)[0], (*v)[1], (*v)[2]);
        if (!(n.norm() > 0.0) || !((*v)[3] >= -1.0 && (*v)[3] <= 1.0)) {
            why = "the direction must have a length and the cosine lie in [-1, 1]";
            return std::nullopt;
        }
        region.kind = SurfaceRegion::Kind::Facing;
        region.direction = n.normalized();
        region.cosine = (*v)[3];
        return region;
    }
    why = "not up, all, box:X0,Y0,Z0,X1,Y1,Z1 or facing:NX,NY,NZ,COS";
    return std::nullopt;
}

std::string formatSurfaceRegion(const SurfaceRegion& r) {
    switch (r.kind) {
    case SurfaceRegion::Kind::Up:
        return "up";
    case SurfaceRegion::Kind::All:
        return "all";
    case SurfaceRegion::Kind::Box:
        return "box:" + joined({r.box.min.x(), r.box.min.y(), r.box.min.z(), r.box.max.x(),
                                r.box.max.y(), r.box.max.z()});
    case SurfaceRegion::Kind::Facing:
        return "facing:" + joined({r.direction.x(), r.direction.y(), r.direction.z(), r.cosine});
    }
    return {};
}

bool regionContains(const SurfaceRegion& region, UpAxis up, const Eigen::Vector3d& point,
                    const Eigen::Vector3d& outwardNormal) {
    switch (region.kind) {
    case SurfaceRegion::Kind::All:
        return true;
    case SurfaceRegion::Kind::Box:
        return (point.array() >= region.box.min.array()).all() && (point.array() <= region.box.max.array()).all();
    case SurfaceRegion::Kind::Up:
        return !outwardNormal.isZero() && outwardNormal.dot(upVector(up)) >= region.cosine;
    case SurfaceRegion::Kind::Facing:
        return !outwardNormal.isZero() && outwardNormal.dot(region.direction) >= region.cosine;
    }
    return false;
}

std::vector<int> regionTriangles(const IndexedMesh& skin, UpAxis up, const SurfaceRegion& region) {
    const std::vector<Eigen::Vector3d> normals = outwardTriangleNormals(skin);
    std::vector<int> inside;
    for (std::size_t t = 0; t < skin.triangles.size(); ++t) {
        const auto& tri = skin.triangles[t];
        const Eigen::Vector3d centroid =
            (skin.positions[tri[0]] + skin.positions[tri[1]] + skin.positions[tri[2]]) / 3.0;
        if (regionContains(region, up, centroid, normals[t]))
            inside.push_back(int(t));
    }
    return inside;
}

} // namespace sf
