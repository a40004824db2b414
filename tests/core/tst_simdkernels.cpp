// The simd kernels (the clone the CPU picks) against Eigen's products, on
// sizes that leave tails after the unrolled parts and with leading
// dimensions larger than the rows, as the callers pass blocks of larger
// buffers.
#include "sim/solve/SimdKernels.h"

#include <Eigen/Core>
#include <QtTest>

using namespace sf;

class TestSimdKernels : public QObject {
    Q_OBJECT
private slots:
    void productsMatchEigen_data();
    void productsMatchEigen();
    void floatKernelsMatchEigen();
    void stiffnessTimes24MatchesEigen();
};

void TestSimdKernels::productsMatchEigen_data() {
    QTest::addColumn<int>("m");
    QTest::addColumn<int>("n");
    QTest::addColumn<int>("k");
    QTest::newRow("1 x 1 x 1") << 1 << 1 << 1;
    QTest::newRow("36 x 20 x 36") << 36 << 20 << 36;
    QTest::newRow("7 x 5 x 11 (tails)") << 7 << 5 << 11;
    QTest::newRow("3 x 9 x 2") << 3 << 9 << 2;
}

void TestSimdKernels::productsMatchEigen() {
    QFETCH(int, m);
    QFETCH(int, n);
    QFETCH(int, k);
    std::srand(3);
    // Blocks of larger buffers: leading dimension = rows + 3.
    Eigen::MatrixXd Abig = Eigen::MatrixXd::Random(m + 3, k), Bbig = Eigen::MatrixXd::Random(k + 3, n);
    Eigen::MatrixXd Cbig = Eigen::MatrixXd::Constant(m + 3, n, 7.0);
    const auto A = Abig.topRows(m);
    const auto B = Bbig.topRows(k);
    simd::multiply(m, n, k, Abig.data(), int(Abig.rows()), Bbig.data(), int(Bbig.rows()), Cbig.data(),
                   int(Cbig.rows()));
    const Eigen::MatrixXd expected = A * B;
    QVERIFY((Cbig.topRows(m) - expected).cwiseAbs().maxCoeff() <= 1e-14 * k);
    QVERIFY((Cbig.bottomRows(3).array() == 7.0).all()); // the rows past m untouched

    Eigen::MatrixXd Atbig = Eigen::MatrixXd::Random(k + 3, m);
    Eigen::MatrixXd Dbig = Eigen::MatrixXd::Constant(m + 3, n, 7.0);
    simd::multiplyTransposed(m, n, k, Atbig.data(), int(Atbig.rows()), Bbig.data(), int(Bbig.rows()),
                             Dbig.data(), int(Dbig.rows()));
    const Eigen::MatrixXd expectedT = Atbig.topRows(k).transpose() * B;
    QVERIFY((Dbig.topRows(m) - expectedT).cwiseAbs().maxCoeff() <= 1e-14 * k);
    QVERIFY((Dbig.bottomRows(3).array() == 7.0).all());
}

void TestSimdKernels::floatKernelsMatchEigen() {
    std::srand(5);
    for (int n : {1, 7, 8, 9, 486}) {
        const Eigen::VectorXf a = Eigen::VectorXf::Random(n), b = Eigen::VectorXf::Random(n);
        QVERIFY(std::abs(simd::dot(a.data(), b.data(), n) - a.dot(b)) <= 1e-5f * float(n));
        const Eigen::VectorXf r1 = Eigen::VectorXf::Random(n), r2 = Eigen::VectorXf::Random(n);
        Eigen::VectorXf y = Eigen::VectorXf::Random(n);
        const Eigen::VectorXf expected = y - (0.5f * a + 2.0f * r1 - 1.5f * r2);
        simd::subtractRows(y.data(), n, a.data(), 0.5f, r1.data(), 2.0f, r2.data(), -1.5f);
        QVERIFY((y - expected).cwiseAbs().maxCoeff() <= 1e-5f);
        Eigen::VectorXf z = b;
        simd::subtractRows(z.data(), n, a.data(), 3.0f, nullptr, 0.0f, nullptr, 0.0f);
        QVERIFY((z - (b - 3.0f * a)).cwiseAbs().maxCoeff() <= 1e-5f);
    }
}

void TestSimdKernels::stiffnessTimes24MatchesEigen() {
    std::srand(9);
    const Eigen::Matrix<double, 24, 24> K = Eigen::Matrix<double, 24, 24>::Random();
    const Eigen::Matrix<double, 24, 1> u = Eigen::Matrix<double, 24, 1>::Random();
    Eigen::Matrix<double, 24, 1> y;
    simd::stiffnessTimes24(K.data(), u.data(), y.data());
    QVERIFY((y - K * u).cwiseAbs().maxCoeff() <= 1e-13);
}

QTEST_APPLESS_MAIN(TestSimdKernels)
#include "tst_simdkernels.moc"
