#include "sim/contact/ProbeContact.h"

#include "mesh/Embedding.h"

#include <algorithm>
#include <cmath>

namespace sf {

ProbeContact::ProbeContact(const Embedding& embedding, std::vector<Eigen::Vector3d> restSkin,
                           std::vector<Eigen::Vector3d> restNormals, std::vector<double> nodeMass,
                           std::vector<char> fixed, ContactSettings settings)
    : embedding_(embedding), restSkin_(std::move(restSkin)), restNormals_(std::move(restNormals)),
      nodeMass_(std::move(nodeMass)), fixed_(std::move(fixed)), settings_(settings),
      before_(3 * nodeMass_.size()), previousX_(3 * nodeMass_.size()) {}

Eigen::Vector3d ProbeContact::skinPosition(const Eigen::VectorXd& x, int vertex) const {
    return embeddedPoint(embedding_, x, vertex);
}

void ProbeContact::gatherCandidates(const Eigen::VectorXd& x, const SphereTool& tool) {
    state_.vertices.clear();
    penetration_.clear();
    const double r2 = tool.radius * tool.radius;
    for (int j = 0; j < static_cast<int>(restSkin_.size()); ++j) {
        const Eigen::Vector3d s = skinPosition(x, j);
        const double d2 = (s - tool.pose.position).squaredNorm();
        if (d2 >= r2)
            continue;
        state_.vertices.push_back(j);
        penetration_.push_back(tool.radius - std::sqrt(d2));
    }
}

// Moves the free nodes of `vertex` so that the vertex moves by `delta`: the
// smallest mass-weighted node correction, dx_i = w_i / m_i * delta / sum_k w_k^2 / m_k.
void ProbeContact::correctVertex(Eigen::VectorXd& x, int vertex, const Eigen::Vector3d& delta) {
    double denominator = 0.0;
    for (Embedding::InnerIterator it(embedding_, vertex); it; ++it)
        if (!fixed_[it.col()])
            denominator += it.value() * it.value() / nodeMass_[it.col()];
    if (!(denominator > 0.0))
        return; // held by fixed nodes only: the support wins
    for (Embedding::InnerIterator it(embedding_, vertex); it; ++it)
        if (!fixed_[it.col()])
            x.segment<3>(3 * it.col()) += (it.value() / nodeMass_[it.col()] / denominator) * delta;
}

// Push out to the sphere's surface along the radius; Coulomb friction on the
// motion relative to the tool since the last frame (Macklin et al. 2014, Sec. 6.1).
Eigen::Vector3d ProbeContact::vertexCorrection(const Eigen::VectorXd& x, int k,
                                               const SphereTool& tool,
                                               const Eigen::Vector3d& toolMotion) {
    const int j = state_.vertices[k];
    const Eigen::Vector3d s = skinPosition(x, j);
    Eigen::Vector3d radial = s - tool.pose.position;
    double distance = radial.norm();
    if (distance >= tool.radius)
        return Eigen::Vector3d::Zero();
    // A vertex at the very centre goes out along its own outward normal.
    const Eigen::Vector3d n = distance > 1e-12 * tool.radius ? Eigen::Vector3d(radial / distance)
                                                             : restNormals_[j];
    const double depth = tool.radius - distance;
    Eigen::Vector3d delta = depth * n;
    if (havePrevious_ && settings_.friction > 0.0) {
        const Eigen::Vector3d relative = (s + delta - skinPosition(previousX_, j)) - toolMotion;
        const Eigen::Vector3d tangential = relative - relative.dot(n) * n;
        const double slip = tangential.norm();
        const double limit = settings_.friction * depth;
        delta -= slip <= limit ? tangential : Eigen::Vector3d(tangential * (limit / slip));
    }
    return delta;
}

void ProbeContact::summarise(const Eigen::VectorXd& before, const Eigen::VectorXd& x, double h) {
    state_.maxPenetration = 0.0;
    state_.toolForce.setZero();
    state_.contactPoint.setZero();
    state_.normal.setZero();
    if (state_.vertices.empty())
        return;
    // The object's reaction on the tool: minus the impulse of the corrections.
    for (int i = 0; i < static_cast<int>(nodeMass_.size()); ++i)
        state_.toolForce -= nodeMass_[i] * (x.segment<3>(3 * i) - before.segment<3>(3 * i)) / (h * h);
    double weight = 0.0;
    for (std::size_t k = 0; k < state_.vertices.size(); ++k) {
        const int j = state_.vertices[k];
        const double w = penetration_[k] + 1e-12;
        state_.contactPoint += w * restSkin_[j];
        state_.normal += w * restNormals_[j];
        weight += w;
        state_.maxPenetration = std::max(state_.maxPenetration, penetration_[k]);
    }
    // c lies on the skin: the contact vertex nearest the weighted centre.
    const Eigen::Vector3d centre = state_.contactPoint / weight;
    int nearest = state_.vertices.front();
    for (int j : state_.vertices)
        if ((restSkin_[j] - centre).squaredNorm() < (restSkin_[nearest] - centre).squaredNorm())
            nearest = j;
    state_.contactPoint = restSkin_[nearest];
    if (state_.normal.norm() > 0.0)
        state_.normal.normalize();
}

// The tool's sphere against the box around the grid: nothing to do when apart.
bool ProbeContact::mayTouch(const Eigen::VectorXd& x, const SphereTool& tool) const {
    const auto nodes = x.reshaped(3, x.size() / 3);
    const Eigen::Vector3d lo = nodes.rowwise().minCoeff(), hi = nodes.rowwise().maxCoeff();
    const Eigen::Vector3d p = tool.pose.position;
    return (p.cwiseMax(lo).cwiseMin(hi) - p).squaredNorm() < tool.radius * tool.radius;
}

const ContactState& ProbeContact::resolve(Eigen::VectorXd& x, const SphereTool& tool,
                                          const ToolPose& previous, double h) {
    if (!mayTouch(x, tool)) {
        state_.vertices.clear(); // keeps its capacity: no allocation next time
        summarise(x, x, h);
        previousX_ = x;
        havePrevious_ = true;
        return state_;
    }
    before_ = x;
    gatherCandidates(x, tool);
    const Eigen::Vector3d toolMotion = tool.pose.position - previous.position;
    for (int sweep = 0; sweep < settings_.iterations && !state_.vertices.empty(); ++sweep)
        for (int k = 0; k < static_cast<int>(state_.vertices.size()); ++k)
            correctVertex(x, state_.vertices[k], vertexCorrection(x, k, tool, toolMotion));
    summarise(before_, x, h);
    previousX_ = x;
    havePrevious_ = true;
    return state_;
}

} // namespace sf
