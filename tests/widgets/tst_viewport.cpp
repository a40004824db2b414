// Render tests of the VTK viewport. They compare structure (where the skin is, how much of
// the view it fills, whether it is shaded), never exact pixels: llvmpipe output varies.
// On failure the grabbed image is saved next to the test binary to be looked at.

#include "mesh/IndexedMesh.h"
#include "viewport/Viewport.h"

#include <QApplication>
#include <QDir>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <vector>

using sf::widgets::Viewport;

namespace {

// An icosphere scaled into an ellipsoid: smooth (so shading is visible) and with three
// different extents (so rotations and standard views change the silhouette).
sf::IndexedMesh makeEllipsoid(const Eigen::Vector3d& radii, const Eigen::Vector3d& centre,
                              int subdivisions = 3) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    sf::IndexedMesh mesh;
    mesh.positions = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                      {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                      {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                      {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                      {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (int s = 0; s < subdivisions; ++s) {
        std::map<std::pair<int, int>, int> midpoints;
        auto midpoint = [&](int a, int b) {
            const auto key = std::minmax(a, b);
            auto [it, inserted] = midpoints.try_emplace(key, int(mesh.positions.size()));
            if (inserted)
                mesh.positions.push_back(0.5 * (mesh.positions[a] + mesh.positions[b]));
            return it->second;
        };
        std::vector<std::array<int, 3>> finer;
        for (const auto& [a, b, c] : mesh.triangles) {
            const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            finer.insert(finer.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
        }
        mesh.triangles = std::move(finer);
    }
    for (Eigen::Vector3d& p : mesh.positions)
        p = centre + p.normalized().cwiseProduct(radii);
    return mesh;
}

sf::IndexedMesh defaultMesh() {
    return makeEllipsoid({1.6, 1.0, 0.6}, {0.2, -0.1, 0.3});
}

// Which pixels differ from the background image, and where they are.
struct Coverage {
    double fraction = 0.0;
    QRect box;
    QPointF centroid;
    double shadingSpread = 0.0; // 5th to 95th percentile of grey level inside the mask
};

bool differs(QRgb a, QRgb b) {
    return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                     std::abs(qBlue(a) - qBlue(b))}) > 24;
}

Coverage coverage(const QImage& image, const QImage& background) {
    Coverage c;
    std::vector<int> greys;
    double sx = 0, sy = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QRgb p = image.pixel(x, y);
            if (!differs(p, background.pixel(x, y)))
                continue;
            greys.push_back(qGray(p));
            c.box |= QRect(x, y, 1, 1);
            sx += x;
            sy += y;
        }
    }
    if (greys.empty())
        return c;
    const auto n = double(greys.size());
    c.fraction = n / (double(image.width()) * image.height());
    c.centroid = QPointF(sx / n, sy / n);
    std::sort(greys.begin(), greys.end());
    c.shadingSpread = greys[greys.size() * 95 / 100] - greys[greys.size() * 5 / 100];
    return c;
}

// Fraction of pixels whose foreground/background classification differs between images.
double maskDifference(const QImage& a, const QImage& b, const QImage& background) {
    int changed = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            changed += differs(a.pixel(x, y), background.pixel(x, y)) !=
                       differs(b.pixel(x, y), background.pixel(x, y));
    return double(changed) / (double(a.width()) * a.height());
}

// Fraction of pixels that changed colour noticeably.
double pixelDifference(const QImage& a, const QImage& b) {
    int changed = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            changed += differs(a.pixel(x, y), b.pixel(x, y));
    return double(changed) / (double(a.width()) * a.height());
}

double shorterSpan(const Coverage& c, const QImage& image) {
    return image.width() < image.height() ? c.box.width() / double(image.width())
                                          : c.box.height() / double(image.height());
}

// How much of the view the skin fills along whichever axis limits it.
double limitingSpan(const Coverage& c, const QImage& image) {
    return std::max(c.box.width() / double(image.width()), c.box.height() / double(image.height()));
}

void saveForInspection(const QImage& image, const char* name) {
    const QString path = QDir(QStringLiteral(STAMPFORGE_BINARY_DIR))
                             .filePath(QStringLiteral("tst_viewport-%1.png").arg(name));
    image.save(path);
    qWarning("saved %s", qPrintable(path));
}

} // namespace

// Saves the image when the condition fails (or always with SF_SAVE_IMAGES=1).
#define VERIFY_IMAGE(condition, image, name)                                                       \
    do {                                                                                           \
        const bool ok_ = (condition);                                                              \
        if (!ok_ || qEnvironmentVariableIntValue("SF_SAVE_IMAGES"))                                \
            saveForInspection(image, name);                                                        \
        QVERIFY2(ok_, #condition);                                                                 \
    } while (false)

class TestViewport : public QObject {
    Q_OBJECT
private slots:
    void init();
    void cleanup();

    void testDefaults();
    void testBackgroundOnly();
    void testSkinFillsView();
    void testDragRotatesAndResetRestores();
    void testWheelZoomsAndFitRestores();
    void testResizeKeepsSkinCentred();
    void testKeysFitAndReset();
    void testStandardViews_data();
    void testStandardViews();
    void testSkinVisibility();
    void testEdgesAndAxes();
    void testReplaceAndClearSkin();
    void testFrameRenderedSignal();
    void testReparentToNewWindow();
    void testDestroyNeverShown();

private:
    QImage grab() { return viewport->grabFramebuffer().convertToFormat(QImage::Format_RGB32); }
    QImage grabBackground();
    void drag(QPoint from, QPoint to, Qt::MouseButton button = Qt::LeftButton);
    void wheel(int notches);

    std::unique_ptr<QWidget> window;
    Viewport* viewport = nullptr;
};

void TestViewport::init() {
    window = std::make_unique<QWidget>();
    auto* layout = new QVBoxLayout(window.get());
    layout->setContentsMargins(0, 0, 0, 0);
    viewport = new Viewport(window.get());
    layout->addWidget(viewport);
    viewport->setAxesVisible(false); // the corner marker would spoil background checks
    window->resize(400, 300);
    window->show();
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
}

void TestViewport::cleanup() {
    window.reset();
    viewport = nullptr;
}

QImage TestViewport::grabBackground() {
    viewport->setSkinVisible(false);
    const QImage background = grab();
    viewport->setSkinVisible(true);
    return background;
}

void TestViewport::drag(QPoint from, QPoint to, Qt::MouseButton button) {
    // Sent directly: QTest::mouseMove does not carry the held button on every Qt version.
    auto send = [&](QEvent::Type type, QPoint at, Qt::MouseButtons held) {
        QMouseEvent event(type, QPointF(at), QPointF(viewport->mapToGlobal(at)), button, held,
                          Qt::NoModifier);
        QCoreApplication::sendEvent(viewport, &event);
    };
    send(QEvent::MouseButtonPress, from, button);
    constexpr int steps = 8;
    for (int i = 1; i <= steps; ++i)
        send(QEvent::MouseMove, from + (to - from) * i / steps, button);
    send(QEvent::MouseButtonRelease, to, Qt::NoButton);
}

void TestViewport::wheel(int notches) {
    const QPoint centre = viewport->rect().center();
    QWheelEvent event(QPointF(centre), QPointF(viewport->mapToGlobal(centre)), QPoint(),
                      QPoint(0, 120 * notches), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase,
                      false);
    QCoreApplication::sendEvent(viewport, &event);
}

void TestViewport::testDefaults() {
    QVERIFY(!viewport->hasSkin());
    QCOMPARE(viewport->focusPolicy(), Qt::StrongFocus);
    viewport->setSkin(defaultMesh());
    QVERIFY(viewport->hasSkin());
    viewport->setSkin(sf::IndexedMesh{});
    QVERIFY(!viewport->hasSkin());
}

void TestViewport::testBackgroundOnly() {
    const QImage image = grab();
    QCOMPARE(image.size(), viewport->size() * viewport->devicePixelRatio());
    bool rowsUniform = true;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            rowsUniform = rowsUniform && !differs(image.pixel(x, y), image.pixel(0, y));
    VERIFY_IMAGE(rowsUniform, image, "background");
    // A vertical gradient: lighter at the top than at the bottom.
    VERIFY_IMAGE(qGray(image.pixel(0, 0)) > qGray(image.pixel(0, image.height() - 1)) + 30, image,
                 "background");
}

void TestViewport::testSkinFillsView() {
    const QImage background = grabBackground();
    viewport->setSkin(defaultMesh());
    const QImage image = grab();
    const Coverage c = coverage(image, background);
    const QPoint centre = image.rect().center();
    VERIFY_IMAGE(differs(image.pixel(centre), background.pixel(centre)), image, "skin");
    VERIFY_IMAGE(c.fraction > 0.3, image, "skin");
    // Fills the view along its limiting axis (the ellipsoid is wide: that is the width).
    VERIFY_IMAGE(limitingSpan(c, image) > 0.8 && limitingSpan(c, image) < 0.95, image, "skin");
    VERIFY_IMAGE(shorterSpan(c, image) > 0.6, image, "skin");
    const QPointF offset = QRectF(c.box).center() - QRectF(image.rect()).center();
    VERIFY_IMAGE(offset.manhattanLength() < 0.03 * image.width(), image, "skin");
    // Nothing is cut off at the border.
    VERIFY_IMAGE(image.rect().adjusted(1, 1, -1, -1).contains(c.box), image, "skin");
    // Lit, not flat: grey levels vary across the surface.
    VERIFY_IMAGE(c.shadingSpread > 40, image, "skin");
}

void TestViewport::testDragRotatesAndResetRestores() {
    const QImage background = grabBackground();
    viewport->setSkin(defaultMesh());
    const QImage before = grab();
    drag({200, 150}, {290, 110});
    const QImage rotated = grab();
    VERIFY_IMAGE(pixelDifference(before, rotated) > 0.1, rotated, "rotated");
    viewport->resetCamera();
    const QImage reset = grab();
    VERIFY_IMAGE(maskDifference(before, reset, background) < 0.01, reset, "reset");
    VERIFY_IMAGE(pixelDifference(before, reset) < 0.02, reset, "reset");
}

void TestViewport::testWheelZoomsAndFitRestores() {
    const QImage background = grabBackground();
    viewport->setSkin(defaultMesh());
    const QImage fitted = grab();
    const double fittedFraction = coverage(fitted, background).fraction;
    wheel(-3); // backwards: zoom out
    const QImage out = grab();
    VERIFY_IMAGE(coverage(out, background).fraction < 0.7 * fittedFraction, out, "zoomed-out");
    wheel(5);
    const QImage in = grab();
    VERIFY_IMAGE(coverage(in, background).fraction > 1.2 * fittedFraction, in, "zoomed-in");
    viewport->fitView();
    const QImage refitted = grab();
    VERIFY_IMAGE(maskDifference(fitted, refitted, background) < 0.01, refitted, "refitted");
}

void TestViewport::testResizeKeepsSkinCentred() {
    viewport->setSkin(defaultMesh());
    grab();
    // Until the user moves the camera, a resize refits: the skin stays centred and whole.
    window->resize(280, 420);
    QTRY_COMPARE(viewport->size(), QSize(280, 420));
    QImage background = grabBackground();
    QImage image = grab();
    QCOMPARE(image.size(), QSize(280, 420) * viewport->devicePixelRatio());
    Coverage c = coverage(image, background);
    QPointF offset = QRectF(c.box).center() - QRectF(image.rect()).center();
    VERIFY_IMAGE(offset.manhattanLength() < 0.03 * image.height(), image, "resized");
    VERIFY_IMAGE(limitingSpan(c, image) > 0.8, image, "resized");
    VERIFY_IMAGE(image.rect().adjusted(1, 1, -1, -1).contains(c.box), image, "resized");

    // After the user zooms, a resize keeps the camera: still centred, size unchanged.
    wheel(-2);
    const Coverage zoomed = coverage(grab(), background);
    window->resize(280, 300);
    QTRY_COMPARE(viewport->size(), QSize(280, 300));
    background = grabBackground();
    image = grab();
    c = coverage(image, background);
    offset = c.centroid - QRectF(image.rect()).center();
    VERIFY_IMAGE(offset.manhattanLength() < 0.06 * image.height(), image, "resized-kept");
    // VTK keeps the vertical view angle: the silhouette scales with the height.
    const double expected = zoomed.box.height() * 300.0 / 420.0;
    VERIFY_IMAGE(std::abs(c.box.height() / expected - 1.0) < 0.1, image, "resized-kept");
}

void TestViewport::testKeysFitAndReset() {
    const QImage background = grabBackground();
    viewport->setSkin(defaultMesh());
    const QImage initial = grab();
    drag({200, 150}, {120, 200});
    wheel(-4);
    const QImage moved = grab();
    VERIFY_IMAGE(limitingSpan(coverage(moved, background), moved) < 0.6, moved, "moved");

    QTest::keyClick(viewport, Qt::Key_F);
    const QImage fitted = grab();
    const Coverage c = coverage(fitted, background);
    VERIFY_IMAGE(limitingSpan(c, fitted) > 0.8 && fitted.rect().contains(c.box), fitted, "key-f");
    VERIFY_IMAGE(pixelDifference(initial, fitted) > 0.05, fitted, "key-f"); // still rotated

    QTest::keyClick(viewport, Qt::Key_R);
    const QImage reset = grab();
    VERIFY_IMAGE(pixelDifference(initial, reset) < 0.02, reset, "key-r");

    // VTK's own key bindings ('w' wireframe, 'e' exit) never reach its interactor style.
    QTest::keyClick(viewport, Qt::Key_W);
    QTest::keyClick(viewport, Qt::Key_E);
    QVERIFY(window->isVisible());
    VERIFY_IMAGE(pixelDifference(reset, grab()) < 0.01, reset, "key-w");
}

void TestViewport::testStandardViews_data() {
    QTest::addColumn<Viewport::StandardView>("view");
    QTest::addColumn<double>("aspect"); // silhouette width / height of radii 1.6, 1.0, 0.6
    QTest::newRow("front") << Viewport::StandardView::Front << 1.6;
    QTest::newRow("back") << Viewport::StandardView::Back << 1.6;
    QTest::newRow("left") << Viewport::StandardView::Left << 0.6;
    QTest::newRow("right") << Viewport::StandardView::Right << 0.6;
    QTest::newRow("top") << Viewport::StandardView::Top << 1.6 / 0.6;
    QTest::newRow("bottom") << Viewport::StandardView::Bottom << 1.6 / 0.6;
}

void TestViewport::testStandardViews() {
    QFETCH(Viewport::StandardView, view);
    QFETCH(double, aspect);
    const QImage background = grabBackground();
    viewport->setSkin(defaultMesh());
    viewport->setStandardView(view);
    const QImage image = grab();
    const Coverage c = coverage(image, background);
    const double measured = c.box.width() / double(c.box.height());
    VERIFY_IMAGE(std::abs(measured / aspect - 1.0) < 0.12, image, "standard-view");
    VERIFY_IMAGE(image.rect().adjusted(1, 1, -1, -1).contains(c.box), image, "standard-view");
}

void TestViewport::testSkinVisibility() {
    const QImage background = grab();
    viewport->setSkin(defaultMesh());
    viewport->setSkinVisible(false);
    const QImage hidden = grab();
    VERIFY_IMAGE(pixelDifference(background, hidden) < 0.001, hidden, "hidden");
    viewport->setSkinVisible(true);
    const QImage shown = grab();
    VERIFY_IMAGE(coverage(shown, background).fraction > 0.3, shown, "shown");
}

void TestViewport::testEdgesAndAxes() {
    const QImage background = grabBackground();
    viewport->setSkin(defaultMesh());
    const QImage plain = grab();
    viewport->setEdgesVisible(true);
    const QImage edges = grab();
    // Edges draw over the surface only: the silhouette stays, the inside changes.
    VERIFY_IMAGE(pixelDifference(plain, edges) > 0.05, edges, "edges");
    // (Dark edge lines look like the dark background, so compare outlines, not masks.)
    const QRect plainBox = coverage(plain, background).box;
    const QRect edgesBox = coverage(edges, background).box;
    VERIFY_IMAGE((plainBox.topLeft() - edgesBox.topLeft()).manhattanLength() <= 4 &&
                     (plainBox.bottomRight() - edgesBox.bottomRight()).manhattanLength() <= 4,
                 edges, "edges");
    viewport->setEdgesVisible(false);
    viewport->setSkinVisible(false);
    viewport->setAxesVisible(true);
    const QImage axes = grab();
    const Coverage marker = coverage(axes, background);
    VERIFY_IMAGE(marker.fraction > 0.002, axes, "axes");
    // The marker sits in the lower-left corner.
    VERIFY_IMAGE(marker.box.right() < axes.width() / 3 && marker.box.top() > axes.height() / 2,
                 axes, "axes");
}

void TestViewport::testReplaceAndClearSkin() {
    const QImage background = grabBackground();
    viewport->setSkin(defaultMesh());
    grab();
    viewport->clearSkin();
    QVERIFY(!viewport->hasSkin());
    VERIFY_IMAGE(pixelDifference(background, grab()) < 0.001, grab(), "cleared");
    for (int i = 0; i < 2; ++i) {
        // Far from the origin and small: the fit must follow the new skin.
        viewport->setSkin(makeEllipsoid({0.3, 0.3, 0.3}, {50.0 + i, -20.0, 7.0}, 2 + i));
        const QImage image = grab();
        const Coverage c = coverage(image, background);
        const QPointF offset = c.centroid - QRectF(image.rect()).center();
        VERIFY_IMAGE(shorterSpan(c, image) > 0.75, image, "replaced");
        VERIFY_IMAGE(offset.manhattanLength() < 0.06 * image.height(), image, "replaced");
    }
    window.reset(); // destroying the shown widget releases VTK's GL objects cleanly
    viewport = nullptr;
}

void TestViewport::testFrameRenderedSignal() {
    QSignalSpy spy(viewport, &Viewport::frameRendered);
    viewport->setSkin(defaultMesh());
    viewport->setFrameTimeVisible(true);
    grab();
    QVERIFY(spy.count() >= 1);
    const double ms = spy.last().at(0).toDouble();
    QVERIFY(ms > 0.0 && ms < 10000.0);
}

void TestViewport::testReparentToNewWindow() {
    viewport->setSkin(defaultMesh());
    const QImage before = grab();
    // Moving to another top-level window recreates the GL context.
    QWidget other;
    auto* layout = new QVBoxLayout(&other);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(viewport);
    other.resize(400, 300);
    other.show();
    QVERIFY(QTest::qWaitForWindowExposed(&other));
    const QImage after = grab();
    VERIFY_IMAGE(pixelDifference(before, after) < 0.02, after, "reparented");
    window->layout()->addWidget(viewport); // back, so cleanup() destroys it
}

void TestViewport::testDestroyNeverShown() {
    auto hidden = std::make_unique<Viewport>();
    hidden->setSkin(defaultMesh());
    hidden->resetCamera();
    hidden.reset();
    QVERIFY(true);
}

int main(int argc, char** argv) {
    Viewport::prepareSurfaceFormat();
    QApplication app(argc, argv);
    TestViewport test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_viewport.moc"
