#pragma once
// What the viewport's render tests share: the window holding the viewport, meshes to show,
// and structural comparisons of grabbed images (never exact pixels: llvmpipe output varies).

#include "mesh/IndexedMesh.h"
#include "viewport/Viewport.h"

#include <QImage>
#include <QRect>
#include <QTest>
#include <QWidget>

namespace sf::test {

// A shown 400 x 300 top-level window filled by a viewport with its axes marker hidden (the
// corner marker would spoil background checks), its views standing on +Y. Wait for it to be
// exposed before grabbing.
class ViewportHarness {
public:
    ViewportHarness();

    QImage grab() const;
    QImage grabBackground() const; // the view with the skin hidden

    QWidget window;
    widgets::Viewport* viewport = nullptr; // owned by `window`
};

// An icosphere scaled into an ellipsoid: smooth (so shading is visible) and with three
// different extents (so rotations and standard views change the silhouette).
IndexedMesh makeEllipsoid(const Eigen::Vector3d& radii, const Eigen::Vector3d& centre,
                          int subdivisions = 3);
IndexedMesh defaultMesh(); // radii 1.6, 1.0, 0.6 around (0.2, -0.1, 0.3)

// Whether two pixels differ noticeably in any channel.
bool differs(QRgb a, QRgb b);

// Which pixels differ from the background image, and where they are.
struct Coverage {
    double fraction = 0.0;
    QRect box;
    QPointF centroid;
    double shadingSpread = 0.0; // 5th to 95th percentile of grey level inside the mask
};
Coverage coverage(const QImage& image, const QImage& background);

// Fraction of pixels whose foreground/background classification differs between images.
double maskDifference(const QImage& a, const QImage& b, const QImage& background);
// Fraction of pixels that changed colour noticeably.
double pixelDifference(const QImage& a, const QImage& b);

// Saves `image` next to the test binary as <binary>-<name>.png.
void saveForInspection(const QImage& image, const char* name);

} // namespace sf::test

// Saves the image when the condition fails (or always with SF_SAVE_IMAGES=1).
#define VERIFY_IMAGE(condition, image, name)                                                       \
    do {                                                                                           \
        const bool ok_ = (condition);                                                              \
        if (!ok_ || qEnvironmentVariableIntValue("SF_SAVE_IMAGES"))                                \
            sf::test::saveForInspection(image, name);                                              \
        QVERIFY2(ok_, #condition);                                                                 \
    } while (false)
