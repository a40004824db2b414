// Stable Neo-Hookean hexahedra: the material point (stress, Hessian, the
// analytic PSD projection) and the element (energy, gradient and Hessian
// against central finite differences, on cubes and distorted hexahedra, for
// random and inverted deformations; rigid motions; the small-strain limit).
#include "FiniteDifference.h"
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
using sf::test::relativeError;

namespace {

HexNodes cubeCorners(double size) {
    HexNodes X;
    for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i)
            X(i, a) = kHexCorners[std::size_t(a)][std::size_t(i)] * size;
    return X;
}

HexNodes restShape(int shape) {
    HexNodes X = cubeCorners(0.1);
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
    const Eigen::Vector2d lame = snhLame(E, nu);
    return {lame[0], lame[1]};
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
    void smallStrainIsLinearElasticity_data();
    void smallStrainIsLinearElasticity();
};

// In H = F - I the energy keeps its relative precision as the strain goes
// to zero: 1e-9 strains give mu |eps|^2-sized energies, not round-off noise.
void TestNeoHookean::energyIsAccurateForSmallStrains() {
    Eigen::Matrix3d eps;
    eps << 1.0, 0.3, -0.2, 0.3, -0.5, 0.1, -0.2, 0.1, 0.7;
    for (double scale : {1e-3, 1e-6, 1e-9}) {
        const Eigen::Matrix3d H = scale * eps;
        const double mu = 2.0, lambda = 30.0;
        // Linear elasticity with Lame (lambda - mu, mu): mu |eps|^2 + (lambda - mu)/2 tr^2.
        const double linear = mu * H.squaredNorm() + 0.5 * (lambda - mu) * H.trace() * H.trace();
        const double energy = isochoricEnergy(H, mu) + volumetricEnergy(H, lambda);
        QVERIFY(linear > 0.0);
        QVERIFY2(std::abs(energy / linear - 1.0) < 10.0 * scale,
                 qPrintable(QString::number(energy / linear - 1.0)));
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
            return isochoricEnergy(H, mu) + volumetricEnergy(H, lambda);
        };
        const auto stress = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd {
            const Eigen::Matrix3d H = asMatrix(y) - Eigen::Matrix3d::Identity();
            return vec(isochoricStress(H, mu) + volumetricStress(H, lambda));
        };
        const Eigen::VectorXd P = stress(f);
        QVERIFY(P.norm() > 1e-3);
        QVERIFY2(relativeError(P, finiteDifferenceGradient(psi, f, 1e-6)) < 1e-7,
                 qPrintable(QString::number(relativeError(P, finiteDifferenceGradient(psi, f, 1e-6)))));
        const FHessianForm iso = isochoricHessianForm(mu), vol = volumetricHessianForm(F, lambda);
        const Matrix9d H = fHessian(F, {iso.a + vol.a, iso.b + vol.b, iso.c + vol.c});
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
        const FHessianForm iso = isochoricHessianForm(1.0), vol = volumetricHessianForm(F, 30.0);
        for (const FHessianForm& form :
             {iso, vol, FHessianForm{iso.a + vol.a, iso.b + vol.b, iso.c + vol.c}}) {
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
                K += product(F, isochoricHessianForm(m.mu), q.gradients[p], q.weights[p]);
            }
            const Eigen::Matrix3d F = Eigen::Matrix3d::Identity() + u * q.centreGradients.transpose();
            K += product(F, volumetricHessianForm(F, m.lambda), q.centreGradients, q.centreWeight);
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

void TestNeoHookean::smallStrainIsLinearElasticity_data() {
    QTest::addColumn<int>("shape");
    QTest::addColumn<double>("nu");
    for (double nu : {0.0, 0.3, 0.45, 0.49}) {
        QTest::addRow("cube nu=%g", nu) << 0 << nu;
        QTest::addRow("distorted nu=%g", nu) << 1 << nu;
    }
}

// At rest the fully integrated element's Hessian is the coarse model's linear
// stiffness (HexElement.h): snhLame's lambda = Lame lambda + mu is right.
void TestNeoHookean::smallStrainIsLinearElasticity() {
    QFETCH(int, shape);
    QFETCH(double, nu);
    const HexNodes X = restShape(shape);
    ElasticMaterial linear;
    linear.youngsModulus = 2e4;
    linear.poissonRatio = nu;
    const HexStiffness K = hexStiffness(X, linear);
    HexDerivatives d;
    hexDerivatives(HexNodes::Zero(), hexQuadrature(X), material(2e4, nu), VolumeIntegration::Full, false, d);
    QVERIFY(std::abs(d.energy) < 1e-12 * material(2e4, nu).mu * hexVolume(X));
    const double error = relativeError(d.hessian, K);
    QVERIFY2(error < 1e-12, qPrintable(QString::number(error)));
}

QTEST_APPLESS_MAIN(TestNeoHookean)
#include "tst_neohookean.moc"
