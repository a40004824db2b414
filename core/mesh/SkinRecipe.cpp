#include "mesh/SkinRecipe.h"

namespace sf {
namespace {

struct MethodName {
    SkinMethod method;
    const char* name;
};

constexpr MethodName kMethodNames[] = {
    {SkinMethod::Imported, "imported"}, {SkinMethod::Loop, "loop"},
    {SkinMethod::Sqrt3, "sqrt3"},       {SkinMethod::EdgeLength, "edge_length"},
    {SkinMethod::Decimate, "decimate"},
};

} // namespace

const char* skinMethodName(SkinMethod method) {
    for (const MethodName& m : kMethodNames)
        if (m.method == method)
            return m.name;
    return "imported";
}

std::optional<SkinMethod> skinMethodFromName(const std::string& name) {
    for (const MethodName& m : kMethodNames)
        if (name == m.name)
            return m.method;
    return std::nullopt;
}

std::string describe(const SkinRecipe& recipe) {
    const std::string levels =
        std::to_string(recipe.levels) + (recipe.levels == 1 ? " level" : " levels");
    switch (recipe.method) {
    case SkinMethod::Imported:
        return "the imported mesh as is";
    case SkinMethod::Loop:
        return "Loop subdivision, " + levels;
    case SkinMethod::Sqrt3:
        return "sqrt(3) subdivision, " + levels;
    case SkinMethod::EdgeLength: {
        char text[64];
        std::snprintf(text, sizeof text, "edges split to at most %g m", recipe.edgeLength);
        return text;
    }
    case SkinMethod::Decimate:
        return "decimated to " + std::to_string(recipe.targetVertices) + " vertices";
    }
    return {};
}

} // namespace sf
