#include "ToolIcons.h"

#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

#include <functional>

namespace sf::gui {
namespace {

// An icon drawn at 16, 24 and 32 pixels on a 32-unit canvas.
QIcon drawn(const std::function<void(QPainter&)>& paint) {
    QIcon icon;
    for (int size : {16, 24, 32}) {
        QPixmap pixmap(size, size);
        pixmap.fill(Qt::transparent);
        QPainter painter(&pixmap);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.scale(size / 32.0, size / 32.0);
        paint(painter);
        icon.addPixmap(pixmap);
    }
    return icon;
}

const QColor kInk(70, 70, 78);
const QColor kProbe(80, 140, 230);
const QColor kFixed(255, 87, 36);
const QColor kStiff(242, 64, 217);
const QColor kGhost(89, 217, 140);

void dashedFrame(QPainter& p) {
    QPen pen(kInk, 2.0, Qt::DashLine);
    p.setPen(pen);
    p.setBrush(Qt::NoBrush);
    p.drawRect(QRectF(4, 4, 24, 24));
}

} // namespace

QIcon probeIcon() {
    return drawn([](QPainter& p) {
        QPainterPath skin; // a surface dented under the tool
        skin.moveTo(2, 22);
        skin.cubicTo(10, 22, 11, 27, 16, 27);
        skin.cubicTo(21, 27, 22, 22, 30, 22);
        p.setPen(QPen(kInk, 2.5));
        p.drawPath(skin);
        p.setPen(Qt::NoPen);
        p.setBrush(kProbe);
        p.drawEllipse(QPointF(16, 17), 8, 8);
    });
}

QIcon fixNodesIcon() {
    return drawn([](QPainter& p) {
        dashedFrame(p);
        p.setPen(Qt::NoPen);
        p.setBrush(kFixed);
        for (double x : {8.0, 16.0, 24.0})
            p.drawEllipse(QPointF(x, 24), 3.5, 3.5);
    });
}

QIcon stiffnessIcon() {
    return drawn([](QPainter& p) {
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(kStiff.red(), kStiff.green(), kStiff.blue(), 110));
        p.drawRect(QRectF(4, 4, 24, 24));
        dashedFrame(p);
        p.setPen(QPen(kStiff, 2.5));
        for (double x : {12.0, 20.0})
            p.drawLine(QPointF(x, 8), QPointF(x, 24));
    });
}

QIcon solveIcon() {
    return drawn([](QPainter& p) {
        p.setPen(Qt::NoPen);
        p.setBrush(kGhost);
        QPolygonF play;
        play << QPointF(9, 5) << QPointF(27, 16) << QPointF(9, 27);
        p.drawPolygon(play);
    });
}

QIcon fitIcon() {
    return drawn([](QPainter& p) {
        p.setPen(QPen(kInk, 2.5, Qt::SolidLine, Qt::FlatCap));
        const double a = 4, b = 28, l = 8;
        for (const auto& [x, dx] : {std::pair{a, l}, std::pair{b, -l}})
            for (const auto& [y, dy] : {std::pair{a, l}, std::pair{b, -l}}) {
                p.drawLine(QPointF(x, y), QPointF(x + dx, y));
                p.drawLine(QPointF(x, y), QPointF(x, y + dy));
            }
        p.setPen(Qt::NoPen);
        p.setBrush(kProbe);
        p.drawEllipse(QPointF(16, 16), 6, 6);
    });
}

} // namespace sf::gui
