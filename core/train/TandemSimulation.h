#pragma once
// Tandem stepping (method.md, pre-computation steps 1-3): per frame the coarse
// probe simulation advances one tool pose, and the accurate model solves
// quasi-statically with its skin held on the coarse skin at the contact
// vertices (or over the tool's footprint: TandemConstraint.h),
// (Aa xa)_j = (Ac xc)_j. The frame then holds sc = Ac xc,
// sa = Aa xa and the detail d = sa - sc, near zero in the contact region and
// free to differ (bulge, wrinkle) elsewhere. The training stage stores these.

#include "mesh/IndexedMesh.h"
#include "sim/accurate/AccurateModel.h"
#include "sim/contact/ProbeSimulation.h"
#include "train/TandemConstraint.h"
#include "train/Trajectory.h"

#include <functional>
#include <vector>

namespace sf {

struct TandemFrame {
    ProbeFrame coarse;
    AccurateSolveStats accurate;
    std::vector<int> contactVertices;    // the touched set
    std::vector<int> constraintVertices; // where the accurate skin is held: touched set or footprint
    std::vector<Eigen::Vector3d> sc, sa, detail; // per skin vertex
    double milliseconds = 0.0;                   // the whole frame
};

class TandemSimulation {
public:
    // The accurate settings' fixed nodes must hold the same part of the skin as
    // the coarse ones (heldNodes() of the same supports on each grid).
    // Throws InvalidParameter for bad settings, for supports that hold different
    // parts of the skin (above kSupportMismatchLimit), and for gravity that does
    // not act on both models alike: the difference would be stored as detail.
    TandemSimulation(const HexGrid& coarseGrid, const CoarseSettings& coarseSettings,
                     const HexGrid& accurateGrid, const AccurateSettings& accurateSettings,
                     const IndexedMesh& skin, double toolRadius,
                     const ContactSettings& contact = {}, const TandemConstraint& constraint = {});

    // One frame; the returned frame stays valid until the next call.
    const TandemFrame& advance(const ToolPose& pose, const SolveControl& control = {});
    // One frame of the coarse model only (a frame that trains nothing): the
    // frame's coarse part and contact sets are updated, sa and d are not, and
    // the accurate model keeps its last state (it is quasi-static: the next
    // solve starts from there).
    const TandemFrame& advanceCoarse(const ToolPose& pose);
    // The accurate solve for the coarse state of the last advanceCoarse: with
    // it, that frame is what advance would have made.
    const TandemFrame& solveAccurate(const SolveControl& control = {});
    // Every pose of the trajectory from the current state, `perFrame` after
    // each; stops early when the control's cancel flag is set.
    void run(const Trajectory& trajectory, const std::function<void(int, const TandemFrame&)>& perFrame,
             const SolveControl& control = {});
    void reset();

    const ProbeSimulation& coarse() const { return coarse_; }
    const AccurateModel& accurate() const { return accurate_; }
    const TandemFrame& frame() const { return frame_; }

private:
    ProbeSimulation coarse_;
    AccurateModel accurate_;
    TandemConstraint constraint_;
    TandemFrame frame_;
    TandemTargets targets_;
    double accurateCellSize_;
};

} // namespace sf
