#include "viewport/ColourLegend.h"

#include "viewport/SequentialColours.h"

#include <QFontMetrics>
#include <QLinearGradient>
#include <QPainter>

#include <algorithm>

namespace sf::widgets {
namespace {

constexpr int kMargin = 8;     // panel edge to contents, and contents to contents
constexpr int kBarWidth = 16;
constexpr int kBarHeight = 150;
constexpr int kTicks = 3;      // 0, the middle and the maximum
constexpr int kCorner = 12;    // from the viewport's edges

QColor colourAt(double t) {
    const auto c = sequentialColour(t);
    return QColor::fromRgbF(float(c[0]), float(c[1]), float(c[2]));
}

} // namespace

ColourLegend::ColourLegend(QWidget* viewport) : QWidget(viewport) {
    setObjectName("colourLegend");
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_NoSystemBackground);
    hide();
}

void ColourLegend::showRange(double maximum, const QString& title) {
    maximum_ = maximum > 0.0 ? maximum : 1.0;
    title_ = title;
    arrange();
    place();
    show();
    raise();
    update();
}

// The title's box on top; below it the bar, its tick labels to its right, each
// centred on its height on the bar but kept within the bar's span, so that the
// top label starts below the title. The labels are 75 px apart, several times
// their height: they do not meet either.
void ColourLegend::arrange() {
    const QFontMetrics metrics(font());
    Layout l;
    l.title = QRect(kMargin, kMargin, metrics.horizontalAdvance(title_), metrics.height());
    const int top = l.title.bottom() + 1 + kMargin;
    l.bar = QRect(kMargin, top, kBarWidth, kBarHeight);
    int widest = 0;
    for (int i = 0; i < kTicks; ++i) {
        const double value = maximum_ * i / (kTicks - 1);
        const QString text = QString::number(value, 'g', 2);
        const int width = metrics.horizontalAdvance(text);
        const int centre = l.bar.bottom() - (l.bar.height() - 1) * i / (kTicks - 1);
        const int y = std::clamp(centre - metrics.height() / 2, l.bar.top(),
                                 l.bar.bottom() + 1 - metrics.height());
        l.ticks.push_back(QRect(l.bar.right() + 1 + kMargin, y, width, metrics.height()));
        l.tickTexts.push_back(text);
        widest = std::max(widest, width);
    }
    const int width = std::max(l.title.right(), l.bar.right() + kMargin + widest) + 1 + kMargin;
    resize(width, l.bar.bottom() + 1 + kMargin);
    layout_ = l;
}

void ColourLegend::place() {
    if (!parentWidget())
        return;
    move(parentWidget()->width() - width() - kCorner, parentWidget()->height() - height() - kCorner);
}

void ColourLegend::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(20, 24, 30)); // opaque: the scene never shows through the text
    painter.drawRect(rect());
    const Layout& l = layout_;
    QLinearGradient gradient(l.bar.bottomLeft(), l.bar.topLeft());
    for (int i = 0; i <= 16; ++i)
        gradient.setColorAt(i / 16.0, colourAt(i / 16.0));
    painter.setBrush(gradient);
    painter.drawRect(l.bar);
    painter.setPen(QColor(235, 235, 235));
    painter.drawText(l.title, Qt::AlignLeft | Qt::AlignVCenter, title_);
    for (std::size_t i = 0; i < l.ticks.size(); ++i) {
        const int y = l.bar.bottom() - (l.bar.height() - 1) * int(i) / (kTicks - 1);
        painter.drawLine(l.bar.right() + 1, y, l.bar.right() + kMargin / 2, y);
        painter.drawText(l.ticks[i], Qt::AlignLeft | Qt::AlignVCenter, l.tickTexts[i]);
    }
}

} // namespace sf::widgets
