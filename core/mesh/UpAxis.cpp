#include "mesh/UpAxis.h"

#include <cctype>

namespace sf {

int upComponent(UpAxis up) {
    return static_cast<int>(up) / 2;
}

double upSign(UpAxis up) {
    return static_cast<int>(up) % 2 == 0 ? 1.0 : -1.0;
}

Eigen::Vector3d upVector(UpAxis up) {
    return upSign(up) * Eigen::Vector3d::Unit(upComponent(up));
}

UpAxis upAxisAlong(int component, bool positive) {
    return static_cast<UpAxis>(2 * component + (positive ? 0 : 1));
}

double heightOf(const Eigen::Vector3d& p, UpAxis up) {
    return upSign(up) * p[upComponent(up)];
}

std::string formatUpAxis(UpAxis up) {
    return std::string(upSign(up) > 0 ? "+" : "-") + "xyz"[upComponent(up)];
}

std::optional<UpAxis> parseUpAxis(std::string_view text) {
    if (text.size() != 2 || (text[0] != '+' && text[0] != '-'))
        return std::nullopt;
    const bool positive = text[0] == '+';
    const char axis = static_cast<char>(std::tolower(static_cast<unsigned char>(text[1])));
    if (axis < 'x' || axis > 'z')
        return std::nullopt;
    return upAxisAlong(axis - 'x', positive);
}

} // namespace sf
