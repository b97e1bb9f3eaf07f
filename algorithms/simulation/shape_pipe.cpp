// Two intersecting pipes of any of the four kinds (seed 001 §3: orthogonal,
// oblique, offset, oblique-offset). Part frame: the main pipe's axis is the
// y axis; the branch axis leaves the main pipe upwards, through (e, 0, 0)
// with direction b = (0, cos theta, sin theta), theta = axis_angle_deg (90 =
// perpendicular axes), e = offset_mm (the common perpendicular of the axes is
// the x axis). The intersection curve is found generally: around the branch at
// angle phi, the branch generator p(phi) + s b meets the main cylinder where a
// quadratic in s has its larger root (the outer sheet, where the branch leaves
// the main pipe). With theta = 90, e = 0 this is seed 001's Eqs. 4-7.
#include <cmath>

#include "algorithms/core/error.h"
#include "algorithms/simulation/sim_shapes.h"

namespace wb::sim {
namespace {

constexpr int kCurvePoints = 3600;  // one every 0.1 deg around the branch

struct PipeGeometry {
  double R = 0, r = 0, theta = 0, e = 0;
  Vector3d b, e1, e2, c;  // branch axis, the two directions across it, its point on the x axis

  PipeGeometry(double R_, double r_, double theta_, double e_) : R(R_), r(r_), theta(theta_), e(e_) {
    b = Vector3d(0, std::cos(theta), std::sin(theta));
    e1 = Vector3d::UnitX();
    e2 = b.cross(e1);
    c = Vector3d(e, 0, 0);
  }
  Vector3d generator(double phi) const { return c + r * (std::cos(phi) * e1 + std::sin(phi) * e2); }
  // Roots s_lo <= s_hi of |P (g + s b)| = R, P the projection across the main
  // axis (y); false when the generator misses the main cylinder.
  bool roots(double phi, double& s_lo, double& s_hi) const {
    const Vector3d g = generator(phi);
    const Vector3d a = Vector3d::UnitY();
    const Vector3d gp = g - g.dot(a) * a, bp = b - b.dot(a) * a;
    const double A = bp.squaredNorm(), B = 2 * gp.dot(bp), C = gp.squaredNorm() - R * R;
    const double disc = B * B - 4 * A * C;
    if (disc < 0) return false;
    const double sq = std::sqrt(disc);
    s_lo = (-B - sq) / (2 * A);
    s_hi = (-B + sq) / (2 * A);
    return true;
  }
};

std::string kindOf(double angle_deg, double offset) {
  const bool oblique = std::abs(angle_deg - 90) > 1e-9, offset_ = offset != 0;
  return oblique ? (offset_ ? "oblique_offset" : "oblique") : (offset_ ? "offset" : "orthogonal");
}

}  // namespace

std::vector<ParamDecl> pipeParams() {
  std::vector<ParamDecl> p = saddleParams();  // radii and lengths, declared once there
  p.push_back(Param::real("axis_angle_deg")
                  .label(QT_TRANSLATE_NOOP("wb::Params", "Axis angle"))
                  .unit("deg")
                  .range(20, 90)
                  .step(1)
                  .byDefault(90)
                  .help(QT_TRANSLATE_NOOP("wb::Params",
                                          "Angle between the two pipes' axes (90 = orthogonal; less = oblique).")));
  p.push_back(Param::real("offset_mm")
                  .label(QT_TRANSLATE_NOOP("wb::Params", "Axis offset"))
                  .unit("mm")
                  .range(-1000, 1000)
                  .step(1)
                  .byDefault(0)
                  .help(QT_TRANSLATE_NOOP("wb::Params",
                                          "Distance between the two axes along their common perpendicular (0 = they "
                                          "meet); |offset| + branch radius <= main radius.")));
  p.push_back(Param::text("kind")
                  .label(QT_TRANSLATE_NOOP("wb::Params", "Kind"))
                  .byDefault("auto")
                  .help(QT_TRANSLATE_NOOP("wb::Params",
                                          "orthogonal, oblique, offset or oblique_offset, checked against the axis "
                                          "angle and offset; auto = whichever they make.")));
  p.push_back(Param::real("seam_width_mm")
                  .label(QT_TRANSLATE_NOOP("wb::Params", "Seam width"))
                  .unit("mm")
                  .range(0, 20)
                  .step(0.1)
                  .byDefault(1.5)
                  .help(QT_TRANSLATE_NOOP("wb::Params",
                                          "Width of the seam along the intersection in the image (0.3-0.5 for seed "
                                          "004's saddle-shaped narrow butt seam).")));
  return p;
}

ShapeBuild buildPipe(const nlohmann::json& p, std::mt19937_64& /*rng*/, const std::string& source) {
  const double R = p["main_radius_mm"].get<double>(), r = p["branch_radius_mm"].get<double>();
  const double lm = p["main_length_mm"].get<double>(), lb = p["branch_length_mm"].get<double>();
  const double angle_deg = p["axis_angle_deg"].get<double>(), e = p["offset_mm"].get<double>();
  const double table_gap = p["table_gap_mm"].get<double>();
  const std::string kind = kindOf(angle_deg, e), asked = p["kind"].get<std::string>();
  if (asked != "auto" && asked != "orthogonal" && asked != "oblique" && asked != "offset" && asked != "oblique_offset")
    badCombination(source, "kind = '" + asked + "': expected auto, orthogonal, oblique, offset or oblique_offset");
  if (asked != "auto" && asked != kind)
    badCombination(source, "kind = '" + asked + "' but axis_angle_deg = " + formatNumber(angle_deg) +
                               " and offset_mm = " + formatNumber(e) + " make an " + kind + " intersection");
  if (std::abs(e) + r > R)
    badCombination(source, "|offset_mm| + branch_radius_mm = " + formatNumber(std::abs(e) + r) +
                               " exceeds main_radius_mm = " + formatNumber(R) +
                               ": the branch would overhang the main pipe");
  const PipeGeometry g(R, r, angle_deg * M_PI / 180, e);

  // The curve, and how far the branch must reach into the main pipe so that its
  // end stays hidden inside: beyond every generator's inner root, below every outer one.
  std::vector<Vector3d> curve;
  curve.reserve(kCurvePoints);
  double inner = -1e300, outer = 1e300, far = -1e300;
  for (int k = 0; k < kCurvePoints; ++k) {
    const double phi = 2 * M_PI * k / kCurvePoints;
    double s_lo = 0, s_hi = 0;
    if (!g.roots(phi, s_lo, s_hi)) badCombination(source, "the branch misses the main pipe");
    inner = std::max(inner, s_lo);
    outer = std::min(outer, s_hi);
    far = std::max(far, s_hi);
    curve.push_back(g.generator(phi) + s_hi * g.b);
  }
  if (inner >= outer)
    badCombination(source, "axis_angle_deg = " + formatNumber(angle_deg) +
                               " is too oblique for these radii: the branch would pierce the main pipe's far side");
  if (lb < far + 1)
    badCombination(source, "branch_length_mm = " + formatNumber(lb) + " must reach at least 1 mm beyond the seam (" +
                               formatNumber(far) + " mm from the main axis)");
  const double s0 = 0.5 * (inner + outer);
  double y_min = 1e300, y_max = -1e300;
  for (const auto& q : curve) {
    y_min = std::min(y_min, q.y());
    y_max = std::max(y_max, q.y());
  }
  if (y_min < -0.5 * lm + 1 || y_max > 0.5 * lm - 1)
    badCombination(source, "main_length_mm = " + formatNumber(lm) + " is too short for the seam (it spans y from " +
                               formatNumber(y_min) + " to " + formatNumber(y_max) + " mm)");

  ShapeBuild out;
  const int main_label = out.addLabel("main_pipe");
  const int branch_label = out.addLabel("branch_pipe");
  out.pixel_classes = {2, 3};  // plate A = main, plate B = branch
  out.scene.primitives.push_back(
      std::make_unique<Cylinder>(main_label, Vector3d::Zero(), Vector3d::UnitY(), R, 0.5 * lm));
  out.scene.primitives.push_back(
      std::make_unique<Cylinder>(branch_label, g.c + 0.5 * (s0 + lb) * g.b, g.b, r, 0.5 * (lb - s0)));
  Vector3d mean = Vector3d::Zero();
  for (const auto& q : curve) mean += q;
  mean /= static_cast<double>(curve.size());
  out.target = mean;
  out.fov_width = out.fov_height = 2 * (R + r) + 60;
  out.table_z = -R - table_gap;
  out.radius = std::sqrt(0.25 * lm * lm + std::pow(lb + R + table_gap, 2)) + 5;
  out.seams.push_back({"intersection", curve, p["seam_width_mm"].get<double>()});

  out.truth = [=](const ScanFrame& f) {
    nlohmann::json t;
    nlohmann::json jc = nlohmann::json::array();
    for (const auto& q : curve) jc.push_back(f.jpoint(q));
    t["curve"] = std::move(jc);
    t["kind"] = kind;
    t["axis_angle_deg"] = angle_deg;
    t["offset_mm"] = e;
    t["main_radius_mm"] = R;
    t["branch_radius_mm"] = r;
    t["main_axis"] = f.jline(Vector3d::Zero(), Vector3d::UnitY());
    t["branch_axis"] = f.jline(g.c, g.b);
    t["pipes"] = {{{"point", f.jpoint(Vector3d::Zero())}, {"axis", f.jdir(Vector3d::UnitY())}, {"radius_mm", R}},
                  {{"point", f.jpoint(g.c)}, {"axis", f.jdir(g.b)}, {"radius_mm", r}}};
    t["main_length_mm"] = lm;
    t["branch_length_mm"] = lb;
    return t;
  };
  return out;
}

}  // namespace wb::sim
