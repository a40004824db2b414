#include "ProjectDocument.h"

#include "io/ProjectFile.h"

#include <QFileInfo>

namespace sf::gui {

ProjectDocument::ProjectDocument(QObject* parent) : QObject(parent) {
    connect(&undoStack_, &QUndoStack::cleanChanged, this, &ProjectDocument::stateChanged);
}

QString ProjectDocument::displayName() const {
    if (!hasProject_)
        return {};
    if (!filePath_.isEmpty())
        return QFileInfo(filePath_).fileName();
    return QString::fromStdString(project_.name) + " (unsaved)";
}

bool ProjectDocument::isModified() const {
    return hasProject_ && (neverSaved_ || !undoStack_.isClean());
}

void ProjectDocument::reset(Project project, const QString& path) {
    project_ = std::move(project);
    hasProject_ = true;
    filePath_ = path;
    neverSaved_ = path.isEmpty();
    gridsStale_ = false;
    undoStack_.clear();
    ++projectSerial_;
    emit projectReplaced();
    emit stateChanged();
    bumpGeneration();
}

void ProjectDocument::close() {
    project_ = Project{};
    hasProject_ = false;
    neverSaved_ = false;
    gridsStale_ = false;
    filePath_.clear();
    undoStack_.clear();
    ++projectSerial_;
    emit projectReplaced();
    emit stateChanged();
    bumpGeneration();
}

void ProjectDocument::bumpGeneration() {
    ++generation_;
    emit generationChanged();
}

void ProjectDocument::open(const QString& path) {
    Project loaded = loadProject(path.toStdString()); // throws before anything changes
    reset(std::move(loaded), QFileInfo(path).absoluteFilePath());
}

void ProjectDocument::setUpAxis(UpAxis up) {
    project_.up = up;
    emit upAxisChanged();
    bumpGeneration();
}

void ProjectDocument::setCoarse(std::optional<CoarseSetup> coarse) {
    project_.coarse = std::move(coarse);
    emit coarseChanged();
    bumpGeneration();
}

void ProjectDocument::setAccurate(std::optional<AccurateSetup> accurate) {
    project_.accurate = std::move(accurate);
    emit accurateChanged();
    bumpGeneration();
}

void ProjectDocument::setSkinStage(SkinStage stage, bool gridsStale) {
    sf::setSkinStage(project_, std::move(stage));
    gridsStale_ = gridsStale;
    emit skinChanged();
    bumpGeneration();
}

void ProjectDocument::setTrajectories(std::vector<Trajectory> trajectories) {
    project_.trajectories = std::move(trajectories);
    emit trajectoriesChanged();
    bumpGeneration();
}

void ProjectDocument::setTraining(std::optional<TrainingSet> training) {
    project_.training = std::move(training);
    emit trainingChanged();
    bumpGeneration();
}

void ProjectDocument::setStampEdit(int trajectory, int example, const StampEdit& edit) {
    project_.training->trajectories[std::size_t(trajectory)].stamps[std::size_t(example)].edit = edit;
    emit trainingChanged();
    bumpGeneration();
}

void ProjectDocument::removeExample(int trajectory, int example) {
    TrajectoryTraining& t = project_.training->trajectories[std::size_t(trajectory)];
    t.examples.erase(t.examples.begin() + example);
    if (std::size_t(example) < t.stamps.size())
        t.stamps.erase(t.stamps.begin() + example);
    emit trainingChanged();
    bumpGeneration();
}

void ProjectDocument::insertExample(int trajectory, int example, TrainingExample value, std::optional<Stamp> stamp) {
    TrajectoryTraining& t = project_.training->trajectories[std::size_t(trajectory)];
    t.examples.insert(t.examples.begin() + example, std::move(value));
    if (stamp)
        t.stamps.insert(t.stamps.begin() + example, std::move(*stamp));
    emit trainingChanged();
    bumpGeneration();
}

void ProjectDocument::saveAs(const QString& path) {
    saveProject(project_, path.toStdString());
    filePath_ = QFileInfo(path).absoluteFilePath();
    neverSaved_ = false;
    undoStack_.setClean();
    emit stateChanged();
}

} // namespace sf::gui
