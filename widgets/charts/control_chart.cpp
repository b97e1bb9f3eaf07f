#include "widgets/charts/control_chart.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>
#include <algorithm>
#include <cmath>

#include "widgets/number_text.h"

namespace wb {

namespace {

const QColor kLine(40, 90, 170);
const QColor kFlag(200, 30, 30);
const QColor kControl(200, 60, 40);
const QColor kSpec(30, 30, 30);
constexpr double kPickRadius = 6;

bool flagged(const ControlChartModel& m, std::size_t i) { return i < m.rules.size() && !m.rules[i].isEmpty(); }

}  // namespace

ControlChart::ControlChart(QWidget* parent) : QWidget(parent) {
  setMinimumSize(minimumSizeHint());
  setMouseTracking(true);
}

void ControlChart::setModel(ControlChartModel model) {
  model_ = std::move(model);
  hover_ = -1;
  double lo = model_.lower, hi = model_.upper;
  for (double v : model_.values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  // A specification limit far from the process would squeeze the points into a line: it is drawn when it
  // lies within the data's span again, otherwise named at the edge it lies beyond.
  const double reach = std::max(hi - lo, 1e-9);
  for (const auto& s : {model_.lsl, model_.usl})
    if (s && *s >= lo - reach && *s <= hi + reach) lo = std::min(lo, *s), hi = std::max(hi, *s);
  const double span = std::max(hi - lo, std::max(1e-6, 0.05 * std::abs(hi)));
  y0_ = lo - 0.06 * span;
  y1_ = hi + 0.06 * span;
  update();
}

void ControlChart::setEmptyText(const QString& text) {
  empty_ = text;
  update();
}

void ControlChart::clear() { setModel({}); }

int ControlChart::flaggedCount() const {
  return static_cast<int>(
      std::count_if(model_.rules.begin(), model_.rules.end(), [](const QString& r) { return !r.isEmpty(); }));
}

QRectF ControlChart::plotRect() const {
  const QFontMetrics fm = fontMetrics();
  const int h = fm.height();
  const int left = std::max(fm.horizontalAdvance(fixedText(y0_, 3)), fm.horizontalAdvance(fixedText(y1_, 3))) + 10;
  const int right = fm.horizontalAdvance(QStringLiteral("UCL 0000.000")) + 8;
  return QRectF(left, h + 8, std::max(0, width() - left - right), std::max(0, height() - 2 * h - 18));
}

QPointF ControlChart::map(double i, double v) const {
  const QRectF r = plotRect();
  const double n = std::max<double>(1, double(model_.values.size()) - 1);
  return {r.left() + i / n * r.width(), r.bottom() - (v - y0_) / (y1_ - y0_) * r.height()};
}

QPointF ControlChart::pointPosition(int i) const {
  if (i < 0 || std::size_t(i) >= model_.values.size()) return {};
  return map(i, model_.values[std::size_t(i)]);
}

int ControlChart::nearestFlagged(const QPoint& pos, double radius) const {
  int best = -1;
  double best_d = radius;
  for (std::size_t i = 0; i < model_.rules.size() && i < model_.values.size(); ++i) {
    if (!flagged(model_, i)) continue;
    const QPointF d = map(double(i), model_.values[i]) - QPointF(pos);
    const double dist = std::hypot(d.x(), d.y());
    if (dist <= best_d) best_d = dist, best = int(i);
  }
  return best;
}

int ControlChart::pointAt(const QPoint& pos) const {
  const std::size_t n = model_.values.size();
  if (n == 0) return -1;
  // Flagged points first: they are what a user points at.
  if (const int f = nearestFlagged(pos, kPickRadius); f >= 0) return f;
  const QRectF r = plotRect();
  if (r.width() <= 0) return -1;
  const double x = (pos.x() - r.left()) / r.width() * double(std::max<std::size_t>(1, n - 1));
  // The points within the pick radius in x, nearest on screen.
  const double per_px = double(std::max<std::size_t>(1, n - 1)) / r.width();
  const long lo = std::max(0L, long(std::floor(x - kPickRadius * per_px)));
  const long hi = std::min(long(n) - 1, long(std::ceil(x + kPickRadius * per_px)));
  int best = -1;
  double best_d = kPickRadius;
  for (long i = lo; i <= hi; ++i) {
    const QPointF d = map(double(i), model_.values[std::size_t(i)]) - QPointF(pos);
    const double dist = std::hypot(d.x(), d.y());
    if (dist <= best_d) best_d = dist, best = int(i);
  }
  return best;
}

void ControlChart::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const QFontMetrics fm = p.fontMetrics();
  const int h = fm.height();
  p.setPen(palette().text().color());
  p.drawText(QRect(0, 2, width(), h), Qt::AlignCenter, model_.title);
  const std::size_t n = model_.values.size();
  if (n == 0) {
    p.setPen(palette().placeholderText().color());
    p.drawText(rect(), Qt::AlignCenter, empty_);
    return;
  }
  const QRectF r = plotRect();
  if (r.width() < 20 || r.height() < 20) return;
  // The baseline, shaded.
  if (model_.baseline_end > model_.baseline_begin) {
    const double a = map(double(model_.baseline_begin), 0).x();
    const double b = map(double(std::min(model_.baseline_end, n) - 1), 0).x();
    p.fillRect(QRectF(a, r.top(), std::max(1.0, b - a), r.height()), QColor(120, 160, 220, 40));
  }
  p.setPen(palette().mid().color());
  p.drawRect(r);
  p.setPen(palette().text().color());
  p.drawText(QRectF(0, r.top() - h / 2.0, r.left() - 4, h), Qt::AlignRight | Qt::AlignVCenter, fixedText(y1_, 3));
  p.drawText(QRectF(0, r.bottom() - h / 2.0, r.left() - 4, h), Qt::AlignRight | Qt::AlignVCenter, fixedText(y0_, 3));
  p.drawText(QRectF(r.left(), r.bottom() + 2, 80, h), Qt::AlignLeft, QStringLiteral("1"));
  p.drawText(QRectF(r.right() - 80, r.bottom() + 2, 80, h), Qt::AlignRight, QString::number(n));
  p.drawText(QRectF(r.left(), r.bottom() + 2, r.width(), h), Qt::AlignCenter, model_.y_label);

  // Horizontal lines: control limits dashed, centre solid, specification limits bold; each named at the right.
  auto hline = [&](double v, const QPen& pen, const QString& name) {
    if (!std::isfinite(v) || v < y0_ || v > y1_) return;
    const double y = map(0, v).y();
    p.setPen(pen);
    p.drawLine(QPointF(r.left(), y), QPointF(r.right(), y));
    p.setPen(pen.color());
    p.drawText(QRectF(r.right() + 4, y - h / 2.0, width() - r.right() - 4, h), Qt::AlignLeft | Qt::AlignVCenter,
               name + QLatin1Char(' ') + fixedText(v, 3));
  };
  hline(model_.upper, QPen(kControl, 1, Qt::DashLine), tr("UCL"));
  hline(model_.lower, QPen(kControl, 1, Qt::DashLine), tr("LCL"));
  hline(model_.center, QPen(QColor(60, 140, 60), 1), tr("CL"));
  if (model_.usl) hline(*model_.usl, QPen(kSpec, 2), tr("USL"));
  if (model_.lsl) hline(*model_.lsl, QPen(kSpec, 2), tr("LSL"));
  // Limits beyond the drawn range, named at its edge.
  p.setPen(kSpec);
  if (model_.usl && *model_.usl > y1_)
    p.drawText(QRectF(r.right() + 4, r.top() - h - 2, width() - r.right() - 4, h), Qt::AlignLeft | Qt::AlignVCenter,
               tr("USL %1 ↑").arg(fixedText(*model_.usl, 3)));
  if (model_.lsl && *model_.lsl < y0_)
    p.drawText(QRectF(r.right() + 4, r.bottom() + 2, width() - r.right() - 4, h), Qt::AlignLeft | Qt::AlignVCenter,
               tr("LSL %1 ↓").arg(fixedText(*model_.lsl, 3)));

  // The series: joined points while there is room, else each pixel column's extent.
  p.save();
  p.setClipRect(r);
  p.setPen(QPen(kLine, 1.5));
  if (double(n) <= r.width() / 2) {
    QPainterPath path;
    for (std::size_t i = 0; i < n; ++i) {
      const QPointF q = map(double(i), model_.values[i]);
      i == 0 ? path.moveTo(q) : path.lineTo(q);
    }
    p.drawPath(path);
    p.setBrush(kLine);
    for (std::size_t i = 0; i < n; ++i) p.drawEllipse(map(double(i), model_.values[i]), 2.2, 2.2);
  } else {
    const int cols = std::max(1, int(r.width()));
    std::vector<double> lo(std::size_t(cols), INFINITY), hi(std::size_t(cols), -INFINITY);
    for (std::size_t i = 0; i < n; ++i) {
      const auto c = std::size_t(std::min<double>(cols - 1, double(i) / double(n - 1) * cols));
      lo[c] = std::min(lo[c], model_.values[i]);
      hi[c] = std::max(hi[c], model_.values[i]);
    }
    for (int c = 0; c < cols; ++c) {
      if (!std::isfinite(lo[std::size_t(c)])) continue;
      const double x = r.left() + c + 0.5;
      const double y_lo = map(0, lo[std::size_t(c)]).y(), y_hi = map(0, hi[std::size_t(c)]).y();
      p.drawLine(QPointF(x, y_lo + 0.5), QPointF(x, y_hi - 0.5));
    }
  }
  p.setPen(QPen(kFlag, 1.5));
  p.setBrush(kFlag);
  for (std::size_t i = 0; i < n && i < model_.rules.size(); ++i)
    if (flagged(model_, i)) p.drawEllipse(map(double(i), model_.values[i]), 3.5, 3.5);
  if (hover_ >= 0 && std::size_t(hover_) < n) {
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(palette().text().color(), 1.5));
    p.drawEllipse(map(hover_, model_.values[std::size_t(hover_)]), 6, 6);
  }
  p.restore();
}

void ControlChart::mouseMoveEvent(QMouseEvent* event) {
  const int i = pointAt(event->pos());
  if (i != hover_) {
    hover_ = i;
    update();
  }
  if (i < 0) {
    QToolTip::hideText();
    return;
  }
  const auto k = std::size_t(i);
  QString text = tr("Point %1: %2").arg(i + 1).arg(fixedText(model_.values[k], 3));
  if (k < model_.tips.size() && !model_.tips[k].isEmpty()) text += QLatin1Char('\n') + model_.tips[k];
  if (flagged(model_, k)) text += QLatin1Char('\n') + model_.rules[k];
  QToolTip::showText(event->globalPos(), text, this);
}

void ControlChart::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  const int i = pointAt(event->pos());
  if (i >= 0) emit pointActivated(i);
}

void ControlChart::resizeEvent(QResizeEvent*) { update(); }

}  // namespace wb
