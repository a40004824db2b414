// CoarseModel::step: one backward-Euler step of the co-rotational FEM, solved by
// preconditioned conjugate gradients with Dirichlet filtering.
#include "sim/coarse/CoarseModel.h"
#include "sim/coarse/CorotationalHexes.h"
#include "sim/coarse/RestPreconditioner.h"
#include "sim/coarse/StepResponse.h"

#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>

namespace sf {

StepStats CoarseModel::step(double h) {
    kTimeStep.check(h);
    StepStats stats;
    if (asleep_) {
        stats.asleep = true;
        return stats;
    }
    const auto start = std::chrono::steady_clock::now();
    stats.rotationIterations = updateForces();
    if (fallsAsleep(h)) {
        stats.asleep = true;
    } else {
        if (h != factoredStep_)
            refactor(h);
        collectConstraints(h);
        const StepStats solved = solve(h);
        stats.solverIterations = solved.solverIterations;
        stats.residual = solved.residual;
        dvPrevious_.swap(dvLast_);
        dvLast_.noalias() = vNew_ - v_;
        v_.swap(vNew_);
        x_.noalias() += h * v_;
        for (const Constraint& c : constraints_)
            if (c.normal.isZero())
                x_.segment<3>(3 * c.node) = c.target; // exact, not x + h (p - x) / h
        forcesStale_ = true;
        lastStep_ = h;
        clearPrescriptions();
    }
    stats.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return stats;
}

// A0 = (1 + h alpha) M + (h beta + h^2) K0: the system matrix of a step from rest.
void CoarseModel::refactor(double h) {
    massCoefficient_ = 1.0 + h * settings_.damping.alpha;
    stiffnessCoefficient_ = h * settings_.damping.beta + h * h;
    Eigen::SparseMatrix<double> A = stiffnessCoefficient_ * hexes_->restStiffness(nodeCount_);
    A.diagonal() += massCoefficient_ * mass_; // every node is in an element: K0_ii > 0 exists
    std::vector<bool> eliminated(std::size_t(A.rows()), false);
    for (int node = 0; node < nodeCount_; ++node)
        for (int i = 0; i < 3; ++i)
            eliminated[std::size_t(3 * node + i)] = fixed_[std::size_t(node)];
    preconditioner_->factorize(A, eliminated, massCoefficient_ * mass_.minCoeff());
    factoredStep_ = h;
    response_->reset(fixed_);
}

// The contact's corrections after the last step, spread by that step's system.
std::optional<Eigen::Vector3d> CoarseModel::respondToCorrection(
    const Eigen::VectorXd& dx, const Eigen::SparseMatrix<double, Eigen::RowMajor>& weights,
    const std::vector<int>& vertices, Eigen::VectorXd& move) {
    const double h = lastStep_ > 0.0 ? lastStep_ : settings_.timeStep;
    if (h != factoredStep_)
        refactor(h);
    return response_->spread(*preconditioner_, hexes_->nodeRotations(), h, dx, weights, vertices,
                             move);
}

// Fixed nodes stay (v+ = 0) unless prescribed; a prescription reaches its target
// in this step: v+ = (p - x) / h, or its normal component only.
void CoarseModel::collectConstraints(double h) {
    constraints_.clear();
    for (int node : settings_.fixedNodes)
        if (prescribedSlot_[std::size_t(node)] < 0)
            constraints_.push_back(
                {node, Eigen::Vector3d::Zero(), x_.segment<3>(3 * node), Eigen::Vector3d::Zero()});
    for (Constraint c : prescribed_) {
        const Eigen::Vector3d move = c.target - x_.segment<3>(3 * c.node);
        const bool along = !c.normal.isZero();
        c.velocity = (along ? Eigen::Vector3d(c.normal * c.normal.dot(move)) : move) / h;
        if (along && fixed_[std::size_t(c.node)]) { // a fixed node does not slide
            c.normal.setZero();
            c.target = x_.segment<3>(3 * c.node) + h * c.velocity;
        }
        constraints_.push_back(c);
    }
}

// S y: the constrained components removed (Baraff & Witkin 1998, Sec. 5.3).
void CoarseModel::filter(Eigen::VectorXd& y) const {
    for (const Constraint& c : constraints_) {
        auto yc = y.segment<3>(3 * c.node);
        if (c.normal.isZero())
            yc.setZero();
        else
            yc -= c.normal * c.normal.dot(yc);
    }
}

// Moves the constrained components of y, times `scale`, into reaction_ (which
// collects the constrained part of the residual) and leaves S y in y.
void CoarseModel::splitConstrained(Eigen::VectorXd& y, double scale) {
    for (const Constraint& c : constraints_) {
        auto yc = y.segment<3>(3 * c.node);
        const Eigen::Vector3d part =
            c.normal.isZero() ? Eigen::Vector3d(yc) : Eigen::Vector3d(c.normal * c.normal.dot(yc));
        reaction_.segment<3>(3 * c.node) += scale * part;
        yc -= part;
    }
}

// A y = (1 + h alpha) M y + (h beta + h^2) sum_e R_e K_e R_e^T y_e.
void CoarseModel::applySystem(const Eigen::VectorXd& y, Eigen::VectorXd& Ay) const {
    Ay.noalias() = massCoefficient_ * mass_.cwiseProduct(y);
    hexes_->addWarpedStiffnessTimes(y, stiffnessCoefficient_, Ay);
}

// z = S B A0^-1 B^T S r with B = diag(nodal rotations): in the nodes' frames the
// warped system is close to the rest one, also when the object turns far.
void CoarseModel::precondition() {
    // r is kept filtered (S r = r), so only the result needs filtering.
    preconditioner_->applyInFrames(r_, hexes_->nodeRotations(), z_);
    filter(z_);
}

// Modified PCG (Baraff & Witkin 1998): the initial guess satisfies the
// constraints, and filtering keeps every update off the constrained components.
StepStats CoarseModel::solve(double h) {
    // b = M v + h (f_el(x) + f_ext + M g)
    b_.noalias() = mass_.cwiseProduct(v_) + h * (elasticForce_ + externalForce_);
    if (settings_.gravityEnabled)
        for (int node = 0; node < nodeCount_; ++node)
            b_.segment<3>(3 * node) += (h * mass_[3 * node]) * settings_.gravity;
    // Warm start: the change of velocity extrapolated from the last two steps.
    vNew_.noalias() = v_ + 2.0 * dvLast_ - dvPrevious_;
    for (const Constraint& c : constraints_) {
        auto vc = vNew_.segment<3>(3 * c.node);
        if (c.normal.isZero())
            vc = c.velocity;
        else
            vc += c.velocity - c.normal * c.normal.dot(vc);
    }
    // r = b - A v+ is kept filtered; its constrained part goes to reaction_.
    reaction_.setZero();
    applySystem(vNew_, q_);
    r_.noalias() = b_ - q_;
    splitConstrained(r_, 1.0);
    if (constraints_.empty())
        balanceMomentum();
    z_ = b_;
    filter(z_);
    const double bNorm = z_.norm();
    // The floor only matters when b is ~0: velocity errors of 1e-9 sizes per second.
    const double floor = 1e-9 * size_ * mass_.norm();
    const double threshold = std::max(settings_.solverTolerance * bNorm, floor);
    hexes_->updateNodeRotations(nodeRotationsFromScratch_, fixed_);
    nodeRotationsFromScratch_ = false;
    StepStats stats;
    double rNorm = r_.norm();
    double rz = 0.0;
    while (rNorm > threshold && stats.solverIterations < settings_.solverMaxIterations) {
        precondition();
        const double rzNew = r_.dot(z_);
        if (stats.solverIterations == 0)
            p_ = z_;
        else
            p_ = z_ + (rzNew / rz) * p_;
        rz = rzNew;
        applySystem(p_, q_);
        const double pq = p_.dot(q_);
        if (!(pq > 0.0))
            break; // p = 0 or a non-positive direction: nothing left to gain
        const double alpha = rz / pq;
        vNew_ += alpha * p_;
        splitConstrained(q_, -alpha);
        r_ -= alpha * q_;
        rNorm = r_.norm();
        ++stats.solverIterations;
    }
    if (constraints_.empty())
        balanceMomentum();
    stats.residual = bNorm > 0.0 ? rNorm / bNorm : rNorm;
    // r = b - A v+ = -h f_reaction on the constrained components.
    for (const Constraint& c : constraints_)
        reaction_.segment<3>(3 * c.node) /= -h;
    return stats;
}

// A free object: A t = (1 + h alpha) M t for every translation t (each K_e
// annihilates translations), so shifting v+ by a uniform velocity changes the
// residual by -(1 + h alpha) M times it. Choosing the shift that makes sum r = 0,
// a Galerkin correction on the translations, gives the exact momentum balance
// sum m v+ = (sum m v + h sum f) / (1 + h alpha): momentum is conserved to
// round-off, not merely to the solver tolerance. Done before CG (a better
// start) and after it.
void CoarseModel::balanceMomentum() {
    Eigen::Vector3d net = Eigen::Vector3d::Zero();
    double totalMass = 0.0;
    for (int node = 0; node < nodeCount_; ++node) {
        net += r_.segment<3>(3 * node);
        totalMass += mass_[3 * node];
    }
    if (!(totalMass > 0.0))
        return;
    const Eigen::Vector3d shift = net / (massCoefficient_ * totalMass);
    for (int node = 0; node < nodeCount_; ++node) {
        vNew_.segment<3>(3 * node) += shift;
        r_.segment<3>(3 * node) -= (massCoefficient_ * mass_[3 * node]) * shift;
    }
}

int CoarseModel::updateForces() const {
    if (!forcesStale_)
        return 0;
    const int iterations = hexes_->updateRotations(x_, rotationsFromScratch_);
    nodeRotationsFromScratch_ = nodeRotationsFromScratch_ || rotationsFromScratch_;
    elasticForce_.setZero();
    elasticEnergy_ = hexes_->addElasticForces(x_, elasticForce_);
    forcesStale_ = rotationsFromScratch_ = false;
    return iterations;
}

// At rest: every free node slower than the sleep speed, and its net force too
// weak to make it faster within one step, for sleep_frames steps.
bool CoarseModel::fallsAsleep(double h) {
    if (settings_.sleepSpeed <= 0.0 || !prescribed_.empty()) {
        quietSteps_ = 0;
        return false;
    }
    const double limit = settings_.sleepSpeed * size_;
    const Eigen::Vector3d g =
        settings_.gravityEnabled ? settings_.gravity : Eigen::Vector3d::Zero();
    bool quiet = true;
    for (int node = 0; node < nodeCount_ && quiet; ++node) {
        if (fixed_[std::size_t(node)])
            continue;
        const double m = mass_[3 * node];
        const Eigen::Vector3d f =
            elasticForce_.segment<3>(3 * node) + externalForce_.segment<3>(3 * node) + m * g;
        quiet = v_.segment<3>(3 * node).norm() < limit && h * f.norm() < limit * m;
    }
    quietSteps_ = quiet ? quietSteps_ + 1 : 0;
    if (quietSteps_ < settings_.sleepFrames)
        return false;
    asleep_ = true;
    v_.setZero();
    dvLast_.setZero();
    dvPrevious_.setZero();
    return true;
}

} // namespace sf
