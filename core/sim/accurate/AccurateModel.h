#pragma once
// The accurate model (method.md, pre-computation step 3): a quasi-static
// stable Neo-Hookean FEM on a finer hexahedral grid of the object, its skin
// embedded (sa = Aa xa). Each frame it minimises
//
//   E(x) = sum_e Psi_e(x) - f_ext . x - m g . x
//          + k/2 sum_{j in contact} |(Aa x)_j - target_j|^2
//
// over the free DOFs, the fixed ones held where they are. The tandem
// constraints (Aa xa)_j = (Ac xc)_j are a stiff penalty (AccurateSettings.h,
// tandemStiffness): the violation, reported per solve, is about the vertex's
// force over k, ~1e-6 of a cell for the default where the accurate grid can
// meet the targets (it is nested in the coarse one). Newton's method with the
// exact Hessian where it is positive definite and the per-quadrature-point
// PSD-projected one where not (StableNeoHookean.h), a sparse
// Cholesky factor whose pattern is analysed once, a backtracking line search
// that rejects non-finite energy (not inversion: QuasiStaticSolve.cpp), a warm
// start from the last state, and load halving when a step fails.
//
// Inexact Newton: each direction is first sought by conjugate gradients on the
// exact Hessian preconditioned by the last factor, kept across iterations and
// frames (PreconditionedCg.h); a new factor only when CG stalls or meets
// negative curvature. A warm frame then costs its assemblies and a few dozen
// triangular solves. When the contact set has changed since the factor, an
// exact factor of a small region around the vertices that joined or left it
// corrects the old one (LocalCorrection.h) instead of a new global factor.
// When supports move, a predictor (the linearised response to their move)
// carries the interior along before Newton starts.

#include "mesh/Embedding.h"
#include "mesh/HexGrid.h"
#include "sim/accurate/AccurateSettings.h"
#include "sim/accurate/NeoHookeanHex.h"
#include "sim/fem/HexShapes.h"
#include "sim/fem/NodeElements.h"

#include <Eigen/Core>
#include <atomic>
#include <functional>
#include <memory>
#include <vector>

namespace sf {

class HexSparsity;
class WorkerPool;
class CholeskyFactor;
class PreconditionedCg;
class LocalCorrection;

// One frame's tandem constraints: skin vertex vertices[i] goes to positions[i].
struct TandemTargets {
    std::vector<int> vertices;
    std::vector<Eigen::Vector3d> positions;
};

struct SolveProgress {
    int iteration = 0; // Newton iterations so far, all load steps
    double relativeResidual = 0.0;
    double loadFraction = 0.0; // of the frame's change already converged
};

// Cooperative control from a worker thread: cancel is polled between Newton
// iterations; progress is called after each (on the solving thread).
struct SolveControl {
    const std::atomic<bool>* cancel = nullptr;
    std::function<void(const SolveProgress&)> progress;
    // Newton iterations the solve may take over all its load steps; past them
    // it stops unconverged (overBudget). 0: no limit. An iteration count, not
    // a time, so that what converges does not depend on the machine.
    int iterationBudget = 0;
};

struct AccurateSolveStats {
    bool converged = false;
    bool cancelled = false;
    int newtonIterations = 0; // all load steps
    int lineSearchHalvings = 0;
    int stepDoublings = 0;       // of projected directions, while the energy fell
    int projectedIterations = 0; // that needed the PSD-projected Hessian
    int factorizations = 0;      // numeric Cholesky factorisations (the rest reuse the last)
    int cgIterations = 0;        // preconditioned CG iterations on directions reusing a factor
    int loadSteps = 0;         // converged ones
    int loadHalvings = 0;
    bool overBudget = false;   // stopped by SolveControl::iterationBudget
    double loadFraction = 0.0; // 1 when converged
    // Of the state returned, against the frame's full targets and loads: when
    // the solve failed, the kept state's distance from the frame's equilibrium.
    double relativeResidual = 0.0;
    double energy = 0.0;
    double maxConstraintError = 0.0;         // m, max_j |(Aa x)_j - target_j|
    double maxConstraintErrorRelative = 0.0; // in cell sizes
    int invertedElements = 0;                // with det F <= 0 at a quadrature point
    double milliseconds = 0.0;
    double factorMilliseconds = 0.0;
};

class AccurateModel {
public:
    // `skin`: the skin embedded in `grid` (embedPoints), needed for tandem
    // targets; empty when there are none. Throws InvalidParameter.
    AccurateModel(const HexGrid& grid, const AccurateSettings& settings, Embedding skin = {});
    ~AccurateModel();
    AccurateModel(const AccurateModel&) = delete;
    AccurateModel& operator=(const AccurateModel&) = delete;

    const AccurateSettings& settings() const { return settings_; }
    int nodeCount() const { return nodeCount_; }
    int elementCount() const { return int(elements_.size()); }
    int threadCount() const;
    const Embedding& skin() const { return skin_; }
    bool usesOneElementShape() const { return shapes_.count() == 1; } // the voxel fast path

    // From the current positions (the warm start): targets and loads are
    // applied, fixed DOFs go where setPositions put them (in load steps from
    // where the last solve left them), and the vertices the last solve held
    // that these targets do not are let go of over the load steps too. Never
    // leaves a non-finite state; on failure
    // the last converged load step's state is kept (stats.loadFraction).
    AccurateSolveStats solve(const TandemTargets& targets, const SolveControl& control = {});

    // State, 3 N node-major.
    const Eigen::VectorXd& positions() const { return x_; }
    const Eigen::VectorXd& restPositions() const { return x0_; }
    void setPositions(const Eigen::VectorXd& x); // also moves fixed DOFs: their new place
    void reset();                                // rest positions, no external forces
    void setExternalForces(const Eigen::VectorXd& f);
    // sa = Aa xa, written into `out`.
    void skinPositions(std::vector<Eigen::Vector3d>& out) const;

    // The elastic part, assembled (all DOFs, no Dirichlet elimination), for
    // the derivative tests and the reactions: energy, gradient (= minus the
    // elastic force; at fixed DOFs the reaction), and the Hessian in the
    // original DOF order.
    double elasticEnergy(const Eigen::VectorXd& x) const;
    Eigen::VectorXd elasticGradient(const Eigen::VectorXd& x) const;
    Eigen::SparseMatrix<double> elasticHessian(const Eigen::VectorXd& x, bool project) const;
    // The deformed volume: sum over elements and Gauss points of w det F.
    double volume(const Eigen::VectorXd& x) const;

    // The system solve() minimises, by its own assembly (the colour-parallel
    // element loop, the tandem penalty, the loads, the fixed DOFs eliminated),
    // at x with `targets` at full weight: for the derivative tests. The energy,
    // its gradient (zero at fixed DOFs) and its Hessian in the original DOF
    // order (identity rows at fixed DOFs). Not during a solve.
    struct Linearisation {
        double energy = 0.0;
        Eigen::VectorXd gradient;
        Eigen::SparseMatrix<double> hessian;
        int invertedElements = 0;
    };
    Linearisation linearise(const Eigen::VectorXd& x, const TandemTargets& targets, bool project);

private:
    struct Shape {
        HexNodes offsets; // rest corners minus corner 0
        HexQuadrature quadrature;
    };
    HexNodes displacement(const Eigen::VectorXd& x, int e) const; // x - x0 at e's corners
    const HexQuadrature& quadrature(int e) const { return shapes_.ofElement(e).quadrature; }
    double energy(const Eigen::VectorXd& x, int* inverted) const;
    void assemble(const Eigen::VectorXd& x, bool project);
    double totalEnergy(const Eigen::VectorXd& x, int* inverted) const;
    double penaltyEnergy(const Eigen::VectorXd& x) const;
    Eigen::Vector3d skinPosition(const Eigen::VectorXd& x, int vertex) const;
    double addPenaltyAndLoads(const Eigen::VectorXd& x);
    void checkTargets(const TandemTargets& targets);
    bool newton(const SolveControl& control, AccurateSolveStats& stats, double loadFraction,
                int maxIterations);
    bool changeScales(const TandemTargets& targets) const;
    double cgTolerance(double relativeResidual) const;
    bool lineSearch(double energy0, double slope, bool expand, AccurateSolveStats& stats);
    void extendStep(double energy, AccurateSolveStats& stats);
    void predict(AccurateSolveStats& stats);
    bool direction(double tolerance, AccurateSolveStats& stats, double& penalty);
    bool factorize(bool shiftIfSingular, AccurateSolveStats& stats);
    bool prepareLocalCorrection();
    void setContact(const TandemTargets& targets);
    void setLoadStep(const TandemTargets& targets, double fraction); // targets and loads
    void moveFixedDofs(double fraction);
    void summarise(const TandemTargets& targets, AccurateSolveStats& stats) const;
    double relativeResidual(const Eigen::VectorXd& x);

    AccurateSettings settings_;
    int nodeCount_ = 0;
    double cellSize_ = 0.0;
    double tandemK_ = 0.0; // penalty per contact vertex, N/m
    Embedding skin_;
    std::vector<std::array<int, 8>> elements_;
    HexShapes<Shape> shapes_;
    std::vector<HexMaterialPoint> materials_;
    std::vector<char> fixedDof_;
    std::unique_ptr<HexSparsity> sparsity_;
    std::unique_ptr<CholeskyFactor> factor_;
    std::unique_ptr<PreconditionedCg> cg_;
    bool refactor_ = true;           // the factor is stale as a preconditioner
    // The vertices held at full weight (the targets'), and those the factor
    // was made with: released ones count as changed against a factor made
    // while they were targets (one made during the release lags their weight).
    std::vector<int> heldTargets_, factorContact_;
    // The exact local correction around the vertices whose contact changed
    // since the factor (LocalCorrection.h), and the contact set it was made for.
    std::unique_ptr<LocalCorrection> local_;
    std::vector<int> localContact_;
    NodeElements nodeElements_; // built on the first local correction, the one user
    // The load step's move of the fixed DOFs (zero at the free ones), while
    // assemble() adds K lift_ to the gradient (predict()).
    Eigen::VectorXd lift_;
    bool lifting_ = false;
    std::unique_ptr<WorkerPool> pool_;

    Eigen::VectorXd x0_, x_, externalForce_, nodalGravity_;
    // Loads and targets of the current load step; of the last converged one.
    Eigen::VectorXd load_, startLoad_, convergedLoad_, fullLoad_;
    // The last solve's state; the fixed DOFs' goal (setPositions), kept until
    // a solve gets there.
    Eigen::VectorXd convergedX_, fixedTarget_;
    // The penalised vertices (the targets', then the released ones), their
    // targets and weights; the vertices held when the last solve ended.
    std::vector<int> contact_, heldVertices_;
    std::vector<Eigen::Vector3d> target_, startTarget_;
    std::vector<double> weight_;
    std::vector<char> inTargets_; // per skin vertex, scratch for setContact
    // Newton buffers, sized once.
    Eigen::VectorXd gradient_, step_, trial_, start_, rhs_, permutedStep_;
    mutable std::vector<double> elementEnergy_;
    mutable std::vector<char> elementInverted_;
    // The residual's scale: this state's forces in play, at least the floor
    // (addPenaltyAndLoads).
    double residualScale_ = 0.0;
    double forceFloor_ = 0.0;
};

} // namespace sf
