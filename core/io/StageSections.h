#pragma once
// The sections that the pipeline's stages add to the project file (after the
// skin of format 1): each is optional, its absence meaning the stage has not
// been set up. Registered in ProjectSections.cpp's table.

#include "project/Project.h"

#include <QCborStreamWriter>

namespace sf::io {

class FieldReader;

// skin_recipe: how the skin was built and the imported mesh it was built from;
// written only for a built skin (SkinRecipeSection.cpp).
void encodeSkinRecipe(QCborStreamWriter& out, const Project& project);
void decodeSkinRecipe(const FieldReader& section, Project& project);
bool hasSkinRecipe(const Project& project);

void encodeCoarse(QCborStreamWriter& out, const Project& project);
void decodeCoarse(const FieldReader& section, Project& project);
bool hasCoarse(const Project& project);

void encodeAccurate(QCborStreamWriter& out, const Project& project);
void decodeAccurate(const FieldReader& section, Project& project);
bool hasAccurate(const Project& project);

void encodeProbe(QCborStreamWriter& out, const Project& project);
void decodeProbe(const FieldReader& section, Project& project);

void encodeTrajectories(QCborStreamWriter& out, const Project& project);
void decodeTrajectories(const FieldReader& section, Project& project);

// examples: the examples of each trained trajectory (ExamplesSection.cpp);
// training: the same with the detail in float32, as the first training
// build wrote it, read only.
void encodeExamples(QCborStreamWriter& out, const Project& project);
void decodeExamples(const FieldReader& section, Project& project);
bool hasExamples(const Project& project);
void decodeLegacyTraining(const FieldReader& section, Project& project);

// stamps: one per example, after the examples (StampsSection.cpp).
void encodeStamps(QCborStreamWriter& out, const Project& project);
void decodeStamps(const FieldReader& section, Project& project);
bool hasStamps(const Project& project);

} // namespace sf::io
