#include "ViewportFixtures.h"

#include <QCoreApplication>
#include <QDir>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace sf::test {

ViewportHarness::ViewportHarness() {
    auto* layout = new QVBoxLayout(&window);
    layout->setContentsMargins(0, 0, 0, 0);
    viewport = new widgets::Viewport(&window);
    layout->addWidget(viewport);
    viewport->setAxesVisible(false);
    // The render tests were laid out for a +Y-up view (front down -Z); the ones
    // about the up axis set their own.
    viewport->setUpAxis(UpAxis::PlusY);
    window.resize(400, 300);
    window.show();
}

QImage ViewportHarness::grab() const {
    return viewport->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
}

QImage ViewportHarness::grabBackground() const {
    viewport->setSkinVisible(false);
    const QImage background = grab();
    viewport->setSkinVisible(true);
    return background;
}

IndexedMesh makeEllipsoid(const Eigen::Vector3d& radii, const Eigen::Vector3d& centre,
                          int subdivisions) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    IndexedMesh mesh;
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

IndexedMesh defaultMesh() {
    return makeEllipsoid({1.6, 1.0, 0.6}, {0.2, -0.1, 0.3});
}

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

double maskDifference(const QImage& a, const QImage& b, const QImage& background) {
    int changed = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            changed += differs(a.pixel(x, y), background.pixel(x, y)) !=
                       differs(b.pixel(x, y), background.pixel(x, y));
    return double(changed) / (double(a.width()) * a.height());
}

double pixelDifference(const QImage& a, const QImage& b) {
    int changed = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            changed += differs(a.pixel(x, y), b.pixel(x, y));
    return double(changed) / (double(a.width()) * a.height());
}

void saveForInspection(const QImage& image, const char* name) {
    const QString path =
        QDir(QStringLiteral(STAMPFORGE_BINARY_DIR))
            .filePath(QStringLiteral("%1-%2.png").arg(QCoreApplication::applicationName(), name));
    image.save(path);
    qWarning("saved %s", qPrintable(path));
}

} // namespace sf::test
