// AccurateModel: construction, state, and the assembled energy, gradient and
// Hessian. The Newton solve itself is in QuasiStaticSolve.cpp.
#include "sim/accurate/AccurateModel.h"

#include "common/Error.h"
#include "sim/solve/CholeskyFactor.h"
#include "sim/solve/HexSparsity.h"
#include "sim/solve/LocalCorrection.h"
#include "sim/solve/PreconditionedCg.h"
#include "sim/solve/WorkerPool.h"

#include <algorithm>
#include <string>

namespace sf {

AccurateModel::AccurateModel(const HexGrid& grid, const AccurateSettings& settings,
                             Embedding skin)
    : settings_(settings), nodeCount_(grid.nodeCount()), cellSize_(grid.cellSize),
      skin_(std::move(skin)), elements_(grid.elements) {
    settings_.validate(grid);
    if (skin_.weights.rows() > 0 && skin_.weights.cols() != nodeCount_)
        throw InvalidParameter("skin", "embedding is not of this grid");
    x0_.resize(3 * nodeCount_);
    for (int n = 0; n < nodeCount_; ++n)
        x0_.segment<3>(3 * n) = grid.nodes[std::size_t(n)];
    const double nu = settings_.material.poissonRatio;
    nodalGravity_.setZero(3 * nodeCount_);
    double meanEdge = 0.0;
    for (int e = 0; e < elementCount(); ++e) {
        const HexNodes X = gatherCorners(x0_, elements_[std::size_t(e)]);
        shapes_.add(X.colwise() - X.col(0), [](const HexNodes& rest) {
            return Shape{rest, hexQuadrature(rest)};
        });
        const double E = settings_.youngsModuli.empty() ? settings_.material.youngsModulus
                                                         : settings_.youngsModuli[std::size_t(e)];
        const Eigen::Vector2d lame = ElasticMaterial{E, nu, 0.0}.lame();
        materials_.push_back({lame[0], lame[1]});
        const Eigen::Matrix<double, 8, 1> m = hexLumpedMass(X, settings_.material.density);
        for (int a = 0; a < 8; ++a)
            nodalGravity_.segment<3>(3 * elements_[std::size_t(e)][std::size_t(a)]) +=
                m[a] * settings_.gravity;
        meanEdge += std::cbrt(std::abs(hexVolume(X))) / elementCount();
    }
    if (!(cellSize_ > 0.0)) // a general mesh: the mean element size
        cellSize_ = meanEdge;
    double maxMu = 0.0;
    for (const HexMaterialPoint& m : materials_)
        maxMu = std::max(maxMu, m.mu);
    tandemK_ = settings_.tandemStiffness * maxMu * cellSize_;
    // The residual's floor: the force of a 0.1% strain on one cell face. A body
    // let go of relaxes against no load, so its forces in play vanish with the
    // residual; against this it stops at 1e-9 mu h^2 for the default tolerance,
    // above the round-off of the energy's line search (a released Wuson at 30
    // accurate cells stalled at 4e-11 mu h^2 against the old floor of 1e-6
    // strain, 34 of 120 frames failing). Loads above it are measured against
    // themselves: gravity on soft tissue is ~rho g h / mu = 3e-2 of mu h^2.
    forceFloor_ = 1e-3 * maxMu * cellSize_ * cellSize_;

    fixedDof_.assign(std::size_t(3 * nodeCount_), 0);
    for (int n : settings_.fixedNodes)
        for (int i = 0; i < 3; ++i)
            fixedDof_[std::size_t(3 * n + i)] = 1;
    for (int dof : settings_.fixedDofs)
        fixedDof_[std::size_t(dof)] = 1;
    sparsity_ = std::make_unique<HexSparsity>(elements_, nodeCount_, fixedDof_);
    factor_ = std::make_unique<CholeskyFactor>(sparsity_->matrix());
    cg_ = std::make_unique<PreconditionedCg>();
    local_ = std::make_unique<LocalCorrection>();
    cg_->resize(3 * nodeCount_);
    pool_ = std::make_unique<WorkerPool>(settings_.threads);
    for (Eigen::VectorXd* y : {&lift_, &externalForce_, &load_, &startLoad_, &convergedLoad_, &fullLoad_, &convergedX_, &fixedTarget_,
                               &gradient_, &step_, &trial_, &start_, &rhs_, &permutedStep_})
        y->setZero(3 * nodeCount_);
    // Sized once for every skin vertex: a solve's contact bookkeeping allocates nothing.
    const std::size_t skinVertices = std::size_t(skin_.weights.rows());
    factorContact_.reserve(skinVertices); // copied when factorising
    for (std::vector<int>* v : {&contact_, &heldVertices_, &heldTargets_})
        v->reserve(skinVertices);
    target_.reserve(skinVertices);
    startTarget_.reserve(skinVertices);
    weight_.reserve(skinVertices);
    inTargets_.assign(skinVertices, 0);
    elementEnergy_.assign(elements_.size(), 0.0);
    elementInverted_.assign(elements_.size(), 0);
    reset();
}

AccurateModel::~AccurateModel() = default;

int AccurateModel::threadCount() const {
    return pool_->threadCount();
}

HexNodes AccurateModel::displacement(const Eigen::VectorXd& x, int e) const {
    const std::array<int, 8>& nodes = elements_[std::size_t(e)];
    return gatherCorners(x, nodes) - gatherCorners(x0_, nodes);
}

void AccurateModel::reset() {
    x_ = x0_;
    convergedX_ = x0_;
    fixedTarget_ = x0_;
    externalForce_.setZero();
    convergedLoad_.setZero();
    heldVertices_.clear();
}

void AccurateModel::setPositions(const Eigen::VectorXd& x) {
    if (x.size() != x_.size() || !x.allFinite())
        throw InvalidParameter("positions", "must be 3 x " + std::to_string(nodeCount_) +
                                                " finite values");
    x_ = x;
    fixedTarget_ = x;
    heldVertices_.clear(); // not a state a solve left
}

void AccurateModel::setExternalForces(const Eigen::VectorXd& f) {
    if (f.size() != x_.size() || !f.allFinite())
        throw InvalidParameter("external_forces", "must be 3 x " + std::to_string(nodeCount_) +
                                                      " finite values");
    externalForce_ = f;
}

void AccurateModel::skinPositions(std::vector<Eigen::Vector3d>& out) const {
    embeddedPoints(skin_.weights, x_, out);
}

// Per-element energies in parallel, summed in element order (deterministic).
double AccurateModel::energy(const Eigen::VectorXd& x, int* inverted) const {
    pool_->forRanges(elementCount(), [&](int begin, int end) {
        for (int e = begin; e < end; ++e) {
            double minDetF = 0.0;
            elementEnergy_[std::size_t(e)] =
                hexEnergy(displacement(x, e), quadrature(e), materials_[std::size_t(e)],
                          settings_.volumeIntegration, &minDetF);
            elementInverted_[std::size_t(e)] = minDetF <= 0.0;
        }
    });
    double sum = 0.0;
    int count = 0;
    for (std::size_t e = 0; e < elementEnergy_.size(); ++e) {
        sum += elementEnergy_[e];
        count += elementInverted_[e];
    }
    if (inverted)
        *inverted = count;
    return sum;
}

// Colour by colour (HexSparsity.h): the elements of one colour share no node,
// so they add gradient and Hessian blocks in parallel without conflicts.
void AccurateModel::assemble(const Eigen::VectorXd& x, bool project) {
    sparsity_->setZero();
    gradient_.setZero();
    for (const std::vector<int>& colour : sparsity_->colours())
        pool_->forRanges(int(colour.size()), [&](int begin, int end) {
            HexDerivatives d;
            for (int c = begin; c < end; ++c) {
                const int e = colour[std::size_t(c)];
                hexDerivatives(displacement(x, e), quadrature(e), materials_[std::size_t(e)],
                               settings_.volumeIntegration, project, d);
                elementEnergy_[std::size_t(e)] = d.energy;
                elementInverted_[std::size_t(e)] = d.minDetF <= 0.0;
                if (lifting_) { // the predictor's K_e times its supports' increment
                    const HexNodes lift = gatherCorners(lift_, elements_[std::size_t(e)]);
                    d.gradient.noalias() += d.hessian * Eigen::Map<const HexVector>(lift.data());
                }
                for (int a = 0; a < 8; ++a)
                    gradient_.segment<3>(3 * elements_[std::size_t(e)][std::size_t(a)]) +=
                        d.gradient.segment<3>(3 * a);
                sparsity_->addElement(e, d.hessian);
            }
        });
}

double AccurateModel::elasticEnergy(const Eigen::VectorXd& x) const {
    return energy(x, nullptr);
}

Eigen::VectorXd AccurateModel::elasticGradient(const Eigen::VectorXd& x) const {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(x.size());
    HexDerivatives d;
    for (int e = 0; e < elementCount(); ++e) {
        hexDerivatives(displacement(x, e), quadrature(e), materials_[std::size_t(e)],
                       settings_.volumeIntegration, false, d);
        for (int a = 0; a < 8; ++a)
            g.segment<3>(3 * elements_[std::size_t(e)][std::size_t(a)]) += d.gradient.segment<3>(3 * a);
    }
    return g;
}

Eigen::SparseMatrix<double> AccurateModel::elasticHessian(const Eigen::VectorXd& x,
                                                          bool project) const {
    std::vector<Eigen::Triplet<double>> entries;
    HexDerivatives d;
    for (int e = 0; e < elementCount(); ++e) {
        hexDerivatives(displacement(x, e), quadrature(e), materials_[std::size_t(e)],
                       settings_.volumeIntegration, project, d);
        for (int p = 0; p < 24; ++p)
            for (int q = 0; q < 24; ++q) {
                const int row = 3 * elements_[std::size_t(e)][std::size_t(p / 3)] + p % 3;
                const int col = 3 * elements_[std::size_t(e)][std::size_t(q / 3)] + q % 3;
                entries.emplace_back(row, col, d.hessian(p, q));
            }
    }
    Eigen::SparseMatrix<double> H(x.size(), x.size());
    H.setFromTriplets(entries.begin(), entries.end());
    return H;
}

double AccurateModel::volume(const Eigen::VectorXd& x) const {
    double sum = 0.0;
    for (int e = 0; e < elementCount(); ++e) {
        const HexQuadrature& q = quadrature(e);
        const HexNodes u = displacement(x, e);
        for (std::size_t p = 0; p < 8; ++p)
            sum += q.weights[p] * (Eigen::Matrix3d::Identity() + u * q.gradients[p].transpose()).determinant();
    }
    return sum;
}

} // namespace sf
