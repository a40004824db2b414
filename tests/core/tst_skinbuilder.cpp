// Skins built from the imported mesh (issue 10, item 4): Loop and sqrt(3)
// subdivision, longest-edge splitting, quadric decimation with the boundary
// kept, the recipes refused before any work, and the Hausdorff distance that
// tells the author how far a built skin strays from its source.
#include "ShapeFixtures.h"
#include "common/Error.h"
#include "mesh/HausdorffDistance.h"
#include "mesh/MeshStats.h"
#include "mesh/SkinBuilder.h"
#include "mesh/SurfaceMesh.h"
#include "mesh/TriangleGeometry.h"
#include "mesh/TriangleTree.h"

#include <Eigen/Geometry>
#include <QElapsedTimer>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

using namespace sf;
using namespace sf::test;

Q_DECLARE_METATYPE(sf::SkinRecipe)
Q_DECLARE_METATYPE(Eigen::Vector3d)

namespace {

SkinRecipe subdivision(SkinMethod method, int levels) {
    SkinRecipe r;
    r.method = method;
    r.levels = levels;
    return r;
}

SkinRecipe edgeSplit(double length) {
    SkinRecipe r;
    r.method = SkinMethod::EdgeLength;
    r.edgeLength = length;
    return r;
}

SkinRecipe decimation(std::size_t vertices) {
    SkinRecipe r;
    r.method = SkinMethod::Decimate;
    r.targetVertices = vertices;
    return r;
}

IndexedMesh built(const IndexedMesh& source, const SkinRecipe& recipe) {
    std::optional<IndexedMesh> skin = buildSkin(source, recipe);
    if (!skin)
        qFatal("buildSkin cancelled without a progress callback");
    return *skin;
}

bool manifold(const IndexedMesh& mesh) {
    const SurfaceMesh m = buildSurfaceMesh(mesh);
    return std::all_of(m.vertices_begin(), m.vertices_end(),
                       [&](auto v) { return m.is_manifold(v) && !m.is_isolated(v); });
}

double longestEdge(const IndexedMesh& mesh) {
    double longest = 0.0;
    for (const auto& t : mesh.triangles)
        for (int i = 0; i < 3; ++i)
            longest = std::max(longest, (mesh.positions[std::size_t(t[std::size_t(i)])] -
                                         mesh.positions[std::size_t(t[std::size_t((i + 1) % 3)])])
                                            .norm());
    return longest;
}

// The upper half of the sphere: curved, with one boundary loop at the equator.
IndexedMesh dome() {
    IndexedMesh sphere = icosphere(3);
    std::vector<int> below;
    for (std::size_t f = 0; f < sphere.triangles.size(); ++f) {
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (int v : sphere.triangles[f])
            c += sphere.positions[std::size_t(v)];
        if (c.z() < 0.0)
            below.push_back(int(f));
    }
    const IndexedMesh cap = withoutTriangles(sphere, below);
    // Without the vertices of the lower half, which OpenMesh would count as boundary.
    IndexedMesh compact;
    std::vector<int> index(cap.positions.size(), -1);
    for (auto t : cap.triangles) {
        for (int& v : t) {
            if (index[std::size_t(v)] < 0) {
                index[std::size_t(v)] = int(compact.positions.size());
                compact.positions.push_back(cap.positions[std::size_t(v)]);
            }
            v = index[std::size_t(v)];
        }
        compact.triangles.push_back(t);
    }
    return compact;
}

std::vector<Eigen::Vector3d> boundaryPoints(const IndexedMesh& mesh) {
    const SurfaceMesh m = buildSurfaceMesh(mesh);
    std::vector<Eigen::Vector3d> points;
    for (auto v : m.vertices())
        if (m.is_boundary(v))
            points.push_back(mesh.positions[std::size_t(v.idx())]);
    std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
        return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
    });
    return points;
}

double circumradius(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const double ab = (b - a).norm(), bc = (c - b).norm(), ca = (a - c).norm();
    return ab * bc * ca / (2.0 * (b - a).cross(c - a).norm());
}

// Distance from the unit sphere to the plane of a triangle inscribed in it with
// circumradius r, over the cap the triangle spans: the sagitta 1 - sqrt(1 - r^2).
double sagitta(double r) {
    return 1.0 - std::sqrt(1.0 - std::min(1.0, r * r));
}

} // namespace

class TestSkinBuilder : public QObject {
    Q_OBJECT

private slots:
    void closedSubdivisionMultipliesFaces_data();
    void closedSubdivisionMultipliesFaces();
    void loopOnOpenMeshKeepsItManifold();
    void highValenceVerticesAreSmoothed_data();
    void highValenceVerticesAreSmoothed();
    void edgeSplittingReachesTheTarget_data();
    void edgeSplittingReachesTheTarget();
    void decimationReachesTheTarget_data();
    void decimationReachesTheTarget();
    void decimationKeepsTheBoundary();
    void badRecipesAreRefused_data();
    void badRecipesAreRefused();
    void cancelStopsTheBuild();
    void closestPointOnTriangleByRegion_data();
    void closestPointOnTriangleByRegion();
    void hausdorffOfParallelPlanes();
    void hausdorffOfTranslatedCube();
    void hausdorffMeasuresToTriangleInteriors();
    void hausdorffTakesBothDirections();
};

void TestSkinBuilder::closedSubdivisionMultipliesFaces_data() {
    QTest::addColumn<QString>("shape");
    QTest::addColumn<int>("method");
    QTest::addColumn<int>("levels");
    QTest::addColumn<int>("factor");
    for (const char* shape : {"octahedron", "torus", "two boxes"}) {
        for (int levels : {1, 2}) {
            QTest::addRow("loop %s x%d", shape, levels)
                << shape << int(SkinMethod::Loop) << levels << 4;
            QTest::addRow("sqrt3 %s x%d", shape, levels)
                << shape << int(SkinMethod::Sqrt3) << levels << 3;
        }
    }
}

void TestSkinBuilder::closedSubdivisionMultipliesFaces() {
    QFETCH(QString, shape);
    QFETCH(int, method);
    QFETCH(int, levels);
    QFETCH(int, factor);
    const IndexedMesh source = namedShape(shape.toStdString());
    const MeshStats before = computeStats(buildSurfaceMesh(source));
    const SkinRecipe recipe = subdivision(SkinMethod(method), levels);
    const IndexedMesh skin = built(source, recipe);
    const MeshStats after = computeStats(buildSurfaceMesh(skin));
    const std::size_t expected = source.triangles.size() * std::size_t(std::pow(factor, levels));
    QCOMPARE(after.faces, expected);
    QCOMPARE(estimatedFaces(source, recipe), expected);
    QVERIFY(after.closed);
    QVERIFY(manifold(skin));
    QCOMPARE(after.components, before.components);
    // Euler characteristic (V - E + F) is topological: subdivision keeps it.
    const SurfaceMesh a = buildSurfaceMesh(source), b = buildSurfaceMesh(skin);
    QCOMPARE(int(b.n_vertices()) - int(b.n_edges()) + int(b.n_faces()),
             int(a.n_vertices()) - int(a.n_edges()) + int(a.n_faces()));
}

void TestSkinBuilder::loopOnOpenMeshKeepsItManifold() {
    const IndexedMesh source = openSheet(6);
    const MeshStats before = computeStats(buildSurfaceMesh(source));
    const IndexedMesh skin = built(source, subdivision(SkinMethod::Loop, 2));
    const MeshStats after = computeStats(buildSurfaceMesh(skin));
    QCOMPARE(after.faces, 16 * before.faces);
    QCOMPARE(after.boundaryEdges, 4 * before.boundaryEdges); // each boundary edge halved twice
    QCOMPARE(after.components, std::size_t(1));
    QVERIFY(manifold(skin));
}

void TestSkinBuilder::highValenceVerticesAreSmoothed_data() {
    QTest::addColumn<int>("method");
    QTest::newRow("loop") << int(SkinMethod::Loop);
    QTest::newRow("sqrt3") << int(SkinMethod::Sqrt3);
}

// A latitude-longitude sphere's poles have 64 neighbours, past OpenMesh's
// default weight table of 50. Both schemes move every vertex towards the
// centre of its neighbours, so the subdivided unit sphere stays inside it and
// within the source's largest sagitta (under 0.02 here) of it.
void TestSkinBuilder::highValenceVerticesAreSmoothed() {
    QFETCH(int, method);
    const IndexedMesh source = uvSphere(16, 64);
    const IndexedMesh skin = built(source, subdivision(SkinMethod(method), 1));
    double farthest = 0.0;
    for (const Eigen::Vector3d& p : skin.positions)
        farthest = std::max(farthest, std::abs(p.norm() - 1.0));
    QVERIFY2(farthest < 0.02, qPrintable(QString::number(farthest)));
    QCOMPARE(built(source, subdivision(SkinMethod(method), 1)), skin); // repeatable
}

void TestSkinBuilder::edgeSplittingReachesTheTarget_data() {
    QTest::addColumn<QString>("shape");
    QTest::addColumn<double>("fraction"); // of the longest source edge
    QTest::newRow("sphere, a half") << "sphere" << 0.5;
    QTest::newRow("sphere, a fifth") << "sphere" << 0.2;
    QTest::newRow("sheet, a third") << "sheet" << 0.33;
    QTest::newRow("two boxes, a quarter") << "two boxes" << 0.25;
}

void TestSkinBuilder::edgeSplittingReachesTheTarget() {
    QFETCH(QString, shape);
    QFETCH(double, fraction);
    const IndexedMesh source = namedShape(shape.toStdString());
    const double target = fraction * longestEdge(source);
    const IndexedMesh skin = built(source, edgeSplit(target));
    QVERIFY2(longestEdge(skin) <= target, qPrintable(QString::number(longestEdge(skin))));
    QVERIFY(skin.triangles.size() > source.triangles.size());
    QVERIFY(skin.triangles.size() <= estimatedFaces(source, edgeSplit(target)));
    QVERIFY(manifold(skin));
    // Midpoint splits only add points on the source's own triangles.
    QVERIFY(directedHausdorffDistance(skin, source) < 1e-12 * source.bounds().diagonal());
    QCOMPARE(computeStats(buildSurfaceMesh(skin)).closed,
             computeStats(buildSurfaceMesh(source)).closed);
}

void TestSkinBuilder::decimationReachesTheTarget_data() {
    QTest::addColumn<int>("target");
    QTest::newRow("2562 to 1000") << 1000;
    QTest::newRow("2562 to 500") << 500;
    QTest::newRow("2562 to 200") << 200;
}

// The unit sphere's decimated skin keeps a subset of its vertices (halfedge
// collapses move nothing), so every point lies within the sagitta of the
// triangle over it. With N vertices a closed triangulation has 2N - 4 faces;
// were they equilateral and equal, each would cover 4 pi / (2N - 4) and have
// edge a = sqrt(4 A / sqrt 3) and circumradius a / sqrt 3. The quadric does
// not make them equal: the a priori bound allows edges twice that long.
void TestSkinBuilder::decimationReachesTheTarget() {
    QFETCH(int, target);
    const IndexedMesh sphere = icosphere(4);
    QCOMPARE(sphere.positions.size(), std::size_t(2562));
    QElapsedTimer timer;
    timer.start();
    const IndexedMesh skin = built(sphere, decimation(std::size_t(target)));
    const qint64 buildMs = timer.elapsed();
    // One vertex per collapse: the target is met exactly while collapses are legal.
    QCOMPARE(skin.positions.size(), std::size_t(target));
    QCOMPARE(skin.triangles.size(), std::size_t(2 * target - 4));
    QVERIFY(computeStats(buildSurfaceMesh(skin)).closed);
    QVERIFY(manifold(skin));

    const double area = 4.0 * std::numbers::pi / (2.0 * target - 4.0);
    const double edge = std::sqrt(4.0 * area / std::sqrt(3.0));
    const double aPriori = sagitta(2.0 * edge / std::sqrt(3.0));
    double largestSagitta = 0.0;
    for (const auto& t : skin.triangles)
        largestSagitta =
            std::max(largestSagitta, sagitta(circumradius(skin.positions[std::size_t(t[0])],
                                                          skin.positions[std::size_t(t[1])],
                                                          skin.positions[std::size_t(t[2])])));
    timer.restart();
    const double distance = hausdorffDistance(sphere, skin);
    qInfo("decimated to %d in %lld ms: Hausdorff %.5f (relative %.5f), a priori bound %.5f, "
          "largest sagitta %.5f, Hausdorff in %lld ms",
          target, buildMs, distance, distance / sphere.bounds().diagonal(), aPriori, largestSagitta,
          timer.elapsed());
    QVERIFY(distance > 0.0);
    QVERIFY(distance <= aPriori);
    QVERIFY(distance <= largestSagitta + 1e-12);
}

void TestSkinBuilder::decimationKeepsTheBoundary() {
    const IndexedMesh source = dome();
    const std::vector<Eigen::Vector3d> boundary = boundaryPoints(source);
    QVERIFY(boundary.size() > 20);
    const std::size_t target = boundary.size() + 10;
    QVERIFY(target < source.positions.size());
    const IndexedMesh skin = built(source, decimation(target));
    QCOMPARE(skin.positions.size(), target);
    QCOMPARE(boundaryPoints(skin), boundary); // bit for bit: not one moved or went
    QVERIFY(manifold(skin));
}

void TestSkinBuilder::badRecipesAreRefused_data() {
    QTest::addColumn<QString>("shape");
    QTest::addColumn<SkinRecipe>("recipe");
    QTest::addColumn<int>("field");
    // fine sphere: 5120 faces; 5120 * 4^4 = 1.3M fits, 4^5 = 5.2M does not.
    QTest::newRow("loop over budget")
        << "fine sphere" << subdivision(SkinMethod::Loop, 5) << int(SkinField::Levels);
    QTest::newRow("sqrt3 over budget")
        << "fine sphere" << subdivision(SkinMethod::Sqrt3, 7) << int(SkinField::Levels);
    QTest::newRow("no levels") << "sphere" << subdivision(SkinMethod::Loop, 0)
                               << int(SkinField::Levels);
    QTest::newRow("sqrt3 with a boundary")
        << "sheet" << subdivision(SkinMethod::Sqrt3, 1) << int(SkinField::Method);
    QTest::newRow("zero edge length") << "sphere" << edgeSplit(0.0) << int(SkinField::EdgeLength);
    QTest::newRow("negative edge length")
        << "sphere" << edgeSplit(-0.1) << int(SkinField::EdgeLength);
    QTest::newRow("edge length over budget")
        << "sphere" << edgeSplit(1e-4) << int(SkinField::EdgeLength);
    QTest::newRow("target above the source")
        << "sphere" << decimation(643) << int(SkinField::TargetVertices);
    QTest::newRow("target below the boundary")
        << "sheet" << decimation(20) << int(SkinField::TargetVertices);
    QTest::newRow("target below a tetrahedron")
        << "sphere" << decimation(3) << int(SkinField::TargetVertices);
    QTest::newRow("empty source") << "empty" << subdivision(SkinMethod::Loop, 1)
                                  << int(SkinField::Source);
}

void TestSkinBuilder::badRecipesAreRefused() {
    QFETCH(QString, shape);
    QFETCH(SkinRecipe, recipe);
    QFETCH(int, field);
    const IndexedMesh source = namedShape(shape.toStdString());
    const std::optional<SkinProblem> problem = skinProblem(source, recipe);
    QVERIFY(problem);
    QCOMPARE(int(problem->field), field);
    QVERIFY(!problem->reason.empty());
    QVERIFY_THROWS_EXCEPTION(InvalidParameter, buildSkin(source, recipe));
}

void TestSkinBuilder::cancelStopsTheBuild() {
    int calls = 0;
    const auto cancelAtTheSecondLevel = [&](double) { return ++calls < 2; };
    QVERIFY(!buildSkin(icosphere(2), subdivision(SkinMethod::Loop, 3), cancelAtTheSecondLevel));
    QCOMPARE(calls, 2);
    QVERIFY(!buildSkin(icosphere(4), decimation(100), [](double) { return false; }));
}

void TestSkinBuilder::closestPointOnTriangleByRegion_data() {
    QTest::addColumn<Eigen::Vector3d>("p");
    QTest::addColumn<Eigen::Vector3d>("closest");
    // Triangle (0,0,0), (2,0,0), (0,2,0).
    QTest::newRow("above the face") << Eigen::Vector3d(0.5, 0.5, 3) << Eigen::Vector3d(0.5, 0.5, 0);
    QTest::newRow("vertex a") << Eigen::Vector3d(-1, -1, 1) << Eigen::Vector3d(0, 0, 0);
    QTest::newRow("vertex b") << Eigen::Vector3d(3, -1, 0) << Eigen::Vector3d(2, 0, 0);
    QTest::newRow("vertex c") << Eigen::Vector3d(-0.5, 3, 0) << Eigen::Vector3d(0, 2, 0);
    QTest::newRow("edge ab") << Eigen::Vector3d(1, -2, 1) << Eigen::Vector3d(1, 0, 0);
    QTest::newRow("edge ca") << Eigen::Vector3d(-2, 1, -1) << Eigen::Vector3d(0, 1, 0);
    QTest::newRow("edge bc") << Eigen::Vector3d(2, 2, 0) << Eigen::Vector3d(1, 1, 0);
}

void TestSkinBuilder::closestPointOnTriangleByRegion() {
    QFETCH(Eigen::Vector3d, p);
    QFETCH(Eigen::Vector3d, closest);
    const Eigen::Vector3d q = closestPointOnTriangle(p, {0, 0, 0}, {2, 0, 0}, {0, 2, 0}).point;
    QVERIFY2((q - closest).norm() < 1e-14,
             qPrintable(QString("%1 %2 %3").arg(q.x()).arg(q.y()).arg(q.z())));
}

// A planar sheet and its copy moved by d along the plane's normal: every vertex
// of either is exactly d from the other (its foot is inside the other sheet or,
// at the rim, on its rim), so the distance is d both ways.
void TestSkinBuilder::hausdorffOfParallelPlanes() {
    const IndexedMesh sheet = openSheet(10); // z = 0.1 x + 0.05 y
    const Eigen::Vector3d normal = Eigen::Vector3d(-0.1, -0.05, 1.0).normalized();
    const double d = 0.037;
    const IndexedMesh moved = scaled(sheet, 1.0, d * normal);
    QVERIFY(std::abs(directedHausdorffDistance(sheet, moved) - d) < 1e-12);
    QVERIFY(std::abs(directedHausdorffDistance(moved, sheet) - d) < 1e-12);
    QVERIFY(std::abs(hausdorffDistance(sheet, sheet)) < 1e-15);
}

// The unit cube and its copy moved by d < 1 along x: the farthest vertices are
// those of the copy's face x = 1 + d (d from the cube's face x = 1) and of the
// cube's face x = 0 (d from the copy's face x = d); the others lie on the other
// cube's surface (its faces y, z = 0 or 1 span x in the overlap).
void TestSkinBuilder::hausdorffOfTranslatedCube() {
    const IndexedMesh cube = unionOfCubes({{0, 0, 0}});
    const double d = 0.3;
    const IndexedMesh moved = scaled(cube, 1.0, {d, 0.0, 0.0});
    QVERIFY(std::abs(hausdorffDistance(cube, moved) - d) < 1e-12);
    // Along the diagonal by (d, d, d): the copy's far corner is sqrt(3) d from the
    // cube's corner (1, 1, 1), its nearest point.
    const IndexedMesh diagonal = scaled(cube, 1.0, Eigen::Vector3d::Constant(d));
    QVERIFY(std::abs(hausdorffDistance(cube, diagonal) - std::sqrt(3.0) * d) < 1e-12);
}

// A fine sheet against two large triangles of the same plane moved by d along its
// normal: the fine sheet's inner vertices have their feet inside the large
// triangles (far from any of their vertices), so only an exact point-to-triangle
// distance gives d.
void TestSkinBuilder::hausdorffMeasuresToTriangleInteriors() {
    const IndexedMesh fine = openSheet(10);
    const Eigen::Vector3d normal = Eigen::Vector3d(-0.1, -0.05, 1.0).normalized();
    const double d = 0.01;
    const IndexedMesh coarse = scaled(openSheet(1), 1.0, d * normal);
    QVERIFY(std::abs(directedHausdorffDistance(fine, coarse) - d) < 1e-12);
    QVERIFY(std::abs(hausdorffDistance(fine, coarse) - d) < 1e-12);
}

// The unit square against its lower-right half (0,0)-(1,0)-(1,1): the half lies on
// the square (0 one way), and the square's corner (0,1) is 1/sqrt 2 from the half's
// diagonal, its closest point (1/2, 1/2) (the other way). Either order gives the larger.
void TestSkinBuilder::hausdorffTakesBothDirections() {
    const IndexedMesh square{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}};
    const IndexedMesh half{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, {{0, 1, 2}}};
    QCOMPARE(directedHausdorffDistance(half, square), 0.0);
    QVERIFY(std::abs(directedHausdorffDistance(square, half) - std::sqrt(0.5)) < 1e-15);
    QVERIFY(std::abs(hausdorffDistance(half, square) - std::sqrt(0.5)) < 1e-15);
    QVERIFY(std::abs(hausdorffDistance(square, half) - std::sqrt(0.5)) < 1e-15);
}

QTEST_APPLESS_MAIN(TestSkinBuilder)
#include "tst_skinbuilder.moc"
