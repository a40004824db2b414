// Render tests of the viewport's overlays (the coarse grid, its fixed nodes, the probe), of
// the per-frame paths that move the skin and the grid, and of picking on the skin. Like
// tst_viewport they compare structure, never exact pixels; failing images are saved.

#include "../core/BoxGrid.h"
#include "ViewportFixtures.h"
#include "viewport/ColourLegend.h"
#include "viewport/GridOverlay.h"
#include "viewport/Viewport.h"

#include <Eigen/Geometry>
#include <QApplication>
#include <QTest>
#include <atomic>
#include <cstdlib>
#include <malloc.h>
#include <memory>
#include <new>

using namespace sf::test;
using sf::widgets::Viewport;

// Counts the allocations of the test's own thread while `countAllocations` is set: the
// per-frame paths must make none. (Qt's threads and llvmpipe's stay out of the count.)
namespace {
std::atomic<long> allocations{0};
thread_local bool countAllocations = false;
} // namespace

void* operator new(std::size_t size) {
    if (countAllocations)
        allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size == 0 ? 1 : size))
        return p;
    throw std::bad_alloc();
}

void operator delete(void* p) noexcept {
    std::free(p);
}

void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}

namespace {

const Eigen::Vector3d kCentre(0.2, -0.1, 0.3);
const Eigen::Vector3d kRadii(1.6, 1.0, 0.6);

bool insideEllipsoid(const Eigen::Vector3d& p, double inflate) {
    return (p - kCentre).cwiseQuotient(inflate * kRadii).squaredNorm() <= 1.0;
}

// The cells of a lattice around the default mesh whose centres lie inside it, a little
// inflated: like a voxelisation, the outer cells stick out of the skin.
sf::HexGrid ellipsoidGrid() {
    const double cell = 0.4;
    sf::HexGrid box = boxGrid(9, 6, 4, cell, kCentre - Eigen::Vector3d(1.8, 1.2, 0.8));
    sf::HexGrid grid = box;
    grid.cells.clear();
    grid.elements.clear();
    for (std::size_t e = 0; e < box.elements.size(); ++e) {
        const Eigen::Vector3d centre =
            box.origin + cell * (box.cells[e].cast<double>() + Eigen::Vector3d::Constant(0.5));
        if (insideEllipsoid(centre, 1.1)) {
            grid.cells.push_back(box.cells[e]);
            grid.elements.push_back(box.elements[e]);
        }
    }
    return grid;
}

// The nodes of the lowest layer that cells use: where a support would hold the object.
std::vector<int> bottomNodes(const sf::HexGrid& grid) {
    double lowest = 1e9;
    for (const auto& element : grid.elements)
        for (int n : element)
            lowest = std::min(lowest, grid.nodes[std::size_t(n)].y());
    std::vector<int> nodes;
    for (const auto& element : grid.elements)
        for (int n : element)
            if (grid.nodes[std::size_t(n)].y() < lowest + 1e-9)
                nodes.push_back(n);
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    return nodes;
}

Eigen::VectorXd flatNodes(const sf::HexGrid& grid, const Eigen::Vector3d& offset) {
    Eigen::VectorXd x(3 * grid.nodeCount());
    for (int n = 0; n < grid.nodeCount(); ++n)
        x.segment<3>(3 * n) = grid.nodes[std::size_t(n)] + offset;
    return x;
}

std::vector<Eigen::Vector3d> transformed(const std::vector<Eigen::Vector3d>& positions,
                                         const Eigen::Vector3d& scale,
                                         const Eigen::Vector3d& offset) {
    std::vector<Eigen::Vector3d> out;
    for (const Eigen::Vector3d& p : positions)
        out.push_back(kCentre + scale.cwiseProduct(p - kCentre) + offset);
    return out;
}

// The grid's light cyan, also where a thin line only partly covers a pixel.
bool gridColoured(QRgb p) {
    return qBlue(p) - qRed(p) > 70 && qGreen(p) - qRed(p) > 50;
}

bool reddish(QRgb p) {
    return qRed(p) - qGreen(p) > 60 && qRed(p) - qBlue(p) > 60;
}

// The stiffness regions' magenta.
bool magenta(QRgb p) {
    return qRed(p) - qGreen(p) > 60 && qBlue(p) - qGreen(p) > 60;
}

double fractionOf(const QImage& image, bool (*test)(QRgb)) {
    int count = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            count += test(image.pixel(x, y));
    return double(count) / (double(image.width()) * image.height());
}

// How many of the 5 x 5 pixels around `at` pass `test`.
int around(const QImage& image, QPoint at, bool (*test)(QRgb)) {
    int count = 0;
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx)
            count += image.valid(at + QPoint(dx, dy)) && test(image.pixel(at + QPoint(dx, dy)));
    return count;
}

QPoint pixelAt(const QPointF& widgetPos, qreal ratio) {
    return QPoint(int(std::floor(widgetPos.x() * ratio)), int(std::floor(widgetPos.y() * ratio)));
}

// Whether `p` projects into the triangle (a, b, c) and lies close to its plane.
bool inTriangle(const Eigen::Vector3d& p, const sf::IndexedMesh& mesh, int triangle) {
    const auto& t = mesh.triangles[std::size_t(triangle)];
    const Eigen::Vector3d a = mesh.positions[t[0]], b = mesh.positions[t[1]],
                          c = mesh.positions[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double area2 = n.squaredNorm();
    const double u = (c - b).cross(p - b).dot(n) / area2;
    const double v = (a - c).cross(p - c).dot(n) / area2;
    const double w = 1.0 - u - v;
    const double tolerance = 1e-6;
    return u > -tolerance && v > -tolerance && w > -tolerance &&
           std::abs((p - a).dot(n.normalized())) < 1e-6;
}

} // namespace

class TestViewportOverlays : public QObject {
    Q_OBJECT
private slots:
    void init();
    void cleanup();

    void testUniqueCellEdges();
    void testGridDefaults();
    void testGridDrawsAndHides();
    void testFixedNodesWhereTheyProject();
    void testUpdateGridNodes();
    void testUpdateSkinPositions();
    void testPerFrameUpdatesAllocateNothing();
    void testPickSkin();
    void testPickFollowsMovedSkin();
    void testPickMapsToMeshTriangles();
    void testToolSphere();
    void testGhostSkin();
    void testHeatMap();
    void testLegendIsReadable();
    void testViewToggles();
    void testFitFramesTheGrids();

private:
    QImage grab() { return harness->grab(); }
    QImage grabBackground() { return harness->grabBackground(); }
    QPoint pixelOf(const Eigen::Vector3d& world);

    std::unique_ptr<ViewportHarness> harness;
    Viewport* viewport = nullptr; // harness->viewport
};

void TestViewportOverlays::init() {
    harness = std::make_unique<ViewportHarness>();
    viewport = harness->viewport;
    QVERIFY(QTest::qWaitForWindowExposed(&harness->window));
}

void TestViewportOverlays::cleanup() {
    harness.reset();
    viewport = nullptr;
}

QPoint TestViewportOverlays::pixelOf(const Eigen::Vector3d& world) {
    const std::optional<QPointF> at = viewport->projectToWidget(world);
    return at ? pixelAt(*at, viewport->devicePixelRatio()) : QPoint(-1, -1);
}

void TestViewportOverlays::testUniqueCellEdges() {
    QCOMPARE(sf::widgets::uniqueCellEdges(boxGrid(1, 1, 1, 1.0)).size(), std::size_t(12));
    // Shared edges once: 3 directions of n * (n + 1)^2 edges for an n^3 box.
    QCOMPARE(sf::widgets::uniqueCellEdges(boxGrid(2, 2, 2, 1.0)).size(), std::size_t(54));
    QVERIFY(sf::widgets::uniqueCellEdges(sf::HexGrid{}).empty());
}

void TestViewportOverlays::testGridDefaults() {
    QVERIFY(!viewport->hasGrid());
    viewport->setGrid(ellipsoidGrid(), {});
    QVERIFY(viewport->hasGrid());
    viewport->clearGrid();
    QVERIFY(!viewport->hasGrid());
    viewport->setGrid(sf::HexGrid{}, {0, 1});
    QVERIFY(!viewport->hasGrid());
}

void TestViewportOverlays::testGridDrawsAndHides() {
    viewport->setSkin(defaultMesh());
    const QImage skinOnly = grab();
    QVERIFY(fractionOf(skinOnly, gridColoured) < 0.0005);
    viewport->setGrid(ellipsoidGrid(), bottomNodes(ellipsoidGrid()));
    const QImage withGrid = grab();
    VERIFY_IMAGE(fractionOf(withGrid, gridColoured) > 0.01, withGrid, "grid");
    VERIFY_IMAGE(pixelDifference(skinOnly, withGrid) > 0.02, withGrid, "grid");

    viewport->setGridVisible(false);
    const QImage hidden = grab();
    VERIFY_IMAGE(pixelDifference(skinOnly, hidden) < 0.001, hidden, "grid-hidden");
    viewport->setGridVisible(true);
    VERIFY_IMAGE(pixelDifference(withGrid, grab()) < 0.001, grab(), "grid-shown-again");
    // The camera never moved for the grid: without it, the image is the skin's again.
    viewport->clearGrid();
    const QImage cleared = grab();
    VERIFY_IMAGE(pixelDifference(skinOnly, cleared) < 0.001, cleared, "grid-cleared");
}

void TestViewportOverlays::testFixedNodesWhereTheyProject() {
    const QImage background = grabBackground();
    viewport->setSkin(defaultMesh());
    const QImage skinOnly = grab();
    const sf::HexGrid grid = ellipsoidGrid();
    const std::vector<int> fixed = bottomNodes(grid);
    viewport->setGrid(grid, fixed);
    const QImage image = grab();
    // Only nodes the skin does not hide show at full strength; those hidden show faintly.
    int checked = 0;
    for (int n : fixed) {
        const QPoint at = pixelOf(grid.nodes[std::size_t(n)]);
        if (!image.rect().adjusted(2, 2, -2, -2).contains(at) ||
            differs(skinOnly.pixel(at), background.pixel(at)))
            continue;
        ++checked;
        VERIFY_IMAGE(around(image, at, reddish) >= 12, image, "fixed-nodes");
    }
    QVERIFY2(checked >= 3, "too few fixed nodes outside the skin's silhouette");
    viewport->setGrid(grid, {});
    const QImage none = grab();
    VERIFY_IMAGE(fractionOf(none, reddish) < 0.0002, none, "no-fixed-nodes");
    VERIFY_IMAGE(fractionOf(image, reddish) > 0.002, image, "fixed-nodes");
}

void TestViewportOverlays::testUpdateGridNodes() {
    viewport->setSkin(defaultMesh());
    const sf::HexGrid grid = ellipsoidGrid();
    viewport->setGrid(grid, bottomNodes(grid));
    const QImage rest = grab();
    viewport->updateGridNodes(flatNodes(grid, {0.3, 0.15, 0.0}));
    const QImage moved = grab();
    VERIFY_IMAGE(pixelDifference(rest, moved) > 0.02, moved, "grid-moved");
    // Sizes that do not match the grid change nothing.
    viewport->updateGridNodes(Eigen::VectorXd::Zero(5));
    VERIFY_IMAGE(pixelDifference(moved, grab()) < 0.001, grab(), "grid-bad-size");
    viewport->updateGridNodes(flatNodes(grid, Eigen::Vector3d::Zero()));
    const QImage back = grab();
    VERIFY_IMAGE(pixelDifference(rest, back) < 0.001, back, "grid-moved-back");
}

void TestViewportOverlays::testUpdateSkinPositions() {
    const QImage background = grabBackground();
    const sf::IndexedMesh mesh = defaultMesh();
    viewport->setSkin(mesh);
    const QImage rest = grab();
    const Coverage before = coverage(rest, background);
    const Eigen::Vector3d offset(0.5, 0.0, 0.0);
    const QPointF expected =
        *viewport->projectToWidget(kCentre + offset) - *viewport->projectToWidget(kCentre);
    viewport->updateSkinPositions(transformed(mesh.positions, Eigen::Vector3d::Ones(), offset));
    const QImage moved = grab();
    const Coverage after = coverage(moved, background);
    // The silhouette moved as far as the centre projects (the camera did not follow).
    const QPointF shift = (after.centroid - before.centroid) / viewport->devicePixelRatio();
    VERIFY_IMAGE(QLineF(shift, expected).length() < 0.2 * QLineF({}, expected).length(), moved,
                 "skin-moved");
    VERIFY_IMAGE(QLineF({}, expected).length() > 20.0, moved, "skin-moved");
    VERIFY_IMAGE(after.shadingSpread > 40, moved, "skin-moved");
    viewport->updateSkinPositions({Eigen::Vector3d::Zero()}); // wrong size: ignored
    VERIFY_IMAGE(pixelDifference(moved, grab()) < 0.001, grab(), "skin-bad-size");
    viewport->updateSkinPositions(mesh.positions);
    const QImage back = grab();
    VERIFY_IMAGE(pixelDifference(rest, back) < 0.001, back, "skin-moved-back");
}

void TestViewportOverlays::testPerFrameUpdatesAllocateNothing() {
    const sf::IndexedMesh mesh = defaultMesh();
    const std::vector<Eigen::Vector3d> moved =
        transformed(mesh.positions, {1.0, 0.8, 1.0}, {0.1, 0.0, 0.0});
    const sf::HexGrid grid = ellipsoidGrid();
    const Eigen::VectorXd rest = flatNodes(grid, Eigen::Vector3d::Zero());
    const Eigen::VectorXd shifted = flatNodes(grid, {0.1, 0.0, 0.0});
    viewport->setSkin(mesh);
    viewport->setGrid(grid, bottomNodes(grid));
    viewport->updateSkinPositions(moved);
    viewport->updateGridNodes(shifted);
    const QImage first = grab();

    // The count sees what libraries allocate (QObject's private data comes from QtCore).
    allocations = 0;
    countAllocations = true;
    delete new QObject;
    countAllocations = false;
    QVERIFY(allocations >= 1);

    const std::size_t heapBefore = mallinfo2().uordblks;
    allocations = 0;
    countAllocations = true;
    for (int i = 0; i < 100; ++i) {
        viewport->updateSkinPositions(i % 2 == 0 ? mesh.positions : moved);
        viewport->updateGridNodes(i % 2 == 0 ? rest : shifted);
    }
    countAllocations = false;
    const long counted = allocations;
    const std::size_t heapAfter = mallinfo2().uordblks;
    // Qt may post one update request; nothing else.
    QVERIFY2(counted <= 3, qPrintable(QString("%1 allocations").arg(counted)));
    qDebug("%ld allocations in 100 updates of the skin and the grid", counted);
    QVERIFY2(heapAfter <= heapBefore + 4096,
             qPrintable(QString("heap grew by %1 bytes").arg(heapAfter - heapBefore)));
    VERIFY_IMAGE(pixelDifference(first, grab()) < 0.001, grab(), "after-100-updates");
}

void TestViewportOverlays::testPickSkin() {
    const sf::IndexedMesh sphere = makeEllipsoid(Eigen::Vector3d::Ones(), kCentre);
    viewport->setSkin(sphere);
    viewport->setStandardView(Viewport::StandardView::Front); // looking down -Z
    const QPoint centre = viewport->rect().center();
    const std::optional<sf::widgets::SurfacePick> pick = viewport->pickSkin(centre);
    QVERIFY(pick.has_value());
    QVERIFY(std::abs((pick->point - kCentre).norm() - 1.0) < 0.01);
    QVERIFY(pick->point.z() > kCentre.z() + 0.99); // the near side
    QVERIFY(pick->normal.z() > 0.99);              // towards the camera
    QVERIFY(std::abs(pick->normal.norm() - 1.0) < 1e-9);
    QVERIFY(pick->triangle >= 0 && pick->triangle < int(sphere.triangles.size()));
    QVERIFY(inTriangle(pick->point, sphere, pick->triangle));
    // It is where it projects.
    const QPointF back = *viewport->projectToWidget(pick->point);
    QVERIFY(QLineF(back, QPointF(centre) + QPointF(0.5, 0.5)).length() < 0.05);

    // The probe is not the skin: a pick goes through it.
    viewport->setToolSphere(pick->point + 0.4 * pick->normal, 0.3, true);
    const std::optional<sf::widgets::SurfacePick> through = viewport->pickSkin(centre);
    QVERIFY(through && (through->point - pick->point).norm() < 1e-9);

    QVERIFY(!viewport->pickSkin(QPoint(3, 3)).has_value()); // background
    viewport->setSkinVisible(false);
    QVERIFY(!viewport->pickSkin(centre).has_value());
    viewport->clearSkin();
    viewport->setSkinVisible(true);
    QVERIFY(!viewport->pickSkin(centre).has_value());
}

void TestViewportOverlays::testPickFollowsMovedSkin() {
    const sf::IndexedMesh sphere = makeEllipsoid(Eigen::Vector3d::Ones(), kCentre);
    viewport->setSkin(sphere);
    viewport->setStandardView(Viewport::StandardView::Front);
    grab();
    // Squashed along the view and pushed away: the normals must be those of the new shape.
    const Eigen::Vector3d scale(1.0, 1.0, 0.4);
    viewport->updateSkinPositions(transformed(sphere.positions, scale, {0.0, 0.0, -0.5}));
    const Eigen::Vector3d centre = kCentre + Eigen::Vector3d(0.0, 0.0, -0.5);
    const Eigen::Vector3d target = centre + Eigen::Vector3d(0.6, 0.0, 0.4 * 0.8);
    const QPointF at = *viewport->projectToWidget(target);
    const std::optional<sf::widgets::SurfacePick> pick = viewport->pickSkin(at.toPoint());
    QVERIFY(pick.has_value());
    const Eigen::Vector3d local = (pick->point - centre).cwiseQuotient(scale);
    QVERIFY(std::abs(local.norm() - 1.0) < 0.01);
    const Eigen::Vector3d analytic =
        (pick->point - centre).cwiseQuotient(scale.cwiseProduct(scale)).normalized();
    // The sphere's stale normal there would be some 20 degrees off.
    QVERIFY2(pick->normal.dot(analytic) > 0.995,
             qPrintable(QString::number(pick->normal.dot(analytic))));
}

void TestViewportOverlays::testPickMapsToMeshTriangles() {
    sf::IndexedMesh sphere = makeEllipsoid(Eigen::Vector3d::Ones(), kCentre);
    // Invalid triangles are not drawn; picks must still name the mesh's own triangles.
    sphere.triangles.insert(sphere.triangles.begin(), {{0, 1, 1000000}});
    sphere.triangles.insert(sphere.triangles.begin() + 40, {{-1, 2, 3}});
    viewport->setSkin(sphere);
    viewport->setStandardView(Viewport::StandardView::Front);
    for (const QPoint offset : {QPoint(0, 0), QPoint(40, 25), QPoint(-60, -10), QPoint(5, -70)}) {
        const std::optional<sf::widgets::SurfacePick> pick =
            viewport->pickSkin(viewport->rect().center() + offset);
        QVERIFY(pick.has_value());
        QVERIFY(pick->triangle > 0 && pick->triangle < int(sphere.triangles.size()));
        QVERIFY(inTriangle(pick->point, sphere, pick->triangle));
    }
}

void TestViewportOverlays::testToolSphere() {
    const sf::IndexedMesh mesh = defaultMesh();
    viewport->setSkin(mesh);
    const QImage skinOnly = grab();
    const std::optional<sf::widgets::SurfacePick> pick =
        viewport->pickSkin(viewport->rect().center());
    QVERIFY(pick.has_value());
    // Resting on the skin, as the probe would.
    const Eigen::Vector3d centre = pick->point + 0.25 * pick->normal;
    viewport->setToolSphere(centre, 0.3, true);
    const QImage shown = grab();
    const QPoint at = pixelOf(centre);
    const QRgb before = skinOnly.pixel(at), after = shown.pixel(at);
    VERIFY_IMAGE(qBlue(after) - qRed(after) > qBlue(before) - qRed(before) + 40, shown, "tool");
    VERIFY_IMAGE(pixelDifference(skinOnly, shown) > 0.01, shown, "tool");

    // Moved by its transform: the new place turns blue, the old one is clay again.
    const Eigen::Vector3d other = centre + Eigen::Vector3d(0.6, 0.3, 0.0);
    viewport->setToolSphere(other, 0.3, true);
    const QImage moved = grab();
    const QPoint to = pixelOf(other);
    const QRgb there = skinOnly.pixel(to), now = moved.pixel(to);
    VERIFY_IMAGE(qBlue(now) - qRed(now) > qBlue(there) - qRed(there) + 40, moved, "tool-moved");
    VERIFY_IMAGE(!differs(moved.pixel(at), skinOnly.pixel(at)), moved, "tool-moved");

    viewport->setToolSphere(other, 0.3, false);
    VERIFY_IMAGE(pixelDifference(skinOnly, grab()) < 0.001, grab(), "tool-hidden");
    viewport->setToolSphere(other, 0.0, true);
    VERIFY_IMAGE(pixelDifference(skinOnly, grab()) < 0.001, grab(), "tool-zero-radius");
}

void TestViewportOverlays::testGhostSkin() {
    const sf::IndexedMesh mesh = defaultMesh();
    viewport->setSkin(mesh);
    const QImage skinOnly = grab();
    QVERIFY(!viewport->ghostSkinShown());
    viewport->setGhostSkin({Eigen::Vector3d::Zero()}); // not one per vertex: ignored
    QVERIFY(!viewport->ghostSkinShown());
    // The accurate skin bulging out by 0.4 along +x: a green shell beside the clay.
    std::vector<Eigen::Vector3d> ghost = mesh.positions;
    for (Eigen::Vector3d& v : ghost)
        v.x() += 0.4 * (v.x() > 0.2 ? 1.0 : 0.0);
    viewport->setGhostSkin(ghost);
    QVERIFY(viewport->ghostSkinShown());
    const QImage shown = grab();
    VERIFY_IMAGE(pixelDifference(skinOnly, shown) > 0.01, shown, "ghost");
    const QPoint beyond = pixelOf({1.95, -0.1, 0.3}); // past the skin's +x end, inside the ghost
    const QRgb was = skinOnly.pixel(beyond), now = shown.pixel(beyond);
    VERIFY_IMAGE(qGreen(now) - qRed(now) > qGreen(was) - qRed(was) + 10, shown, "ghost-green");
    viewport->clearDetail();
    QVERIFY(!viewport->ghostSkinShown());
    VERIFY_IMAGE(pixelDifference(skinOnly, grab()) < 0.001, grab(), "ghost-cleared");
}

void TestViewportOverlays::testHeatMap() {
    const sf::IndexedMesh mesh = defaultMesh();
    viewport->setSkin(mesh);
    const QImage skinOnly = grab();
    // Zero on the -x half, the maximum on the +x half: the sequential map's dark
    // purple there, its yellow here (lighter: more reads as lighter).
    std::vector<double> values;
    for (const Eigen::Vector3d& v : mesh.positions)
        values.push_back(v.x() > 0.2 ? 1.0 : 0.0);
    viewport->setSkinHeatMap(values, 1.0, "|sa - sc| (m)");
    QVERIFY(viewport->heatMapShown());
    const QImage shown = grab();
    // Points of the skin facing the camera, 20% in from either end of the view's middle row.
    const int w = viewport->width(), h = viewport->height();
    const auto left = viewport->pickSkin({w / 5, h / 2});
    const auto right = viewport->pickSkin({w * 4 / 5, h / 2});
    QVERIFY(left && right);
    const bool rightIsHot = right->point.x() > left->point.x();
    const auto& hotPick = rightIsHot ? *right : *left;
    const auto& coldPick = rightIsHot ? *left : *right;
    QVERIFY2(hotPick.point.x() > 0.4 && coldPick.point.x() < 0.0,
             qPrintable(QString("%1 %2").arg(hotPick.point.x()).arg(coldPick.point.x())));
    const QRgb hot = shown.pixel(pixelOf(hotPick.point));
    const QRgb cold = shown.pixel(pixelOf(coldPick.point));
    VERIFY_IMAGE(qGray(hot) > qGray(cold) + 80, shown, "heat-lighter");
    VERIFY_IMAGE(qRed(hot) > qBlue(hot) + 60 && qGreen(hot) > qBlue(hot) + 60, shown, "heat-hot");
    VERIFY_IMAGE(qBlue(cold) > qGreen(cold) + 30, shown, "heat-cold");
    // A new skin starts plain.
    viewport->setSkin(mesh);
    QVERIFY(!viewport->heatMapShown());
    VERIFY_IMAGE(pixelDifference(skinOnly, grab()) < 0.001, grab(), "heat-cleared");
}

// The legend: over the scene in the lower-right corner, its title above the
// bar and clear of every tick label, the labels clear of each other; a child
// widget, so the scene (here the grid's lines and node markers, drawn through
// the skin) is never drawn over it: its pixels are the same with the grid and
// without. It goes with the heat map.
void TestViewportOverlays::testLegendIsReadable() {
    const sf::IndexedMesh mesh = defaultMesh();
    viewport->setSkin(mesh);
    viewport->setGrid(ellipsoidGrid(), bottomNodes(ellipsoidGrid()));
    std::vector<double> values;
    for (const Eigen::Vector3d& v : mesh.positions)
        values.push_back(std::abs(v.x()));
    viewport->setSkinHeatMap(values, 3.4e-3, "not converged: residual 0.67 — |sa - sc| (m)");
    const sf::widgets::ColourLegend* legend = viewport->legend();
    QVERIFY(legend->isVisible());
    QVERIFY(viewport->rect().contains(legend->geometry()));
    const sf::widgets::ColourLegend::Layout l = legend->layout();
    QCOMPARE(l.ticks.size(), std::size_t(3));
    QVERIFY(legend->rect().contains(l.title) && legend->rect().contains(l.bar));
    for (std::size_t i = 0; i < l.ticks.size(); ++i) {
        QVERIFY2(!l.ticks[i].intersects(l.title), qPrintable(l.tickTexts[i]));
        QVERIFY(legend->rect().contains(l.ticks[i]));
        QVERIFY(l.ticks[i].top() > l.title.bottom());
        for (std::size_t j = i + 1; j < l.ticks.size(); ++j)
            QVERIFY(!l.ticks[i].intersects(l.ticks[j]));
    }
    QCOMPARE(l.tickTexts.front(), QString("0"));
    QCOMPARE(l.tickTexts.back(), QString("0.0034"));
    const auto legendPixels = [&] {
        return viewport->QWidget::grab(legend->geometry()).toImage().convertToFormat(QImage::Format_RGB32);
    };
    const QImage withGrid = legendPixels();
    viewport->setGridVisible(false);
    const QImage withoutGrid = legendPixels();
    VERIFY_IMAGE(pixelDifference(withGrid, withoutGrid) == 0.0, withGrid, "legend-over-grid");
    viewport->clearDetail();
    QVERIFY(!legend->isVisible());
}

// Each overlay has its toggle, and a toggle hides what it names only: the
// fixed nodes without the grid, the stiffness regions (outlined in magenta),
// the accurate grid, the heat map's colours and its legend (kept, not cleared).
void TestViewportOverlays::testViewToggles() {
    const sf::IndexedMesh mesh = defaultMesh();
    viewport->setSkin(mesh);
    const QImage skinOnly = grab();
    const sf::HexGrid grid = ellipsoidGrid();
    viewport->setGrid(grid, bottomNodes(grid));
    const QImage withGrid = grab();
    viewport->setFixedNodesVisible(false);
    const QImage noDots = grab();
    VERIFY_IMAGE(fractionOf(withGrid, reddish) > 5 * fractionOf(noDots, reddish) + 1e-4, noDots,
                 "toggle-fixed");
    VERIFY_IMAGE(fractionOf(noDots, gridColoured) > 0.01, noDots, "toggle-fixed-grid-stays");
    viewport->setFixedNodesVisible(true);
    // A region of a third of the cells.
    std::vector<int> region;
    for (int e = 0; e < grid.elementCount(); e += 3)
        region.push_back(e);
    QVERIFY(fractionOf(withGrid, magenta) < 1e-4);
    viewport->setStiffnessRegions(grid, region);
    QVERIFY(viewport->stiffnessRegionsShown());
    const QImage regions = grab();
    VERIFY_IMAGE(fractionOf(regions, magenta) > 0.003, regions, "toggle-regions");
    viewport->setStiffnessRegionsVisible(false);
    VERIFY_IMAGE(pixelDifference(withGrid, grab()) < 0.001, grab(), "toggle-regions-off");
    // They are cells of that grid: another grid (a preview, say) drops them.
    viewport->setStiffnessRegionsVisible(true);
    viewport->setGrid(grid, bottomNodes(grid));
    QVERIFY(!viewport->stiffnessRegionsShown());
    // The accurate grid: a lattice twice as fine.
    viewport->setGridVisible(false);
    viewport->setAccurateGrid(boxGrid(18, 12, 8, 0.2, kCentre - Eigen::Vector3d(1.8, 1.2, 0.8)));
    QVERIFY(viewport->accurateGridShown());
    const QImage accurate = grab();
    VERIFY_IMAGE(pixelDifference(skinOnly, accurate) > 0.02, accurate, "toggle-accurate");
    viewport->setAccurateGridVisible(false);
    QVERIFY(!viewport->accurateGridShown());
    VERIFY_IMAGE(pixelDifference(skinOnly, grab()) < 0.001, grab(), "toggle-accurate-off");
    // The heat map hidden and shown again.
    std::vector<double> values(mesh.positions.size(), 1.0);
    viewport->setSkinHeatMap(values, 1.0, "|sa - sc| (m)");
    const QImage heat = grab();
    VERIFY_IMAGE(pixelDifference(skinOnly, heat) > 0.05, heat, "toggle-heat");
    viewport->setHeatMapVisible(false);
    QVERIFY(viewport->heatMapShown());
    QVERIFY(!viewport->legend()->isVisible());
    VERIFY_IMAGE(pixelDifference(skinOnly, grab()) < 0.001, grab(), "toggle-heat-off");
    viewport->setHeatMapVisible(true);
    QVERIFY(viewport->legend()->isVisible());
    VERIFY_IMAGE(pixelDifference(heat, grab()) < 0.001, grab(), "toggle-heat-on");
}

// Fit frames everything shown: a grid reaching far past the skin ends up
// inside the view, every node of it.
void TestViewportOverlays::testFitFramesTheGrids() {
    viewport->setSkin(defaultMesh());
    const sf::HexGrid wide = boxGrid(4, 2, 2, 2.0, kCentre - Eigen::Vector3d(4.0, 2.0, 2.0));
    viewport->setGrid(wide, {});
    viewport->fitView();
    grab();
    for (const Eigen::Vector3d& node : wide.nodes) {
        const std::optional<QPointF> at = viewport->projectToWidget(node);
        QVERIFY(at);
        QVERIFY2(QRectF(viewport->rect()).contains(*at),
                 qPrintable(QString("%1 %2").arg(at->x()).arg(at->y())));
    }
}

int main(int argc, char** argv) {
    Viewport::prepareSurfaceFormat();
    QApplication app(argc, argv);
    TestViewportOverlays test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_viewport_overlays.moc"
