// Stamps (method.md, "Stamping"): the quantised storage within half a step,
// the chart's frame, a detail sampled back through its own stamp (exactly
// for a detail linear over a flat skin, within the interpolation error bound
// for a smooth bump on a sphere), holes filled smoothly (a linear detail
// across a hole comes back linear), the far side of a thin plate never in the
// chart, and the edits (gain, smoothing, crop).
#include "ShapeFixtures.h"
#include "common/Error.h"
#include "mesh/OutwardNormals.h"
#include "train/QuantisedVectors.h"
#include "train/StampBaker.h"

#include <Eigen/Geometry>
#include <QtTest>

#include <cmath>

using namespace sf;

namespace {

// A plate of 16 x 16 x 1 unit cubes scaled to 1 x 1 x 1/16, its top at z = 1/16.
IndexedMesh plate() {
    return test::scaled(test::unionOfCubes(test::blockOfCubes({0, 0, 0}, {15, 15, 0})), 1.0 / 16.0,
                        Eigen::Vector3d::Zero());
}
constexpr double kPlateTop = 1.0 / 16.0;

// The stamp's value at skin vertex j (world frame), through its chart.
Eigen::Vector3d sampledAt(const Stamp& stamp, const ChartFrame& frame, const Eigen::Vector3d& position) {
    const Eigen::Vector3d p = frame.toLocal(position - frame.origin);
    const std::vector<Eigen::Vector3f> values = editedValues(stamp);
    return frame.toWorld(sampleChart(values, stamp.samples, stamp.radius, p.x(), p.y()).cast<double>());
}

std::vector<Eigen::Vector3d> linearField(const IndexedMesh& skin) {
    const Eigen::Matrix3d a = (Eigen::Matrix3d() << 0.01, -0.02, 0.0, 0.03, 0.005, 0.0, -0.01, 0.02, 0.0).finished();
    const Eigen::Vector3d b(0.001, -0.002, 0.004);
    std::vector<Eigen::Vector3d> d;
    for (const Eigen::Vector3d& s : skin.positions)
        d.push_back(a * s + b);
    return d;
}

} // namespace

class TestStamps : public QObject {
    Q_OBJECT
private slots:
    void quantisedWithinHalfAStep() {
        std::vector<Eigen::Vector3d> v = {{1e-3, -2e-3, 0.0}, {5e-4, 3e-7, -1.5e-3}, {0.0, 0.0, 2e-3}};
        const QuantisedVectors q = quantise(v);
        QCOMPARE(q.size(), v.size());
        QCOMPARE(double(q.step), double(float(2e-3 / kQuantisedLevels)));
        for (std::size_t i = 0; i < v.size(); ++i)
            QVERIFY((q[i].cast<double>() - v[i]).cwiseAbs().maxCoeff() <= 0.5 * q.step * (1 + 1e-6));
        QCOMPARE(int(q.components[1]), -kQuantisedLevels); // the largest magnitude takes every level
        // All zero: a zero step, no division by it.
        const QuantisedVectors zero = quantise(std::vector<Eigen::Vector3d>(4, Eigen::Vector3d::Zero()));
        QCOMPARE(zero.step, 0.0f);
        QCOMPARE(zero[3], Eigen::Vector3f::Zero());
        // Quantising the decoded values again gives the same integers (what a re-bake relies on).
        std::vector<Eigen::Vector3f> decoded;
        for (std::size_t i = 0; i < q.size(); ++i)
            decoded.push_back(q[i]);
        QCOMPARE(quantise(decoded), q);
    }

    void chartFrameIsOrthonormalAndSteady() {
        for (const Eigen::Vector3d& n : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.3, -0.8, 0.2),
                                         Eigen::Vector3d(-0.95, 0.1, 0.2), Eigen::Vector3d(0, -1, 0)}) {
            const ChartFrame f = chartFrame(Eigen::Vector3d(1, 2, 3), n);
            QVERIFY((f.normal - n.normalized()).norm() < 1e-12);
            QVERIFY(std::abs(f.tangent.norm() - 1) < 1e-12 && std::abs(f.bitangent.norm() - 1) < 1e-12);
            QVERIFY(std::abs(f.tangent.dot(f.normal)) < 1e-12 && std::abs(f.bitangent.dot(f.tangent)) < 1e-12);
            QVERIFY(f.tangent.cross(f.bitangent).dot(f.normal) > 0.999); // right-handed
            const Eigen::Vector3d v(0.1, -0.2, 0.3);
            QVERIFY((f.toWorld(f.toLocal(v)) - v).norm() < 1e-15);
        }
        // Nearby normals, nearby frames: the tangent turns by about the normal's turn.
        const ChartFrame a = chartFrame(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.1, 0.2, 1.0));
        const ChartFrame b = chartFrame(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.11, 0.2, 1.0));
        QVERIFY((a.tangent - b.tangent).norm() < 0.02);
    }

    // A detail linear in the reference position is linear over every
    // projected triangle of a flat skin, and bilinear interpolation of a
    // linear function is exact: it must come back to within the quantisation.
    void linearDetailOnAPlaneComesBack() {
        const IndexedMesh skin = plate();
        const std::vector<Eigen::Vector3d> d = linearField(skin);
        const double radius = 0.3;
        const StampBaker baker(skin, {radius, 0}, 0.05);
        const Eigen::Vector3d c(0.5, 0.5, kPlateTop);
        const Stamp stamp = baker.bake(c, Eigen::Vector3d::UnitZ(), d);
        QCOMPARE(stamp.radius, radius);
        QVERIFY(stamp.samples >= 8 && stamp.samples <= 32);
        const ChartFrame frame = chartFrame(c, Eigen::Vector3d::UnitZ());
        int checked = 0;
        double worst = 0.0;
        for (std::size_t j = 0; j < skin.positions.size(); ++j) {
            const Eigen::Vector3d p = skin.positions[j] - c;
            if (std::abs(p.z()) > 1e-12 || p.cwiseAbs().maxCoeff() > radius)
                continue;
            worst = std::max(worst, (sampledAt(stamp, frame, skin.positions[j]) - d[j]).norm());
            ++checked;
        }
        QVERIFY2(checked > 40, qPrintable(QString::number(checked)));
        // Half a step per component, and float rounding of the interpolation.
        const double bound = std::sqrt(3.0) * 0.5 * stamp.values.step + 1e-7 * 0.02;
        QVERIFY2(worst <= bound, qPrintable(QString("%1 > %2").arg(worst).arg(bound)));
    }

    // A hole in the skin under the chart: the nodes over it are filled with the
    // harmonic interpolation of the covered ones, which reproduces a linear field.
    void holesAreFilledSmoothly() {
        IndexedMesh skin = plate();
        std::vector<int> removed;
        for (int t = 0; t < int(skin.triangles.size()); ++t) {
            Eigen::Vector3d centre = Eigen::Vector3d::Zero();
            for (int v : skin.triangles[std::size_t(t)])
                centre += skin.positions[std::size_t(v)] / 3.0;
            if (std::abs(centre.z() - kPlateTop) < 1e-9 && (centre.head<2>() - Eigen::Vector2d(0.5, 0.5)).cwiseAbs().maxCoeff() < 0.1)
                removed.push_back(t);
        }
        QVERIFY(removed.size() >= 16);
        skin = test::withoutTriangles(skin, removed);
        const std::vector<Eigen::Vector3d> d = linearField(skin);
        const Eigen::Vector3d c(0.5, 0.5, kPlateTop);
        const StampBaker baker(skin, {0.3, 24}, 0.05);
        const Stamp stamp = baker.bake(c, Eigen::Vector3d::UnitZ(), d);
        QCOMPARE(stamp.samples, 24);
        const ChartFrame frame = chartFrame(c, Eigen::Vector3d::UnitZ());
        const Eigen::Vector3d centre = sampledAt(stamp, frame, c);
        // The linear field at the hole's centre (no skin there to take it from).
        const Eigen::Vector3d expected = linearField(IndexedMesh{{c}, {}})[0];
        QVERIFY2((centre - expected).norm() < 1e-4 * expected.norm() + stamp.values.step,
                 qPrintable(QString("%1 vs %2").arg(centre.norm()).arg(expected.norm())));
    }

    // A thin plate pressed from its top: the bottom lies within the chart's
    // radius of c, but faces the other way, so none of its vertices belongs,
    // and a detail only on the bottom leaves the stamp zero.
    void farSideOfAThinPlateIsNotStamped() {
        const IndexedMesh skin = plate();
        const Eigen::Vector3d c(0.5, 0.5, kPlateTop);
        const double radius = 0.2; // the plate is 1/16 thick
        const StampBaker baker(skin, {radius, 0}, 0.05);
        const ChartFrame frame = chartFrame(c, Eigen::Vector3d::UnitZ());
        const std::vector<bool> in = baker.chartVertices(frame, radius);
        int top = 0, bottomNear = 0;
        std::vector<Eigen::Vector3d> d(skin.positions.size(), Eigen::Vector3d::Zero());
        for (std::size_t j = 0; j < skin.positions.size(); ++j) {
            const Eigen::Vector3d p = skin.positions[j] - c;
            const bool near = p.head<2>().cwiseAbs().maxCoeff() <= radius;
            if (std::abs(skin.positions[j].z()) < 1e-12) {
                bottomNear += near;
                QVERIFY2(!in[j], "a vertex of the far side is in the chart");
                d[j] = Eigen::Vector3d(0, 0, -0.01);
            } else if (near && std::abs(p.z()) < 1e-12) {
                top += in[j];
            }
        }
        QVERIFY(bottomNear > 20 && top > 20);
        const Stamp stamp = baker.bake(c, Eigen::Vector3d::UnitZ(), d);
        QCOMPARE(stamp.values.step, 0.0f);
    }

    // A smooth bump on a sphere, sampled back at the vertices within R/2. The
    // bound: linear interpolation over a triangle misses a function whose
    // second derivatives are at most M by at most M Rc^2 / 2 (Rc its
    // circumradius, below the longest edge e here), and bilinear interpolation
    // between nodes h apart by M h^2 / 4; M = 2 A / sigma^2 for a Gaussian of
    // height A and width sigma.
    void bumpOnASphereComesBackWithinTheInterpolationBound() {
        const IndexedMesh skin = test::icosphere(4, 1.0);
        const Eigen::Vector3d c(0, 0, 1);
        const double amplitude = 0.01, sigma = 0.25, radius = 0.5;
        std::vector<Eigen::Vector3d> d;
        for (const Eigen::Vector3d& s : skin.positions)
            d.push_back(amplitude * std::exp(-(s - c).squaredNorm() / (sigma * sigma)) * Eigen::Vector3d(0.2, -0.1, 1.0));
        const StampBaker baker(skin, {radius, 0}, 0.1);
        const Stamp stamp = baker.bake(c, Eigen::Vector3d::UnitZ(), d);
        double edge = 0.0;
        for (const auto& t : skin.triangles)
            edge = std::max(edge, (skin.positions[std::size_t(t[0])] - skin.positions[std::size_t(t[1])]).norm());
        const double m = 2.0 * amplitude * Eigen::Vector3d(0.2, -0.1, 1.0).norm() / (sigma * sigma);
        const double bound = m * (edge * edge / 2.0 + stamp.spacing() * stamp.spacing() / 4.0);
        const ChartFrame frame = chartFrame(c, Eigen::Vector3d::UnitZ());
        double worst = 0.0;
        int checked = 0;
        for (std::size_t j = 0; j < skin.positions.size(); ++j) {
            if ((skin.positions[j] - c).norm() > radius / 2)
                continue;
            worst = std::max(worst, (sampledAt(stamp, frame, skin.positions[j]) - d[j]).norm());
            ++checked;
        }
        QVERIFY(checked > 20);
        qInfo("bump: %d vertices within R/2, worst %.3g of the height (bound %.3g), %d samples a side",
              checked, worst / amplitude, bound / amplitude, stamp.samples);
        QVERIFY2(worst <= bound, qPrintable(QString("%1 > %2").arg(worst).arg(bound)));
    }

    void editsApplyOnReading() {
        Stamp stamp;
        stamp.radius = 1.0;
        stamp.samples = 9;
        std::vector<Eigen::Vector3d> v(81, Eigen::Vector3d(0.0, 0.0, 1e-3));
        v[40] = Eigen::Vector3d(0.0, 0.0, 9e-3); // a spike at the centre
        stamp.values = quantise(v);
        const std::vector<Eigen::Vector3f> plain = editedValues(stamp);
        QVERIFY(std::abs(plain[40].z() - 9e-3f) < 1e-6f);
        stamp.edit.gain = 2.0;
        QVERIFY(std::abs(editedValues(stamp)[40].z() - 18e-3f) < 2e-6f);
        stamp.edit.gain = 1.0;
        stamp.edit.smoothing = 2;
        const std::vector<Eigen::Vector3f> smooth = editedValues(stamp);
        QVERIFY(smooth[40].z() < 0.5f * 9e-3f);           // the spike spreads
        QVERIFY(std::abs(smooth[0].z() - 1e-3f) < 1e-6f); // far from it the level stays
        float sum = 0, sumPlain = 0;
        for (int k = 0; k < 81; ++k) {
            sum += smooth[std::size_t(k)].z();
            sumPlain += plain[std::size_t(k)].z();
        }
        QVERIFY(std::abs(sum - sumPlain) < 1e-5f); // mirrored edges: what spreads is kept
        stamp.edit.smoothing = 0;
        stamp.edit.cropRadius = 0.5;
        const std::vector<Eigen::Vector3f> cropped = editedValues(stamp);
        QCOMPARE(cropped[0], Eigen::Vector3f::Zero());         // a corner, beyond the crop
        QCOMPARE(cropped[40], plain[40]);                      // the centre, within 0.8 crop
        QCOMPARE(sampleChart(plain, 9, 1.0, 1.5, 0.0), Eigen::Vector3f::Zero()); // outside the chart
    }

    void badSettingsAreRefused() {
        const IndexedMesh skin = plate();
        QVERIFY_THROWS_EXCEPTION(InvalidParameter, StampBaker(skin, {-1.0, 0}, 0.05));
        QVERIFY_THROWS_EXCEPTION(InvalidParameter, StampBaker(skin, {0.0, 1}, 0.05));
        QVERIFY_THROWS_EXCEPTION(InvalidParameter, StampBaker(skin, {0.0, 300}, 0.05));
        QVERIFY_THROWS_EXCEPTION(InvalidParameter, StampBaker(skin, {0.0, 0}, 0.0));
    }
};

QTEST_APPLESS_MAIN(TestStamps)
#include "tst_stamps.moc"
