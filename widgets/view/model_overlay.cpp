#include "widgets/view/model_overlay.h"

#include <Eigen/Eigenvalues>
#include <QCoreApplication>
#include <QLocale>
#include <QStringList>
#include <algorithm>
#include <cmath>

namespace wb {

namespace {

Eigen::Vector3d v3(const nlohmann::json& j) {
  return Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

// Value at fraction q of the sorted values (nth_element; `v` is reordered).
double quantile(std::vector<double>& v, double q) {
  const std::size_t k = std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  return v[k];
}

// The patch of a plane over its inliers: a rectangle along the inliers'
// principal directions in the plane, spanning the 0.5 .. 99.5 % of their
// coordinates so that a few stray inliers do not stretch it. With `label`
// >= 0 (several planes) the inliers are the points labelled so.
void addPlanePatch(const Cloud& cloud, const StageResult& r, double t, const Eigen::Vector4d& plane, Overlay& o,
                   int label = -1) {
  const auto& pts = *cloud.points;
  if (r.scalar.size() != pts.size()) return;
  if (label >= 0 && r.labels.size() != pts.size()) return;
  auto inlier = [&](std::size_t i) { return label >= 0 ? r.labels[i] == label : std::fabs(r.scalar[i]) <= t; };
  const Eigen::Vector3d n = plane.head<3>().normalized();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  // A stride keeps this cheap on millions of points; the extent barely moves.
  const std::size_t stride = std::max<std::size_t>(1, pts.size() / 200000);
  for (std::size_t i = 0; i < pts.size(); i += stride)
    if (inlier(i)) mean += pts[i].getVector3fMap().cast<double>(), ++count;
  if (count < 3) return;
  mean /= double(count);
  const Eigen::Vector3d u0 = n.unitOrthogonal(), v0 = n.cross(u0);
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  std::vector<Eigen::Vector2d> uv;
  uv.reserve(count);
  for (std::size_t i = 0; i < pts.size(); i += stride) {
    if (!inlier(i)) continue;
    const Eigen::Vector3d w = pts[i].getVector3fMap().cast<double>() - mean;
    uv.emplace_back(w.dot(u0), w.dot(v0));
    cov += uv.back() * uv.back().transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  const Eigen::Vector2d e1 = es.eigenvectors().col(1), e2 = es.eigenvectors().col(0);
  std::vector<double> a, b;
  for (const auto& q : uv) a.push_back(q.dot(e1)), b.push_back(q.dot(e2));
  const double a0 = quantile(a, 0.005), a1 = quantile(a, 0.995), b0 = quantile(b, 0.005), b1 = quantile(b, 0.995);
  const Eigen::Vector3d d1 = e1.x() * u0 + e1.y() * v0, d2 = e2.x() * u0 + e2.y() * v0;
  // The centre on the plane itself (the inliers' mean lies within t of it).
  const Eigen::Vector3d c = mean - (n.dot(mean) + plane[3] / plane.head<3>().norm()) * n;
  Overlay::Patch patch;
  patch.corners = {c + a0 * d1 + b0 * d2, c + a1 * d1 + b0 * d2, c + a1 * d1 + b1 * d2, c + a0 * d1 + b1 * d2};
  patch.colour = modelOverlayColour();
  patch.opacity = 0.3;
  o.patches.push_back(patch);
  Overlay::Polyline edge;
  edge.points = patch.corners;
  edge.closed = true;
  edge.colour = modelOverlayColour();
  o.polylines.push_back(edge);
}

}  // namespace

Overlay modelOverlay(const Cloud& cloud, const StageResult& r, double inlierThresholdMm) {
  Overlay o;
  const QColor colour = modelOverlayColour();
  if (r.model.contains("planes")) {
    int k = 0;
    for (const auto& m : r.model["planes"]) {
      const auto& p = m["plane"];
      addPlanePatch(cloud, r, inlierThresholdMm, Eigen::Vector4d(p[0], p[1], p[2], p[3]), o, k++);
    }
    return o;
  }
  if (r.model.contains("plane")) {
    const auto p = r.model["plane"];
    addPlanePatch(cloud, r, inlierThresholdMm, Eigen::Vector4d(p[0], p[1], p[2], p[3]), o);
    return o;
  }
  if (!r.model.contains("models")) return o;
  for (const auto& m : r.model["models"]) {
    const std::string type = m.value("type", "");
    if (type == "line") {
      Overlay::Polyline line;
      line.points = {v3(m["start"]), v3(m["end"])};
      line.colour = colour;
      line.width_px = 4;
      line.on_top = true;  // it runs through the middle of its points
      o.polylines.push_back(line);
    } else if (type == "cylinder") {
      Overlay::Cylinder c;
      c.p0 = v3(m["start"]);
      c.p1 = v3(m["end"]);
      c.radius_mm = m["radius_mm"].get<double>();
      c.colour = colour;
      c.opacity = 0.45;
      o.cylinders.push_back(c);
      Overlay::Polyline axis;  // the axis itself, visible through the surface
      axis.points = {c.p0, c.p1};
      axis.colour = colour;
      axis.on_top = true;
      o.polylines.push_back(axis);
    } else if (type == "cone") {
      Overlay::Cone c;
      c.apex = v3(m["apex"]);
      c.axis = v3(m["axis"]).normalized();
      c.half_angle_deg = m["half_angle_deg"].get<double>();
      c.height_mm = m["height_mm"].get<double>();
      c.colour = colour;
      c.opacity = 0.45;
      o.cones.push_back(c);
      Overlay::Polyline axis;  // the axis from the apex, visible through the surface
      axis.points = {c.apex, c.apex + c.height_mm * c.axis};
      axis.colour = colour;
      axis.on_top = true;
      o.polylines.push_back(axis);
    } else if (type == "sphere") {
      Overlay::Marker s;
      s.centre = v3(m["centre"]);
      s.radius_mm = m["radius_mm"].get<double>();
      s.colour = colour;
      o.markers.push_back(s);
    } else if (type == "circle") {
      const Eigen::Vector3d c = v3(m["centre"]), n = v3(m["normal"]).normalized();
      const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
      const double radius = m["radius_mm"].get<double>();
      Overlay::Polyline ring;
      for (int k = 0; k < 72; ++k) {
        const double a = k * 5.0 * 3.14159265358979323846 / 180.0;
        ring.points.push_back(c + radius * (std::cos(a) * u + std::sin(a) * v));
      }
      ring.closed = true;
      ring.colour = colour;
      ring.width_px = 3;
      o.polylines.push_back(ring);
    }
  }
  return o;
}

namespace {
QString mtr(const char* text) { return QCoreApplication::translate("wb::ModelOverlay", text); }
}  // namespace

QString describeModels(const nlohmann::json& model, int maxLines) {
  // No group separators: "1234.5" reads back, "1,234.5" would split a vector's components.
  QLocale locale;
  locale.setNumberOptions(QLocale::OmitGroupSeparator);
  auto num = [&](double v, int decimals) { return locale.toString(v, 'f', decimals); };
  auto vec = [&](const nlohmann::json& j, int decimals) {
    return QStringLiteral("(%1, %2, %3)")
        .arg(num(j[0].get<double>(), decimals), num(j[1].get<double>(), decimals), num(j[2].get<double>(), decimals));
  };
  auto tail = [&](const nlohmann::json& m) {
    return mtr("%1 inliers, RMS %2 mm")
        .arg(locale.toString(qulonglong(m.value("inliers", std::size_t(0)))), num(m.value("rms_mm", 0.0), 3));
  };
  QStringList lines;
  if (model.contains("planes")) {
    int k = 0;
    for (const auto& m : model["planes"]) {
      if (k == maxLines) {
        lines << mtr("… and %1 more").arg(int(model["planes"].size()) - maxLines);
        break;
      }
      const auto& p = m["plane"];
      lines << mtr("Plane %1: normal %2, offset %3 mm, %4")
                   .arg(QString::number(++k), vec(p, 4), num(p[3].get<double>(), 3), tail(m));
    }
  } else if (model.contains("plane")) {
    const auto& p = model["plane"];
    lines << mtr("Plane: normal %1, offset %2 mm, %3").arg(vec(p, 4), num(p[3].get<double>(), 3), tail(model));
  }
  if (model.contains("models")) {
    const auto& models = model["models"];
    int k = 0;
    for (const auto& m : models) {
      if (k == maxLines) {
        lines << mtr("… and %1 more").arg(int(models.size()) - maxLines);
        break;
      }
      const std::string type = m.value("type", "");
      const QString id = QString::number(++k);
      if (type == "line")
        lines << mtr("Line %1: direction %2, through %3, length %4 mm, %5")
                     .arg(id, vec(m["direction"], 4), vec(m["point"], 2), num(m["length_mm"].get<double>(), 1),
                          tail(m));
      else if (type == "cylinder")
        lines << mtr("Cylinder %1: radius %2 mm, axis %3, through %4, length %5 mm, %6")
                     .arg(id, num(m["radius_mm"].get<double>(), 3), vec(m["direction"], 4), vec(m["point"], 2),
                          num(m["length_mm"].get<double>(), 1), tail(m));
      else if (type == "cone")
        lines << mtr("Cone %1: half-angle %2°, apex %3, axis %4, height %5 mm, %6")
                     .arg(id, num(m["half_angle_deg"].get<double>(), 3), vec(m["apex"], 3), vec(m["axis"], 4),
                          num(m["height_mm"].get<double>(), 1), tail(m));
      else if (type == "sphere")
        lines << mtr("Sphere %1: radius %2 mm, centre %3, %4")
                     .arg(id, num(m["radius_mm"].get<double>(), 3), vec(m["centre"], 3), tail(m));
      else if (type == "circle")
        lines << mtr("Circle %1: radius %2 mm, centre %3, normal %4, %5")
                     .arg(id, num(m["radius_mm"].get<double>(), 3), vec(m["centre"], 3), vec(m["normal"], 4), tail(m));
    }
  }
  return lines.join(QLatin1Char('\n'));
}

}  // namespace wb
