// The coarse model: the hexahedron's stiffness and mass, the polar
// decomposition, the rest preconditioner, and the co-rotational FEM's
// invariants (rigid motions, the force of a rotated stretch, linear and angular
// momentum, a cantilever against beam theory, constraints, sleep).
#include "AllocationCounter.h"
#include "BoxGrid.h"
#include "common/Error.h"
#include "sim/coarse/CoarseModel.h"
#include "sim/fem/HexElement.h"
#include "sim/coarse/PolarDecomposition.h"
#include "sim/coarse/RestPreconditioner.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <QtTest>
#include <cmath>
#include <functional>
#include <limits>
#include <random>


Q_DECLARE_METATYPE(Eigen::Vector3d)

using namespace sf;
using sf::test::boxGrid;
using sf::test::nodesAt;

namespace {

HexNodes cubeCorners(const Eigen::Vector3d& size) {
    HexNodes X;
    for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i)
            X(i, a) = kHexCorners[std::size_t(a)][std::size_t(i)] * size[i];
    return X;
}

// A general (non-parallelepiped) hexahedron: a brick with its corners moved.
HexNodes distortedCorners() {
    HexNodes X = cubeCorners({0.1, 0.12, 0.09});
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jitter(-0.015, 0.015);
    for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i)
            X(i, a) += jitter(rng);
    return X;
}

ElasticMaterial material(double E, double nu) {
    ElasticMaterial m;
    m.youngsModulus = E;
    m.poissonRatio = nu;
    return m;
}

Eigen::Matrix3d rotationAbout(const Eigen::Vector3d& axis, double degrees) {
    return Eigen::AngleAxisd(degrees * M_PI / 180.0, axis.normalized()).toRotationMatrix();
}

bool isProperRotation(const Eigen::Matrix3d& R, double tolerance) {
    return R.allFinite() &&
           (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < tolerance &&
           std::abs(R.determinant() - 1.0) < tolerance;
}

// The positions of `grid` mapped by x -> Q x + t.
Eigen::VectorXd mapped(const HexGrid& grid, const Eigen::Matrix3d& Q, const Eigen::Vector3d& t) {
    Eigen::VectorXd x(3 * grid.nodeCount());
    for (int n = 0; n < grid.nodeCount(); ++n)
        x.segment<3>(3 * n) = Q * grid.nodes[std::size_t(n)] + t;
    return x;
}

// Runs steps of length h until the model sleeps (or `maxSteps`); returns the steps.
int runToRest(CoarseModel& model, double h, int maxSteps) {
    for (int s = 0; s < maxSteps; ++s)
        if (model.step(h).asleep)
            return s;
    return maxSteps;
}

// The rest stiffness K_e of one cell of `grid`, made as the model makes its
// elements' (CorotationalHexes): by the element's stiffness function for the
// settings' material and volume integration. A test that needs K_e takes it
// from here, so that it follows the model's element rather than a copy of its
// integration rule.
HexStiffness cellStiffness(const CoarseSettings& settings, const HexGrid& grid) {
    return hexStiffness(cubeCorners(Eigen::Vector3d::Constant(grid.cellSize)), settings.material,
                        settings.volumeIntegration);
}

// L = sum_n m_n (x_n - c) x (v_n - v_c) about the centre of mass c.
Eigen::Vector3d angularMomentum(const CoarseModel& model) {
    const Eigen::Index n = model.nodeCount();
    const Eigen::VectorXd m = model.lumpedMass()(Eigen::seq(0, 3 * n - 1, 3));
    const auto x = model.positions().reshaped(3, n), v = model.velocities().reshaped(3, n);
    const Eigen::Vector3d c = x * m / m.sum(), vc = v * m / m.sum();
    Eigen::Vector3d L = Eigen::Vector3d::Zero();
    for (Eigen::Index i = 0; i < n; ++i)
        L += m[i] * Eigen::Vector3d(x.col(i) - c).cross(Eigen::Vector3d(v.col(i) - vc));
    return L;
}

// The dense system (1 + h alpha) M + (h beta + h^2) sum_e R_e K_e R_e^T.
Eigen::MatrixXd denseWarpedSystem(const CoarseModel& model, const HexGrid& grid, double h) {
    const CoarseSettings& s = model.settings();
    const int n = 3 * grid.nodeCount();
    Eigen::MatrixXd A = ((1.0 + h * s.damping.alpha) * model.lumpedMass()).asDiagonal();
    const HexStiffness K = cellStiffness(s, grid);
    for (int e = 0; e < grid.elementCount(); ++e) {
        const Eigen::Matrix3d& R = model.rotation(e);
        for (int a = 0; a < 8; ++a)
            for (int b = 0; b < 8; ++b) {
                const int na = grid.elements[std::size_t(e)][std::size_t(a)];
                const int nb = grid.elements[std::size_t(e)][std::size_t(b)];
                A.block<3, 3>(3 * na, 3 * nb) +=
                    (h * s.damping.beta + h * h) * R * K.block<3, 3>(3 * a, 3 * b) * R.transpose();
            }
    }
    Q_ASSERT(A.rows() == n);
    return A;
}

void expectInvalid(const std::function<void()>& action, const char* prefix) {
    try {
        action();
    } catch (const InvalidParameter& error) {
        const QString what = QString::fromUtf8(error.what());
        QVERIFY2(what.startsWith(QString::fromUtf8(prefix)), qPrintable(what));
        return;
    }
    QFAIL(qPrintable(QStringLiteral("no InvalidParameter, expected %1").arg(prefix)));
}

} // namespace

class TestCoarseModel : public QObject {
    Q_OBJECT

private slots:
    void stiffnessHasSixRigidModes_data();
    void stiffnessHasSixRigidModes();
    void stiffnessGivesUniformStrainEnergy_data();
    void stiffnessGivesUniformStrainEnergy();
    void lumpedMassAndDeformationGradient();
    void polarRotationIsProper_data();
    void polarRotationIsProper();
    void iterativeRotationMatchesSvd();
    void restPreconditionerSolvesRestSystem_data();
    void restPreconditionerSolvesRestSystem();
    void rigidMotionHasNoElasticForce_data();
    void rigidMotionHasNoElasticForce();
    void rotatedStretchGivesCorotatedForce_data();
    void rotatedStretchGivesCorotatedForce();
    void stepSolvesWarpedSystem();
    void linearMomentumIsConserved();
    void spinningBodyKeepsItsMomenta();
    void externalForceAndGravityAccelerate();
    void cantileverMatchesBeamTheory();
    void youngsModulusPerElementScalesDeflection();
    void reactionForcesCarryTheWeight();
    void prescriptionsHoldForOneStep();
    void sleepsAtRestAndWakesOnChange();
    void correctPositionsAddsVelocity();
    void stepAllocatesNothing();
    void invalidParametersAreNamed();
};

void TestCoarseModel::stiffnessHasSixRigidModes_data() {
    QTest::addColumn<int>("shape");
    QTest::addColumn<double>("nu");
    for (double nu : {0.0, 0.3, 0.45, 0.49}) {
        QTest::addRow("cube nu=%g", nu) << 0 << nu;
        QTest::addRow("brick nu=%g", nu) << 1 << nu;
        QTest::addRow("distorted nu=%g", nu) << 2 << nu;
    }
}

void TestCoarseModel::stiffnessHasSixRigidModes() {
    QFETCH(int, shape);
    QFETCH(double, nu);
    const HexNodes X = shape == 0   ? cubeCorners(Eigen::Vector3d::Constant(0.1))
                       : shape == 1 ? cubeCorners({0.1, 0.2, 0.05})
                                    : distortedCorners();
    const HexStiffness K = hexStiffness(X, material(1e4, nu));
    QVERIFY((K - K.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * K.cwiseAbs().maxCoeff());
    const Eigen::SelfAdjointEigenSolver<HexStiffness> eigen(K);
    const Eigen::Matrix<double, 24, 1> lambda = eigen.eigenvalues(); // ascending
    const double largest = lambda[23];
    QVERIFY(largest > 0.0);
    for (int i = 0; i < 6; ++i)
        QVERIFY2(std::abs(lambda[i]) < 1e-10 * largest, qPrintable(QString::number(lambda[i])));
    QVERIFY2(lambda[6] > 1e-4 * largest, qPrintable(QString::number(lambda[6] / largest)));
}

void TestCoarseModel::stiffnessGivesUniformStrainEnergy_data() {
    stiffnessHasSixRigidModes_data();
}

// Trilinear elements represent affine fields exactly, so u = eps X (eps
// symmetric) must store 0.5 sigma:eps V with sigma = lambda tr(eps) I + 2 mu eps.
void TestCoarseModel::stiffnessGivesUniformStrainEnergy() {
    QFETCH(int, shape);
    QFETCH(double, nu);
    const HexNodes X = shape == 0   ? cubeCorners(Eigen::Vector3d::Constant(0.1))
                       : shape == 1 ? cubeCorners({0.1, 0.2, 0.05})
                                    : distortedCorners();
    const ElasticMaterial m = material(2e4, nu);
    const HexStiffness K = hexStiffness(X, m);
    Eigen::Matrix3d eps;
    eps << 1e-3, 2e-4, -3e-4, 2e-4, -5e-4, 1e-4, -3e-4, 1e-4, 7e-4;
    HexVector u;
    Eigen::Map<HexNodes>(u.data()) = eps * X;
    const double lambda = m.lame()[0], mu = m.lame()[1];
    const Eigen::Matrix3d sigma = lambda * eps.trace() * Eigen::Matrix3d::Identity() + 2 * mu * eps;
    const double expected = 0.5 * (sigma.cwiseProduct(eps)).sum() * hexVolume(X);
    const double energy = 0.5 * u.dot(K * u);
    QVERIFY2(std::abs(energy - expected) <= 1e-10 * expected,
             qPrintable(QStringLiteral("%1 vs %2").arg(energy).arg(expected)));
}

void TestCoarseModel::lumpedMassAndDeformationGradient() {
    const HexNodes cube = cubeCorners(Eigen::Vector3d::Constant(0.1));
    QCOMPARE(hexVolume(cube), 1e-3);
    const Eigen::Matrix<double, 8, 1> m = hexLumpedMass(cube, 1000.0);
    for (int a = 0; a < 8; ++a)
        QVERIFY(std::abs(m[a] - 0.125) < 1e-14);
    const HexNodes X = distortedCorners();
    QVERIFY(std::abs(hexLumpedMass(X, 900.0).sum() - 900.0 * hexVolume(X)) < 1e-12);
    // F of an affine map x = A X + t is A, at the centre of any hexahedron.
    Eigen::Matrix3d A;
    A << 1.1, 0.2, -0.1, 0.05, 0.9, 0.3, -0.2, 0.1, 1.3;
    const HexNodes x = (A * X).colwise() + Eigen::Vector3d(1, 2, 3);
    const Eigen::Matrix3d F = deformationGradient(x, hexShapeGradients(X, Eigen::Vector3d::Zero()));
    QVERIFY((F - A).cwiseAbs().maxCoeff() < 1e-12);
}

void TestCoarseModel::polarRotationIsProper_data() {
    QTest::addColumn<int>("kind");
    QTest::newRow("random, det > 0") << 0;
    QTest::newRow("inverted, det < 0") << 1;
    QTest::newRow("flat, rank 2") << 2;
    QTest::newRow("line, rank 1") << 3;
    QTest::newRow("zero") << 4;
    QTest::newRow("not finite") << 5;
}

void TestCoarseModel::polarRotationIsProper() {
    QFETCH(int, kind);
    std::mt19937 rng(11);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int trial = 0; trial < 200; ++trial) {
        Eigen::Matrix3d F;
        for (int i = 0; i < 9; ++i)
            F.data()[i] = normal(rng);
        if ((kind == 0 && F.determinant() < 0) || (kind == 1 && F.determinant() > 0))
            F.col(0) = -F.col(0);
        if (kind == 2)
            F.col(2) = 0.3 * F.col(0) - 1.7 * F.col(1);
        if (kind == 3)
            F = F.col(0) * Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).transpose();
        if (kind == 4)
            F.setZero();
        if (kind == 5)
            F(1, 2) = std::numeric_limits<double>::quiet_NaN();
        const Eigen::Matrix3d R = polarRotationSvd(F);
        QVERIFY(isProperRotation(R, 1e-12));
        Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
        extractRotation(F, q);
        QVERIFY(isProperRotation(q.toRotationMatrix(), 1e-12));
        if (kind <= 2) {
            // F = R S with S symmetric (Irving et al.: S has one negative value if det F < 0).
            const Eigen::Matrix3d S = R.transpose() * F;
            QVERIFY((S - S.transpose()).cwiseAbs().maxCoeff() < 1e-10 * (1 + F.norm()));
            const Eigen::Vector3d s =
                Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(S).eigenvalues();
            QVERIFY(kind == 1 ? (s[0] <= 0 && s[1] >= -1e-12) : s[0] >= -1e-10);
        }
    }
}

// Warm started near the answer (the previous frame), the iterative method finds
// the polar rotation in a few iterations, also for strongly stretched F.
void TestCoarseModel::iterativeRotationMatchesSvd() {
    std::mt19937 rng(5);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int trial = 0; trial < 500; ++trial) {
        const double strain = trial < 250 ? 0.05 : 0.5;
        Eigen::Matrix3d G;
        for (int i = 0; i < 9; ++i)
            G.data()[i] = strain * normal(rng);
        const Eigen::Matrix3d S = (Eigen::Matrix3d::Identity() + 0.5 * (G + G.transpose()));
        if (S.determinant() <= 0.1)
            continue;
        const Eigen::Vector3d axis(normal(rng), normal(rng), normal(rng));
        const Eigen::Matrix3d F = rotationAbout(axis, 360.0 * (trial % 7) / 7.0) * S;
        const Eigen::Matrix3d expected = polarRotationSvd(F);
        Eigen::Quaterniond q(expected * rotationAbout({1, 2, 3}, 2.0));
        const int iterations = extractRotation(F, q);
        QVERIFY((q.toRotationMatrix() - expected).cwiseAbs().maxCoeff() < 1e-9);
        QVERIFY2(iterations <= (strain < 0.1 ? 3 : 8), qPrintable(QString::number(iterations)));
    }
}

void TestCoarseModel::restPreconditionerSolvesRestSystem_data() {
    QTest::addColumn<int>("factor");
    QTest::addColumn<bool>("single");
    QTest::newRow("envelope") << int(RestPreconditioner::Factor::Envelope) << false;
    QTest::newRow("envelope, float") << int(RestPreconditioner::Factor::Envelope) << true;
    QTest::newRow("sparse") << int(RestPreconditioner::Factor::Sparse) << false;
    QTest::newRow("automatic") << int(RestPreconditioner::Factor::Automatic) << false;
}

void TestCoarseModel::restPreconditionerSolvesRestSystem() {
    QFETCH(int, factor);
    QFETCH(bool, single);
    const HexGrid grid = boxGrid(3, 2, 4, 0.05);
    const int n = 3 * grid.nodeCount();
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
    const HexStiffness K =
        hexStiffness(cubeCorners(Eigen::Vector3d::Constant(0.05)), material(1e5, 0.4));
    for (const auto& element : grid.elements)
        for (int a = 0; a < 8; ++a)
            for (int b = 0; b < 8; ++b)
                A.block<3, 3>(3 * element[std::size_t(a)], 3 * element[std::size_t(b)]) +=
                    1e-4 * K.block<3, 3>(3 * a, 3 * b);
    A.diagonal().array() += 0.01;
    std::vector<bool> eliminated(std::size_t(n), false);
    for (int node : nodesAt(grid, 2, 0.0))
        for (int i = 0; i < 3; ++i)
            eliminated[std::size_t(3 * node + i)] = true;
    eliminated[7] = true; // a single DOF too
    RestPreconditioner P;
    P.factorize(A.sparseView(), eliminated, single ? 0.01 : 0.0,
                RestPreconditioner::Factor(factor));
    QCOMPARE(P.usesFloat(), single);
    // The reference: A restricted to the kept DOFs, solved densely.
    std::vector<int> kept;
    for (int dof = 0; dof < n; ++dof)
        if (!eliminated[std::size_t(dof)])
            kept.push_back(dof);
    const Eigen::MatrixXd Ak = A(kept, kept);
    const Eigen::VectorXd r = Eigen::VectorXd::Random(n);
    const Eigen::VectorXd expected = Ak.ldlt().solve(r(kept));
    Eigen::VectorXd z = r;
    test::startCountingAllocations();
    P.apply(z, z);
    QCOMPARE(test::stopCountingAllocations(), 0L);
    for (int dof = 0; dof < n; ++dof)
        if (eliminated[std::size_t(dof)])
            QCOMPARE(z[dof], 0.0);
    const double error = (z(kept) - expected).norm() / expected.norm();
    QVERIFY2(error < (single ? 1e-5 : 1e-12), qPrintable(QString::number(error)));
}

void TestCoarseModel::rigidMotionHasNoElasticForce_data() {
    QTest::addColumn<Eigen::Vector3d>("axis");
    QTest::addColumn<double>("degrees");
    QTest::addColumn<Eigen::Vector3d>("translation");
    const Eigen::Vector3d t(0.3, -1.2, 5.0);
    QTest::newRow("translation") << Eigen::Vector3d(1, 0, 0) << 0.0 << t;
    // No half turn: a rotation by 180 degrees is symmetric (R = R^T), so it cannot tell
    // R^T x from R x; 179 degrees turns as far and is not symmetric.
    for (double degrees : {30.0, 90.0, 179.0, 270.0}) {
        QTest::addRow("x %g", degrees) << Eigen::Vector3d(1, 0, 0) << degrees << t;
        QTest::addRow("y %g", degrees) << Eigen::Vector3d(0, 1, 0) << degrees << t;
        QTest::addRow("z %g", degrees) << Eigen::Vector3d(0, 0, 1) << degrees << t;
        QTest::addRow("(1,1,1) %g", degrees) << Eigen::Vector3d(1, 1, 1) << degrees << t;
        QTest::addRow("(-2,1,0.5) %g", degrees) << Eigen::Vector3d(-2, 1, 0.5) << degrees << t;
    }
}

// Co-rotation's purpose: a rigid motion stores no energy and makes no force.
void TestCoarseModel::rigidMotionHasNoElasticForce() {
    QFETCH(Eigen::Vector3d, axis);
    QFETCH(double, degrees);
    QFETCH(Eigen::Vector3d, translation);
    const HexGrid grid = boxGrid(3, 2, 4, 0.02);
    CoarseSettings settings;
    CoarseModel model(grid, settings);
    model.setPositions(mapped(grid, rotationAbout(axis, degrees), translation));
    // The scale of the forces: a 1% strain of one cell's face.
    const double scale = 0.01 * settings.material.youngsModulus * grid.cellSize * grid.cellSize;
    const double force = model.elasticForces().cwiseAbs().maxCoeff();
    QVERIFY2(force <= 1e-9 * scale, qPrintable(QString::number(force / scale)));
    QVERIFY(model.elasticEnergy() <= 1e-18 * scale * grid.cellSize);
    // ... and nothing moves in a step.
    const Eigen::VectorXd before = model.positions();
    model.step();
    QVERIFY((model.positions() - before).cwiseAbs().maxCoeff() < 1e-12 * grid.cellSize);
    QVERIFY(model.velocities().cwiseAbs().maxCoeff() < 1e-10 * grid.cellSize);
}

// x = R (S X + w) + t with S symmetric positive definite and w an hourglass
// field: w's gradient at every cell's centre is zero (on a cube the centre
// gradients of the corners are s_a / (4 h), s_a in {-1, 1}^3, and the lattice
// patterns (-1)^(i+j) and (-1)^(i+j+k) are products of two or three of s_a's
// signs, orthogonal to each sign), so F = R S at every centre, and the polar
// decomposition's rotation is R, known exactly. R^T (x_a - x_0) - (X_a - X_0) =
// (S - I)(X_a - X_0) + w_a - w_0 then, and f_e = -R K_e of that. R is not
// symmetric (37 degrees about a skew axis), so R and R^T in the force differ,
// and the stretch and the hourglass make K_e u non-zero at every node.
void TestCoarseModel::rotatedStretchGivesCorotatedForce_data() {
    QTest::addColumn<int>("integration");
    QTest::newRow("selective reduced") << int(VolumeIntegration::SelectiveReduced);
    QTest::newRow("full") << int(VolumeIntegration::Full);
}

void TestCoarseModel::rotatedStretchGivesCorotatedForce() {
    QFETCH(int, integration);
    const HexGrid grid = boxGrid(3, 2, 4, 0.02);
    CoarseSettings settings;
    settings.volumeIntegration = VolumeIntegration(integration);
    CoarseModel model(grid, settings);
    const Eigen::Matrix3d R = rotationAbout({0.3, -0.5, 0.8}, 37.0);
    QVERIFY((R - R.transpose()).cwiseAbs().maxCoeff() > 0.5);
    Eigen::Matrix3d S;
    S << 1.08, 0.03, -0.02, 0.03, 0.95, 0.04, -0.02, 0.04, 1.05;
    QVERIFY(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(S).eigenvalues().minCoeff() > 0.9);
    const Eigen::Vector3d t(0.3, -1.2, 5.0);
    const Eigen::Vector3d a(0.0004, -0.0003, 0.0002), b(-0.0002, 0.0001, 0.0003);
    std::vector<Eigen::Vector3d> w(std::size_t(grid.nodeCount()));
    Eigen::VectorXd x(3 * grid.nodeCount());
    for (int n = 0; n < grid.nodeCount(); ++n) {
        const Eigen::Vector3d& X = grid.nodes[std::size_t(n)];
        const Eigen::Vector3i ijk = (X / grid.cellSize).array().round().cast<int>();
        const double ij = (ijk.x() + ijk.y()) % 2 ? -1.0 : 1.0;
        const double ijk3 = (ijk.x() + ijk.y() + ijk.z()) % 2 ? -1.0 : 1.0;
        w[std::size_t(n)] = ij * a + ijk3 * b;
        x.segment<3>(3 * n) = R * (S * X + w[std::size_t(n)]) + t;
    }
    model.setPositions(x);
    const HexStiffness K = cellStiffness(settings, grid);
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(x.size());
    double energy = 0.0;
    for (int e = 0; e < grid.elementCount(); ++e) {
        const auto& nodes = grid.elements[std::size_t(e)];
        const auto X0 = grid.nodes[std::size_t(nodes[0])];
        HexVector u;
        for (int c = 0; c < 8; ++c) {
            const auto node = std::size_t(nodes[std::size_t(c)]);
            u.segment<3>(3 * c) = (S - Eigen::Matrix3d::Identity()) * (grid.nodes[node] - X0) +
                                  w[node] - w[std::size_t(nodes[0])];
        }
        const HexVector Ku = K * u;
        energy += 0.5 * u.dot(Ku);
        for (int c = 0; c < 8; ++c)
            expected.segment<3>(3 * nodes[std::size_t(c)]) -= R * Ku.segment<3>(3 * c);
        QVERIFY2((model.rotation(e) - R).cwiseAbs().maxCoeff() < 1e-12,
                 qPrintable(QString::number(e)));
    }
    const double scale = expected.cwiseAbs().maxCoeff();
    // Every node is pushed: the check sees the force's direction everywhere.
    for (int n = 0; n < grid.nodeCount(); ++n)
        QVERIFY2(expected.segment<3>(3 * n).norm() > 1e-3 * scale, qPrintable(QString::number(n)));
    const double error = (model.elasticForces() - expected).cwiseAbs().maxCoeff();
    QVERIFY2(error <= 1e-9 * scale, qPrintable(QStringLiteral("%1 of %2").arg(error).arg(scale)));
    QVERIFY2(std::abs(model.elasticEnergy() - energy) <= 1e-9 * energy,
             qPrintable(QStringLiteral("%1 vs %2").arg(model.elasticEnergy()).arg(energy)));
}

// One step against the assembled warped system, solved densely.
void TestCoarseModel::stepSolvesWarpedSystem() {
    const HexGrid grid = boxGrid(2, 2, 3, 0.03);
    CoarseSettings settings;
    settings.solverTolerance = 1e-13;
    settings.gravityEnabled = true;
    settings.fixedNodes = nodesAt(grid, 2, 0.0);
    CoarseModel model(grid, settings);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> jitter(-0.004, 0.004);
    Eigen::VectorXd x = mapped(grid, rotationAbout({1, 1, 0}, 25.0), Eigen::Vector3d::Zero());
    Eigen::VectorXd v(x.size());
    for (int i = 0; i < x.size(); ++i) {
        x[i] += jitter(rng);
        v[i] = 10 * jitter(rng);
    }
    model.setPositions(x);
    model.setVelocities(v);
    const double h = settings.timeStep;
    const Eigen::MatrixXd A = denseWarpedSystem(model, grid, h);
    Eigen::VectorXd b =
        model.lumpedMass().cwiseProduct(model.velocities()) + h * model.elasticForces();
    for (int node = 0; node < grid.nodeCount(); ++node)
        b.segment<3>(3 * node) += h * model.lumpedMass()[3 * node] * settings.gravity;
    std::vector<int> free;
    for (int dof = 0; dof < A.rows(); ++dof)
        if (std::find(settings.fixedNodes.begin(), settings.fixedNodes.end(), dof / 3) ==
            settings.fixedNodes.end())
            free.push_back(dof);
    const Eigen::VectorXd expected = A(free, free).ldlt().solve(b(free));
    const StepStats stats = model.step();
    const Eigen::VectorXd vNew = model.velocities();
    QVERIFY((vNew(free) - expected).norm() <= 1e-10 * expected.norm());
    QVERIFY2(
        stats.solverIterations > 0 && stats.residual <= 1e-10,
        qPrintable(QStringLiteral("%1 its, %2").arg(stats.solverIterations).arg(stats.residual)));
    for (int node : settings.fixedNodes)
        QCOMPARE(model.positions().segment<3>(3 * node), x.segment<3>(3 * node));
}

// With no constraint, no external force and no mass damping (alpha M damps
// absolute velocity), sum m v stays constant while the object tumbles and wobbles.
// Any K whose rows sum to zero conserves it; spinningBodyKeepsItsMomenta tells
// the right K from one that also resists rotations.
void TestCoarseModel::linearMomentumIsConserved() {
    const HexGrid grid = boxGrid(3, 3, 3, 0.02);
    CoarseSettings settings;
    settings.damping.alpha = 0.0;
    settings.sleepSpeed = 0.0;
    CoarseModel model(grid, settings);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> jitter(-1.0, 1.0);
    Eigen::VectorXd x = model.restPositions(), v(x.size());
    for (int i = 0; i < x.size(); ++i) {
        x[i] += 0.003 * jitter(rng);
        v[i] = 0.2 * jitter(rng) + (i % 3 == 0 ? 0.1 : 0.0);
    }
    for (int node = 0; node < grid.nodeCount(); ++node) // and a spin about z
        v.segment<3>(3 * node) += 3.0 * Eigen::Vector3d::UnitZ().cross(x.segment<3>(3 * node));
    model.setPositions(x);
    model.setVelocities(v);
    const Eigen::Vector3d p0 = model.linearMomentum();
    const double e0 = model.elasticEnergy();
    double energyChange = 0.0;
    for (int s = 0; s < 100; ++s) {
        model.step();
        const double drift = (model.linearMomentum() - p0).norm() / p0.norm();
        QVERIFY2(drift <= 1e-10, qPrintable(QStringLiteral("step %1: %2").arg(s).arg(drift)));
        energyChange = std::max(energyChange, std::abs(model.elasticEnergy() - e0));
    }
    QVERIFY(energyChange > 0.1 * e0); // it did wobble
}

// A free body spinning about a skew axis (tumbling) and drifting, with no
// damping: sum m v stays exactly, and L about the centre of mass within the
// drift expected of backward Euler on co-rotational forces. With alpha = beta
// = 0 and no load, a step changes L by sum_n x_n x M (v+ - v)_n =
//   -h sum_e R_e tau(u_e, K_e u_e) - h^2 sum_e R_e tau(u_e, K_e R_e^T v+_e),
// tau(u, g) = sum_a u_a x g_a, u_e = R_e^T x_e - X_e (because K_e annihilates
// its rest shape's translations and infinitesimal rotations). Both terms are
// quadratic in the elements' deformation: about h E eps^2 V = 2 h U for strain
// eps and elastic energy U, the h^2 term smaller by h omega. With L about
// 2 T / omega (T the kinetic energy of the spin) the drift over N steps is at
// most about N h omega max(U) / T. (For an isotropic K the affine part of u
// makes no torque at all, so the drift found is far below this.) A force that
// rotates K u by R^T instead of R turns at first order in eps, and a K that
// resists rotations (rows summing to zero, but no rotational null space)
// brakes the spin in the implicit solve: both exceed it many times.
void TestCoarseModel::spinningBodyKeepsItsMomenta() {
    const HexGrid grid = boxGrid(4, 3, 2, 0.05);
    CoarseSettings settings;
    settings.damping = {0.0, 0.0};
    settings.sleepSpeed = 0.0;
    settings.solverTolerance = 1e-12; // what remains of L's drift is the method's, not CG's
    CoarseModel model(grid, settings);
    const Eigen::Vector3d centre(0.1, 0.075, 0.05), drift(0.01, -0.02, 0.005);
    const Eigen::Vector3d omega = 2.0 * Eigen::Vector3d(1, 2, 3).normalized();
    Eigen::VectorXd v(3 * grid.nodeCount());
    for (int n = 0; n < grid.nodeCount(); ++n)
        v.segment<3>(3 * n) = omega.cross(grid.nodes[std::size_t(n)] - centre) + drift;
    model.setVelocities(v);
    const Eigen::Vector3d p0 = model.linearMomentum(), L0 = angularMomentum(model);
    const double spin =
        model.kineticEnergy() - 0.5 * model.lumpedMass().sum() / 3 * drift.squaredNorm();
    const int steps = 300; // about a revolution at 2 rad/s
    double linear = 0.0, worst = 0.0, maxEnergy = 0.0;
    for (int s = 0; s < steps; ++s) {
        model.step();
        linear = std::max(linear, (model.linearMomentum() - p0).norm() / p0.norm());
        worst = std::max(worst, (angularMomentum(model) - L0).norm() / L0.norm());
        maxEnergy = std::max(maxEnergy, model.elasticEnergy());
    }
    const double expected = steps * settings.timeStep * omega.norm() * maxEnergy / spin;
    qInfo("over %d steps: momentum drift %.3g, angular momentum drift %.3g, expected at most "
          "%.3g (U/T %.3g)",
          steps, linear, worst, expected, maxEnergy / spin);
    QVERIFY2(linear <= 1e-10, qPrintable(QString::number(linear)));
    // The centrifugal stretch is small but there: the estimate is a small number.
    QVERIFY2(maxEnergy > 1e-4 * spin && maxEnergy < 1e-2 * spin,
             qPrintable(QString::number(maxEnergy / spin)));
    QVERIFY2(worst <= expected, qPrintable(QStringLiteral("%1 > %2").arg(worst).arg(expected)));
}

void TestCoarseModel::externalForceAndGravityAccelerate() {
    const HexGrid grid = boxGrid(2, 3, 2, 0.05);
    CoarseSettings settings;
    settings.damping.alpha = 0.0;
    CoarseModel model(grid, settings);
    // A force proportional to mass accelerates every node alike: no deformation.
    const Eigen::Vector3d a(0.5, -2.0, 1.0);
    Eigen::VectorXd f(3 * grid.nodeCount());
    for (int node = 0; node < grid.nodeCount(); ++node)
        f.segment<3>(3 * node) = model.lumpedMass()[3 * node] * a;
    model.setExternalForces(f);
    const double h = 0.02;
    for (int s = 0; s < 10; ++s)
        model.step(h);
    for (int node = 0; node < grid.nodeCount(); ++node)
        QVERIFY((model.velocities().segment<3>(3 * node) - 10 * h * a).norm() < 1e-9);
    model.reset();
    QCOMPARE(model.externalForces().norm(), 0.0);
    model.setGravity(true, {0, 0, -9.81});
    for (int s = 0; s < 10; ++s)
        model.step(h);
    QVERIFY(std::abs(model.linearMomentum().z() / model.lumpedMass().sum() * 3 + 10 * h * 9.81) <
            1e-9);
    QVERIFY(model.elasticEnergy() < 1e-20);
}

// Tip-loaded cantilever, L : b : t = 10 : 1 : 1 (1 m x 0.1 m x 0.1 m), clamped
// at x = 0, E = 1e6 Pa, nu = 0 (no Poisson effects at the clamp), tip load
// P = 0.025 N on the end face: Euler-Bernoulli P L^3 / (3 E I) = 1 mm (0.1% of
// L: linear). Shear adds P L / (kappa G A) = 0.6%. Fully integrated trilinear
// hexahedra are too stiff in bending and converge from below as n grows.
void TestCoarseModel::cantileverMatchesBeamTheory() {
    const double L = 1.0, b = 0.1, E = 1e6, P = 0.025;
    const double I = b * b * b * b / 12.0;
    const double eulerBernoulli = P * L * L * L / (3.0 * E * I);
    double previous = 0.0;
    for (int n : {2, 3, 4, 6}) {
        const HexGrid grid = boxGrid(10 * n, n, n, b / n);
        CoarseSettings settings;
        settings.material = material(E, 0.0);
        settings.fixedNodes = nodesAt(grid, 0, 0.0);
        CoarseModel model(grid, settings);
        const std::vector<int> tip = nodesAt(grid, 0, L);
        Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * grid.nodeCount());
        double weights = 0.0; // bilinear face: corner 1, edge 2, interior 4
        for (int node : tip) {
            const Eigen::Vector3d p = grid.nodes[std::size_t(node)];
            const double w = (p.y() > 1e-9 && p.y() < b - 1e-9 ? 2.0 : 1.0) *
                             (p.z() > 1e-9 && p.z() < b - 1e-9 ? 2.0 : 1.0);
            f[3 * node + 2] = -w;
            weights += w;
        }
        model.setExternalForces(f * (P / weights));
        // Backward Euler with h = 1 s is Newton on the statics (h^2 K >> M).
        QVERIFY(runToRest(model, 1.0, 100) < 100);
        double deflection = 0.0;
        for (int node : tip)
            deflection -= (model.positions() - model.restPositions())[3 * node + 2] / tip.size();
        const double ratio = deflection / eulerBernoulli;
        qInfo("cantilever %dx%dx%d: tip deflection %.6g m = %.4f x Euler-Bernoulli", 10 * n, n, n,
              deflection, ratio);
        QVERIFY(deflection > previous); // converges from below
        previous = deflection;
        if (n == 6)
            QVERIFY2(std::abs(ratio - 1.0) < 0.05, qPrintable(QString::number(ratio)));
    }
}

// Doubling E element by element halves a small (linear) deflection.
void TestCoarseModel::youngsModulusPerElementScalesDeflection() {
    const HexGrid grid = boxGrid(8, 2, 2, 0.01);
    CoarseSettings settings;
    settings.gravityEnabled = true;
    settings.material.youngsModulus = 1e6;
    settings.fixedNodes = nodesAt(grid, 0, 0.0);
    CoarseModel model(grid, settings);
    runToRest(model, 1.0, 100);
    const double soft = model.positions()[3 * (grid.nodeCount() - 1) + 2] - 0.02;
    model.setYoungsModuli(std::vector<double>(std::size_t(grid.elementCount()), 2e6));
    model.reset();
    runToRest(model, 1.0, 100);
    const double stiff = model.positions()[3 * (grid.nodeCount() - 1) + 2] - 0.02;
    QVERIFY(soft < 0.0);
    QVERIFY2(std::abs(stiff / soft - 0.5) < 1e-3, qPrintable(QString::number(stiff / soft)));
}

// At static equilibrium the clamp holds the whole weight.
void TestCoarseModel::reactionForcesCarryTheWeight() {
    const HexGrid grid = boxGrid(6, 2, 2, 0.02);
    CoarseSettings settings;
    settings.gravityEnabled = true;
    settings.sleepSpeed = 0.0;
    settings.fixedNodes = nodesAt(grid, 0, 0.0);
    CoarseModel model(grid, settings);
    for (int s = 0; s < 30; ++s)
        model.step(1.0);
    Eigen::Vector3d reaction = Eigen::Vector3d::Zero();
    for (int node : settings.fixedNodes)
        reaction += model.reactionForces().segment<3>(3 * node);
    const Eigen::Vector3d weight = model.lumpedMass().sum() / 3.0 * settings.gravity;
    QVERIFY2((reaction + weight).norm() < 1e-6 * weight.norm(),
             qPrintable(QStringLiteral("%1 vs %2").arg(reaction.z()).arg(weight.z())));
}

void TestCoarseModel::prescriptionsHoldForOneStep() {
    const HexGrid grid = boxGrid(3, 3, 3, 0.02);
    CoarseSettings settings;
    settings.fixedNodes = nodesAt(grid, 2, 0.0);
    CoarseModel model(grid, settings);
    const int top = test::boxNode(grid.cellCounts, 1, 1, 3);
    const int side = test::boxNode(grid.cellCounts, 3, 1, 2);
    const Eigen::Vector3d target =
        model.restPositions().segment<3>(3 * top) + Eigen::Vector3d(0.001, 0.0, -0.01);
    const Eigen::Vector3d normal = Eigen::Vector3d(-1, 0, 0.2).normalized();
    const Eigen::Vector3d plane = model.restPositions().segment<3>(3 * side) + 0.004 * normal;
    model.prescribe(top, target);
    model.prescribeAlong(side, normal, plane);
    model.step();
    QCOMPARE(model.positions().segment<3>(3 * top), target);
    const Eigen::Vector3d sideAt = model.positions().segment<3>(3 * side);
    QVERIFY(std::abs(normal.dot(sideAt - plane)) < 1e-12);
    // It slid in the plane: its tangential motion is free, not held.
    const Eigen::Vector3d tangential = (sideAt - plane) - normal * normal.dot(sideAt - plane);
    QVERIFY(tangential.norm() > 1e-6);
    // The constraints pushed: reactions at the prescribed nodes, along the normal.
    QVERIFY(model.reactionForces().segment<3>(3 * top).z() < 0.0);
    const Eigen::Vector3d sideForce = model.reactionForces().segment<3>(3 * side);
    QVERIFY(sideForce.cross(normal).norm() < 1e-9 * sideForce.norm());
    // Released in the next step: the pressed node springs back.
    for (int s = 0; s < 200; ++s)
        model.step();
    QVERIFY((model.positions() - model.restPositions()).cwiseAbs().maxCoeff() < 1e-4 * 0.06);
    QVERIFY_THROWS_EXCEPTION(InvalidParameter, model.prescribe(grid.nodeCount(), target));
}

void TestCoarseModel::sleepsAtRestAndWakesOnChange() {
    const HexGrid grid = boxGrid(6, 2, 2, 0.02);
    CoarseSettings settings;
    settings.gravityEnabled = true;
    settings.fixedNodes = nodesAt(grid, 0, 0.0);
    CoarseModel model(grid, settings);
    QVERIFY(!model.asleep());
    const int steps = runToRest(model, 0.01, 5000);
    QVERIFY2(steps < 5000, "never fell asleep");
    QVERIFY(model.asleep());
    const Eigen::VectorXd resting = model.positions();
    QVERIFY((resting - model.restPositions()).norm() > 1e-4); // sagging, not at x0
    const StepStats slept = model.step();
    QVERIFY(slept.asleep && slept.solverIterations == 0);
    QCOMPARE(model.positions(), resting);
    model.setExternalForces(Eigen::VectorXd::Zero(resting.size())); // no change
    QVERIFY(model.asleep());
    Eigen::VectorXd push = Eigen::VectorXd::Zero(resting.size());
    push[3 * (grid.nodeCount() - 1) + 1] = 0.01;
    model.setExternalForces(push);
    QVERIFY(!model.asleep());
    QVERIFY(!model.step().asleep);
    QVERIFY(model.positions() != resting);
    QVERIFY(runToRest(model, 0.01, 5000) < 5000);
    model.prescribe(grid.nodeCount() - 1, resting.tail<3>());
    QVERIFY(!model.asleep());
}

// Position-based contact moves nodes after a step; the move becomes velocity.
void TestCoarseModel::correctPositionsAddsVelocity() {
    const HexGrid grid = boxGrid(2, 2, 2, 0.02);
    CoarseSettings settings;
    CoarseModel model(grid, settings);
    model.step(0.02);
    Eigen::VectorXd x = model.positions();
    const Eigen::VectorXd v = model.velocities();
    x[5] += 0.001;
    model.correctPositions(x);
    QCOMPARE(model.positions(), x);
    QVERIFY(std::abs(model.velocities()[5] - v[5] - 0.001 / 0.02) < 1e-12);
    QVERIFY(model.elasticEnergy() > 0.0);
}

// Once factorised, stepping (with loads, prescriptions and contact-style
// corrections) allocates nothing, for both factors' sizes.
void TestCoarseModel::stepAllocatesNothing() {
    for (const Eigen::Vector3i& n : {Eigen::Vector3i(8, 4, 4), Eigen::Vector3i(6, 6, 6)}) {
        const HexGrid grid = boxGrid(n.x(), n.y(), n.z(), 0.01);
        CoarseSettings settings;
        settings.gravityEnabled = true;
        settings.sleepSpeed = 0.0;
        settings.fixedNodes = nodesAt(grid, 0, 0.0);
        CoarseModel model(grid, settings);
        Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * grid.nodeCount());
        model.step();
        test::startCountingAllocations();
        for (int s = 0; s < 50; ++s) {
            f[f.size() - 1] = 0.01 * std::sin(0.3 * s);
            model.setExternalForces(f);
            model.prescribeAlong(grid.nodeCount() - 2, {0, 0, 1}, model.positions().tail<3>());
            model.prescribe(grid.nodeCount() - 3,
                            model.positions().segment<3>(3 * (grid.nodeCount() - 3)));
            model.step();
            model.correctPositions(model.positions());
        }
        QCOMPARE(test::stopCountingAllocations(), 0L);
    }
}

void TestCoarseModel::invalidParametersAreNamed() {
    const HexGrid grid = boxGrid(2, 2, 2, 0.01);
    const auto build = [&](const std::function<void(CoarseSettings&)>& change) {
        return [&grid, change] {
            CoarseSettings settings;
            change(settings);
            CoarseModel model(grid, settings);
        };
    };
    expectInvalid(build([](CoarseSettings& s) { s.material.youngsModulus = 0; }),
                  "youngs_modulus: 0 is out of range");
    expectInvalid(build([](CoarseSettings& s) { s.material.youngsModulus = NAN; }),
                  "youngs_modulus:");
    expectInvalid(build([](CoarseSettings& s) { s.material.poissonRatio = 0.5; }),
                  "poisson_ratio: 0.5 is out of range");
    expectInvalid(build([](CoarseSettings& s) { s.material.poissonRatio = -1; }), "poisson_ratio:");
    expectInvalid(build([](CoarseSettings& s) { s.material.density = -1; }), "density:");
    expectInvalid(build([](CoarseSettings& s) { s.damping.alpha = -0.1; }), "mass_damping:");
    expectInvalid(build([](CoarseSettings& s) { s.damping.beta = -0.1; }), "stiffness_damping:");
    expectInvalid(build([](CoarseSettings& s) { s.timeStep = 0; }), "time_step:");
    expectInvalid(build([](CoarseSettings& s) { s.solverTolerance = 0; }), "solver_tolerance:");
    expectInvalid(build([](CoarseSettings& s) { s.sleepFrames = 0; }), "sleep_frames:");
    expectInvalid(build([](CoarseSettings& s) { s.fixedNodes = {27}; }), "fixed_nodes: node 27");
    expectInvalid(build([](CoarseSettings& s) { s.youngsModuli = {1e4}; }), "youngs_modulus:");
    expectInvalid(
        build([](CoarseSettings& s) { s.youngsModuli = {1e4, 1e4, 1e4, -1, 1e4, 1e4, 1e4, 1e4}; }),
        "youngs_modulus: element 3");
    expectInvalid(build([](CoarseSettings& s) { s.gravity.x() = INFINITY; }), "gravity:");
    expectInvalid(
        [&] {
            HexGrid empty;
            CoarseModel model(empty, CoarseSettings{});
        },
        "grid:");
    CoarseModel model(grid, CoarseSettings{});
    expectInvalid([&] { model.step(-1.0); }, "time_step:");
    expectInvalid([&] { model.setPositions(Eigen::VectorXd::Zero(5)); }, "positions:");
    expectInvalid([&] { model.setExternalForces(Eigen::VectorXd::Constant(81, NAN)); },
                  "external_forces:");
    // The defaults are valid and the declarations agree with them.
    ElasticMaterial().validate();
    RayleighDamping().validate();
    QCOMPARE(ElasticMaterial().youngsModulus, kYoungsModulus.defaultValue);
    QVERIFY(kPoissonRatio.accepts(0.49) && !kPoissonRatio.accepts(0.5));
}

QTEST_GUILESS_MAIN(TestCoarseModel)
#include "tst_coarsemodel.moc"
