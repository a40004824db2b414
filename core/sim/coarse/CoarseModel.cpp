// CoarseModel: construction, state, loads and constraints. The time step itself
// is in CoarseStep.cpp.
#include "sim/coarse/CoarseModel.h"

#include "common/Error.h"
#include "sim/coarse/CorotationalHexes.h"
#include "sim/coarse/RestPreconditioner.h"
#include "sim/coarse/StepResponse.h"

#include <string>

namespace sf {
namespace {

Eigen::VectorXd flatten(const std::vector<Eigen::Vector3d>& points) {
    Eigen::VectorXd flat(3 * Eigen::Index(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i)
        flat.segment<3>(3 * Eigen::Index(i)) = points[i];
    return flat;
}

double boundingDiagonal(const std::vector<Eigen::Vector3d>& points) {
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d& p : points)
        box.extend(p);
    return points.empty() ? 0.0 : box.diagonal().norm();
}

void checkNodeIndex(const char* what, int node, int nodeCount) {
    if (node < 0 || node >= nodeCount)
        throw InvalidParameter(what, "node " + std::to_string(node) +
                                         " is out of range: must be in [0, " +
                                         std::to_string(nodeCount) + ")");
}

void checkVector(const char* what, const Eigen::VectorXd& y, int nodeCount) {
    if (y.size() != 3 * Eigen::Index(nodeCount))
        throw InvalidParameter(what, "size " + std::to_string(y.size()) + " must be 3 x " +
                                         std::to_string(nodeCount) + " nodes");
    if (!y.allFinite())
        throw InvalidParameter(what, "must be finite");
}

} // namespace

std::vector<int> CoarseSettings::elementsWithOwnModulus() const {
    std::vector<int> own;
    for (std::size_t e = 0; e < youngsModuli.size(); ++e)
        if (youngsModuli[e] != material.youngsModulus)
            own.push_back(int(e));
    return own;
}

void CoarseSettings::validate(const HexGrid& grid) const {
    if (grid.empty())
        throw InvalidParameter("grid", "has no elements");
    material.validate();
    damping.validate();
    kTimeStep.check(timeStep);
    if (!gravity.allFinite())
        throw InvalidParameter("gravity", "must be finite");
    for (int node : fixedNodes)
        checkNodeIndex("fixed_nodes", node, grid.nodeCount());
    kSolverTolerance.check(solverTolerance);
    kSolverMaxIterations.check(solverMaxIterations);
    kSleepSpeed.check(sleepSpeed);
    kSleepFrames.check(sleepFrames);
}

CoarseModel::CoarseModel(const HexGrid& grid, const CoarseSettings& settings)
    : settings_(settings), nodeCount_(grid.nodeCount()) {
    settings_.validate(grid);
    hexes_ = std::make_unique<CorotationalHexes>(
        grid, settings_.material, settings_.volumeIntegration, settings_.youngsModuli);
    preconditioner_ = std::make_unique<RestPreconditioner>();
    response_ = std::make_unique<StepResponse>(nodeCount_, fixed_);
    x0_ = flatten(grid.nodes);
    size_ = boundingDiagonal(grid.nodes);
    mass_ = hexes_->lumpedMass(nodeCount_, settings_.material.density);
    for (Eigen::VectorXd* y : {&x_, &v_, &elasticForce_, &externalForce_, &reaction_, &b_, &vNew_,
                               &dvLast_, &dvPrevious_, &r_, &z_, &p_, &q_})
        y->setZero(3 * nodeCount_);
    prescribedSlot_.assign(std::size_t(nodeCount_), -1);
    prescribed_.reserve(64);
    setFixedNodes(settings_.fixedNodes);
    reset();
}

CoarseModel::~CoarseModel() = default;

int CoarseModel::elementCount() const {
    return hexes_->elementCount();
}

const Eigen::Matrix3d& CoarseModel::rotation(int element) const {
    updateForces();
    return hexes_->rotation(element);
}

const Eigen::VectorXd& CoarseModel::elasticForces() const {
    updateForces();
    return elasticForce_;
}

double CoarseModel::elasticEnergy() const {
    updateForces();
    return elasticEnergy_;
}

void CoarseModel::reset() {
    x_ = x0_;
    v_.setZero();
    dvLast_.setZero();
    dvPrevious_.setZero();
    externalForce_.setZero();
    reaction_.setZero();
    clearPrescriptions();
    hexes_->resetRotations();
    forcesStale_ = true;
    rotationsFromScratch_ = true;
    wake();
}

void CoarseModel::setPositions(const Eigen::VectorXd& x) {
    checkVector("positions", x, nodeCount_);
    x_ = x;
    forcesStale_ = true;
    rotationsFromScratch_ = true;
    wake();
}

void CoarseModel::correctPositions(const Eigen::VectorXd& x) {
    checkVector("positions", x, nodeCount_);
    if (x == x_)
        return;
    if (lastStep_ > 0.0)
        v_ += (x - x_) / lastStep_;
    x_ = x;
    forcesStale_ = true;
    wake();
}

void CoarseModel::setVelocities(const Eigen::VectorXd& v) {
    checkVector("velocities", v, nodeCount_);
    v_ = v;
    for (int node = 0; node < nodeCount_; ++node)
        if (fixed_[std::size_t(node)])
            v_.segment<3>(3 * node).setZero();
    dvLast_.setZero();
    dvPrevious_.setZero();
    wake();
}

double CoarseModel::kineticEnergy() const {
    return 0.5 * mass_.cwiseProduct(v_).dot(v_);
}

Eigen::Vector3d CoarseModel::linearMomentum() const {
    Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
    for (int node = 0; node < nodeCount_; ++node)
        momentum += mass_[3 * node] * v_.segment<3>(3 * node);
    return momentum;
}

void CoarseModel::setExternalForces(const Eigen::VectorXd& f) {
    checkVector("external_forces", f, nodeCount_);
    if (f == externalForce_)
        return;
    externalForce_ = f;
    wake();
}

void CoarseModel::clearExternalForces() {
    setExternalForces(Eigen::VectorXd::Zero(x_.size()));
}

void CoarseModel::setGravity(bool enabled, const Eigen::Vector3d& gravity) {
    if (!gravity.allFinite())
        throw InvalidParameter("gravity", "must be finite");
    if (enabled == settings_.gravityEnabled && gravity == settings_.gravity)
        return;
    settings_.gravityEnabled = enabled;
    settings_.gravity = gravity;
    wake();
}

void CoarseModel::checkNode(int node) const {
    checkNodeIndex("node", node, nodeCount_);
}

void CoarseModel::prescribe(int node, const Eigen::Vector3d& position) {
    prescribeAlong(node, Eigen::Vector3d::Zero(), position);
}

void CoarseModel::prescribeAlong(int node, const Eigen::Vector3d& normal,
                                 const Eigen::Vector3d& position) {
    checkNode(node);
    if (!position.allFinite() || !normal.allFinite())
        throw InvalidParameter("prescription", "must be finite");
    const double length = normal.norm();
    const Eigen::Vector3d unit = length > 0.0 ? Eigen::Vector3d(normal / length) : normal;
    int& slot = prescribedSlot_[std::size_t(node)];
    if (slot < 0) {
        slot = int(prescribed_.size());
        prescribed_.push_back({node, unit, position, Eigen::Vector3d::Zero()});
    } else {
        prescribed_[std::size_t(slot)] = {node, unit, position, Eigen::Vector3d::Zero()};
    }
    wake();
}

void CoarseModel::clearPrescriptions() {
    for (const Constraint& c : prescribed_)
        prescribedSlot_[std::size_t(c.node)] = -1;
    prescribed_.clear();
}

void CoarseModel::setFixedNodes(const std::vector<int>& nodes) {
    for (int node : nodes)
        checkNodeIndex("fixed_nodes", node, nodeCount_);
    settings_.fixedNodes = nodes;
    fixed_.assign(std::size_t(nodeCount_), false);
    for (int node : nodes) {
        fixed_[std::size_t(node)] = true;
        v_.segment<3>(3 * node).setZero();
    }
    constraints_.reserve(nodes.size() + 64);
    factoredStep_ = 0.0;
    nodeRotationsFromScratch_ = true; // fixed nodes' frames were not tracked
    wake();
}

void CoarseModel::setYoungsModuli(const std::vector<double>& perElement) {
    hexes_->setYoungsModuli(perElement);
    settings_.youngsModuli = perElement;
    factoredStep_ = 0.0;
    forcesStale_ = true;
    wake();
}

void CoarseModel::wake() {
    asleep_ = false;
    quietSteps_ = 0;
}

} // namespace sf
