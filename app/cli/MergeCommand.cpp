// merge PROJECT PART...: folds the parts of a sharded training run (train
// --shard K/N --out PART, one per Slurm array task) into the project, the
// same bits as one run on one machine. A missing, duplicated, foreign or
// corrupt part is refused with its name and the project is left as it was.
#include "CliArgs.h"
#include "Commands.h"
#include "Report.h"
#include "common/Error.h"
#include "io/ProjectFile.h"
#include "io/ProjectSections.h"
#include "io/TrainingDigest.h"
#include "train/ExampleSelection.h"
#include "train/ShardMerge.h"
#include "train/TandemTrainer.h"

namespace sf::cli {

int runMerge(const Args& argv) {
    const CliArgs args(argv, {"out"}, {"json", "quiet"});
    if (args.positional().size() < 2)
        throw UsageError{"merge: expects the project and its parts (stampforge-cli merge PROJECT PART...)"};
    const std::string& path = args.positional()[0];
    Project project = loadProject(path);
    std::vector<TrainingPart> parts;
    for (std::size_t i = 1; i < args.positional().size(); ++i) {
        const std::string& file = args.positional()[i];
        Project part = loadProject(file); // names the file if it is not a whole project file
        if (!part.training)
            throw InvalidParameter(file, "holds no training results: not a part of a training run");
        parts.push_back({file, std::move(*part.training)});
    }
    TrainingOptions options; // the parts' own: the set-up digest is checked with them
    const TrainingSet& first = parts.front().set;
    options.every = first.every;
    options.detailTolerance = first.detailTolerance;
    options.kineticRatio = first.kineticRatio;
    options.frameIterations = first.frameIterations;
    project.training = mergeShards(project, io::trainingSetupDigest(project, options), io::trajectoryDigests(project),
                                   parts);
    const std::string out = args.value("out").value_or(path);
    saveProject(project, out);
    const std::vector<ExampleRef> kept = selectExamples(*project.training, similarityRuleFor(project, options));
    Report report;
    report.set("project", QString::fromStdString(out));
    report.set("parts", qint64(parts.size()));
    report.set("trained_trajectories", qint64(project.training->trajectories.size()));
    report.set("examples", qint64(kept.size()));
    report.set("stamps", stampedExamples(*project.training, kept));
    report.set("data_bytes", qint64(io::trainedDataBytes(project)));
    report.print(args.flag("json"));
    return 0;
}

} // namespace sf::cli
