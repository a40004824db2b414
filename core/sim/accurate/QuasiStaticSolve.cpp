// AccurateModel::solve: one quasi-static frame by Newton's method with load
// stepping (AccurateModel.h).
#include "common/Error.h"
#include "sim/accurate/AccurateModel.h"
#include "sim/solve/CholeskyFactor.h"
#include "sim/solve/HexSparsity.h"
#include "sim/solve/LocalCorrection.h"
#include "sim/solve/PreconditionedCg.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <string>

namespace sf {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Armijo's sufficient decrease, c = 1e-4 (Nocedal & Wright, 3.1).
constexpr double kArmijo = 1e-4;
constexpr int kMaxLineSearchHalvings = 40;
constexpr int kMaxStepDoublings = 10;

// Inexact Newton (Eisenstat & Walker 1996): CG's relative tolerance for a
// direction (cgTolerance). A factor is cheaper than ~40 of its solves only
// for small systems; past 20 iterations the next direction is factorised
// afresh. The predictor solves to kCgTolerance.
constexpr double kCgTolerance = 1e-4;
constexpr double kCgLoosest = 1e-2;
constexpr int kCgMaxIterations = 40;
constexpr int kCgStaleIterations = 20;

// The local correction's region (LocalCorrection.h): the nodes of the
// vertices whose contact changed since the factor and this many element
// layers around them (at 28,800 elements: 16 CG iterations a growing-contact
// frame with 2, 21 with 1, 12 with 3 but a 3x larger local factor); a new
// factor instead when the region would exceed this share of the DOFs.
constexpr int kLocalLayers = 2;
constexpr double kLocalMaxShare = 0.25;

} // namespace

void AccurateModel::checkTargets(const TandemTargets& targets) {
    if (targets.vertices.size() != targets.positions.size())
        throw InvalidParameter("tandem_targets", "needs one position per vertex");
    for (std::size_t i = 0; i < targets.vertices.size(); ++i) {
        const int j = targets.vertices[i];
        if (j < 0 || j >= skin_.weights.rows())
            throw InvalidParameter("tandem_targets", "vertex " + std::to_string(j) +
                                                         " is not a skin vertex");
        if (!targets.positions[i].allFinite())
            throw InvalidParameter("tandem_targets", "must be finite");
        if (inTargets_[std::size_t(j)]) {
            for (std::size_t k = 0; k < i; ++k)
                inTargets_[std::size_t(targets.vertices[k])] = 0;
            throw InvalidParameter("tandem_targets", "vertex " + std::to_string(j) +
                                                         " is listed twice");
        }
        inTargets_[std::size_t(j)] = 1;
    }
    for (int j : targets.vertices)
        inTargets_[std::size_t(j)] = 0;
}

Eigen::Vector3d AccurateModel::skinPosition(const Eigen::VectorXd& x, int vertex) const {
    return embeddedPoint(skin_.weights, x, vertex);
}

AccurateSolveStats AccurateModel::solve(const TandemTargets& targets, const SolveControl& control) {
    const auto start = Clock::now();
    checkTargets(targets);
    AccurateSolveStats stats;
    setContact(targets);
    fullLoad_ = externalForce_;
    if (settings_.gravityEnabled)
        fullLoad_ += nodalGravity_;
    startLoad_ = convergedLoad_;
    const bool scales = changeScales(targets);
    const int iterations = scales ? settings_.newtonMaxIterations
                                  : settings_.newtonMaxIterations * (settings_.loadHalvings + 1);
    double done = 0.0, increment = 1.0;
    while (done < 1.0 && !stats.cancelled) {
        const double fraction = std::min(1.0, done + increment);
        setLoadStep(targets, fraction);
        moveFixedDofs(fraction);
        // The fixed DOFs' move since the last converged load step (setPositions
        // may have put them at their goal already).
        for (Eigen::Index dof = 0; dof < x_.size(); ++dof)
            lift_[dof] = fixedDof_[std::size_t(dof)]
                             ? (fraction - done) * (fixedTarget_[dof] - convergedX_[dof])
                             : 0.0;
        start_ = x_;
        if (!lift_.isZero(0.0))
            predict(stats);
        if (newton(control, stats, done, iterations)) {
            done = fraction;
            ++stats.loadSteps;
            increment *= 2.0; // the halving was local: grow back
        } else {
            x_ = start_;
            if (stats.cancelled || stats.overBudget || !scales || ++stats.loadHalvings > settings_.loadHalvings)
                break; // a step with nothing to scale would only repeat itself
            increment *= 0.5;
        }
    }
    // x_'s free DOFs are the last converged load step's; its fixed ones go
    // where that step put them (a failed step had moved them further).
    moveFixedDofs(done);
    // The vertices held from here: after a failed solve the released ones too
    // (partly let go of), which the next solve lets go of from where they are.
    const auto heldEnd = done == 1.0
                             ? contact_.begin() + std::ptrdiff_t(targets.vertices.size())
                             : contact_.end();
    heldVertices_.assign(contact_.begin(), heldEnd);
    convergedLoad_ = startLoad_ + done * (fullLoad_ - startLoad_);
    convergedX_ = x_;
    stats.loadFraction = done;
    stats.converged = done == 1.0;
    if (!stats.converged) { // the last residual was of a rejected iterate
        setLoadStep(targets, 1.0);
        trial_ = x_;
        for (Eigen::Index dof = 0; dof < x_.size(); ++dof)
            if (fixedDof_[std::size_t(dof)])
                trial_[dof] = fixedTarget_[dof];
        stats.relativeResidual = relativeResidual(trial_);
    }
    setLoadStep(targets, done);
    summarise(targets, stats);
    stats.milliseconds = millisecondsSince(start);
    return stats;
}

// Whether a load step scales any of the frame's change: its targets, loads,
// supports or released vertices. A frame with none (a body left to relax, as
// from an inverted start) would repeat the same Newton iterations in a halved
// step: it gets those of all its halvings at once instead, and is not halved.
bool AccurateModel::changeScales(const TandemTargets& targets) const {
    if (fullLoad_ != startLoad_ || contact_.size() != targets.vertices.size())
        return true;
    for (std::size_t i = 0; i < targets.vertices.size(); ++i)
        if (targets.positions[i] != startTarget_[i])
            return true;
    for (Eigen::Index dof = 0; dof < x_.size(); ++dof)
        if (fixedDof_[std::size_t(dof)] && fixedTarget_[dof] != convergedX_[dof])
            return true;
    return false;
}

// The net force on the free DOFs over the forces in play, at x for the
// current load step's targets and loads.
double AccurateModel::relativeResidual(const Eigen::VectorXd& x) {
    assemble(x, false);
    addPenaltyAndLoads(x);
    return gradient_.norm() / residualScale_;
}

AccurateModel::Linearisation AccurateModel::linearise(const Eigen::VectorXd& x,
                                                      const TandemTargets& targets, bool project) {
    checkTargets(targets);
    if (x.size() != x_.size())
        throw InvalidParameter("positions", "must be 3 x " + std::to_string(nodeCount_) + " values");
    contact_ = targets.vertices;
    target_ = targets.positions;
    weight_.assign(contact_.size(), 1.0);
    load_ = externalForce_;
    if (settings_.gravityEnabled)
        load_ += nodalGravity_;
    assemble(x, project);
    Linearisation out;
    out.energy = addPenaltyAndLoads(x) - load_.dot(x - x0_);
    for (std::size_t e = 0; e < elementEnergy_.size(); ++e) {
        out.energy += elementEnergy_[e];
        out.invertedElements += elementInverted_[e];
    }
    out.gradient = gradient_;
    // The upper triangle, permuted, back to the full matrix in DOF order.
    std::vector<int> dofAt(std::size_t(x.size()));
    for (int dof = 0; dof < int(x.size()); ++dof)
        dofAt[std::size_t(sparsity_->permuted(dof))] = dof;
    std::vector<Eigen::Triplet<double>> entries;
    const HexSparsity::Matrix& H = sparsity_->matrix();
    for (int c = 0; c < H.outerSize(); ++c)
        for (HexSparsity::Matrix::InnerIterator it(H, c); it; ++it) {
            const int row = dofAt[std::size_t(it.row())], col = dofAt[std::size_t(c)];
            entries.emplace_back(row, col, it.value());
            if (row != col)
                entries.emplace_back(col, row, it.value());
        }
    out.hessian.resize(x.size(), x.size());
    out.hessian.setFromTriplets(entries.begin(), entries.end());
    return out;
}

// The penalised vertices of this solve: the targets' first, then those held
// before that the targets release, each at its place at the start. A released
// vertex's weight falls from 1 to 0 over the load steps (setLoadStep): letting
// go of a pressed patch at once was not a load that halving could scale, and
// a snapping element failed at every halving (Wuson, 36 accurate cells).
void AccurateModel::setContact(const TandemTargets& targets) {
    heldTargets_ = targets.vertices;
    contact_ = targets.vertices;
    for (int j : targets.vertices)
        inTargets_[std::size_t(j)] = 1;
    for (int j : heldVertices_)
        if (!inTargets_[std::size_t(j)])
            contact_.push_back(j);
    for (int j : targets.vertices)
        inTargets_[std::size_t(j)] = 0;
    target_.resize(contact_.size());
    weight_.assign(contact_.size(), 1.0);
    startTarget_.resize(contact_.size());
    for (std::size_t i = 0; i < contact_.size(); ++i)
        startTarget_[i] = target_[i] = skinPosition(x_, contact_[i]);
}

void AccurateModel::setLoadStep(const TandemTargets& targets, double fraction) {
    for (std::size_t i = 0; i < targets.vertices.size(); ++i)
        target_[i] = startTarget_[i] + fraction * (targets.positions[i] - startTarget_[i]);
    // The penalty is ~tandemStiffness times the elements' stiffness: a weight
    // falling linearly would hold a released vertex until the last step and
    // leave the whole relaxation to it. This one lets go evenly: the penalty
    // over the elastic stiffness is about (1 - fraction) / fraction.
    const double ratio = std::max(settings_.tandemStiffness, 1.0);
    for (std::size_t i = targets.vertices.size(); i < contact_.size(); ++i)
        weight_[i] = (1.0 - fraction) / (1.0 + (ratio - 1.0) * fraction);
    load_ = startLoad_ + fraction * (fullLoad_ - startLoad_);
}

// Moved supports are a load too: their DOFs go the same fraction of the way
// from where the last solve left them (convergedX_) to their goal.
void AccurateModel::moveFixedDofs(double fraction) {
    for (Eigen::Index dof = 0; dof < x_.size(); ++dof)
        if (fixedDof_[std::size_t(dof)])
            x_[dof] = convergedX_[dof] + fraction * (fixedTarget_[dof] - convergedX_[dof]);
}

void AccurateModel::summarise(const TandemTargets& targets, AccurateSolveStats& stats) const {
    for (std::size_t i = 0; i < targets.vertices.size(); ++i)
        stats.maxConstraintError = std::max(
            stats.maxConstraintError, (skinPosition(x_, contact_[i]) - targets.positions[i]).norm());
    stats.maxConstraintErrorRelative = stats.maxConstraintError / cellSize_;
    stats.energy = totalEnergy(x_, &stats.invertedElements);
}

double AccurateModel::penaltyEnergy(const Eigen::VectorXd& x) const {
    double sum = 0.0;
    for (std::size_t i = 0; i < contact_.size(); ++i)
        sum += weight_[i] * (skinPosition(x, contact_[i]) - target_[i]).squaredNorm();
    return 0.5 * tandemK_ * sum;
}

// The loads' potential is taken from the rest positions so that it stays of
// the size of the elastic energy (its round-off decides the line search).
double AccurateModel::totalEnergy(const Eigen::VectorXd& x, int* inverted) const {
    return energy(x, inverted) - load_.dot(x - x0_) + penaltyEnergy(x);
}

// Adds -f and the penalty's gradient and Hessian k w_a w_b I3 (a, b nodes of
// the vertex's element) to the assembled elastic part, eliminates the fixed
// DOFs, and sets the residual's scale: the largest of this state's forces in
// play (elastic, reactions included; loads; the penalty's), never below
// forceFloor_ (AccurateModel.cpp). Only this frame's: a light frame after a
// heavy one is not measured against the heavy one's forces.
// Returns the penalty energy.
double AccurateModel::addPenaltyAndLoads(const Eigen::VectorXd& x) {
    // The elastic forces at all DOFs: at equilibrium those on the free ones
    // vanish, the reactions at the fixed ones do not.
    const double elastic = gradient_.squaredNorm();
    const double loads = load_.squaredNorm();
    double penalty = 0.0, energy = 0.0;
    gradient_ -= load_;
    for (std::size_t i = 0; i < contact_.size(); ++i) {
        const int j = contact_[i];
        const Eigen::Vector3d r = skinPosition(x, j) - target_[i];
        const double k = weight_[i] * tandemK_;
        energy += 0.5 * k * r.squaredNorm();
        penalty += k * k * r.squaredNorm();
        const int e = skin_.elementOf[std::size_t(j)];
        const auto& element = elements_[std::size_t(e)];
        using Row = Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator;
        for (Row a(skin_.weights, j); a; ++a) {
            gradient_.segment<3>(3 * a.col()) += k * a.value() * r;
            const int la = int(std::find(element.begin(), element.end(), a.col()) - element.begin());
            for (Row b(skin_.weights, j); b; ++b) {
                const int lb =
                    int(std::find(element.begin(), element.end(), b.col()) - element.begin());
                sparsity_->addNodePairScalar(e, la, lb, k * a.value() * b.value());
            }
        }
    }
    for (Eigen::Index dof = 0; dof < x.size(); ++dof)
        if (fixedDof_[std::size_t(dof)])
            gradient_[dof] = 0.0;
    sparsity_->setFixedDiagonal();
    residualScale_ = std::max(std::sqrt(std::max({elastic, loads, penalty})), forceFloor_);
    return energy;
}

// When supports move, moving only them leaves the elements next to them to
// take the whole increment (a 10% compression of a cube of 8 cells put J = 0.2
// in the top layer, and Newton then needed the projected Hessian for ~25
// iterations). The linearised response from the last converged state,
// K_ff dx_f = -(g_f + K_fc dx_c), moves the free DOFs with them (Dirichlet
// lifting); it is taken along a line search in the new load step's energy,
// from the supports-only state, and skipped when that finds no decrease.
void AccurateModel::predict(AccurateSolveStats& stats) {
    trial_ = x_ - lift_; // the last converged state
    x_.swap(trial_);
    lifting_ = true;
    assemble(x_, false);
    double penalty = addPenaltyAndLoads(x_);
    const bool solved = direction(kCgTolerance, stats, penalty);
    lifting_ = false;
    x_.swap(trial_);
    if (!solved)
        return;
    ++stats.newtonIterations;
    const double energy = totalEnergy(x_, nullptr);
    if (std::isfinite(energy) && !lineSearch(energy, 0.0, false, stats))
        x_ = start_;
}

// The forcing term for a Newton direction at relative residual r: at most a
// tenth of r, which keeps Newton's convergence quadratic, and at most 1e-2 far
// from the solution, where the quadratic model is rough anyway; but no
// tighter than what brings the next residual to a tenth of the tolerance (a
// last direction solved to 1e-4 overshot it ten thousandfold). At 28,800
// elements with growing contact: 9-14 CG iterations a frame instead of
// 13-18, the Newton iterations unchanged (bench_accurate).
double AccurateModel::cgTolerance(double relativeResidual) const {
    const double quadratic = std::min(kCgLoosest, 0.1 * relativeResidual);
    return std::max(quadratic, 0.1 * settings_.newtonTolerance / relativeResidual);
}

// Newton iterations on the current load step; true when converged.
bool AccurateModel::newton(const SolveControl& control, AccurateSolveStats& stats,
                           double loadFraction, int maxIterations) {
    for (int iteration = 0;; ++iteration) {
        assemble(x_, false);
        double penalty = addPenaltyAndLoads(x_);
        const double residual = gradient_.norm();
        stats.relativeResidual = residual / residualScale_;
        if (control.progress)
            control.progress({stats.newtonIterations, stats.relativeResidual, loadFraction});
        if (stats.relativeResidual <= settings_.newtonTolerance)
            return true;
        if (iteration >= maxIterations)
            return false;
        if (control.cancel && control.cancel->load()) {
            stats.cancelled = true;
            return false;
        }
        if (control.iterationBudget > 0 && stats.newtonIterations >= control.iterationBudget) {
            stats.overBudget = true;
            return false;
        }
        const int projectedBefore = stats.projectedIterations;
        if (!direction(cgTolerance(stats.relativeResidual), stats, penalty))
            return false;
        const bool projected = stats.projectedIterations != projectedBefore;
        double elastic = 0.0;
        for (double e : elementEnergy_)
            elastic += e;
        ++stats.newtonIterations;
        if (!lineSearch(elastic - load_.dot(x_ - x0_) + penalty, gradient_.dot(step_), projected,
                        stats))
            return false;
    }
}

// The Newton direction into step_. First by conjugate gradients on the exact
// Hessian, preconditioned by the last factor (PreconditionedCg.h), to the
// relative `tolerance` in the factor's norm; when there
// is none, CG does not converge or meets negative curvature, the Hessian is
// factorised afresh: the exact one where it is definite (quadratic
// convergence near the solution), else the per-quadrature-point projected
// one, positive semi-definite by construction (a descent direction).
bool AccurateModel::direction(double tolerance, AccurateSolveStats& stats, double& penalty) {
    for (Eigen::Index dof = 0; dof < x_.size(); ++dof)
        rhs_[sparsity_->permuted(int(dof))] = -gradient_[dof];
    bool solved = false;
    // A changed contact set changes the Hessian by the penalty's k (1e6 times
    // the elastic stiffness) at a few vertices: CG then needed 3-5 times the
    // iterations (bench_accurate, growing contact), more than a new factor.
    // Then an exact factor of a small region around those vertices corrects
    // the old one (LocalCorrection.h).
    bool sameContact = heldTargets_ == factorContact_;
    bool local = false;
    if (factor_->valid() && !refactor_ && !sameContact) {
        local = prepareLocalCorrection();
        sameContact = heldTargets_ == factorContact_; // the same vertices in another order
    }
    if (factor_->valid() && !refactor_ && (sameContact || local)) {
        HexSparsity::Matrix& H = sparsity_->matrix();
        const CgResult cg =
            local ? cg_->solve(
                        H,
                        [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) {
                            local_->apply(H, *factor_, r, z);
                        },
                        rhs_, permutedStep_, tolerance, kCgMaxIterations)
                  : cg_->solve(H, *factor_, rhs_, permutedStep_, tolerance, kCgMaxIterations);
        stats.cgIterations += cg.iterations;
        solved = cg.converged;
        // A preconditioner that needs many iterations has gone stale.
        refactor_ = !cg.converged || cg.iterations > kCgStaleIterations;
    }
    if (!solved) {
        if (!factorize(false, stats)) {
            assemble(x_, true);
            penalty = addPenaltyAndLoads(x_);
            ++stats.projectedIterations;
            if (!factorize(true, stats))
                return false;
        }
        factor_->solve(rhs_, permutedStep_);
    }
    for (Eigen::Index dof = 0; dof < x_.size(); ++dof)
        step_[dof] = permutedStep_[sparsity_->permuted(int(dof))];
    return true;
}

// The projected Hessian is positive semi-definite; where it is singular (no
// support, a free rigid mode) a growing diagonal shift makes it definite.
bool AccurateModel::factorize(bool shiftIfSingular, AccurateSolveStats& stats) {
    const auto start = Clock::now();
    HexSparsity::Matrix& H = sparsity_->matrix();
    ++stats.factorizations;
    bool ok = factor_->factorize(H);
    double shift = 0.0;
    for (int attempt = 0; shiftIfSingular && !ok && attempt < 6; ++attempt) {
        double largest = 0.0;
        for (int c = 0; c < H.cols(); ++c)
            largest = std::max(largest, H.valuePtr()[H.outerIndexPtr()[c + 1] - 1]);
        const double next = largest * std::pow(10.0, -12.0 + 2.0 * attempt);
        for (int c = 0; c < H.cols(); ++c)
            H.valuePtr()[H.outerIndexPtr()[c + 1] - 1] += next - shift;
        shift = next;
        ++stats.factorizations;
        ok = factor_->factorize(H);
    }
    stats.factorMilliseconds += millisecondsSince(start);
    refactor_ = !ok;
    if (ok) {
        factorContact_ = heldTargets_;
        local_->clear();
    }
    return ok;
}

// The local correction for the current contact set against the factor's:
// its region (once per contact set) and its factor of the current Hessian.
// False when the region is too large or its matrix not definite.
bool AccurateModel::prepareLocalCorrection() {
    HexSparsity::Matrix& H = sparsity_->matrix();
    if (!local_->active() || heldTargets_ != localContact_) {
        local_->clear();
        localContact_ = heldTargets_;
        if (nodeElements_.empty())
            nodeElements_ = NodeElements(elements_, nodeCount_);
        std::vector<int> now = heldTargets_, before = factorContact_, changed;
        std::sort(now.begin(), now.end());
        std::sort(before.begin(), before.end());
        std::set_symmetric_difference(now.begin(), now.end(), before.begin(), before.end(),
                                      std::back_inserter(changed));
        if (changed.empty()) { // the factor's contact set in another order
            factorContact_ = heldTargets_;
            return false;
        }
        std::vector<char> in(std::size_t(nodeCount_), 0);
        std::vector<int> region, frontier, next;
        using Row = Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator;
        for (int j : changed)
            for (Row it(skin_.weights, j); it; ++it)
                if (it.value() != 0.0 && !in[std::size_t(it.col())]) {
                    in[std::size_t(it.col())] = 1;
                    frontier.push_back(int(it.col()));
                }
        region = frontier;
        for (int layer = 0; layer < kLocalLayers; ++layer) {
            next.clear();
            for (int n : frontier)
                for (int e : nodeElements_.of(n))
                    for (int m : elements_[std::size_t(e)])
                        if (!in[std::size_t(m)]) {
                            in[std::size_t(m)] = 1;
                            next.push_back(m);
                        }
            region.insert(region.end(), next.begin(), next.end());
            frontier.swap(next);
        }
        if (3.0 * double(region.size()) > kLocalMaxShare * double(3 * nodeCount_))
            return false;
        std::vector<int> dofs;
        dofs.reserve(3 * region.size());
        for (int n : region)
            for (int i = 0; i < 3; ++i)
                dofs.push_back(sparsity_->permuted(3 * n + i));
        local_->setRegion(H, std::move(dofs));
    }
    const bool ok = local_->factorize(H);
    if (!ok)
        local_->clear();
    return ok;
}

// Backtracking from the full Newton step: accepted when the energy is finite
// and decreases enough (Armijo, up to its round-off). Steps that invert
// elements are not refused: the targets can demand inversion (a deep press
// folds the coarse skin, whose elements invert, and the accurate skin must
// follow), and refusing them left Newton at det F = 0 with the constraint
// unmet, or crawling by steps short of it (Wuson, 24 accurate cells: 25 of 30
// press frames failed). Stable Neo-Hookean is defined and pushes back there.
bool AccurateModel::lineSearch(double energy0, double slope, bool expand,
                               AccurateSolveStats& stats) {
    const double roundOff = 1e-12 * std::abs(energy0);
    double alpha = 1.0;
    for (int halving = 0; halving <= kMaxLineSearchHalvings; ++halving, alpha *= 0.5) {
        trial_ = x_ + alpha * step_;
        if (trial_ == x_)
            return false; // the step is below the positions' precision: a stall
        const double energy = trial_.allFinite() ? totalEnergy(trial_, nullptr) : NAN;
        if (std::isfinite(energy) &&
            energy <= energy0 + kArmijo * alpha * std::min(slope, 0.0) + roundOff) {
            x_.swap(trial_);
            stats.lineSearchHalvings += halving;
            if (expand && halving == 0)
                extendStep(energy, stats);
            return true;
        }
    }
    return false;
}

// After a full step along a direction of the projected Hessian, steps twice
// as long while the energy keeps falling. Projection drops the negative
// curvature a saddle has, so its steps are short where the energy falls
// fastest: from a snapping element (Wuson, 30 accurate cells, frame 8) Newton
// crept out by steps growing a tenth per iteration, 42 of them to converge
// (29 with this).
void AccurateModel::extendStep(double energy, AccurateSolveStats& stats) {
    double taken = 1.0;
    for (int doubling = 0; doubling < kMaxStepDoublings; ++doubling, taken *= 2.0) {
        trial_ = x_ + taken * step_;
        const double next = trial_.allFinite() ? totalEnergy(trial_, nullptr) : NAN;
        if (!(next < energy))
            return;
        x_.swap(trial_);
        energy = next;
        ++stats.stepDoublings;
    }
}

} // namespace sf
