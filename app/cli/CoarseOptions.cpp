#include "CoarseOptions.h"

#include "common/Error.h"

#include <sstream>

namespace sf::cli {
namespace {

const ParameterInfo* const kSettingParameters[] = {
    &kYoungsModulus, &kPoissonRatio, &kDensity, &kMassDamping, &kStiffnessDamping, &kTimeStep};

std::vector<double> numberList(const std::string& option, const std::string& text, std::size_t n) {
    std::vector<double> values;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (item.empty() || *end != '\0' || !std::isfinite(v))
            throw InvalidParameter(option, "'" + item + "' is not a number");
        values.push_back(v);
    }
    if (values.size() != n)
        throw InvalidParameter(option, "expects " + std::to_string(n) + " comma-separated numbers");
    return values;
}

SupportRegion parseSupport(const std::string& text) {
    const std::string option = "--support";
    if (text == "bottom")
        return bottomSupport();
    const auto colon = text.find(':');
    const std::string kind = text.substr(0, colon);
    if (kind == "bottom" && colon != std::string::npos) {
        const double height = numberList(option, text.substr(colon + 1), 1).front();
        if (height < 0.0)
            throw InvalidParameter(option, "the bottom slab's height must be 0 or more metres");
        return bottomSupport(height);
    }
    if (colon == std::string::npos || (kind != "box" && kind != "plane"))
        throw InvalidParameter(option, "'" + text + "' is not box:..., plane:..., bottom or bottom:H");
    const std::vector<double> v = numberList(option, text.substr(colon + 1), 6);
    const Eigen::Vector3d a(v[0], v[1], v[2]), b(v[3], v[4], v[5]);
    return kind == "box" ? boxSupport(a, b) : halfSpaceSupport(a, b);
}

} // namespace

std::set<std::string> coarseValueOptions() {
    std::set<std::string> names = {"cells", "cell-size", "support", "gravity",
                                   optionName(kVolumeIntegration, "coarse")};
    for (const ParameterInfo* p : kSettingParameters)
        names.insert(optionName(*p));
    return names;
}

std::set<std::string> coarseFlags() {
    return {"no-surface-cells", "drop-weak-connections", "keep-all-components"};
}

HexGridOptions gridOptionsFrom(const CliArgs& args, const HexGridOptions& base) {
    HexGridOptions o = base;
    if (args.value("cells")) {
        ParameterInfo cells = kCellsAlongLongestAxis;
        cells.key = "--cells";
        const double n = args.number("cells", o.cellsAlongLongestAxis, -HUGE_VAL, HUGE_VAL);
        cells.check(n);
        if (n != std::floor(n))
            throw InvalidParameter("--cells", "must be a whole number");
        o.cellsAlongLongestAxis = static_cast<int>(n);
        o.cellSize = 0.0;
    }
    if (args.value("cell-size")) {
        ParameterInfo size = kCellSize;
        size.key = "--cell-size";
        o.cellSize = args.number("cell-size", 0.0, -HUGE_VAL, HUGE_VAL);
        size.check(o.cellSize);
    }
    if (args.flag("no-surface-cells"))
        o.keepSurfaceCells = false;
    if (args.flag("drop-weak-connections"))
        o.dropWeakConnections = true;
    if (args.flag("keep-all-components"))
        o.keepLargestComponent = false;
    return o;
}

std::vector<SupportRegion> supportsFrom(const CliArgs& args, const std::vector<SupportRegion>& base) {
    const std::vector<std::string> given = args.values("support");
    if (given.empty())
        return base;
    std::vector<SupportRegion> out;
    for (const std::string& s : given)
        out.push_back(parseSupport(s));
    return out;
}

CoarseSettings settingsFrom(const CliArgs& args, const CoarseSettings& base) {
    CoarseSettings c = base;
    c.material.youngsModulus = args.parameter(kYoungsModulus, c.material.youngsModulus);
    c.material.poissonRatio = args.parameter(kPoissonRatio, c.material.poissonRatio);
    c.material.density = args.parameter(kDensity, c.material.density);
    c.damping.alpha = args.parameter(kMassDamping, c.damping.alpha);
    c.damping.beta = args.parameter(kStiffnessDamping, c.damping.beta);
    c.timeStep = args.parameter(kTimeStep, c.timeStep);
    // "coarse-": --volume-integration is the accurate model's (AccurateOptions).
    c.volumeIntegration =
        VolumeIntegration(args.choice(kVolumeIntegration, int(c.volumeIntegration), "coarse"));
    if (const auto g = args.value("gravity")) {
        if (*g != "on" && *g != "off")
            throw InvalidParameter("--gravity", "'" + *g + "' is neither on nor off");
        c.gravityEnabled = *g == "on";
    }
    return c;
}

} // namespace sf::cli
