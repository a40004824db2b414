#pragma once
// The heat map's legend: a Qt widget over the viewport (a child of it, so
// that nothing of the 3D scene, grid lines and node markers included, is ever
// drawn over it), in its lower-right corner on an opaque panel: the title
// on top, clear of everything under it, the colour bar of the sequential map
// below, and the tick labels beside the bar, spaced so that none overlaps
// another. Transparent to the mouse: the camera and the tools work through it.

#include <QRect>
#include <QString>
#include <QWidget>

#include <vector>

namespace sf::widgets {

class ColourLegend : public QWidget {
    Q_OBJECT
public:
    explicit ColourLegend(QWidget* viewport);

    // Shows 0 to `maximum` under `title`.
    void showRange(double maximum, const QString& title);

    // Where each part is drawn, in the legend's coordinates (for tests).
    struct Layout {
        QRect title;
        QRect bar;
        std::vector<QRect> ticks; // bottom (0) to top (maximum)
        std::vector<QString> tickTexts;
    };
    Layout layout() const { return layout_; }

    // Back into the viewport's lower-right corner (after the viewport resized).
    void place();

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    void arrange();

    double maximum_ = 1.0;
    QString title_;
    Layout layout_;
};

} // namespace sf::widgets
