// Stable Neo-Hookean hexahedra: the material point (stress, Hessian, the
// analytic PSD projection) and the element (energy, gradient and Hessian
// against central finite differences, on cubes and distorted hexahedra, for
// random and inverted deformations; rigid motions; the small-strain limit:
// at rest the element is the linear selective reduced or fully integrated
// hexahedron, assembled independently, its 8-point part positive
// semi-definite, and the PSD projection exact there).
#include "FiniteDifference.h"
#include "LinearHex.h"
#include "mesh/HexGrid.h"
#include "sim/fem/HexElement.h"
#include "sim/accurate/NeoHookeanHex.h"
#include "sim/accurate/StableNeoHookean.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <QtTest>
#include <random>

using namespace sf;
using sf::test::finiteDifferenceGradient;
using sf::test::finiteDifferenceJacobian;
using sf::test::linearHexStiffness;
using sf::test::relativeError;
using sf::test::rigidModes;

namespace {

HexNodes cubeCorners(double size) {
    HexNodes X;
    for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i)
            X(i, a) = kHexCorners[std::size_t(a)][std::size_t(i)] * size;
    return X;
}

// 0: a cube; 1: a general hexahedron; 2: a brick (a parallelepiped, not a cube).
HexNodes restShape(int shape) {
    HexNodes X = cubeCorners(0.1);
    if (shape == 2)
        X = Eigen::Vector3d(0.1, 0.2, 0.05).asDiagonal() * cubeCorners(1.0);
    if (shape == 1) { // a general hexahedron: corners moved, faces not planar
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> jitter(-0.02, 0.02);
        for (int i = 0; i < 24; ++i)
            X.data()[i] += jitter(rng);
    }
    return X;
}

// kind 0: near the rest shape; 1: large random; 2: inverted (one corner pushed
// through the opposite face, det F < 0 at some points); 3: mirror (all inverted).
HexNodes deformed(const HexNodes& X, int kind, std::mt19937& rng) {
    std::normal_distribution<double> normal(0.0, 1.0);
    Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
    const double amount = kind == 0 ? 0.05 : 0.3;
    for (int i = 0; i < 9; ++i)
        A.data()[i] += amount * normal(rng);
    if (kind == 3)
        A.row(0) *= -1.0;
    HexNodes x = A * X;
    for (int i = 0; i < 24; ++i)
        x.data()[i] += 0.01 * amount * normal(rng);
    if (kind == 2)
        x.col(6) = x.col(0) - 0.3 * (x.col(6) - x.col(0));
    return x;
}

HexMaterialPoint material(double E, double nu) {
    ElasticMaterial m;
    m.youngsModulus = E;
    m.poissonRatio = nu;
    const Eigen::Vector2d lame = m.lame();
    return {lame[0], lame[1]};
}

const char* shapeName(int shape) {
    return shape == 0 ? "cube" : shape == 1 ? "distorted" : "brick";
}

Eigen::Matrix3d randomF(std::mt19937& rng, bool inverted) {
    std::normal_distribution<double> normal(0.0, 0.4);
    Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
    for (int i = 0; i < 9; ++i)
        F.data()[i] += normal(rng);
    if ((F.determinant() < 0) != inverted)
        F.col(0) *= -1.0;
    return F;
}

Eigen::Matrix3d asMatrix(const Eigen::VectorXd& v) {
    return Eigen::Map<const Eigen::Matrix3d>(v.data());
}

} // namespace

class TestNeoHookean : public QObject {
    Q_OBJECT

private slots:
    void energyIsAccurateForSmallStrains();
    void materialPointDerivatives_data();
    void materialPointDerivatives();
    void projectionIsNearestPsd_data();
    void projectionIsNearestPsd();
    void elementDerivatives_data();
    void elementDerivatives();
    void projectedElementHessianIsPsd();
    void structuredHessianIsTheGeneralProduct();
    void rigidMotionsHaveNoEnergyOrForce();
    void restHessianIsTheLinearElement_data();
    void restHessianIsTheLinearElement();
    void pointPartIsSemiDefiniteAtRest_data();
    void pointPartIsSemiDefiniteAtRest();
    void projectionIsExactAtRest_data();
    void projectionIsExactAtRest();
    void restHessianIsTheCoarseStiffness_data();
    void restHessianIsTheCoarseStiffness();
};

// In H = F - I the energy keeps its relative precision as the strain goes
// to zero: 1e-9 strains give mu |eps|^2-sized energies, not round-off noise.
void TestNeoHookean::energyIsAccurateForSmallStrains() {
    Eigen::Matrix3d eps;
    eps << 1.0, 0.3, -0.2, 0.3, -0.5, 0.1, -0.2, 0.1, 0.7;
    for (double scale : {1e-3, 1e-6, 1e-9}) {
        const Eigen::Matrix3d H = scale * eps;
        const double mu = 2.0, lambda = 30.0;
        // Each part is its part of linear elasticity: mu |eps|^2 and lambda/2 tr^2.
        const double shear = mu * H.squaredNorm();
        const double dilatation = 0.5 * lambda * H.trace() * H.trace();
        QVERIFY(shear > 0.0 && dilatation > 0.0);
        QVERIFY2(std::abs(muEnergy(H, mu) / shear - 1.0) < 10.0 * scale,
                 qPrintable(QString::number(muEnergy(H, mu) / shear - 1.0)));
        QVERIFY2(std::abs(lambdaEnergy(H, lambda) / dilatation - 1.0) < 10.0 * scale,
                 qPrintable(QString::number(lambdaEnergy(H, lambda) / dilatation - 1.0)));
    }
}

void TestNeoHookean::materialPointDerivatives_data() {
    QTest::addColumn<bool>("inverted");
    QTest::newRow("det F > 0") << false;
    QTest::newRow("det F < 0") << true;
}

// P = dPsi/dF and d^2 Psi / dF^2 of both parts against central differences.
void TestNeoHookean::materialPointDerivatives() {
    QFETCH(bool, inverted);
    std::mt19937 rng(3);
    const double mu = 1.3, lambda = 40.0;
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::Matrix3d F = randomF(rng, inverted);
        const Eigen::VectorXd f = vec(F);
        const auto psi = [&](const Eigen::VectorXd& y) {
            const Eigen::Matrix3d H = asMatrix(y) - Eigen::Matrix3d::Identity();
            return muEnergy(H, mu) + lambdaEnergy(H, lambda);
        };
        const auto stress = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd {
            const Eigen::Matrix3d H = asMatrix(y) - Eigen::Matrix3d::Identity();
            return vec(muStress(H, mu) + lambdaStress(H, lambda));
        };
        const Eigen::VectorXd P = stress(f);
        QVERIFY(P.norm() > 1e-3);
        QVERIFY2(relativeError(P, finiteDifferenceGradient(psi, f, 1e-6)) < 1e-7,
                 qPrintable(QString::number(relativeError(P, finiteDifferenceGradient(psi, f, 1e-6)))));
        const Matrix9d H = fHessian(F, muHessianForm(F, mu) + lambdaHessianForm(F, lambda));
        const double error = relativeError(H, finiteDifferenceJacobian(stress, f, 1e-6));
        QVERIFY2(error < 1e-7, qPrintable(QString::number(error)));
    }
}

void TestNeoHookean::projectionIsNearestPsd_data() {
    materialPointDerivatives_data();
}

// The analytic eigen-system of Smith et al. gives the same clamp as a numerical
// eigen-decomposition of the 9 x 9 matrix, for both parts and their sum.
void TestNeoHookean::projectionIsNearestPsd() {
    QFETCH(bool, inverted);
    std::mt19937 rng(5);
    int clamped = 0;
    for (int trial = 0; trial < 50; ++trial) {
        const Eigen::Matrix3d F = randomF(rng, inverted);
        const FHessianForm shear = muHessianForm(F, 1.0), dilatation = lambdaHessianForm(F, 30.0);
        for (const FHessianForm& form : {shear, dilatation, shear + dilatation}) {
            const Matrix9d H = fHessian(F, form);
            const Eigen::SelfAdjointEigenSolver<Matrix9d> eigen(H);
            const Matrix9d expected = eigen.eigenvectors() *
                                      eigen.eigenvalues().cwiseMax(0.0).asDiagonal() *
                                      eigen.eigenvectors().transpose();
            clamped += eigen.eigenvalues().minCoeff() < 0.0;
            const double error = relativeError(projectedFHessian(F, form), expected);
            QVERIFY2(error < 1e-10, qPrintable(QString::number(error)));
        }
    }
    QVERIFY(clamped > 10); // the clamp was exercised, not only the definite case
}

void TestNeoHookean::elementDerivatives_data() {
    QTest::addColumn<int>("shape");
    QTest::addColumn<int>("kind");
    QTest::addColumn<int>("integration");
    const char* kinds[] = {"small", "large", "inverted corner", "mirrored"};
    for (int shape : {0, 1})
        for (int kind = 0; kind < 4; ++kind)
            for (int integration : {0, 1})
                QTest::addRow("%s, %s, %s", shape ? "distorted" : "cube", kinds[kind],
                              integration ? "full" : "selective")
                    << shape << kind << integration;
}

// The element's gradient and Hessian against central differences of its energy
// and gradient, the step 1e-6 of the element size.
void TestNeoHookean::elementDerivatives() {
    QFETCH(int, shape);
    QFETCH(int, kind);
    QFETCH(int, integration);
    const HexNodes X = restShape(shape);
    const HexQuadrature q = hexQuadrature(X);
    const HexMaterialPoint m = material(1e4, 0.45);
    const auto rule = VolumeIntegration(integration);
    std::mt19937 rng(11 + kind);
    for (int trial = 0; trial < 5; ++trial) {
        const HexNodes x = deformed(X, kind, rng);
        HexDerivatives d;
        hexDerivatives(x - X, q, m, rule, false, d);
        if (kind >= 2)
            QVERIFY(d.minDetF < 0.0);
        const double scale = m.mu * 1e-2; // stress of a 1% strain on a 0.1 m cube face
        QVERIFY2(d.gradient.norm() > 1e-2 * scale, qPrintable(QString::number(d.gradient.norm())));
        const Eigen::VectorXd flat = Eigen::Map<const HexVector>(x.data());
        const auto energy = [&](const Eigen::VectorXd& y) {
            return hexEnergy(Eigen::Map<const HexNodes>(y.data()) - X, q, m, rule);
        };
        const auto gradient = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd {
            HexDerivatives e;
            hexDerivatives(Eigen::Map<const HexNodes>(y.data()) - X, q, m, rule, false, e);
            return e.gradient;
        };
        const double h = 1e-7;
        const double gError = relativeError(d.gradient, finiteDifferenceGradient(energy, flat, h));
        const double hError = relativeError(d.hessian, finiteDifferenceJacobian(gradient, flat, h));
        QVERIFY2(gError < 1e-5, qPrintable(QString::number(gError)));
        QVERIFY2(hError < 1e-5, qPrintable(QString::number(hError)));
        QVERIFY((d.hessian - d.hessian.transpose()).norm() < 1e-12 * d.hessian.norm());
    }
}

void TestNeoHookean::projectedElementHessianIsPsd() {
    const HexNodes X = restShape(1);
    const HexQuadrature q = hexQuadrature(X);
    std::mt19937 rng(2);
    int indefinite = 0;
    for (int trial = 0; trial < 40; ++trial) {
        const HexNodes x = deformed(X, 1 + trial % 3, rng);
        HexDerivatives exact, projected;
        hexDerivatives(x - X, q, material(1e4, 0.49), VolumeIntegration::SelectiveReduced, false, exact);
        hexDerivatives(x - X, q, material(1e4, 0.49), VolumeIntegration::SelectiveReduced, true,
                       projected);
        const double top = exact.hessian.norm();
        indefinite += Eigen::SelfAdjointEigenSolver<HexStiffness>(exact.hessian).eigenvalues()[0] <
                      -1e-10 * top;
        const double lowest =
            Eigen::SelfAdjointEigenSolver<HexStiffness>(projected.hessian).eigenvalues()[0];
        QVERIFY2(lowest > -1e-12 * top, qPrintable(QString::number(lowest / top)));
        QCOMPARE(projected.gradient, exact.gradient);
    }
    QVERIFY(indefinite > 10);
}

// The exact element Hessian is assembled from its node-pair structure
// (a G.G I - b [F (G x G)]_x + c (C G)(C G)^T): it is the general product
// sum_p w_p B_p^T A_p B_p with the 9 x 9 A_p = fHessian, to round-off.
void TestNeoHookean::structuredHessianIsTheGeneralProduct() {
    const HexNodes X = restShape(1);
    const HexQuadrature q = hexQuadrature(X);
    const HexMaterialPoint m = material(1e4, 0.45);
    const auto product = [](const Eigen::Matrix3d& F, const FHessianForm& form,
                            const HexGradients& G, double w) {
        Eigen::Matrix<double, 9, 24> B = Eigen::Matrix<double, 9, 24>::Zero();
        for (int a = 0; a < 8; ++a)
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    B(3 * j + i, 3 * a + i) = G(j, a);
        return HexStiffness(w * B.transpose() * fHessian(F, form) * B);
    };
    std::mt19937 rng(5);
    for (int kind : {1, 2})
        for (int trial = 0; trial < 3; ++trial) {
            const HexNodes u = deformed(X, kind, rng) - X;
            HexDerivatives d;
            hexDerivatives(u, q, m, VolumeIntegration::SelectiveReduced, false, d);
            HexStiffness K = HexStiffness::Zero();
            for (std::size_t p = 0; p < 8; ++p) {
                const Eigen::Matrix3d F = Eigen::Matrix3d::Identity() + u * q.gradients[p].transpose();
                K += product(F, muHessianForm(F, m.mu), q.gradients[p], q.weights[p]);
            }
            const Eigen::Matrix3d F = Eigen::Matrix3d::Identity() + u * q.centreGradients.transpose();
            K += product(F, lambdaHessianForm(F, m.lambda), q.centreGradients, q.centreWeight);
            QVERIFY((d.hessian - K).norm() < 1e-12 * K.norm());
        }
}

// Rotations (up to 180 degrees) and translations: zero energy, zero force.
void TestNeoHookean::rigidMotionsHaveNoEnergyOrForce() {
    const HexNodes X = restShape(1);
    const HexQuadrature q = hexQuadrature(X);
    const HexMaterialPoint m = material(1e4, 0.49);
    const double scale = m.mu * 0.01 * 0.01; // force of a 1% strain on a face
    std::mt19937 rng(9);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (double degrees : {0.0, 30.0, 90.0, 179.0, 180.0}) {
        const Eigen::Vector3d axis(normal(rng), normal(rng), normal(rng));
        const Eigen::Matrix3d R = Eigen::AngleAxisd(degrees * M_PI / 180, axis.normalized()).toRotationMatrix();
        for (int integration : {0, 1}) {
            const HexNodes x = (R * X).colwise() + Eigen::Vector3d(0.3, -2.0, 1.0);
            HexDerivatives d;
            hexDerivatives(x - X, q, m, VolumeIntegration(integration), false, d);
            QVERIFY2(std::abs(d.energy) < 1e-12 * scale * 0.1, qPrintable(QString::number(d.energy)));
            QVERIFY2(d.gradient.cwiseAbs().maxCoeff() < 1e-10 * scale,
                     qPrintable(QString::number(d.gradient.cwiseAbs().maxCoeff() / scale)));
            // ... while a 1% stretch makes a force of the expected size.
            const HexNodes stretched = R * Eigen::Vector3d(1.01, 1, 1).asDiagonal() * X;
            hexDerivatives(stretched - X, q, m, VolumeIntegration(integration), false, d);
            QVERIFY(d.gradient.cwiseAbs().maxCoeff() > 0.1 * scale);
        }
    }
}

void TestNeoHookean::restHessianIsTheLinearElement_data() {
    QTest::addColumn<int>("shape");
    QTest::addColumn<double>("nu");
    QTest::addColumn<int>("integration");
    for (int integration : {0, 1})
        for (double nu : {0.0, 0.3, 0.45, 0.49})
            for (int shape : {0, 1, 2})
                QTest::addRow("%s, nu=%g, %s", shapeName(shape), nu,
                              integration ? "full" : "selective")
                    << shape << nu << integration;
}

// At rest (u = 0) the element is stress free and its Hessian is the linear
// element of the same Lame parameters (LinearHex.h, assembled independently
// from B matrices and the elasticity matrix): mu |eps|^2 at the 8 points and
// lambda/2 tr^2 eps with the mean dilatation, or both at the points (full).
void TestNeoHookean::restHessianIsTheLinearElement() {
    QFETCH(int, shape);
    QFETCH(double, nu);
    QFETCH(int, integration);
    const HexNodes X = restShape(shape);
    const HexMaterialPoint m = material(2e4, nu);
    HexDerivatives d;
    hexDerivatives(HexNodes::Zero(), hexQuadrature(X), m, VolumeIntegration(integration), false, d);
    QCOMPARE(d.energy, 0.0);
    QCOMPARE(d.gradient.cwiseAbs().maxCoeff(), 0.0);
    const HexStiffness K = linearHexStiffness(X, m.lambda, m.mu, VolumeIntegration(integration));
    const double error = relativeError(d.hessian, K);
    QVERIFY2(error < 1e-12, qPrintable(QString::number(error)));
}

void TestNeoHookean::pointPartIsSemiDefiniteAtRest_data() {
    QTest::addColumn<int>("shape");
    for (int shape : {0, 1, 2})
        QTest::addRow("%s", shapeName(shape)) << shape;
}

// The part integrated at the 8 Gauss points, Psi_mu (the element with lambda
// = 0: then the centre adds nothing), is positive semi-definite at rest, at
// each point (its 9 x 9 d^2 Psi_mu / dF^2 at F = I) and for the element, whose
// null space is the 6 rigid motions alone: no volumetric softness (such as
// the Lame lambda of -mu that mu/2 (I_C - 3) - mu (J - 1) alone would carry,
// which makes the points indefinite) and no hourglass mode.
void TestNeoHookean::pointPartIsSemiDefiniteAtRest() {
    QFETCH(int, shape);
    const double mu = 7e3;
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    const Eigen::SelfAdjointEigenSolver<Matrix9d> point(fHessian(I, muHessianForm(I, mu)));
    QVERIFY2(point.eigenvalues()[0] > -1e-12 * mu,
             qPrintable(QString::number(point.eigenvalues()[0])));
    // Its eigenvalues at rest: 0 for the 3 rotations, 2 mu for the 6 strains.
    for (int i = 0; i < 9; ++i)
        QVERIFY(std::abs(point.eigenvalues()[i] - (i < 3 ? 0.0 : 2.0 * mu)) < 1e-12 * mu);
    const HexNodes X = restShape(shape);
    HexDerivatives d, full;
    hexDerivatives(HexNodes::Zero(), hexQuadrature(X), HexMaterialPoint{0.0, mu},
                   VolumeIntegration::SelectiveReduced, false, d);
    // With lambda = 0 the centre carries nothing: the selective element is the
    // full one, its 8 points all of it.
    hexDerivatives(HexNodes::Zero(), hexQuadrature(X), HexMaterialPoint{0.0, mu},
                   VolumeIntegration::Full, false, full);
    QVERIFY2(relativeError(d.hessian, full.hessian) < 1e-12,
             qPrintable(QString::number(relativeError(d.hessian, full.hessian))));
    const Eigen::SelfAdjointEigenSolver<HexStiffness> element(d.hessian);
    const Eigen::Matrix<double, 24, 1> lambda = element.eigenvalues(); // ascending
    const double largest = lambda[23];
    QVERIFY2(lambda[0] > -1e-12 * largest, qPrintable(QString::number(lambda[0] / largest)));
    // Numerical rank 18 (round-off is some 1e-15 of the largest, the smallest
    // deformation of these shapes 6e-3 to 0.2 of it)...
    QCOMPARE((lambda.array() < 1e-9 * largest).count(), 6);
    // ... and those 6 are the rigid motions.
    const Eigen::Matrix<double, 24, 6> R = rigidModes(X);
    QVERIFY((d.hessian * R).norm() < 1e-12 * largest * R.norm());
}

void TestNeoHookean::projectionIsExactAtRest_data() {
    restHessianIsTheLinearElement_data();
}

// Every quadrature point's d^2 Psi / dF^2 is positive semi-definite at rest,
// so the PSD-projected Hessian is the exact one there (not 13% off, as when
// the 8 points carried a Lame lambda of -mu).
void TestNeoHookean::projectionIsExactAtRest() {
    QFETCH(int, shape);
    QFETCH(double, nu);
    QFETCH(int, integration);
    const HexNodes X = restShape(shape);
    HexDerivatives exact, projected;
    hexDerivatives(HexNodes::Zero(), hexQuadrature(X), material(2e4, nu),
                   VolumeIntegration(integration), false, exact);
    hexDerivatives(HexNodes::Zero(), hexQuadrature(X), material(2e4, nu),
                   VolumeIntegration(integration), true, projected);
    const double error = relativeError(projected.hessian, exact.hessian);
    QVERIFY2(error < 1e-12, qPrintable(QString::number(error)));
}

void TestNeoHookean::restHessianIsTheCoarseStiffness_data() {
    restHessianIsTheLinearElement_data();
}

// The accurate element at rest is the coarse model's element (hexStiffness)
// with either rule: in the linear limit the two models are one discretisation.
void TestNeoHookean::restHessianIsTheCoarseStiffness() {
    QFETCH(int, shape);
    QFETCH(double, nu);
    QFETCH(int, integration);
    const HexNodes X = restShape(shape);
    ElasticMaterial linear;
    linear.youngsModulus = 2e4;
    linear.poissonRatio = nu;
    HexDerivatives d;
    hexDerivatives(HexNodes::Zero(), hexQuadrature(X), material(2e4, nu),
                   VolumeIntegration(integration), false, d);
    const double error =
        relativeError(d.hessian, hexStiffness(X, linear, VolumeIntegration(integration)));
    QVERIFY2(error < 1e-12, qPrintable(QString::number(error)));
}

QTEST_APPLESS_MAIN(TestNeoHookean)
#include "tst_neohookean.moc"
