#include "widgets/charts/colour_bar.h"

#include <QLinearGradient>
#include <QLocale>
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "widgets/view/cloud_colours.h"

namespace wb {

ColourBar::ColourBar(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("colourBar"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void ColourBar::setRange(double lo, double hi, const QString& unit) {
  lo_ = lo;
  hi_ = hi > lo ? hi : lo + 1e-6;
  unit_ = unit;
  setToolTip(rangeText());
  update();
}

void ColourBar::setTitle(const QString& title) {
  title_ = title;
  update();
}

int ColourBar::decimals() const {
  // Enough digits that the ends differ visibly: 3 mm -> 2 decimals, 30 mm -> 1.
  const double span = hi_ - lo_;
  return std::clamp(int(std::ceil(-std::log10(span))) + 2, 0, 4);
}

QString ColourBar::valueText(double value) const { return QLocale().toString(value, 'f', decimals()); }

QString ColourBar::rangeText() const { return tr("%1 … %2 %3").arg(valueText(lo_), valueText(hi_), unit_).trimmed(); }

QSize ColourBar::sizeHint() const { return QSize(240, 3 * fontMetrics().height() + 14); }
QSize ColourBar::minimumSizeHint() const { return QSize(120, sizeHint().height()); }

void ColourBar::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing, false);
  const QFontMetrics fm = fontMetrics();
  const int margin = 6, lineH = fm.height();
  const QColor text = palette().color(QPalette::WindowText);
  p.setPen(text);
  p.drawText(QRect(margin, 0, width() - 2 * margin, lineH), Qt::AlignLeft | Qt::AlignVCenter,
             unit_.isEmpty() ? title_ : tr("%1 (%2)").arg(title_, unit_));
  const QRect bar(margin, lineH + 2, width() - 2 * margin, lineH);
  QLinearGradient g(bar.topLeft(), bar.topRight());
  for (int k = 0; k <= 16; ++k) {
    const Rgb8 c = heightColour(float(k) / 16.0f);
    g.setColorAt(k / 16.0, QColor(c.r, c.g, c.b));
  }
  p.fillRect(bar, g);
  p.setPen(text);
  p.drawRect(bar.adjusted(0, 0, -1, -1));
  // Ticks and labels at the ends, and at zero when it lies inside.
  const int labelY = bar.bottom() + 4;
  auto xOf = [&](double v) { return bar.left() + int(std::lround((v - lo_) / (hi_ - lo_) * (bar.width() - 1))); };
  auto tick = [&](double v, Qt::Alignment align) {
    const int x = xOf(v);
    p.drawLine(x, bar.bottom() + 1, x, bar.bottom() + 3);
    const QString s = valueText(v);
    const int w = fm.horizontalAdvance(s);
    int left = align == Qt::AlignLeft ? x : align == Qt::AlignRight ? x - w : x - w / 2;
    p.drawText(QRect(left, labelY, w + 1, lineH), Qt::AlignLeft | Qt::AlignVCenter, s);
  };
  tick(lo_, Qt::AlignLeft);
  tick(hi_, Qt::AlignRight);
  if (lo_ < 0 && hi_ > 0) {
    const int x0 = xOf(0), half = fm.horizontalAdvance(valueText(0)) / 2 + 4;
    // Zero only when its label clears the end labels.
    if (x0 - half > xOf(lo_) + fm.horizontalAdvance(valueText(lo_)) &&
        x0 + half < xOf(hi_) - fm.horizontalAdvance(valueText(hi_)))
      tick(0, Qt::AlignHCenter);
  }
}

}  // namespace wb
