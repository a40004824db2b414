// The skin_recipe section: the recipe's method and settings, and the imported
// mesh the skin was built from, packed as in the skin section.
#include "io/CborFields.h"
#include "io/MeshBytes.h"
#include "io/StageSections.h"

#include <climits>

namespace sf::io {

using Qt::StringLiterals::operator""_L1;

bool hasSkinRecipe(const Project& project) {
    return project.skinRecipe.method != SkinMethod::Imported;
}

void encodeSkinRecipe(QCborStreamWriter& out, const Project& project) {
    const SkinRecipe& recipe = project.skinRecipe;
    out.startMap(4 + 4);
    out.append("method"_L1);
    out.append(QLatin1StringView(skinMethodName(recipe.method)));
    out.append("levels"_L1);
    out.append(qint64(recipe.levels));
    out.append("edge_length"_L1);
    out.append(recipe.edgeLength);
    out.append("target_vertices"_L1);
    out.append(quint64(recipe.targetVertices));
    appendMeshFields(out, project.importedMesh);
    out.endMap();
}

// The settings are kept as written: the skin beside them is what they made, and
// nothing rebuilds it on opening. Only the method must be one this build knows.
void decodeSkinRecipe(const FieldReader& section, Project& project) {
    const std::string method = section.text("method");
    const std::optional<SkinMethod> known = skinMethodFromName(method);
    if (!known || *known == SkinMethod::Imported)
        section.fail("the method '" + method + "' is not a skin recipe this build knows");
    SkinRecipe& recipe = project.skinRecipe;
    recipe.method = *known;
    recipe.levels = int(section.count("levels", INT_MAX));
    recipe.edgeLength = section.number("edge_length");
    recipe.targetVertices = std::size_t(section.count("target_vertices", INT_MAX));
    project.importedMesh = readMeshFields(section);
    if (project.importedMesh.empty())
        section.fail("the imported mesh has no triangles");
}

} // namespace sf::io
