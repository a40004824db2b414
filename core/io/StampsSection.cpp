// The "stamps" section: the settings the stamps were baked with and, per
// trained trajectory of the "examples" section and in its order, one stamp per
// example: its chart's radius and samples, its quantised values and its edits
// (docs/project-format.md).
#include "io/StageSections.h"

#include "io/CborFields.h"
#include "io/GridFields.h"
#include "io/PackedArrays.h"

#include <QCborArray>

#include <climits>

namespace sf::io {
namespace {

QCborMap stampsMap(const TrajectoryTraining& t) {
    std::vector<double> radii, gains, crops;
    std::vector<int> samples, smoothing, enabled;
    std::vector<float> steps;
    std::vector<std::int16_t> values;
    for (const Stamp& s : t.stamps) {
        radii.push_back(s.radius);
        samples.push_back(s.samples);
        steps.push_back(s.values.step);
        values.insert(values.end(), s.values.components.begin(), s.values.components.end());
        gains.push_back(s.edit.gain);
        smoothing.push_back(s.edit.smoothing);
        crops.push_back(s.edit.cropRadius);
        enabled.push_back(s.edit.enabled ? 1 : 0);
    }
    return QCborMap{{"trajectory", QString::fromStdString(t.trajectory)},
                    {"digest", digestText(t.digest)},
                    {"stamp_count", qint64(t.stamps.size())},
                    {"radii", packDoubles(radii.data(), radii.size())},
                    {"samples", packInts(samples.data(), samples.size())},
                    {"steps", packFloats(steps.data(), steps.size())},
                    {"values", packInt16s(values.data(), values.size())},
                    {"gains", packDoubles(gains.data(), gains.size())},
                    {"smoothing", packInts(smoothing.data(), smoothing.size())},
                    {"crops", packDoubles(crops.data(), crops.size())},
                    {"enabled", packInts(enabled.data(), enabled.size())}};
}

std::vector<Stamp> readStamps(const FieldReader& s, const TrajectoryTraining& trained) {
    if (s.text("trajectory") != trained.trajectory || readDigest(s, "digest") != trained.digest)
        s.fail("its stamps are of '" + s.text("trajectory") + "', but the examples there are of '" +
               trained.trajectory + "' (or of another training of it)");
    const std::uint64_t n = s.count("stamp_count", trained.examples.size());
    if (n != trained.examples.size())
        s.fail("it has " + std::to_string(n) + " stamps for " + std::to_string(trained.examples.size()) +
               " examples");
    const std::vector<double> radii = readDoubles(s, "radii", n);
    const std::vector<int> samples = readInts(s, "samples", n, 2, int(kStampSamples.maximum));
    const std::vector<float> steps = readFloats(s, "steps", n);
    std::uint64_t total = 0;
    for (int k : samples)
        total += 3 * std::uint64_t(k) * std::uint64_t(k);
    const std::vector<std::int16_t> values = readInt16s(s, "values", total);
    const std::vector<double> gains = readDoubles(s, "gains", n);
    const std::vector<int> smoothing = readInts(s, "smoothing", n, 0, int(kStampSmoothing.maximum));
    const std::vector<double> crops = readDoubles(s, "crops", n);
    const std::vector<int> enabled = readInts(s, "enabled", n, 0, 1);
    std::vector<Stamp> stamps(n);
    std::size_t at = 0;
    for (std::size_t i = 0; i < n; ++i) {
        Stamp& stamp = stamps[i];
        const std::string which = "stamp " + std::to_string(i + 1);
        if (!(radii[i] > 0.0))
            s.fail(which + "'s radius is not positive");
        if (!(steps[i] >= 0.0f))
            s.fail(which + "'s step is negative");
        if (!kStampGain.accepts(gains[i]) || !kStampCrop.accepts(crops[i]))
            s.fail(which + "'s gain or crop radius is out of range");
        stamp.radius = radii[i];
        stamp.samples = samples[i];
        stamp.values.step = steps[i];
        const std::size_t count = 3 * std::size_t(samples[i]) * std::size_t(samples[i]);
        stamp.values.components.assign(values.begin() + std::ptrdiff_t(at), values.begin() + std::ptrdiff_t(at + count));
        at += count;
        stamp.edit = {gains[i], smoothing[i], crops[i], enabled[i] == 1};
    }
    return stamps;
}

} // namespace

bool hasStamps(const Project& project) {
    if (!project.training)
        return false;
    for (const TrajectoryTraining& t : project.training->trajectories)
        if (!t.stamps.empty())
            return true;
    return false;
}

void encodeStamps(QCborStreamWriter& out, const Project& project) {
    const TrainingSet& set = *project.training;
    QCborArray list;
    for (const TrajectoryTraining& t : set.trajectories)
        list.append(stampsMap(t));
    write(out, QCborMap{{"radius", set.stampSettings.radius},
                        {"samples", set.stampSettings.samples},
                        {"list", list}});
}

void decodeStamps(const FieldReader& section, Project& project) {
    if (!project.training)
        section.fail("the file has stamps but no examples to go with them");
    TrainingSet& set = *project.training;
    set.stampSettings.radius = section.number("radius");
    set.stampSettings.samples = int(section.count("samples", std::uint64_t(kStampSamples.maximum)));
    if (!kStampRadius.accepts(set.stampSettings.radius) || set.stampSettings.samples == 1)
        section.fail("its radius or samples are out of range");
    const std::vector<FieldReader> list = section.list("list", "stamped trajectory");
    if (list.size() != set.trajectories.size())
        section.fail("it has stamps for " + std::to_string(list.size()) + " trajectories, the examples are of " +
                     std::to_string(set.trajectories.size()));
    for (std::size_t t = 0; t < list.size(); ++t)
        set.trajectories[t].stamps = readStamps(list[t], set.trajectories[t]);
}

} // namespace sf::io
