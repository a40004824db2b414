#pragma once
// The coarse simulation as the user drives it: the co-rotational model, the
// skin embedded in it (sc = Ac xc) and the sphere probe, advanced one tool pose
// per frame. Used by `stampforge-cli simulate`, the GUI's interactive mode and,
// later, the tandem trainer.

#include "mesh/Embedding.h"
#include "mesh/IndexedMesh.h"
#include "sim/coarse/CoarseModel.h"
#include "sim/contact/ProbeContact.h"

#include <Eigen/Geometry>
#include <memory>

namespace sf {

struct ProbeFrame {
    StepStats step;
    int contactVertices = 0;
    double touchedArea = 0.0;
    Eigen::Vector3d contactPoint = Eigen::Vector3d::Zero();
    Eigen::Vector3d contactNormal = Eigen::Vector3d::Zero();
    Eigen::Vector3d toolForce = Eigen::Vector3d::Zero();
    double milliseconds = 0.0;    // the whole frame: step and contact
    double maxDisplacement = 0.0; // of any grid node from its rest position
    bool finite = true;
    bool reused = false; // asleep with the tool away: the last frame's results stand
};

class ProbeSimulation {
public:
    // Throws InvalidParameter for bad settings or a radius that is not positive.
    ProbeSimulation(const HexGrid& grid, const CoarseSettings& settings, const IndexedMesh& skin,
                    double toolRadius, const ContactSettings& contact = {});
    // The contact refers to the skin, embedding and elements held here.
    ProbeSimulation(const ProbeSimulation&) = delete;
    ProbeSimulation& operator=(const ProbeSimulation&) = delete;

    // One frame: a model step, then the probe at `pose` pushes the skin out.
    ProbeFrame advance(const ToolPose& pose);
    void reset();
    // A teleport: the grid's nodes to `x` (3 N) at rest, the contact's record
    // of the skin forgotten. Throws InvalidParameter for a wrong size.
    void setPositions(const Eigen::VectorXd& x);

    const CoarseModel& model() const { return model_; }
    const Embedding& embedding() const { return embedding_; }
    const ContactState& contact() const { return contactState_; }
    // The last frame's footprint (ProbeContact::footprint), into `out`.
    void footprint(double margin, std::vector<int>& out) { contact_.footprint(margin, out); }
    double toolRadius() const { return tool_.radius; }
    // sc = Ac xc, written into `out` (resized once).
    void skinPositions(std::vector<Eigen::Vector3d>& out) const;
    // On by default. Off, every frame is computed in full (tests compare the two).
    void setReuseQuietFrames(bool reuse) { reuseQuietFrames_ = reuse; }

private:
    bool quietFrame(const ProbeFrame& frame) const;
    void finishFrame(ProbeFrame& frame);

    CoarseModel model_;
    IndexedMesh skin_;
    std::vector<std::array<int, 8>> elements_;
    Embedding embedding_;
    ProbeContact contact_;
    ContactState contactState_;
    SphereTool tool_;
    ToolPose previousPose_;
    bool havePose_ = false;
    Eigen::VectorXd x_; // scratch: positions under contact correction
    // The last frame, when it ended with the model asleep and out of contact:
    // the nodes' bounding box then, and its results.
    bool reuseQuietFrames_ = true;
    bool quiet_ = false;
    Eigen::AlignedBox3d quietBox_;
    ProbeFrame quietFrame_;
};

} // namespace sf
