#include "app/gui/tools/inspection/tjoint_drawing.h"

#include <QCoreApplication>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace wb {

namespace {

QString mm(double v, int decimals = 2) { return QString::number(v, 'f', decimals); }

// "Nice" tick step for a range.
double niceStep(double range, int target) {
  if (!(range > 0)) return 1;
  const double raw = range / target, mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
}

QFont sized(QFont f, int px, bool bold = false) {
  f.setPixelSize(px);
  f.setBold(bold);
  return f;
}

// The worst limit the grading used for a check at a level (NaN when not checked).
double gradedLimit(const TJointGrades& g, bool aws, const std::string& id, const std::string& level) {
  const nlohmann::json& checks = (aws ? g.aws : g.iso).summary.value("checks", nlohmann::json::array());
  for (const auto& c : checks) {
    if (c.value("id", "") != id || !c.contains("levels") || !c["levels"].contains(level)) continue;
    const auto& lj = c["levels"][level];
    if (lj.contains("worst_limit") && lj["worst_limit"].is_number()) return lj["worst_limit"].get<double>();
  }
  return std::nan("");
}

}  // namespace

QColor verdictColour(const std::string& verdict) {
  if (verdict == "pass") return QColor(46, 139, 87);
  if (verdict == "fail") return QColor(192, 57, 43);
  return QColor(138, 143, 156);
}

std::vector<ChartLimit> sizeChartLimits(const TJointGrades& g, bool aws, const std::string& level, QString* note) {
  std::vector<ChartLimit> out;
  QString missing;
  if (aws) {
    const double leg = g.options.nominal_leg_mm;
    if (leg > 0) {
      out.push_back({QCoreApplication::translate("wb::TJointDrawing", "nominal leg"), QColor(69, 90, 100), leg});
      const double u = gradedLimit(g, true, "U", "statically loaded");
      if (std::isfinite(u))
        out.push_back(
            {QCoreApplication::translate("wb::TJointDrawing", "leg min (AWS)"), QColor(239, 108, 0), leg - u});
    } else {
      missing = QCoreApplication::translate("wb::TJointDrawing",
                                            "Enter the nominal leg to see the AWS D1.1 undersize limit.");
    }
  } else {
    const double a = g.options.nominal_throat_mm;
    if (a > 0) {
      const QString lv = QString::fromStdString(level);
      out.push_back({QCoreApplication::translate("wb::TJointDrawing", "nominal a"), QColor(46, 139, 87), a});
      const double up = gradedLimit(g, false, "5214", level);
      if (std::isfinite(up))
        out.push_back(
            {QCoreApplication::translate("wb::TJointDrawing", "a max (%1)").arg(lv), QColor(123, 31, 162), a + up});
      const double down = gradedLimit(g, false, "5213", level);
      if (std::isfinite(down))
        out.push_back(
            {QCoreApplication::translate("wb::TJointDrawing", "a min (%1)").arg(lv), QColor(239, 108, 0), a - down});
    } else {
      missing = QCoreApplication::translate("wb::TJointDrawing",
                                            "Enter the nominal throat to see the ISO 5817 throat limits.");
    }
  }
  if (note) *note = missing;
  return out;
}

// ---- The cross-section -------------------------------------------------------

void paintCrossSection(QPainter& p, const QRectF& area, const TJointResult& r, const TJointSlice& s) {
  p.save();
  p.setRenderHint(QPainter::Antialiasing);
  p.setClipRect(area);
  p.fillRect(area, QColor(251, 251, 253));
  p.setPen(QColor(200, 200, 208));
  p.setBrush(Qt::NoBrush);
  p.drawRect(area.adjusted(0, 0, -1, -1));
  const QFont base = sized(p.font(), 12);
  p.setFont(base);

  const double th = r.angle_deg * M_PI / 180;
  const Eigen::Vector2d rib(std::cos(th), std::sin(th));
  const Eigen::Vector3d nb = r.base_plane.head<3>().normalized(), nr = r.rib_plane.head<3>().normalized();
  const Eigen::Vector3d eb = (nr - nr.dot(nb) * nb).normalized();
  auto in2d = [&](const Eigen::Vector3d& q) { return Eigen::Vector2d((q - s.root).dot(eb), (q - s.root).dot(nb)); };
  const Eigen::Vector2d tb = s.valid ? in2d(s.toe_base) : Eigen::Vector2d(s.leg_width_mm, 0);
  const Eigen::Vector2d tr_ = s.valid ? in2d(s.toe_rib) : Eigen::Vector2d(s.leg_height_mm * rib);

  // What to show: the bead and some plate around it, at equal scales.
  double L = std::max({s.leg_height_mm, s.leg_width_mm, 1.0});
  if (!s.valid) {
    L = 4;
    for (const auto& q : s.profile) L = std::max(L, std::min(double(q.norm()) * 0.6, 40.0));
  }
  const double x0 = std::min(0.0, tr_.x()) - 0.45 * L - 1, x1 = std::max(tb.x(), tr_.x()) + 0.45 * L + 1;
  const double y0 = -0.4 * L - 1, y1 = std::max(tr_.y(), tb.y()) + 0.35 * L + 1;
  const QRectF inner = area.adjusted(12, 26, -12, -12);
  const double k = std::min(inner.width() / (x1 - x0), inner.height() / (y1 - y0));
  const double ox = inner.center().x() - 0.5 * (x0 + x1) * k, oy = inner.center().y() + 0.5 * (y0 + y1) * k;
  auto P = [&](const Eigen::Vector2d& q) { return QPointF(ox + q.x() * k, oy - q.y() * k); };
  auto Pf = [&](const Eigen::Vector2f& q) { return P(q.cast<double>()); };

  // The plates: material shaded, surfaces drawn.
  const double far = 4 * (x1 - x0 + y1 - y0);
  const Eigen::Vector2d rn(-rib.y(), rib.x());  // towards the rib's far side
  QPolygonF basePoly(QVector<QPointF>{P({-far, 0}), P({far, 0}), P({far, -far}), P({-far, -far})});
  QPolygonF ribPoly(QVector<QPointF>{P(-2.0 * rib), P(far * rib), P(far * rib + far * rn), P(-2.0 * rib + far * rn)});
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(227, 230, 238));
  p.drawPolygon(basePoly);
  p.drawPolygon(ribPoly);
  p.setPen(QPen(QColor(122, 129, 148), 1.5));
  p.drawLine(P({-far, 0}), P({far, 0}));
  p.drawLine(P({0, 0}), P(far * rib));

  // The scan's points in the slice.
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(59, 111, 182, 180));
  for (const auto& q : s.profile) p.drawEllipse(Pf(q), 2.0, 2.0);

  const QColor legColour(178, 34, 34), throatColour(46, 139, 87), faceColour(217, 115, 26), convexColour(123, 31, 162);
  if (s.valid) {
    // The fitted face.
    if (r.measures_face && s.face.size() >= 2) {
      QPainterPath face;
      face.moveTo(Pf(s.face.front()));
      for (std::size_t i = 1; i < s.face.size(); ++i) face.lineTo(Pf(s.face[i]));
      p.setBrush(Qt::NoBrush);
      p.setPen(QPen(faceColour, 2.2));
      p.drawPath(face);
    }
    // The line through the toes, and the throat from the root to it.
    const Eigen::Vector2d c = tr_ - tb;
    const Eigen::Vector2d foot = tb + c * ((-tb).dot(c) / c.squaredNorm());
    p.setPen(QPen(QColor(85, 85, 85), 1.2, Qt::DashLine));
    p.drawLine(P(tb), P(tr_));
    p.setPen(QPen(throatColour, 2.0));
    p.drawLine(P({0, 0}), P(foot));
    p.setPen(throatColour);
    p.drawText(P(0.5 * foot) + QPointF(8, 14),
               QCoreApplication::translate("wb::TJointDrawing", "a %1").arg(mm(s.throat_mm)));

    // Convexity: from the chord to the face point farthest from it.
    if (r.measures_face && !s.face.empty()) {
      const Eigen::Vector2d u = c.normalized(), out(-u.y(), u.x());
      const double sign = out.dot(-tb) > 0 ? -1.0 : 1.0;  // outside = away from the root
      double best = 0;
      Eigen::Vector2d at = 0.5 * (tb + tr_);
      for (const auto& f : s.face) {
        const double d = sign * out.dot(f.cast<double>() - tb);
        if (std::abs(d) > std::abs(best)) best = d, at = f.cast<double>();
      }
      if (std::abs(best) * k > 2) {
        const Eigen::Vector2d onChord = at - sign * best * out;
        p.setPen(QPen(convexColour, 1.8));
        p.drawLine(P(onChord), P(at));
      }
      p.setPen(convexColour);
      const QPointF lbl = P(at + (best >= 0 ? 1 : -1) * sign * out * (0.08 * L));
      p.drawText(lbl + QPointF(4, 0), QCoreApplication::translate("wb::TJointDrawing", "c %1").arg(mm(s.convexity_mm)));
    }

    // Legs: dimension lines along the plates, on their material side, from the root to the toe's foot.
    const double off = 0.14 * L;
    const Eigen::Vector2d legB(s.leg_width_mm, 0), legH = s.leg_height_mm * rib;
    p.setPen(QPen(legColour, 1.5));
    const Eigen::Vector2d bo(0, -off), ro = off * rn;
    p.drawLine(P(bo), P(legB + bo));
    p.drawLine(P(ro), P(legH + ro));
    for (const auto& [a, d] : {std::pair{Eigen::Vector2d(bo), Eigen::Vector2d(0, 0.35 * off)},
                               std::pair{Eigen::Vector2d(legB + bo), Eigen::Vector2d(0, 0.35 * off)},
                               std::pair{Eigen::Vector2d(ro), Eigen::Vector2d(0.35 * off * rn)},
                               std::pair{Eigen::Vector2d(legH + ro), Eigen::Vector2d(0.35 * off * rn)}})
      p.drawLine(P(a - d), P(a + d));
    p.setPen(legColour);
    const QFont bold = sized(base, 12, true);
    p.setFont(bold);
    const QFontMetricsF fm(bold);
    const QString bText = QCoreApplication::translate("wb::TJointDrawing", "b %1").arg(mm(s.leg_width_mm)),
                  hText = QCoreApplication::translate("wb::TJointDrawing", "h %1").arg(mm(s.leg_height_mm));
    const QPointF bAt = P(0.5 * legB + bo);
    p.drawText(QPointF(bAt.x() - fm.horizontalAdvance(bText) / 2, bAt.y() + fm.ascent() + 4), bText);
    const QPointF hAt = P(0.5 * legH + ro * 1.3);
    p.drawText(QPointF(hAt.x() - fm.horizontalAdvance(hText) - 6, hAt.y() + fm.ascent() / 2), hText);
    p.setFont(base);

    // Toes.
    p.setPen(QPen(legColour, 2.2));
    for (const auto& t : {tb, tr_}) {
      const QPointF q = P(t);
      p.drawLine(q + QPointF(-6, -6), q + QPointF(6, 6));
      p.drawLine(q + QPointF(-6, 6), q + QPointF(6, -6));
    }
    p.setPen(legColour);
    // Kept inside the drawing: the base toe sits near its right edge and a translation may be long.
    const QString baseToe = QCoreApplication::translate("wb::TJointDrawing", "toe (base)");
    const double baseToeX =
        std::min(P(tb).x() + 9, area.right() - QFontMetricsF(p.font(), p.device()).horizontalAdvance(baseToe) - 4);
    p.drawText(QPointF(baseToeX, P(tb).y() - 9), baseToe);
    p.drawText(P(tr_) + QPointF(10, 4), QCoreApplication::translate("wb::TJointDrawing", "toe (rib)"));
  } else {
    p.setPen(QColor(192, 57, 43));
    p.drawText(inner.adjusted(0, 0, 0, -inner.height() / 2), Qt::AlignCenter | Qt::TextWordWrap,
               QCoreApplication::translate("wb::TJointDrawing", "Not measured here: %1")
                   .arg(QString::fromStdString(s.problem)));
  }
  // The root.
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(34, 34, 34));
  p.drawEllipse(P({0, 0}), 4, 4);
  p.setPen(QColor(34, 34, 34));
  p.drawText(P({0, 0}) + QPointF(-40, 18), QCoreApplication::translate("wb::TJointDrawing", "root"));

  // Title and scale bar.
  p.setFont(sized(base, 13, true));
  p.drawText(area.adjusted(10, 4, -10, 0), Qt::AlignLeft | Qt::AlignTop,
             QCoreApplication::translate("wb::TJointDrawing", "Cross-section at s = %1 mm").arg(mm(s.s_mm, 1)));
  p.setFont(base);
  const double bar = niceStep((x1 - x0), 4);
  const QPointF be(area.right() - 14, area.top() + 30);
  p.setPen(QPen(QColor(34, 34, 34), 2));
  p.drawLine(be - QPointF(bar * k, 0), be);
  p.drawText(QRectF(be.x() - bar * k - 30, be.y() - 20, bar * k + 60, 16), Qt::AlignCenter,
             QCoreApplication::translate("wb::TJointDrawing", "%1 mm").arg(QString::number(bar, 'g', 3)));
  p.restore();
}

// ---- The size chart ----------------------------------------------------------

// The height of a legend row; the plot's top margin holds two.
constexpr double kLegendRow = 18;

QRectF sizeChartPlotRect(const QRectF& area) { return area.adjusted(52, 40, -14, -34); }

bool sizeChartSRange(const TJointResult& r, double& s0, double& s1) {
  if (r.slices.empty()) return false;
  s0 = r.slices.front().s_mm;
  s1 = r.slices.back().s_mm;
  if (s1 - s0 < 1e-9) s0 -= 1, s1 += 1;
  return true;
}

void paintSizeChart(QPainter& p, const QRectF& area, const TJointResult& r, const std::vector<ChartLimit>& limits,
                    int current, const QString& note) {
  p.save();
  p.setRenderHint(QPainter::Antialiasing);
  p.setClipRect(area);
  p.fillRect(area, Qt::white);
  const QFont base = sized(p.font(), 11);
  p.setFont(base);
  const QRectF plot = sizeChartPlotRect(area);
  struct Series {
    QString name;
    QColor colour;
    double TJointSlice::*field;
  };
  const std::vector<Series> series = {
      {QCoreApplication::translate("wb::TJointDrawing", "leg height h"), QColor(178, 34, 34),
       &TJointSlice::leg_height_mm},
      {QCoreApplication::translate("wb::TJointDrawing", "leg width b"), QColor(59, 111, 182),
       &TJointSlice::leg_width_mm},
      {QCoreApplication::translate("wb::TJointDrawing", "throat a"), QColor(46, 139, 87), &TJointSlice::throat_mm}};
  double s0 = 0, s1 = 1;
  double y0 = 1e300, y1 = -1e300;
  const bool any = sizeChartSRange(r, s0, s1);
  for (const auto& sl : r.slices)
    if (sl.valid)
      for (const auto& se : series) y0 = std::min(y0, sl.*se.field), y1 = std::max(y1, sl.*se.field);
  for (const auto& l : limits) y0 = std::min(y0, l.value_mm), y1 = std::max(y1, l.value_mm);
  p.setPen(QColor(200, 200, 208));
  p.setBrush(QColor(251, 251, 253));
  p.drawRect(plot);
  if (!any || y0 > y1) {
    p.setPen(QColor(102, 102, 102));
    p.drawText(plot, Qt::AlignCenter, QCoreApplication::translate("wb::TJointDrawing", "no measured slices"));
    p.restore();
    return;
  }
  const double pad = std::max(0.2, 0.08 * (y1 - y0));
  y0 -= pad, y1 += pad;
  auto X = [&](double s) { return plot.left() + (s - s0) / (s1 - s0) * plot.width(); };
  auto Y = [&](double v) { return plot.bottom() - (v - y0) / (y1 - y0) * plot.height(); };
  // Grid and ticks.
  const double ys = niceStep(y1 - y0, 5), xs = niceStep(s1 - s0, 10);
  for (double t = std::ceil(y0 / ys) * ys; t <= y1 + 1e-9; t += ys) {
    p.setPen(QColor(228, 228, 234));
    p.drawLine(QPointF(plot.left(), Y(t)), QPointF(plot.right(), Y(t)));
    p.setPen(QColor(68, 68, 68));
    p.drawText(QRectF(area.left(), Y(t) - 8, plot.left() - area.left() - 5, 16), Qt::AlignRight | Qt::AlignVCenter,
               QString::number(t, 'f', ys < 0.1 ? 2 : 1));
  }
  for (double t = std::ceil(s0 / xs) * xs; t <= s1 + 1e-9; t += xs) {
    p.setPen(QColor(238, 238, 242));
    p.drawLine(QPointF(X(t), plot.top()), QPointF(X(t), plot.bottom()));
    p.setPen(QColor(68, 68, 68));
    p.drawText(QRectF(X(t) - 30, plot.bottom() + 2, 60, 14), Qt::AlignCenter, QString::number(t, 'f', xs < 1 ? 1 : 0));
  }
  p.drawText(QRectF(plot.left(), area.bottom() - 16, plot.width(), 16), Qt::AlignCenter,
             QCoreApplication::translate("wb::TJointDrawing", "s along the weld (mm)"));
  p.save();
  p.translate(area.left() + 10, plot.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-40, -8, 80, 16), Qt::AlignCenter, QCoreApplication::translate("wb::TJointDrawing", "mm"));
  p.restore();

  // Limits, dashed, labelled at the right end.
  for (const auto& l : limits) {
    p.setPen(QPen(l.colour, 1.5, Qt::DashLine));
    p.drawLine(QPointF(plot.left(), Y(l.value_mm)), QPointF(plot.right(), Y(l.value_mm)));
  }
  // The series, with gaps at unmeasured slices.
  for (const auto& se : series) {
    QPainterPath path;
    bool pen = false;
    for (const auto& sl : r.slices) {
      if (!sl.valid) {
        pen = false;
        continue;
      }
      const QPointF q(X(sl.s_mm), Y(sl.*se.field));
      if (pen)
        path.lineTo(q);
      else
        path.moveTo(q);
      pen = true;
    }
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(se.colour, 1.8));
    p.drawPath(path);
  }
  // The current slice.
  if (current >= 0 && current < int(r.slices.size())) {
    const TJointSlice& sl = r.slices[std::size_t(current)];
    p.setPen(QPen(QColor(255, 140, 0), 2));
    p.drawLine(QPointF(X(sl.s_mm), plot.top()), QPointF(X(sl.s_mm), plot.bottom()));
    if (sl.valid)
      for (const auto& se : series) {
        p.setPen(QPen(se.colour.darker(130), 1.5));
        p.setBrush(Qt::white);
        p.drawEllipse(QPointF(X(sl.s_mm), Y(sl.*se.field)), 4, 4);
      }
  }
  // Legend above the plot: the series, then the limits; an entry that does
  // not fit on the row goes on to the next (issue 21 item 10: "a min" was
  // dropped), then the note.
  double lx = plot.left(), row = area.top();
  const QFontMetricsF fm(base);
  auto legend = [&](const QString& name, const QColor& colour, bool dashed) {
    const double w = 24 + 6 + fm.horizontalAdvance(name) + 16;
    if (lx + w > area.right() && lx > plot.left()) {
      lx = plot.left();
      row += kLegendRow;
    }
    p.setPen(QPen(colour, 2, dashed ? Qt::DashLine : Qt::SolidLine));
    p.drawLine(QPointF(lx, row + 12), QPointF(lx + 24, row + 12));
    p.setPen(QColor(34, 34, 34));
    p.drawText(QPointF(lx + 30, row + 16), name);
    lx += w;
  };
  for (const auto& se : series) legend(se.name, se.colour, false);
  for (const auto& l : limits) legend(QStringLiteral("%1 %2").arg(l.name, mm(l.value_mm)), l.colour, true);
  if (!note.isEmpty()) {
    p.setPen(QColor(110, 110, 110));
    p.drawText(QRectF(plot.left(), row + 20, plot.width(), 16), Qt::AlignLeft | Qt::AlignVCenter, note);
  }
  p.restore();
}

}  // namespace wb
