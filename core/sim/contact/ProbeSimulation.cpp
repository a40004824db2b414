#include "sim/contact/ProbeSimulation.h"

#include "common/Error.h"

#include <chrono>

namespace sf {
namespace {

std::vector<double> nodeMasses(const CoarseModel& model) {
    std::vector<double> mass(model.nodeCount());
    for (int i = 0; i < model.nodeCount(); ++i)
        mass[i] = model.lumpedMass()[3 * i];
    return mass;
}

std::vector<char> fixedFlags(const CoarseModel& model) {
    std::vector<char> fixed(model.nodeCount(), 0);
    for (int i : model.settings().fixedNodes)
        fixed[i] = 1;
    return fixed;
}

double radiusChecked(double radius) {
    if (!(radius > 0.0) || !std::isfinite(radius))
        throw InvalidParameter("tool_radius", "must be a positive length");
    return radius;
}

} // namespace

ProbeSimulation::ProbeSimulation(const HexGrid& grid, const CoarseSettings& settings,
                                 const IndexedMesh& skin, double toolRadius,
                                 const ContactSettings& contact)
    : model_(grid, settings), skin_(skin), elements_(grid.elements),
      embedding_(embedPoints(skin.positions, grid)),
      contact_(skin_, embedding_, elements_, nodeMasses(model_), fixedFlags(model_), contact) {
    tool_.radius = radiusChecked(toolRadius);
    contact_.setResponse([this](const Eigen::VectorXd& dx, const std::vector<int>& vertices,
                                Eigen::VectorXd& move) {
        return model_.respondToCorrection(dx, embedding_.weights, vertices, move);
    });
}

// A frame can be skipped when the model slept through its step (so nothing
// moved), the last frame ended out of contact (so the contact's state, and its
// record of the skin's previous positions, are what a resolve would leave) and
// the tool's sphere misses the nodes' box (so the resolve would find nothing).
bool ProbeSimulation::quietFrame(const ProbeFrame& frame) const {
    if (!reuseQuietFrames_ || !quiet_ || !frame.step.asleep)
        return false;
    const Eigen::Vector3d p = tool_.pose.position;
    const Eigen::Vector3d nearest = p.cwiseMax(quietBox_.min()).cwiseMin(quietBox_.max());
    return (nearest - p).squaredNorm() >= tool_.radius * tool_.radius;
}

ProbeFrame ProbeSimulation::advance(const ToolPose& pose) {
    const auto start = std::chrono::steady_clock::now();
    ProbeFrame frame;
    frame.step = model_.step();
    tool_.pose = pose;
    if (quietFrame(frame)) {
        const StepStats step = frame.step;
        frame = quietFrame_;
        frame.step = step;
        frame.reused = true;
    } else {
        x_ = model_.positions();
        contactState_ = contact_.resolve(x_, tool_, havePose_ ? previousPose_ : pose,
                                         model_.settings().timeStep);
        if (contactState_.inContact())
            model_.correctPositions(x_);
        finishFrame(frame);
    }
    previousPose_ = pose;
    havePose_ = true;
    frame.milliseconds = std::chrono::duration<double, std::milli>(
                             std::chrono::steady_clock::now() - start).count();
    return frame;
}

void ProbeSimulation::finishFrame(ProbeFrame& frame) {
    frame.contactVertices = static_cast<int>(contactState_.vertices.size());
    frame.touchedArea = contactState_.touchedArea;
    frame.contactPoint = contactState_.contactPoint;
    frame.contactNormal = contactState_.normal;
    frame.toolForce = contactState_.toolForce;
    const Eigen::VectorXd& x = model_.positions();
    frame.finite = x.allFinite() && model_.velocities().allFinite();
    const auto nodes = x.reshaped(3, x.size() / 3);
    frame.maxDisplacement =
        (nodes - model_.restPositions().reshaped(3, x.size() / 3)).colwise().norm().maxCoeff();
    quiet_ = frame.step.asleep && !contactState_.inContact();
    if (quiet_) {
        quietBox_ = Eigen::AlignedBox3d(nodes.rowwise().minCoeff(), nodes.rowwise().maxCoeff());
        quietFrame_ = frame;
    }
}

void ProbeSimulation::reset() {
    model_.reset();
    contact_.reset();
    havePose_ = false;
    quiet_ = false;
}

void ProbeSimulation::setPositions(const Eigen::VectorXd& x) {
    model_.setPositions(x);
    model_.setVelocities(Eigen::VectorXd::Zero(x.size()));
    contact_.reset();
    havePose_ = false;
    quiet_ = false;
}

void ProbeSimulation::skinPositions(std::vector<Eigen::Vector3d>& out) const {
    embeddedPoints(embedding_.weights, model_.positions(), out);
}

} // namespace sf
