#include "train/TandemSimulation.h"

#include "common/Error.h"
#include "sim/fem/SupportAgreement.h"

#include <chrono>
#include <cmath>
#include <string>

namespace sf {

namespace {

// `coarse`, once its gravity is found to be the accurate model's.
const CoarseSettings& withSameGravity(const CoarseSettings& coarse, const AccurateSettings& accurate) {
    if (coarse.gravityEnabled != accurate.gravityEnabled)
        throw InvalidParameter(
            "gravity", std::string("is ") + (coarse.gravityEnabled ? "on" : "off") +
                           " in the coarse model and " + (accurate.gravityEnabled ? "on" : "off") +
                           " in the accurate one (rebuild the grids: the accurate stage takes the "
                           "scene's gravity)");
    if (coarse.gravityEnabled && coarse.gravity != accurate.gravity)
        throw InvalidParameter("gravity", "pulls differently in the coarse and the accurate model "
                                          "(rebuild the grids)");
    return coarse;
}

} // namespace

TandemSimulation::TandemSimulation(const HexGrid& coarseGrid, const CoarseSettings& coarseSettings,
                                   const HexGrid& accurateGrid,
                                   const AccurateSettings& accurateSettings,
                                   const IndexedMesh& skin, double toolRadius,
                                   const ContactSettings& contact,
                                   const TandemConstraint& constraint)
    : coarse_(coarseGrid, withSameGravity(coarseSettings, accurateSettings), skin, toolRadius,
              contact),
      accurate_(accurateGrid, accurateSettings, embedPoints(skin.positions, accurateGrid)),
      constraint_(constraint) {
    const double mismatch = supportMismatch(coarse_.embedding(), coarseSettings.fixedNodes,
                                            accurate_.skin(), accurateSettings.fixedNodes);
    if (mismatch > kSupportMismatchLimit)
        throw InvalidParameter(
            "supports", "hold different parts of the skin in the coarse and the accurate model (" +
                            std::to_string(int(std::lround(100.0 * mismatch))) +
                            "% of its vertices held in one only): the held motion would be "
                            "stored as detail; hold the bottom slab, or put boxes and planes on "
                            "the coarse grid's node layers");
}

const TandemFrame& TandemSimulation::advanceCoarse(const ToolPose& pose) {
    const auto start = std::chrono::steady_clock::now();
    frame_.coarse = coarse_.advance(pose);
    coarse_.skinPositions(frame_.sc);
    frame_.contactVertices = coarse_.contact().vertices;
    if (constraint_.region == ConstraintRegion::Footprint)
        coarse_.footprint(constraint_.marginFor(coarse_.toolRadius()), frame_.constraintVertices);
    else
        frame_.constraintVertices = frame_.contactVertices;
    frame_.milliseconds = std::chrono::duration<double, std::milli>(
                              std::chrono::steady_clock::now() - start).count();
    return frame_;
}

const TandemFrame& TandemSimulation::advance(const ToolPose& pose, const SolveControl& control) {
    const auto start = std::chrono::steady_clock::now();
    advanceCoarse(pose);
    solveAccurate(control);
    frame_.milliseconds = std::chrono::duration<double, std::milli>(
                              std::chrono::steady_clock::now() - start).count();
    return frame_;
}

const TandemFrame& TandemSimulation::solveAccurate(const SolveControl& control) {
    // The targets: the coarse skin at the constrained vertices this frame.
    targets_.vertices = frame_.constraintVertices;
    targets_.positions.resize(targets_.vertices.size());
    for (std::size_t i = 0; i < targets_.vertices.size(); ++i)
        targets_.positions[i] = frame_.sc[std::size_t(targets_.vertices[i])];
    frame_.accurate = accurate_.solve(targets_, control);
    accurate_.skinPositions(frame_.sa);
    frame_.detail.resize(frame_.sa.size());
    for (std::size_t j = 0; j < frame_.sa.size(); ++j)
        frame_.detail[j] = frame_.sa[j] - frame_.sc[j];
    return frame_;
}

void TandemSimulation::run(const Trajectory& trajectory,
                           const std::function<void(int, const TandemFrame&)>& perFrame,
                           const SolveControl& control) {
    for (int f = 0; f < trajectory.frameCount(); ++f) {
        if (control.cancel && control.cancel->load())
            return;
        advance(trajectory.poses[std::size_t(f)], control);
        if (perFrame)
            perFrame(f, frame_);
    }
}

void TandemSimulation::reset() {
    coarse_.reset();
    accurate_.reset();
    frame_ = {};
}

} // namespace sf
