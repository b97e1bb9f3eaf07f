#include "widgets/charts/series_chart.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "widgets/number_text.h"

namespace wb {

SeriesChart::SeriesChart(QWidget* parent) : QWidget(parent) { setMinimumSize(minimumSizeHint()); }

void SeriesChart::setSeries(std::vector<QPointF> points, const QColor& colour, double gap) {
  points_ = std::move(points);
  colour_ = colour;
  gap_ = gap;
  if (!points_.empty()) {
    x0_ = x1_ = points_.front().x();
    y0_ = y1_ = points_.front().y();
    for (const QPointF& p : points_) {
      x0_ = std::min(x0_, p.x()), x1_ = std::max(x1_, p.x());
      y0_ = std::min(y0_, p.y()), y1_ = std::max(y1_, p.y());
    }
    // A flat series still gets a readable span about its value.
    const double span = std::max(y1_ - y0_, std::max(1e-6, 0.05 * std::abs(y1_)));
    const double mid = 0.5 * (y0_ + y1_);
    y0_ = mid - 0.55 * span;
    y1_ = mid + 0.55 * span;
    if (x1_ <= x0_) x1_ = x0_ + 1;
  }
  update();
}

void SeriesChart::setLabels(const QString& title, const QString& x_label, const QString& y_label) {
  title_ = title;
  xLabel_ = x_label;
  yLabel_ = y_label;
  update();
}

void SeriesChart::setEmptyText(const QString& text) {
  empty_ = text;
  update();
}

void SeriesChart::setMarker(double x) {
  marker_ = x;
  update();
}

void SeriesChart::clear() {
  points_.clear();
  marker_ = std::numeric_limits<double>::quiet_NaN();
  update();
}

void SeriesChart::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const QFontMetrics fm = p.fontMetrics();
  const int h = fm.height();
  p.setPen(palette().text().color());
  p.drawText(QRect(0, 2, width(), h), Qt::AlignCenter, title_);
  if (points_.empty()) {
    p.setPen(palette().placeholderText().color());
    p.drawText(rect(), Qt::AlignCenter, empty_);
    return;
  }
  const int decimals = (y1_ - y0_) < 0.1 ? 4 : (y1_ - y0_) < 10 ? 2 : 1;
  const QString lo = fixedText(y0_, decimals), hi = fixedText(y1_, decimals);
  const int left = std::max(fm.horizontalAdvance(lo), fm.horizontalAdvance(hi)) + 8;
  const QRectF plot(left, h + 6, width() - left - 10, height() - 3 * h - 12);
  if (plot.width() < 20 || plot.height() < 20) return;
  p.setPen(palette().mid().color());
  p.drawRect(plot);
  p.setPen(palette().text().color());
  p.drawText(QRectF(0, plot.top() - h / 2.0, left - 4, h), Qt::AlignRight | Qt::AlignVCenter, hi);
  p.drawText(QRectF(0, plot.bottom() - h / 2.0, left - 4, h), Qt::AlignRight | Qt::AlignVCenter, lo);
  p.drawText(QRectF(plot.left(), plot.bottom() + 2, 80, h), Qt::AlignLeft, fixedText(x0_, 0));
  p.drawText(QRectF(plot.right() - 80, plot.bottom() + 2, 80, h), Qt::AlignRight, fixedText(x1_, 0));
  p.drawText(QRectF(plot.left(), plot.bottom() + 2 + h, plot.width(), h), Qt::AlignCenter,
             xLabel_ + QStringLiteral("   ·   ") + yLabel_);
  const auto map = [&](const QPointF& q) {
    return QPointF(plot.left() + (q.x() - x0_) / (x1_ - x0_) * plot.width(),
                   plot.bottom() - (q.y() - y0_) / (y1_ - y0_) * plot.height());
  };
  QPainterPath path;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const bool join = i > 0 && (gap_ <= 0 || points_[i].x() - points_[i - 1].x() <= gap_);
    if (join)
      path.lineTo(map(points_[i]));
    else
      path.moveTo(map(points_[i]));
  }
  p.setPen(QPen(colour_, 2));
  p.drawPath(path);
  if (std::isfinite(marker_) && marker_ >= x0_ && marker_ <= x1_) {
    const double x = map(QPointF(marker_, y0_)).x();
    p.setPen(QPen(palette().text().color(), 1, Qt::DashLine));
    p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
  }
}

}  // namespace wb
