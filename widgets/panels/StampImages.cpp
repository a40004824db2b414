#include "StampImages.h"

#include <QApplication>
#include <QFontMetrics>
#include <QPainter>
#include <QPalette>

#include <algorithm>
#include <cmath>

namespace sf::widgets {
namespace {

QColor mix(const QColor& a, const QColor& b, double t) {
    return QColor::fromRgbF(float(a.redF() + t * (b.redF() - a.redF())), float(a.greenF() + t * (b.greenF() - a.greenF())),
                            float(a.blueF() + t * (b.blueF() - a.blueF())));
}

} // namespace

QColor divergingColour(double t) {
    t = std::clamp(std::isfinite(t) ? t : 0.0, -1.0, 1.0);
    const QColor blue(59, 76, 192), white(221, 221, 221), red(180, 4, 38);
    return t < 0.0 ? mix(white, blue, -t) : mix(white, red, t);
}

double stampNormalExtent(const Stamp& stamp) {
    double extent = 0.0;
    for (const Eigen::Vector3f& v : editedValues(stamp))
        extent = std::max(extent, double(std::abs(v.z())));
    return extent;
}

QImage stampImage(const Stamp& stamp, double scale, int size) {
    QImage image(size, size, QImage::Format_RGB32);
    image.fill(divergingColour(0.0));
    if (stamp.samples < 2 || size < 1)
        return image;
    const std::vector<Eigen::Vector3f> values = editedValues(stamp);
    for (int py = 0; py < size; ++py)
        for (int px = 0; px < size; ++px) {
            const double x = stamp.radius * (2.0 * (px + 0.5) / size - 1.0);
            const double y = stamp.radius * (1.0 - 2.0 * (py + 0.5) / size);
            const double v = sampleChart(values, stamp.samples, stamp.radius, x, y).z();
            QColor c = divergingColour(scale > 0.0 ? v / scale : 0.0);
            if (!stamp.edit.enabled)
                c = mix(c, QColor(160, 160, 160), 0.7);
            image.setPixelColor(px, py, c);
        }
    return image;
}

QPixmap divergingLegend(double scale, int width, int height) {
    QPixmap pixmap(width, height);
    pixmap.fill(Qt::transparent);
    QPainter painter(&pixmap);
    const QFontMetrics metrics = painter.fontMetrics();
    const QString low = QString("−%1 mm").arg(scale * 1e3, 0, 'g', 3);
    const QString high = QString("+%1 mm").arg(scale * 1e3, 0, 'g', 3);
    const int left = metrics.horizontalAdvance(low) + 6, right = metrics.horizontalAdvance(high) + 6;
    const int bar = std::max(1, width - left - right);
    for (int x = 0; x < bar; ++x) {
        painter.setPen(divergingColour(2.0 * (x + 0.5) / bar - 1.0));
        painter.drawLine(left + x, 2, left + x, height - 3);
    }
    painter.setPen(QApplication::palette().text().color());
    painter.drawText(QRect(0, 0, left - 4, height), Qt::AlignRight | Qt::AlignVCenter, low);
    painter.drawText(QRect(left + bar + 4, 0, right, height), Qt::AlignLeft | Qt::AlignVCenter, high);
    return pixmap;
}

} // namespace sf::widgets
