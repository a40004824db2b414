// The "accurate" section: the accurate model's grid, layered material and
// solver settings (docs/project-format.md).
#include "io/StageSections.h"

#include "io/GridFields.h"
#include "io/PackedArrays.h"

#include <climits>

namespace sf::io {
namespace {

QCborMap settingsMap(const AccurateSettings& a) {
    return QCborMap{
        {"youngs_modulus", a.material.youngsModulus},
        {"poisson_ratio", a.material.poissonRatio},
        {"density", a.material.density},
        {kVolumeIntegration.key,
         QString::fromStdString(kVolumeIntegration.name(int(a.volumeIntegration)))},
        {"element_youngs_moduli_count", qint64(a.youngsModuli.size())},
        {"element_youngs_moduli", packDoubles(a.youngsModuli.data(), a.youngsModuli.size())},
        {"fixed_node_count", qint64(a.fixedNodes.size())},
        {"fixed_nodes", packInts(a.fixedNodes.data(), a.fixedNodes.size())},
        {"fixed_dof_count", qint64(a.fixedDofs.size())},
        {"fixed_dofs", packInts(a.fixedDofs.data(), a.fixedDofs.size())},
        {"newton_tolerance", a.newtonTolerance},
        {"newton_max_iterations", a.newtonMaxIterations},
        {"tandem_stiffness", a.tandemStiffness},
        {"load_halvings", a.loadHalvings},
        {"threads", a.threads}};
}

AccurateSettings readSettings(const FieldReader& s, const HexGrid& grid) {
    AccurateSettings a;
    a.material.youngsModulus = s.number("youngs_modulus");
    a.material.poissonRatio = s.number("poisson_ratio");
    a.material.density = s.number("density");
    a.volumeIntegration = VolumeIntegration(s.choice(kVolumeIntegration, -1));
    a.youngsModuli = readDoubles(s, "element_youngs_moduli",
                                 s.count("element_youngs_moduli_count", INT_MAX / 8));
    const int nodes = grid.nodeCount();
    a.fixedNodes = readInts(s, "fixed_nodes", s.count("fixed_node_count", INT_MAX / 4), 0, nodes - 1);
    a.fixedDofs = readInts(s, "fixed_dofs", s.count("fixed_dof_count", INT_MAX / 4), 0, 3 * nodes - 1);
    a.newtonTolerance = s.number("newton_tolerance");
    a.newtonMaxIterations = int(s.count("newton_max_iterations", INT_MAX));
    a.tandemStiffness = s.number("tandem_stiffness");
    a.loadHalvings = int(s.count("load_halvings", INT_MAX));
    a.threads = int(s.count("threads", INT_MAX));
    validated(s, [&] { a.validate(grid); });
    return a;
}

} // namespace

bool hasAccurate(const Project& project) { return project.accurate.has_value(); }

void encodeAccurate(QCborStreamWriter& out, const Project& project) {
    const AccurateSetup& a = *project.accurate;
    write(out, QCborMap{{"grid_options", gridOptionsMap(a.gridOptions)},
                        {"grid", gridMap(a.grid)},
                        {"shell_thickness", a.shellThickness},
                        {"shell_stiffness", a.shellStiffness},
                        {"settings", settingsMap(a.settings)},
                        {"constraint_region", regionName(a.constraint.region)},
                        {"footprint_margin", a.constraint.footprintMargin}});
}

void decodeAccurate(const FieldReader& section, Project& project) {
    AccurateSetup a;
    a.gridOptions =
        readGridOptions(section.map("grid_options", "section 'accurate', map 'grid_options'"));
    a.grid = readGrid(section.map("grid", "section 'accurate', map 'grid'"));
    a.shellThickness = section.number("shell_thickness");
    a.shellStiffness = section.number("shell_stiffness");
    if (!(a.shellThickness >= 0.0) || !(a.shellStiffness > 0.0))
        section.fail("the shell needs a thickness >= 0 and a stiffness factor > 0");
    a.settings = readSettings(section.map("settings", "section 'accurate', map 'settings'"), a.grid);
    // Gravity is the scene's, kept once in the coarse section (read before this
    // one); older files' own copy is not read, so the two models cannot differ.
    if (project.coarse) {
        a.settings.gravityEnabled = project.coarse->settings.gravityEnabled;
        a.settings.gravity = project.coarse->settings.gravity;
    }
    // Files before the footprint was offered held the touched set.
    if (section.has("constraint_region")) {
        const std::string region = section.text("constraint_region");
        const auto known = regionNamed(region);
        if (!known)
            section.fail("the constraint region '" + region + "' is neither 'touched' nor 'footprint'");
        a.constraint.region = *known;
        a.constraint.footprintMargin = section.number("footprint_margin");
        if (!(a.constraint.footprintMargin >= 0.0))
            section.fail("the footprint margin must be a length >= 0");
    }
    project.accurate = std::move(a);
}

} // namespace sf::io
