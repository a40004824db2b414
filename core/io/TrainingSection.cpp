// The "training" section: per training trajectory, what tandem training kept
// (its examples: u, the sparse detail in float, c and its normal, the coarse
// energies, the frame) and how it went, with the digests that tell a stale
// result from a current one (docs/project-format.md).
#include "io/StageSections.h"

#include "io/CborFields.h"
#include "io/GridFields.h"
#include "io/PackedArrays.h"

#include <QCborArray>

#include <climits>
#include <cstdio>

namespace sf::io {
namespace {

QString hex(std::uint64_t digest) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(digest));
    return QString::fromLatin1(text);
}

std::uint64_t readHex(const FieldReader& s, const char* key) {
    const std::string text = s.text(key);
    std::uint64_t value = 0;
    if (text.size() != 16)
        s.fail(std::string("the field '") + key + "' is not 16 hexadecimal digits");
    for (char c : text) {
        const int digit = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
        if (digit < 0)
            s.fail(std::string("the field '") + key + "' is not 16 hexadecimal digits");
        value = value << 4 | std::uint64_t(digit);
    }
    return value;
}

QCborMap trajectoryMap(const TrajectoryTraining& t) {
    std::vector<int> failedFrames, exampleFrames, detailCounts, detailVertices;
    std::vector<double> failedResiduals, u, contacts, energies;
    std::vector<float> detailValues;
    for (const FailedFrame& f : t.failed) {
        failedFrames.push_back(f.frame);
        failedResiduals.push_back(f.relativeResidual);
    }
    for (const TrainingExample& e : t.examples) {
        exampleFrames.push_back(e.frame);
        u.insert(u.end(), e.u.data(), e.u.data() + e.u.size());
        contacts.insert(contacts.end(), e.contactPoint.data(), e.contactPoint.data() + 3);
        contacts.insert(contacts.end(), e.contactNormal.data(), e.contactNormal.data() + 3);
        energies.push_back(e.kineticEnergy);
        energies.push_back(e.elasticEnergy);
        detailCounts.push_back(int(e.detail.vertices.size()));
        detailVertices.insert(detailVertices.end(), e.detail.vertices.begin(), e.detail.vertices.end());
        for (const Eigen::Vector3f& d : e.detail.values)
            detailValues.insert(detailValues.end(), d.data(), d.data() + 3);
    }
    const double split[4] = {t.split.nearEnergy, t.split.farEnergy, t.split.detailSquares,
                             t.split.motionSquares};
    const qint64 uSize = t.examples.empty() ? 0 : qint64(t.examples.front().u.size());
    return QCborMap{{"trajectory", QString::fromStdString(t.trajectory)},
                    {"u_size", uSize},
                    {"digest", hex(t.digest)},
                    {"frames", t.frames},
                    {"contact_frames", t.contactFrames},
                    {"solved_frames", t.solvedFrames},
                    {"skipped_similar", t.skippedSimilar},
                    {"skipped_moving", t.skippedMoving},
                    {"failed_count", qint64(t.failed.size())},
                    {"failed_frames", packInts(failedFrames.data(), failedFrames.size())},
                    {"failed_residuals", packDoubles(failedResiduals.data(), failedResiduals.size())},
                    {"detail_split", packDoubles(split, 4)},
                    {"example_count", qint64(t.examples.size())},
                    {"example_frames", packInts(exampleFrames.data(), exampleFrames.size())},
                    {"u", packDoubles(u.data(), u.size())},
                    {"contacts", packDoubles(contacts.data(), contacts.size())},
                    {"energies", packDoubles(energies.data(), energies.size())},
                    {"detail_counts", packInts(detailCounts.data(), detailCounts.size())},
                    {"detail_vertices", packInts(detailVertices.data(), detailVertices.size())},
                    {"detail_values", packFloats(detailValues.data(), detailValues.size())}};
}

TrajectoryTraining readTrajectoryTraining(const FieldReader& s, int skinVertices) {
    TrajectoryTraining t;
    // Of the grid it was trained on, which need not be the project's now (the
    // digests then say it is stale).
    const std::size_t uSize = s.count("u_size", INT_MAX / 8);
    t.trajectory = s.text("trajectory");
    t.digest = readHex(s, "digest");
    t.frames = int(s.count("frames", INT_MAX));
    t.contactFrames = int(s.count("contact_frames", std::uint64_t(t.frames)));
    t.solvedFrames = int(s.count("solved_frames", std::uint64_t(t.contactFrames)));
    t.skippedSimilar = int(s.count("skipped_similar", std::uint64_t(t.solvedFrames)));
    t.skippedMoving = int(s.count("skipped_moving", std::uint64_t(t.solvedFrames)));
    const std::uint64_t failed = s.count("failed_count", std::uint64_t(t.contactFrames - t.solvedFrames));
    const std::vector<int> failedFrames = readInts(s, "failed_frames", failed, 0, t.frames - 1);
    const std::vector<double> residuals = readDoubles(s, "failed_residuals", failed);
    for (std::size_t i = 0; i < failed; ++i)
        t.failed.push_back({failedFrames[i], residuals[i]});
    const std::vector<double> split = readDoubles(s, "detail_split", 4);
    t.split = {split[0], split[1], split[2], split[3]};
    const std::uint64_t n = s.count("example_count", std::uint64_t(t.solvedFrames));
    const std::vector<int> frames = readInts(s, "example_frames", n, 0, t.frames - 1);
    const std::vector<double> u = readDoubles(s, "u", n * uSize);
    const std::vector<double> contacts = readDoubles(s, "contacts", 6 * n);
    const std::vector<double> energies = readDoubles(s, "energies", 2 * n);
    const std::vector<int> counts = readInts(s, "detail_counts", n, 0, skinVertices);
    std::uint64_t total = 0;
    for (int c : counts)
        total += std::uint64_t(c);
    const std::vector<int> vertices = readInts(s, "detail_vertices", total, 0, skinVertices - 1);
    const std::vector<float> values = readFloats(s, "detail_values", 3 * total);
    std::size_t at = 0;
    for (std::size_t i = 0; i < n; ++i) {
        TrainingExample e;
        e.frame = frames[i];
        if (uSize == 0)
            s.fail("the field 'u_size' is 0 with examples to hold");
        e.u = Eigen::Map<const Eigen::VectorXd>(u.data() + i * uSize, Eigen::Index(uSize));
        e.contactPoint = Eigen::Vector3d(contacts.data() + 6 * i);
        e.contactNormal = Eigen::Vector3d(contacts.data() + 6 * i + 3);
        e.kineticEnergy = energies[2 * i];
        e.elasticEnergy = energies[2 * i + 1];
        for (int k = 0; k < counts[i]; ++k, ++at) {
            if (!e.detail.vertices.empty() && vertices[at] <= e.detail.vertices.back())
                s.fail("the detail of example " + std::to_string(i + 1) + " lists its vertices out of order");
            e.detail.vertices.push_back(vertices[at]);
            e.detail.values.emplace_back(values[3 * at], values[3 * at + 1], values[3 * at + 2]);
        }
        if (i > 0 && !(e.frame > t.examples.back().frame))
            s.fail("example " + std::to_string(i + 1) + "'s frame " + std::to_string(e.frame) +
                   " is not after the one before");
        t.examples.push_back(std::move(e));
    }
    return t;
}

} // namespace

bool hasTraining(const Project& project) { return project.training.has_value(); }

void encodeTraining(QCborStreamWriter& out, const Project& project) {
    const TrainingSet& set = *project.training;
    QCborArray list;
    for (const TrajectoryTraining& t : set.trajectories)
        list.append(trajectoryMap(t));
    write(out, QCborMap{{"setup_digest", hex(set.setupDigest)},
                        {"every", set.every},
                        {"detail_tolerance", set.detailTolerance},
                        {"kinetic_ratio", set.kineticRatio},
                        {"skin_vertices", set.skinVertices},
                        {"list", list}});
}

void decodeTraining(const FieldReader& section, Project& project) {
    TrainingSet set;
    set.setupDigest = readHex(section, "setup_digest");
    set.every = int(section.count("every", INT_MAX));
    if (set.every < 1)
        section.fail("the field 'every' must be at least 1");
    set.detailTolerance = section.number("detail_tolerance");
    set.kineticRatio = section.number("kinetic_ratio");
    set.skinVertices = int(section.count("skin_vertices", INT_MAX));
    for (const FieldReader& t : section.list("list", "trained trajectory"))
        set.trajectories.push_back(readTrajectoryTraining(t, set.skinVertices));
    // One coarse grid made them all: every u has the same size.
    Eigen::Index uSize = -1;
    for (const TrajectoryTraining& t : set.trajectories)
        for (const TrainingExample& e : t.examples) {
            if (uSize >= 0 && e.u.size() != uSize)
                section.fail("trained trajectory '" + t.trajectory + "' has displacements of " +
                             std::to_string(e.u.size()) + " values where the others have " + std::to_string(uSize));
            uSize = e.u.size();
        }
    project.training = std::move(set);
}

} // namespace sf::io
