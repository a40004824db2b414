#include "project/SkinStage.h"

namespace sf {

SkinStage skinStageOf(const Project& project) {
    return {project.skin, project.skinRecipe, project.importedMesh, project.coarse,
            project.accurate};
}

void setSkinStage(Project& project, SkinStage stage) {
    project.skin = std::move(stage.skin);
    project.skinRecipe = stage.recipe;
    project.importedMesh = std::move(stage.importedMesh);
    project.coarse = std::move(stage.coarse);
    project.accurate = std::move(stage.accurate);
}

SkinStage withSkin(const Project& project, IndexedMesh skin, const SkinRecipe& recipe) {
    SkinStage stage;
    const bool sameSkin = skin == project.skin;
    stage.importedMesh =
        recipe.method == SkinMethod::Imported ? IndexedMesh{} : project.sourceMesh();
    stage.skin = std::move(skin);
    stage.recipe = recipe;
    if (sameSkin) {
        stage.coarse = project.coarse;
        stage.accurate = project.accurate;
    }
    return stage;
}

} // namespace sf
