#include "io/TrainingDigest.h"

#include "io/PackedArrays.h"
#include "io/StageSections.h"

#include <QCborStreamWriter>
#include <QCryptographicHash>
#include <QtEndian>

#include <algorithm>

namespace sf::io {
namespace {

std::uint64_t first64(QCryptographicHash& hash) {
    return qFromLittleEndian<quint64>(hash.result().constData());
}

void addDoubles(QCryptographicHash& hash, std::initializer_list<double> values) {
    const std::vector<double> v(values);
    hash.addData(packDoubles(v.data(), v.size()));
}

} // namespace

std::uint64_t trainingSetupDigest(const Project& project, const TrainingOptions& options) {
    Project copy;
    copy.skin = project.skin;
    copy.coarse = project.coarse;
    copy.accurate = project.accurate;
    if (copy.accurate)
        copy.accurate->settings.threads = 1;
    copy.probe = project.probe;
    QByteArray bytes;
    {
        QCborStreamWriter out(&bytes);
        if (copy.coarse)
            encodeCoarse(out, copy);
        if (copy.accurate)
            encodeAccurate(out, copy);
        encodeProbe(out, copy);
    }
    QCryptographicHash hash(QCryptographicHash::Sha256);
    hash.addData(bytes);
    for (const Eigen::Vector3d& p : copy.skin.positions)
        addDoubles(hash, {p.x(), p.y(), p.z()});
    for (const auto& t : copy.skin.triangles)
        hash.addData(packInts(t.data(), 3));
    addDoubles(hash, {double(options.every), options.detailTolerance, options.kineticRatio,
                      options.similarity.correlation, options.similarity.sizeRatio,
                      options.similarity.contactDistance, options.similarity.smallestShare});
    if (options.frameIterations != 0) // absent from the digests of before the budget
        addDoubles(hash, {double(options.frameIterations)});
    return first64(hash);
}

std::uint64_t trajectoryDigest(const Trajectory& t) {
    QCryptographicHash hash(QCryptographicHash::Sha256);
    addDoubles(hash, {t.frameSeconds, t.toolRadius, double(t.poses.size())});
    for (const ToolPose& p : t.poses)
        addDoubles(hash, {p.position.x(), p.position.y(), p.position.z(), p.orientation.x(),
                          p.orientation.y(), p.orientation.z(), p.orientation.w()});
    return first64(hash);
}

std::vector<std::uint64_t> trajectoryDigests(const Project& project) {
    std::vector<std::uint64_t> digests;
    for (const Trajectory& t : project.trajectories)
        digests.push_back(trajectoryDigest(t));
    return digests;
}

bool trainingIsStale(const Project& project) {
    if (!project.training)
        return false;
    const TrainingSet& set = *project.training;
    TrainingOptions options;
    options.every = set.every;
    options.detailTolerance = set.detailTolerance;
    options.kineticRatio = set.kineticRatio;
    options.frameIterations = set.frameIterations;
    if (trainingSetupDigest(project, options) != set.setupDigest)
        return true;
    for (const TrajectoryTraining& t : set.trajectories) {
        const auto it = std::find_if(project.trajectories.begin(), project.trajectories.end(),
                                     [&](const Trajectory& p) { return p.name == t.trajectory; });
        if (it == project.trajectories.end() || it->role != TrajectoryRole::Training ||
            trajectoryDigest(*it) != t.digest)
            return true;
    }
    return false;
}

} // namespace sf::io
