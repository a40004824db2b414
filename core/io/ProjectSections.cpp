#include "io/ProjectSections.h"

#include "io/CborFields.h"
#include "io/MeshBytes.h"
#include "io/PayloadError.h"
#include "io/StageSections.h"

#include <QCborStreamWriter>
#include <QCborValue>
#include <climits>
#include <optional>
#include <utility>

namespace sf::io {

namespace {

using Qt::StringLiterals::operator""_L1;

// An unknown section with `optional: true` may be skipped; any other unknown
// section means the file needs a newer reader.
constexpr auto kOptionalKey = "optional"_L1;

// Map entries go straight into the file's buffer, so no QCborValue tree copies
// the large arrays on the way.
void put(QCborStreamWriter& out, QLatin1StringView key, const std::string& text) {
    out.append(key);
    out.appendTextString(text.data(), qsizetype(text.size()));
}

void put(QCborStreamWriter& out, QLatin1StringView key, std::size_t count) {
    out.append(key);
    out.append(quint64(count));
}

// meta: what describes the project as a whole.
void encodeMeta(QCborStreamWriter& out, const Project& project) {
    out.startMap(1);
    put(out, "name"_L1, project.name);
    out.endMap();
}

void decodeMeta(const FieldReader& section, Project& project) {
    project.name = section.text("name");
}

// skin: the mesh, its arrays packed (see MeshBytes.h).
void encodeSkin(QCborStreamWriter& out, const Project& project) {
    out.startMap(4);
    appendMeshFields(out, project.skin);
    out.endMap();
}

void decodeSkin(const FieldReader& section, Project& project) {
    project.skin = readMeshFields(section);
}

// skin_source: where the skin came from and what the repair changed.
struct RepairField {
    const char* key;
    std::size_t RepairReport::*member;
};

constexpr RepairField kRepairFields[] = {
    {"input_vertices", &RepairReport::inputVertices},
    {"input_triangles", &RepairReport::inputTriangles},
    {"welded_vertices", &RepairReport::weldedVertices},
    {"degenerate_triangles", &RepairReport::degenerateTriangles},
    {"duplicate_triangles", &RepairReport::duplicateTriangles},
    {"non_manifold_edges", &RepairReport::nonManifoldEdges},
    {"flipped_edges", &RepairReport::flippedEdges},
    {"non_manifold_vertices", &RepairReport::nonManifoldVertices},
    {"split_vertices", &RepairReport::splitVertices},
};

void encodeSkinSource(QCborStreamWriter& out, const Project& project) {
    out.startMap(3);
    put(out, "file_name"_L1, project.skinSource.fileName);
    put(out, "format"_L1, project.skinSource.format);
    out.append("repair"_L1);
    out.startMap(std::size(kRepairFields));
    for (const RepairField& f : kRepairFields)
        put(out, QLatin1StringView(f.key), project.skinSource.repair.*f.member);
    out.endMap();
    out.endMap();
}

void decodeSkinSource(const FieldReader& section, Project& project) {
    SkinSource& source = project.skinSource;
    source.fileName = section.text("file_name");
    source.format = section.text("format");
    const FieldReader repair = section.map("repair", "section 'skin_source', map 'repair'");
    for (const RepairField& f : kRepairFields)
        source.repair.*f.member = repair.count(f.key, std::uint64_t(INT64_MAX));
}

// orientation: the skin's up axis. Written only when it is not +Z, which is
// what a file without the section means (files from before it existed), so
// that an older build opens a +Z project and refuses a +Y one rather than
// silently treating it as +Z.
void encodeOrientation(QCborStreamWriter& out, const Project& project) {
    out.startMap(1);
    put(out, "up"_L1, formatUpAxis(project.up));
    out.endMap();
}

void decodeOrientation(const FieldReader& section, Project& project) {
    const std::string text = section.text("up");
    const std::optional<UpAxis> up = parseUpAxis(text);
    if (!up)
        section.fail("the field 'up' is '" + text + "', not one of +x, -x, +y, -y, +z, -z");
    project.up = *up;
}

bool hasOrientation(const Project& project) {
    return project.up != kDefaultUpAxis;
}

bool neverWritten(const Project&) { return false; }

struct Section {
    QLatin1StringView name;
    void (*encode)(QCborStreamWriter&, const Project&); // writes one map; nullptr: read only
    void (*decode)(const FieldReader&, Project&);
    // Sections of format 1 are always written; a section added later is
    // optional to be present, its absence meaning that stage's defaults.
    bool required;
    // Whether the project has anything to write there; nullptr: always.
    bool (*present)(const Project&) = nullptr;
};

constexpr Section kSections[] = {
    {"meta"_L1, encodeMeta, decodeMeta, true},
    {"skin"_L1, encodeSkin, decodeSkin, true},
    {"skin_source"_L1, encodeSkinSource, decodeSkinSource, true},
    {"orientation"_L1, encodeOrientation, decodeOrientation, false, hasOrientation},
    {"skin_recipe"_L1, encodeSkinRecipe, decodeSkinRecipe, false, hasSkinRecipe},
    {"coarse"_L1, encodeCoarse, decodeCoarse, false, hasCoarse},
    {"accurate"_L1, encodeAccurate, decodeAccurate, false, hasAccurate},
    {"probe"_L1, encodeProbe, decodeProbe, false},
    {"trajectories"_L1, encodeTrajectories, decodeTrajectories, false},
    // Read from the files of the first training build; "examples" replaced it.
    {"training"_L1, nullptr, decodeLegacyTraining, false, neverWritten},
    {"examples"_L1, encodeExamples, decodeExamples, false, hasExamples},
    {"stamps"_L1, encodeStamps, decodeStamps, false, hasStamps},
};

bool isPresent(const Section& s, const Project& project) {
    return !s.present || s.present(project);
}

bool isKnown(const QString& name) {
    for (const Section& s : kSections) {
        if (s.name == name)
            return true;
    }
    return false;
}

std::string sectionLabel(QAnyStringView name) {
    return "section '" + name.toString().toStdString() + "'";
}

void checkUnknownSections(const FieldReader& payload) {
    for (const QString& name : payload.keys()) {
        if (isKnown(name))
            continue;
        const std::string label = sectionLabel(name);
        if (!payload.map(name, label).flag(kOptionalKey, false))
            throw PayloadError("written by a newer StampForge: the " + label +
                               " is unknown to this build and not marked optional");
    }
}

bool isUtf8(const std::string& s) {
    return QString::fromStdString(s).toStdString() == s;
}

} // namespace

void encodeProject(const Project& project, QCborStreamWriter& out) {
    qsizetype count = 0;
    for (const Section& s : kSections)
        count += isPresent(s, project);
    out.startMap(count);
    for (const Section& s : kSections) {
        if (!isPresent(s, project))
            continue;
        out.append(s.name);
        s.encode(out, project);
    }
    out.endMap();
}

qsizetype payloadSizeHint(const Project& project) {
    constexpr qsizetype kKeysAndCounts = 1024;
    const auto meshBytes = [](const IndexedMesh& m) {
        return m.positions.size() * kPositionBytes + m.triangles.size() * kTriangleBytes;
    };
    return qsizetype(meshBytes(project.skin) + meshBytes(project.importedMesh) + project.name.size() +
                     project.skinSource.fileName.size() + project.skinSource.format.size()) +
           kKeysAndCounts;
}

qsizetype trainedDataBytes(const Project& project) {
    QByteArray bytes;
    {
        QCborStreamWriter out(&bytes);
        if (hasExamples(project))
            encodeExamples(out, project);
        if (hasStamps(project))
            encodeStamps(out, project);
    }
    return bytes.size();
}

Project decodeProject(const QCborMap& payload) {
    const FieldReader sections(payload, "payload", "section");
    // First, so that a newer file is reported as such rather than as malformed.
    checkUnknownSections(sections);
    Project project;
    for (const Section& s : kSections) {
        if (sections.has(s.name))
            s.decode(sections.map(s.name, sectionLabel(s.name)), project);
        else if (s.required)
            sections.fail("the required " + sectionLabel(s.name) + " is missing");
    }
    return project;
}

std::string unsavableReason(const Project& project) {
    const std::pair<const char*, const std::string*> texts[] = {
        {"project name", &project.name},
        {"skin's file name", &project.skinSource.fileName},
        {"skin's format", &project.skinSource.format}};
    for (const auto& [what, text] : texts) {
        if (!isUtf8(*text))
            return std::string("the ") + what + " is not valid UTF-8";
    }
    if (std::string problem = meshProblem(project.skin); !problem.empty())
        return problem;
    if (hasSkinRecipe(project)) {
        if (project.importedMesh.empty())
            return "the skin was built by a recipe, but the imported mesh it was built from is empty";
        if (std::string problem = meshProblem(project.importedMesh); !problem.empty())
            return "the imported mesh: " + problem;
    }
    return {};
}

} // namespace sf::io
