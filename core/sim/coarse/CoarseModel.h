#pragma once
// The coarse model (method.md, pre-computation step 2): a dynamic co-rotational
// linear FEM on the hexahedra of a HexGrid (Mueller & Gross 2004), integrated by
// backward Euler with one linearisation per step,
//
//   (M + h C + h^2 K) v+ = M v + h (f_el(x) + f_ext),   x+ = x + h v+,
//
// with K = sum_e R_e K_e R_e^T the warped stiffness, C = alpha M + beta K
// (Rayleigh) and M lumped. Fixed nodes are Dirichlet conditions; for contact, any
// node can be prescribed for the next step (fully, or along a normal only), and
// nodal forces can be added. The linear system is solved by conjugate gradients
// preconditioned with the factor of the rest system (RestPreconditioner).
//
// At rest (every node slower than sleep_speed object sizes per second, and the
// net forces too small to change that in one step, for sleep_frames steps) with
// nothing prescribed, the model sleeps: step() returns at once until any setter
// wakes it.

#include "common/Parameter.h"
#include "mesh/HexGrid.h"
#include "sim/fem/HexElement.h"
#include "sim/fem/Material.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <optional>
#include <vector>

namespace sf {

class CorotationalHexes;
class RestPreconditioner;
class StepResponse;

inline constexpr ParameterInfo kTimeStep{
    .key = "time_step",
    .label = "Time step",
    .unit = "s",
    .minimum = 0.0,
    .maximum = 1.0,
    .minimumIncluded = false,
    .maximumIncluded = true,
    .defaultValue = 0.01,
    .tooltip = "Simulated time per coarse step (backward Euler); changing it refactorises the rest "
               "system."};
// 1e-6 of the right-hand side: below what is visible, and what the tests need;
// the warm start and the rest preconditioner make it cost a few iterations.
inline constexpr ParameterInfo kSolverTolerance{
    .key = "solver_tolerance",
    .label = "Solver tolerance",
    .unit = "",
    .minimum = 0.0,
    .maximum = 0.1,
    .minimumIncluded = false,
    .maximumIncluded = true,
    .defaultValue = 1e-6,
    .tooltip = "Relative residual at which the conjugate gradients stop."};
inline constexpr ParameterInfo kSolverMaxIterations{
    .key = "solver_max_iterations",
    .label = "Solver iterations (max)",
    .unit = "",
    .minimum = 1.0,
    .maximum = 1e5,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 200.0,
    .tooltip = "Upper bound on conjugate-gradient iterations per step."};
inline constexpr ParameterInfo kSleepSpeed{
    .key = "sleep_speed",
    .label = "Sleep speed",
    .unit = "1/s",
    .minimum = 0.0,
    .maximum = 1.0,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 1e-4,
    .tooltip = "The model sleeps when every node moves slower than this many object sizes per "
               "second; 0 never sleeps."};
inline constexpr ParameterInfo kSleepFrames{
    .key = "sleep_frames",
    .label = "Sleep after",
    .unit = "steps",
    .minimum = 1.0,
    .maximum = 1e6,
    .minimumIncluded = true,
    .maximumIncluded = true,
    .defaultValue = 10.0,
    .tooltip = "Consecutive steps at rest before the model sleeps: it then skips its steps until a "
               "load, a prescription or the state changes."};

struct CoarseSettings {
    ElasticMaterial material;
    // The elements' stiffness (HexElement.h): selective reduced does not lock.
    VolumeIntegration volumeIntegration = VolumeIntegration(kVolumeIntegration.defaultValue);
    RayleighDamping damping;
    double timeStep = kTimeStep.defaultValue;
    bool gravityEnabled = false;
    Eigen::Vector3d gravity{0.0, 0.0, -9.81}; // m/s^2
    std::vector<int> fixedNodes;              // held where they are (Dirichlet)
    std::vector<double> youngsModuli;         // per element; empty: material's
    double solverTolerance = kSolverTolerance.defaultValue;
    int solverMaxIterations = int(kSolverMaxIterations.defaultValue);
    double sleepSpeed = kSleepSpeed.defaultValue;
    int sleepFrames = int(kSleepFrames.defaultValue);

    // Throws InvalidParameter naming the first parameter out of range.
    void validate(const HexGrid& grid) const;
    // The elements whose modulus differs from the material's (the stiffness regions).
    std::vector<int> elementsWithOwnModulus() const;
    bool operator==(const CoarseSettings&) const = default;
};

struct StepStats {
    int solverIterations = 0;
    double residual = 0.0; // final |r| / |b| of the free DOFs
    double milliseconds = 0.0;
    int rotationIterations = 0; // polar-decomposition iterations, all elements
    bool asleep = false;        // nothing was computed
};

class CoarseModel {
public:
    CoarseModel(const HexGrid& grid, const CoarseSettings& settings);
    ~CoarseModel();
    CoarseModel(const CoarseModel&) = delete;
    CoarseModel& operator=(const CoarseModel&) = delete;

    const CoarseSettings& settings() const { return settings_; }
    int nodeCount() const { return nodeCount_; }
    int elementCount() const;

    // Allocates nothing, except when h differs from the last step's, the fixed
    // nodes or the moduli changed: then the rest system is factorised again.
    StepStats step() { return step(settings_.timeStep); }
    StepStats step(double h);
    void reset(); // rest positions, zero velocity, no loads or prescriptions

    // State: 3 N vectors, node-major (x0, y0, z0, x1, ...).
    const Eigen::VectorXd& positions() const { return x_; }
    const Eigen::VectorXd& velocities() const { return v_; }
    const Eigen::VectorXd& restPositions() const { return x0_; }
    const Eigen::VectorXd& lumpedMass() const { return mass_; } // per DOF
    const Eigen::Matrix3d& rotation(int element) const;
    void setPositions(const Eigen::VectorXd& x); // a teleport: rotations from scratch
    void setVelocities(const Eigen::VectorXd& v);
    // Position-based contact after a step: moves to x and adds (x - x_old) / h of
    // the last step to the velocities, so that momentum follows the correction.
    void correctPositions(const Eigen::VectorXd& x);
    // How the step's own system spreads the contact's position corrections
    // `dx` to the whole grid (StepResponse; `vertices`: the contact vertices,
    // rows of the skin's embedding `weights`): the move, into `move`, and the
    // force that makes it. Nothing if no contact vertex has a free node.
    std::optional<Eigen::Vector3d> respondToCorrection(
        const Eigen::VectorXd& dx, const Eigen::SparseMatrix<double, Eigen::RowMajor>& weights,
        const std::vector<int>& vertices, Eigen::VectorXd& move);

    // At the current positions (computed on demand, once per change).
    const Eigen::VectorXd& elasticForces() const;
    double elasticEnergy() const;
    double kineticEnergy() const;
    Eigen::Vector3d linearMomentum() const;

    // Loads. External forces stay until changed; gravity adds m g per node.
    void setExternalForces(const Eigen::VectorXd& f);
    void clearExternalForces();
    const Eigen::VectorXd& externalForces() const { return externalForce_; }
    void setGravity(bool enabled, const Eigen::Vector3d& gravity);

    // Constraints. A prescription holds for the next step only: the node arrives
    // at `position` (prescribe), or only its component along the unit `normal`
    // does while it slides freely in the tangent plane (prescribeAlong).
    void prescribe(int node, const Eigen::Vector3d& position);
    void prescribeAlong(int node, const Eigen::Vector3d& normal, const Eigen::Vector3d& position);
    void clearPrescriptions();
    // Forces the constraints (fixed and prescribed nodes) exerted in the last step.
    const Eigen::VectorXd& reactionForces() const { return reaction_; }
    void setFixedNodes(const std::vector<int>& nodes);
    void setYoungsModuli(const std::vector<double>& perElement);

    bool asleep() const { return asleep_; }
    void wake();

private:
    struct Constraint {
        int node;
        Eigen::Vector3d normal;   // zero: all three components are prescribed
        Eigen::Vector3d target;   // position at the end of the step
        Eigen::Vector3d velocity; // v+ (along: its normal component)
    };
    void checkNode(int node) const;
    void refactor(double h);
    void collectConstraints(double h);
    void filter(Eigen::VectorXd& y) const;
    void splitConstrained(Eigen::VectorXd& y, double scale);
    void applySystem(const Eigen::VectorXd& y, Eigen::VectorXd& Ay) const;
    StepStats solve(double h);
    void balanceMomentum();
    void precondition();
    int updateForces() const; // returns the polar iterations, 0 if up to date
    bool fallsAsleep(double h);

    CoarseSettings settings_;
    int nodeCount_ = 0;
    double size_ = 0.0; // rest bounding-box diagonal
    std::unique_ptr<CorotationalHexes> hexes_;
    std::unique_ptr<RestPreconditioner> preconditioner_;
    std::unique_ptr<StepResponse> response_; // A0^-1's columns at the contact, cached
    double factoredStep_ = 0.0; // h of the factor; 0: refactor
    double massCoefficient_ = 0.0, stiffnessCoefficient_ = 0.0;

    Eigen::VectorXd x0_, x_, v_, mass_, externalForce_, reaction_;
    double lastStep_ = 0.0;
    // Cache of the rotations, forces and energy at x_.
    mutable Eigen::VectorXd elasticForce_;
    mutable double elasticEnergy_ = 0.0;
    mutable bool forcesStale_ = true;
    mutable bool rotationsFromScratch_ = true;
    mutable bool nodeRotationsFromScratch_ = true;
    std::vector<bool> fixed_;                          // per node
    std::vector<Constraint> prescribed_, constraints_; // requested, active this step
    std::vector<int> prescribedSlot_;                  // node -> index in prescribed_
    // Solver buffers, sized once.
    Eigen::VectorXd b_, vNew_, dvLast_, dvPrevious_, r_, z_, p_, q_;
    bool asleep_ = false;
    int quietSteps_ = 0;
};

} // namespace sf
