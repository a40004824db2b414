// The "examples" section: per training trajectory, what tandem training kept
// (its examples: u, the sparse detail quantised, c and its normal, the coarse
// energies, the frame) and how it went, with the digests that tell a stale
// result from a current one (docs/project-format.md). Files of the first
// training build hold the same in a "training" section with the detail in
// float32; they still open, their detail quantised on reading.
#include "io/StageSections.h"

#include "io/CborFields.h"
#include "io/GridFields.h"
#include "io/PackedArrays.h"
#include "train/TandemTrainer.h"

#include <QCborArray>

#include <algorithm>
#include <climits>

namespace sf::io {
namespace {

QCborMap trajectoryMap(const TrajectoryTraining& t, int skinVertices) {
    std::vector<int> failedFrames, exampleFrames;
    std::vector<double> failedResiduals, u, contacts, energies;
    std::vector<float> steps;
    std::vector<std::int16_t> quantised;
    std::vector<bool> masks;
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
        const std::size_t base = masks.size();
        masks.resize(base + std::size_t(skinVertices), false);
        for (int v : e.detail.vertices)
            masks[base + std::size_t(v)] = true;
        steps.push_back(e.detail.values.step);
        quantised.insert(quantised.end(), e.detail.values.components.begin(), e.detail.values.components.end());
    }
    const double split[4] = {t.split.nearEnergy, t.split.farEnergy, t.split.detailSquares,
                             t.split.motionSquares};
    const qint64 uSize = t.examples.empty() ? 0 : qint64(t.examples.front().u.size());
    QCborMap map{{"trajectory", QString::fromStdString(t.trajectory)},
                    {"u_size", uSize},
                    {"digest", digestText(t.digest)},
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
                    {"detail_masks", packBits(masks)},
                    {"detail_steps", packFloats(steps.data(), steps.size())},
                    {"detail_values", packInt16s(quantised.data(), quantised.size())}};
    if (t.abandonedAt >= 0)
        map.insert(QStringLiteral("abandoned_at"), t.abandonedAt);
    if (t.skippedSmall > 0)
        map.insert(QStringLiteral("skipped_small"), t.skippedSmall);
    return map;
}

// Per example its sparse detail, from the quantised encoding of "examples"
// or the float one of "training".
std::vector<SparseDetail> readQuantisedDetails(const FieldReader& s, std::size_t n, int skinVertices) {
    const std::vector<bool> masks = readBits(s, "detail_masks", n * std::uint64_t(skinVertices));
    const std::vector<float> steps = readFloats(s, "detail_steps", n);
    std::uint64_t total = 0;
    for (bool b : masks)
        total += b;
    const std::vector<std::int16_t> values = readInt16s(s, "detail_values", 3 * total);
    std::vector<SparseDetail> details(n);
    std::size_t at = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!(steps[i] >= 0.0f))
            s.fail("the detail step of example " + std::to_string(i + 1) + " is negative");
        details[i].values.step = steps[i];
        for (int v = 0; v < skinVertices; ++v)
            if (masks[i * std::size_t(skinVertices) + std::size_t(v)]) {
                details[i].vertices.push_back(v);
                details[i].values.components.insert(details[i].values.components.end(),
                                                    values.begin() + std::ptrdiff_t(3 * at),
                                                    values.begin() + std::ptrdiff_t(3 * at + 3));
                ++at;
            }
    }
    return details;
}

std::vector<SparseDetail> readFloatDetails(const FieldReader& s, std::size_t n, int skinVertices) {
    const std::vector<int> counts = readInts(s, "detail_counts", n, 0, skinVertices);
    std::uint64_t total = 0;
    for (int c : counts)
        total += std::uint64_t(c);
    const std::vector<int> vertices = readInts(s, "detail_vertices", total, 0, skinVertices - 1);
    const std::vector<float> values = readFloats(s, "detail_values", 3 * total);
    std::vector<SparseDetail> details(n);
    std::size_t at = 0;
    for (std::size_t i = 0; i < n; ++i) {
        std::vector<Eigen::Vector3f> d;
        for (int k = 0; k < counts[i]; ++k, ++at) {
            if (!details[i].vertices.empty() && vertices[at] <= details[i].vertices.back())
                s.fail("the detail of example " + std::to_string(i + 1) + " lists its vertices out of order");
            details[i].vertices.push_back(vertices[at]);
            d.emplace_back(values[3 * at], values[3 * at + 1], values[3 * at + 2]);
        }
        details[i].values = quantise(d);
    }
    return details;
}

TrajectoryTraining readTrajectoryTraining(const FieldReader& s, int skinVertices, bool floatDetails) {
    TrajectoryTraining t;
    // Of the grid it was trained on, which need not be the project's now (the
    // digests then say it is stale).
    const std::size_t uSize = s.count("u_size", INT_MAX / 8);
    t.trajectory = s.text("trajectory");
    t.digest = readDigest(s, "digest");
    t.frames = int(s.count("frames", INT_MAX));
    t.contactFrames = int(s.count("contact_frames", std::uint64_t(t.frames)));
    t.solvedFrames = int(s.count("solved_frames", std::uint64_t(t.contactFrames)));
    // Skipped frames were solved first in files of before the coarse pass; now they
    // are not: each count is bounded by the contact frames.
    t.skippedSimilar = int(s.count("skipped_similar", std::uint64_t(t.contactFrames)));
    t.skippedMoving = int(s.count("skipped_moving", std::uint64_t(t.contactFrames)));
    if (s.has("skipped_small"))
        t.skippedSmall = int(s.count("skipped_small", std::uint64_t(t.contactFrames)));
    const std::uint64_t failed = s.count("failed_count", std::uint64_t(t.contactFrames - t.solvedFrames));
    const std::vector<int> failedFrames = readInts(s, "failed_frames", failed, 0, t.frames - 1);
    const std::vector<double> residuals = readDoubles(s, "failed_residuals", failed);
    for (std::size_t i = 0; i < failed; ++i)
        t.failed.push_back({failedFrames[i], residuals[i]});
    if (s.has("abandoned_at"))
        t.abandonedAt = int(s.count("abandoned_at", std::uint64_t(std::max(0, t.frames - 1))));
    const std::vector<double> split = readDoubles(s, "detail_split", 4);
    t.split = {split[0], split[1], split[2], split[3]};
    const std::uint64_t n = s.count("example_count", std::uint64_t(t.solvedFrames));
    const std::vector<int> frames = readInts(s, "example_frames", n, 0, t.frames - 1);
    const std::vector<double> u = readDoubles(s, "u", n * uSize);
    const std::vector<double> contacts = readDoubles(s, "contacts", 6 * n);
    const std::vector<double> energies = readDoubles(s, "energies", 2 * n);
    std::vector<SparseDetail> details = floatDetails ? readFloatDetails(s, n, skinVertices)
                                                     : readQuantisedDetails(s, n, skinVertices);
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
        e.detail = std::move(details[i]);
        if (i > 0 && !(e.frame > t.examples.back().frame))
            s.fail("example " + std::to_string(i + 1) + "'s frame " + std::to_string(e.frame) +
                   " is not after the one before");
        t.examples.push_back(std::move(e));
    }
    return t;
}

void decodeAny(const FieldReader& section, Project& project, bool floatDetails) {
    if (project.training)
        section.fail("the file holds examples twice, in both 'training' and 'examples'");
    TrainingSet set;
    set.setupDigest = readDigest(section, "setup_digest");
    set.every = int(section.count("every", INT_MAX));
    if (set.every < 1)
        section.fail("the field 'every' must be at least 1");
    set.detailTolerance = section.number("detail_tolerance");
    set.kineticRatio = section.number("kinetic_ratio");
    set.skinVertices = int(section.count("skin_vertices", INT_MAX));
    if (section.has("frame_iterations"))
        set.frameIterations = int(section.count("frame_iterations", std::uint64_t(kTrainFrameIterations.maximum)));
    if (section.has("shard_count")) {
        set.shardCount = int(section.count("shard_count", std::uint64_t(kMaxShards)));
        if (set.shardCount < 2)
            section.fail("the field 'shard_count' must be at least 2");
        set.shardIndex = int(section.count("shard_index", std::uint64_t(set.shardCount) - 1));
    }
    for (const FieldReader& t : section.list("list", "trained trajectory"))
        set.trajectories.push_back(readTrajectoryTraining(t, set.skinVertices, floatDetails));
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

} // namespace

bool hasExamples(const Project& project) { return project.training.has_value(); }

void encodeExamples(QCborStreamWriter& out, const Project& project) {
    const TrainingSet& set = *project.training;
    QCborArray list;
    for (const TrajectoryTraining& t : set.trajectories)
        list.append(trajectoryMap(t, set.skinVertices));
    QCborMap map{{"setup_digest", digestText(set.setupDigest)},
                 {"every", set.every},
                 {"detail_tolerance", set.detailTolerance},
                 {"kinetic_ratio", set.kineticRatio},
                 {"skin_vertices", set.skinVertices},
                 {"list", list}};
    if (set.frameIterations > 0)
        map.insert(QStringLiteral("frame_iterations"), set.frameIterations);
    if (set.shardCount > 1) { // a part of a sharded run only: a whole set's file is as before
        map.insert(QStringLiteral("shard_index"), set.shardIndex);
        map.insert(QStringLiteral("shard_count"), set.shardCount);
    }
    write(out, map);
}

void decodeExamples(const FieldReader& section, Project& project) { decodeAny(section, project, false); }

void decodeLegacyTraining(const FieldReader& section, Project& project) { decodeAny(section, project, true); }

} // namespace sf::io
