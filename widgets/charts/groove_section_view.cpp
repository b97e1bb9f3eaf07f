#include "widgets/charts/groove_section_view.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "widgets/number_text.h"

namespace wb {

namespace {

const QColor kProfileColour(150, 150, 150);
const QColor kTopLineColour(60, 120, 200);
const QColor kBevelColour(200, 80, 50);

// A grid step of 1, 2 or 5 times a power of ten near `span` / `lines`.
double niceStep(double span, int lines) {
  const double raw = span / std::max(1, lines);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

// The point of the line (point q, unit direction d) nearest to `x`.
Eigen::Vector2d onLine(const Eigen::Vector2d& q, const Eigen::Vector2d& d, const Eigen::Vector2d& x) {
  return q + (x - q).dot(d) * d;
}

void drawHaloText(QPainter& p, const QRectF& box, int flags, const QString& text, const QColor& colour,
                  const QColor& halo) {
  p.setPen(halo);
  for (const QPointF& o : {QPointF(-1, 0), QPointF(1, 0), QPointF(0, -1), QPointF(0, 1)})
    p.drawText(box.translated(o), flags, text);
  p.setPen(colour);
  p.drawText(box, flags, text);
}

}  // namespace

GrooveSectionView::GrooveSectionView(QWidget* parent) : QWidget(parent) { setMinimumSize(minimumSizeHint()); }

QColor GrooveSectionView::layerColour(int layer) {
  static const QColor colours[] = {QColor(230, 85, 60),  QColor(245, 175, 40),  QColor(95, 180, 90),
                                   QColor(70, 145, 225), QColor(165, 105, 215), QColor(40, 185, 185)};
  const int n = int(sizeof(colours) / sizeof(colours[0]));
  return colours[((std::max(layer, 1) - 1) % n)];
}

void GrooveSectionView::setSection(const GrooveSection& section, const std::vector<int>& beads_per_layer) {
  section_ = section;
  has_ = true;
  layout_ = BeadLayout();
  layoutError_.clear();
  try {
    layout_ = layoutBeads(section_.profile_pt, beads_per_layer);
  } catch (const std::invalid_argument& e) {
    layoutError_ = QString::fromStdString(e.what());
  }
  update();
}

void GrooveSectionView::clear() {
  has_ = false;
  section_ = GrooveSection();
  layout_ = BeadLayout();
  layoutError_.clear();
  update();
}

void GrooveSectionView::setEmptyText(const QString& text) {
  empty_ = text;
  update();
}

void GrooveSectionView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const QColor text = palette().text().color(), base = palette().base().color();
  if (!has_) {
    p.setPen(palette().placeholderText().color());
    p.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap, empty_);
    return;
  }
  const GrooveQuad& q = section_.profile_pt;
  const QFontMetrics fm = p.fontMetrics();
  const int h = fm.height();

  // The groove with a margin about it, at one scale on both axes.
  double x0 = q[0].x(), x1 = q[0].x(), z0 = q[0].y(), z1 = q[0].y();
  for (const auto& v : q) {
    x0 = std::min(x0, v.x()), x1 = std::max(x1, v.x());
    z0 = std::min(z0, v.y()), z1 = std::max(z1, v.y());
  }
  const double span_x = std::max(x1 - x0, 1.0), span_z = std::max(z1 - z0, 1.0);
  x0 -= std::max(2.0, 0.3 * span_x), x1 += std::max(2.0, 0.3 * span_x);
  z0 -= std::max(1.0, 0.2 * span_z), z1 += std::max(1.5, 0.3 * span_z);
  const int left = fm.horizontalAdvance(QStringLiteral("-000")) + 10;
  const QRectF area(left, h + 8, width() - left - 10, height() - 3 * h - 14);
  if (area.width() < 40 || area.height() < 40) return;
  const double scale = std::min(area.width() / (x1 - x0), area.height() / (z1 - z0));
  // Centre the box in the drawing area: widen the shorter side to the area's proportions.
  const double cx = 0.5 * (x0 + x1), cz = 0.5 * (z0 + z1);
  x0 = cx - 0.5 * area.width() / scale, x1 = cx + 0.5 * area.width() / scale;
  z0 = cz - 0.5 * area.height() / scale, z1 = cz + 0.5 * area.height() / scale;
  const auto map = [&](const Eigen::Vector2d& v) {
    return QPointF(area.left() + (v.x() - x0) * scale, area.bottom() - (v.y() - z0) * scale);
  };

  // The grid in mm, labelled on the left (z) and below (x).
  const double step = niceStep(std::max(x1 - x0, z1 - z0), 8);
  p.setPen(QPen(palette().mid().color(), 1));
  p.drawRect(area);
  QColor grid = palette().mid().color();
  grid.setAlpha(90);
  for (double x = std::ceil(x0 / step) * step; x <= x1; x += step) {
    const double px = map({x, 0}).x();
    p.setPen(QPen(grid, 1, std::abs(x) < 1e-9 ? Qt::SolidLine : Qt::DotLine));
    p.drawLine(QPointF(px, area.top()), QPointF(px, area.bottom()));
    p.setPen(text);
    p.drawText(QRectF(px - 30, area.bottom() + 2, 60, h), Qt::AlignCenter, fixedText(x, step < 1 ? 1 : 0));
  }
  for (double z = std::ceil(z0 / step) * step; z <= z1; z += step) {
    const double pz = map({0, z}).y();
    p.setPen(QPen(grid, 1, std::abs(z) < 1e-9 ? Qt::SolidLine : Qt::DotLine));
    p.drawLine(QPointF(area.left(), pz), QPointF(area.right(), pz));
    p.setPen(text);
    p.drawText(QRectF(0, pz - h / 2.0, left - 4, h), Qt::AlignRight | Qt::AlignVCenter, fixedText(z, step < 1 ? 1 : 0));
  }
  p.drawText(QRectF(area.left(), area.bottom() + 2 + h, area.width(), h), Qt::AlignCenter,
             tr("x across (mm)   ·   z up from the top surface (mm)   ·   equal scale"));
  p.save();
  p.setClipRect(area);

  // The bead layout under everything else; its numbers over everything.
  struct BeadText {
    QPointF centre;
    double px;
    QStringList lines;  // the number (bold), then the area
  };
  std::vector<BeadText> texts;
  QFont beadFont = font();
  for (std::size_t i = 0; i < layout_.beads.size(); ++i) {
    const Bead& b = layout_.beads[i];
    QPolygonF poly;
    for (const auto& c : b.corner) poly << map(c);
    QColor fill = layerColour(b.layer);
    fill.setAlpha(190);
    p.setPen(QPen(layerColour(b.layer).darker(170), 1.5));
    p.setBrush(fill);
    p.drawPolygon(poly);
    // The number and the area, as large as the bead allows: the area's
    // text fits the bead's width at its centre (without the unit when even
    // the smallest font does not).
    const QPointF c = map(b.centre);
    double across = 0;  // the bead's width through its centre, px
    {
      double lo = 1e30, hi = -1e30;
      for (int e = 0; e < 4; ++e) {
        const QPointF a = poly[e], d = poly[(e + 1) % 4];
        if ((a.y() - c.y()) * (d.y() - c.y()) > 0 || a.y() == d.y()) continue;
        const double x = a.x() + (c.y() - a.y()) / (d.y() - a.y()) * (d.x() - a.x());
        lo = std::min(lo, x), hi = std::max(hi, x);
      }
      across = hi > lo ? hi - lo : poly.boundingRect().width();
    }
    // On one line ("12.1 mm²") when it fits at a readable size, else the
    // unit on a line of its own.
    const QRectF box = poly.boundingRect();
    const QString value = fixedText(b.area_mm2, 1), unit = tr("mm²");
    const auto fits = [&](const QString& line, double size) {
      beadFont.setPixelSize(int(std::lround(size)));
      return QFontMetricsF(beadFont).horizontalAdvance(line) <= 0.9 * across;
    };
    QStringList lines = {QString::number(i + 1), tr("%1 mm²").arg(value)};
    double px = std::clamp(box.height() / 3.0, 7.0, 16.0);
    while (px > 10.0 && !fits(lines[1], px)) px -= 0.5;
    if (!fits(lines[1], px)) {
      lines = QStringList{QString::number(i + 1), value, unit};
      px = std::clamp(box.height() / 4.0, 7.0, 16.0);
      while (px > 7.0 && !fits(value, px)) px -= 0.5;
    }
    texts.push_back({c, px, lines});
  }
  p.setFont(font());
  p.setBrush(Qt::NoBrush);

  // The four fitted lines: each plate top from the drawing's edge to its
  // corner, each bevel from its top corner to its lower end and a little on.
  const auto& lp = section_.line_point;
  const auto& ld = section_.line_direction;
  const auto atX = [&](int i, double x) {
    const Eigen::Vector2d d = ld[std::size_t(i)];
    if (std::abs(d.x()) < 1e-9) return lp[std::size_t(i)];
    return Eigen::Vector2d(lp[std::size_t(i)] + (x - lp[std::size_t(i)].x()) / d.x() * d);
  };
  const auto segment = [&](int i, const Eigen::Vector2d& a, const Eigen::Vector2d& b, const QColor& colour) {
    if (ld[std::size_t(i)].squaredNorm() < 0.5) return;  // no line fitted
    p.setPen(QPen(colour, 1.5));
    p.drawLine(map(a), map(b));
  };
  segment(0, atX(0, x0), onLine(lp[0], ld[0], q[0]), kTopLineColour);
  segment(3, onLine(lp[3], ld[3], q[3]), atX(3, x1), kTopLineColour);
  for (int i : {1, 2}) {
    const Eigen::Vector2d a = onLine(lp[std::size_t(i)], ld[std::size_t(i)], q[i == 1 ? 0 : 3]);
    const Eigen::Vector2d b = onLine(lp[std::size_t(i)], ld[std::size_t(i)], q[i == 1 ? 1 : 2]);
    segment(i, a - 0.1 * (b - a), b + 0.15 * (b - a), kBevelColour);
  }

  // The profile's points.
  p.setPen(Qt::NoPen);
  p.setBrush(kProfileColour);
  for (const auto& v : section_.profile) {
    if (v.x() < x0 || v.x() > x1 || v.y() < z0 || v.y() > z1) continue;
    p.drawEllipse(map(v), 1.6, 1.6);
  }
  p.setBrush(Qt::NoBrush);

  // Pt1..Pt4, labelled away from the groove.
  const QPointF offsets[4] = {QPointF(-1, -1), QPointF(-1, 1), QPointF(1, 1), QPointF(1, -1)};
  QFont ptFont = font();
  ptFont.setBold(true);
  p.setFont(ptFont);
  for (int f = 0; f < 4; ++f) {
    const QPointF c = map(q[std::size_t(f)]);
    p.setPen(QPen(Qt::black, 1.5));
    p.setBrush(QColor(255, 255, 255));
    p.drawEllipse(c, 4.5, 4.5);
    p.setBrush(Qt::NoBrush);
    const QString name = QStringLiteral("Pt%1").arg(f + 1);
    const double tw = fm.horizontalAdvance(name) + 8;
    const QPointF o = offsets[f];
    const QRectF box(c.x() + (o.x() < 0 ? -tw - 4 : 4), c.y() + (o.y() < 0 ? -h - 2 : 2), tw, h);
    drawHaloText(p, box, Qt::AlignCenter, name, text, base);
  }
  for (const BeadText& t : texts) {
    const double line = 1.2 * t.px;
    double y = t.centre.y() - 0.5 * line * t.lines.size();
    for (int l = 0; l < t.lines.size(); ++l, y += line) {
      beadFont.setPixelSize(int(std::lround(l == 0 ? 1.15 * t.px : t.px)));
      beadFont.setBold(l == 0);
      p.setFont(beadFont);
      drawHaloText(p, QRectF(t.centre.x() - 60, y, 120, line), Qt::AlignCenter, t.lines[l], Qt::black,
                   QColor(255, 255, 255, 160));
    }
  }
  p.setFont(font());
  p.restore();

  // What the picture holds, above it.
  QString head = tr("● profile points   — plate tops   — bevels   ○ Pt1-Pt4");
  if (section_.status == SectionStatus::Filled)
    head = tr("Rejected (%1): the feature points are filled from its neighbours")
               .arg(QString::fromStdString(section_.reason));
  head = fm.elidedText(head, Qt::ElideRight, int(area.width()));
  p.setPen(section_.status == SectionStatus::Filled ? QColor(200, 120, 0) : text);
  p.drawText(QRectF(area.left(), 2, area.width(), h + 4), Qt::AlignLeft | Qt::AlignVCenter, head);
  if (!layoutError_.isEmpty()) {
    p.setPen(QColor(200, 40, 40));
    p.drawText(area.adjusted(8, 8, -8, -8), Qt::AlignTop | Qt::AlignLeft | Qt::TextWordWrap,
               tr("No bead layout: %1").arg(layoutError_));
  }
  // The layers' colours, in the plot's top right corner (above the plates).
  double lx = area.right() - 6;
  const double ly = area.top() + 4;
  for (int layer = int(layout_.beads_per_layer.size()); layer >= 1; --layer) {
    const QString name = tr("layer %1").arg(layer);
    const int w = fm.horizontalAdvance(name);
    lx -= w;
    drawHaloText(p, QRectF(lx, ly, w + 2, h), Qt::AlignLeft | Qt::AlignVCenter, name, text, base);
    lx -= 14;
    p.fillRect(QRectF(lx, ly + h / 2.0 - 5, 10, 10), layerColour(layer));
    lx -= 10;
  }
}

}  // namespace wb
