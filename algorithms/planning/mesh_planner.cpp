#include "algorithms/planning/mesh_planner.h"
#include "algorithms/core/stopwatch.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>

#include "algorithms/core/error.h"
#include "algorithms/filters/pass_through_stage.h"
#include "algorithms/filters/radius_outlier_stage.h"
#include "algorithms/planning/cylinder_fit.h"
#include "algorithms/planning/mesh_planner_internal.h"
#include "algorithms/segmentation/ransac_plane_stage.h"

namespace wb {

using Eigen::Vector2d;
using Eigen::Vector3d;
using nlohmann::json;

mesh_detail::MeshPaperGroups& mesh_detail::meshPaperGroups() {
  static MeshPaperGroups g{ParamGroup(PassThroughStage().decl()), ParamGroup(RansacPlaneStage().decl()),
                           ParamGroup(RadiusOutlierStage().decl())};
  return g;
}

const StageDecl& meshPlannerDecl() {
  ParamGroup& pass = mesh_detail::meshPaperGroups().pass;
  ParamGroup& plane = mesh_detail::meshPaperGroups().plane;
  ParamGroup& radius = mesh_detail::meshPaperGroups().radius;
  static const StageDecl d{
      "mesh",
      QT_TRANSLATE_NOOP("wb::Params", "Steel mesh planner"),
      QT_TRANSLATE_NOOP("wb::Params",
                        "Finds the bars of a steel mesh, every crossing, its gap and process, and the welding "
                        "points P, E1, F1, G1, H1 (seed 000)."),
      {
          Param::choice("method", {"default", "paper"})
              .label(QT_TRANSLATE_NOOP("wb::Params", "Method"))
              .choiceLabels(
                  {QT_TRANSLATE_NOOP("wb::Params", "Default"), QT_TRANSLATE_NOOP("wb::Params", "Line clustering")})
              .byDefault("default")
              .help(
                  QT_TRANSLATE_NOOP("wb::Params",
                                    "default: bars fitted as cylinders, gap = axis distance - both radii; paper: seed "
                                    "000's chain (RANSAC lines, SVD lines, gap = D_MN - d_up), for comparison.")),
          Param::real("upper_diameter_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Upper bar diameter"))
              .unit("mm")
              .range(0, 100)
              .step(0.1)
              .byDefault(0)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Measured diameter of the upper bars; 0 = fit it from the scan (the paper's "
                                      "method needs it).")),
          Param::real("lower_diameter_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Lower bar diameter"))
              .unit("mm")
              .range(0, 100)
              .step(0.1)
              .byDefault(0)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Measured diameter of the lower bars; 0 = fit it from the scan (the paper's "
                                      "method needs it).")),
          Param::real("spot_max_gap_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Spot welding gap limit"))
              .unit("mm")
              .range(0, 50, Bound::Exclusive)
              .step(0.1)
              .byDefault(2)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Crossings with a gap under this are spot welded, the others arc "
                                      "welded (seed 000: 2 mm).")),
          Param::real("large_gap_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Large gap"))
              .unit("mm")
              .range(0, 50)
              .step(0.1)
              .byDefault(3)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Arc welds with a gap over this get large_gap_passes passes.")),
          Param::integer("arc_passes")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Arc passes"))
              .range(1, 10)
              .byDefault(1)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Passes of an arc weld (H1 -> E1 -> G1, then back) when the gap is not large.")),
          Param::integer("large_gap_passes")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Large-gap passes"))
              .range(1, 10)
              .byDefault(2)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Passes of an arc weld whose gap is over large_gap_mm.")),
          Param::real("torch_tilt_deg")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Torch tilt"))
              .unit("deg")
              .range(0, 80)
              .step(1)
              .byDefault(30)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Tilt of the torch from straight down, away from the upper bar (towards E1's "
                                      "side).")),
          Param::real("arc_speed_mm_s")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Arc welding speed"))
              .unit("mm/s")
              .range(0, 500, Bound::Exclusive)
              .step(0.5)
              .byDefault(5)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Travel speed of the arc welds in the plan.")),
          Param::real("background_distance_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Background distance"))
              .unit("mm")
              .range(0, 100, Bound::Exclusive)
              .step(0.5)
              .byDefault(3)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Points this close to the dominant background plane (the table) are removed.")),
          Param::real("max_height_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Maximum height"))
              .unit("mm")
              .range(0, 10000, Bound::Exclusive)
              .step(10)
              .byDefault(300)
              .help(
                  QT_TRANSLATE_NOOP("wb::Params", "Points farther than this above the background plane are ignored.")),
          Param::real("max_bar_diameter_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Largest bar diameter"))
              .unit("mm")
              .range(1, 200)
              .step(1)
              .byDefault(40)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "No bar is thicker than this (it separates bars from broader things).")),
          Param::real("fit_tolerance_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Cylinder fit tolerance"))
              .unit("mm")
              .range(0, 10, Bound::Exclusive)
              .step(0.05)
              .byDefault(0.5)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Points within this distance of a bar's cylinder belong to the bar (a few times "
                                      "the scan noise).")),
          Param::integer("min_bar_points")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Minimum points per bar"))
              .range(10, 1e9)
              .byDefault(200)
              .help(QT_TRANSLATE_NOOP("wb::Params", "A bar needs at least this many points.")),
          Param::real("min_bar_length_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Minimum bar length"))
              .unit("mm")
              .range(0, 10000)
              .step(1)
              .byDefault(20)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "A bar's points must span at least this length (and three diameters).")),
          Param::real("min_crossing_angle_deg")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Minimum crossing angle"))
              .unit("deg")
              .range(5, 90)
              .step(1)
              .byDefault(20)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Bars closer than this to parallel belong to the same layer direction.")),
          Param::integer("seed")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Random seed"))
              .range(0, 2147483647)
              .byDefault(1)
              .help(
                  QT_TRANSLATE_NOOP("wb::Params", "Seed of the random samples (the same seed gives the same result).")),
          pass.take("field", "paper_pass_field")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Lines: pass-through field"))
              .byDefault("x")
              .help(QT_TRANSLATE_NOOP("wb::Params", "paper method: the field its pass-through cuts (seed 000: x).")),
          pass.take("min", "paper_pass_min")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Lines: pass-through minimum"))
              .step(1)
              .byDefault(-10)
              .help(QT_TRANSLATE_NOOP("wb::Params", "paper method: pass-through lower limit (seed 000: -10).")),
          pass.take("max", "paper_pass_max")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Lines: pass-through maximum"))
              .step(1)
              .byDefault(140)
              .help(QT_TRANSLATE_NOOP("wb::Params", "paper method: pass-through upper limit (seed 000: 140).")),
          plane.take("distance_mm", "paper_plane_distance_mm")
              .role(ParamRole::None)
              .label(QT_TRANSLATE_NOOP("wb::Params", "Lines: plane threshold"))  // ransacParams' log scale
              .byDefault(6)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "paper method: RANSAC plane threshold, the outliers are kept (seed 000: 6).")),
          plane.take("max_iterations", "paper_plane_iterations")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Lines: plane iterations"))
              .step(1)
              .byDefault(1000)
              .help(QT_TRANSLATE_NOOP("wb::Params", "paper method: RANSAC plane iterations.")),
          Param::real("paper_line_distance_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Lines: line threshold"))
              .unit("mm")
              .range(0, 1000, Bound::Exclusive)
              .step(0.5)
              .byDefault(10)
              .help(QT_TRANSLATE_NOOP("wb::Params", "paper method: RANSAC line clustering threshold (seed 000: 10).")),
          Param::integer("paper_line_iterations")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Lines: line iterations"))
              .range(1, 1e7)
              .byDefault(1000)
              .help(QT_TRANSLATE_NOOP("wb::Params", "paper method: RANSAC line iterations per bar.")),
          radius.take("radius_mm", "paper_radius_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Lines: outlier radius"))
              .byDefault(2.5)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "paper method: radius outlier removal radius per bar (seed 000: 2.5).")),
          radius.take("min_neighbors", "paper_min_neighbors")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Lines: outlier neighbours"))
              .byDefault(12)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "paper method: radius outlier removal minimum neighbours (seed 000: 12).")),
      }};
  return d;
}

MeshWeldOptions meshWeldOptions(const json& p) {
  MeshWeldOptions o;
  o.spot_max_gap_mm = p["spot_max_gap_mm"].get<double>();
  o.large_gap_mm = p["large_gap_mm"].get<double>();
  o.arc_passes = p["arc_passes"].get<int>();
  o.large_gap_passes = p["large_gap_passes"].get<int>();
  return o;
}

namespace mesh_detail {

bool commonPerpendicular(const Vector3d& pa, const Vector3d& da, const Vector3d& pb, const Vector3d& db, double& ta,
                         double& tb) {
  // Seed 000 Eqs. 5-7: AB . MN = 0 and CD . NM = 0.
  const Vector3d w = pa - pb;
  const double aa = da.dot(da), ab = da.dot(db), bb = db.dot(db), aw = da.dot(w), bw = db.dot(w);
  const double den = aa * bb - ab * ab;
  if (den < 1e-10 * aa * bb) return false;
  ta = (ab * bw - bb * aw) / den;
  tb = (aa * bw - ab * aw) / den;
  return true;
}

void orderAndNumberBars(MeshResult& r) {
  std::vector<MeshBar*> upper, lower;
  for (auto& b : r.bars) (b.layer == "upper" ? upper : lower).push_back(&b);
  // Upper direction: a fixed, frame-based sign (scan x, else y) so that the
  // same scan always gives the same one; lower: (d_u x d_l) . up > 0.
  Vector3d du = Vector3d::Zero();
  for (auto* b : upper) du += b->direction.dot(upper.front()->direction) >= 0 ? b->direction : -b->direction;
  if (!upper.empty()) {
    du.normalize();
    const Vector3d ref = std::abs(du.x()) > 0.1 ? Vector3d::UnitX() : Vector3d::UnitY();
    if (du.dot(ref) < 0) du = -du;
    for (auto* b : upper)
      if (b->direction.dot(du) < 0) b->direction = -b->direction;
  }
  for (auto* b : lower)
    if (!upper.empty() && du.cross(b->direction).dot(r.up) < 0) b->direction = -b->direction;
  auto across = [&](std::vector<MeshBar*>& v) {
    if (v.empty()) return;
    const Vector3d side = r.up.cross(v.front()->direction);
    std::sort(v.begin(), v.end(), [&](MeshBar* a, MeshBar* b) { return a->point.dot(side) < b->point.dot(side); });
  };
  across(upper);
  across(lower);
  std::vector<MeshBar> ordered;
  std::map<int, int> old_to_new;
  for (auto* b : upper) ordered.push_back(*b);
  for (auto* b : lower) ordered.push_back(*b);
  for (std::size_t k = 0; k < ordered.size(); ++k) {
    old_to_new[ordered[k].id] = int(k);
    ordered[k].id = int(k);
  }
  for (auto& c : r.crossings) {
    c.upper = old_to_new.at(c.upper);
    c.lower = old_to_new.at(c.lower);
  }
  r.bars = std::move(ordered);
  std::sort(r.crossings.begin(), r.crossings.end(), [](const MeshCrossing& a, const MeshCrossing& b) {
    return a.upper != b.upper ? a.upper < b.upper : a.lower < b.lower;
  });
}

}  // namespace mesh_detail

using namespace mesh_detail;

void meshWeldPoints(MeshCrossing& c, const Vector3d& du, const Vector3d& dl, double ru, double rl,
                    const Vector3d& p_centre, double spot_max_gap_mm, double large_gap_mm, int large_gap_passes) {
  c.P = p_centre;
  c.E1 = c.P + ru * dl;
  c.F1 = c.P + rl * du;
  c.G1 = c.E1 + rl * du;
  c.H1 = c.E1 - rl * du;
  c.process = c.gap_mm < spot_max_gap_mm ? WeldProcess::Spot : WeldProcess::Arc;
  c.path.clear();
  if (c.process == WeldProcess::Spot) {
    c.passes = 1;
    c.path.push_back(c.E1);
    return;
  }
  if (c.gap_mm > large_gap_mm) c.passes = std::max(c.passes, large_gap_passes);
  // Pass 1: H1 -> E1 -> G1; pass 2 back G1 -> E1 -> H1; and so on.
  c.path.push_back(c.H1);
  for (int k = 0; k < c.passes; ++k) {
    c.path.push_back(c.E1);
    c.path.push_back(k % 2 == 0 ? c.G1 : c.H1);
  }
}

namespace {

// An even stride through `idx` giving at most `max` of them.
std::vector<int> strided(const std::vector<int>& idx, std::size_t max) {
  if (idx.size() <= max) return idx;
  std::vector<int> out;
  out.reserve(max);
  const double step = double(idx.size()) / double(max);
  for (std::size_t k = 0; k < max; ++k) out.push_back(idx[std::size_t(k * step)]);
  return out;
}

// Coordinates in the background plane (u, v) and the height along its normal.
struct PlaneFrame {
  Vector3d origin = Vector3d::Zero(), normal = Vector3d::UnitZ(), e1 = Vector3d::UnitX(), e2 = Vector3d::UnitY();
  void setNormal(const Vector3d& n) {
    normal = n.normalized();
    const Vector3d a = std::abs(normal.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
    e1 = normal.cross(a).normalized();
    e2 = normal.cross(e1);
  }
  Vector2d uv(const Vector3d& p) const { return {(p - origin).dot(e1), (p - origin).dot(e2)}; }
  Vector3d dir3(double theta) const { return std::cos(theta) * e1 + std::sin(theta) * e2; }
};

// A family of parallel bars seen from above: its direction in the plane and
// the strips (offset ranges across it) that hold one bar each.
// A strip holding (probably) one bar: offsets across the family, the
// half-height band grown (`lo`, `hi`), its core (where a block under the
// bar widens the band), and the peak.
struct Strip {
  double lo = 0, hi = 0, core_lo = 0, core_hi = 0, peak = 0;
};
struct Family {
  double theta = 0;  // radians in [0, pi)
  std::vector<Strip> strips;
};

double angleDistance(double a, double b) {  // between undirected directions, radians in [0, pi/2]
  double d = std::fmod(std::abs(a - b), M_PI);
  return std::min(d, M_PI - d);
}

// Sum of squared bin counts of the points' offsets across direction theta:
// largest when the points gather in narrow strips along theta (bars).
double radonScore(const std::vector<Vector2d>& q, double theta, double bin, double radius, std::vector<int>& hist) {
  const Vector2d n(-std::sin(theta), std::cos(theta));
  const int nb = int(2 * radius / bin) + 2;
  hist.assign(std::size_t(nb), 0);
  for (const auto& p : q) {
    const int b = int((n.dot(p) + radius) / bin);
    if (b >= 0 && b < nb) hist[std::size_t(b)]++;
  }
  double s = 0;
  for (int c : hist) s += double(c) * double(c);
  return s;
}

// The sharpest direction of the usable points (at least min_angle away from
// `avoid` when given), then its strips.
// The strips of the family running along theta (radians).
Family familyAt(double theta, const std::vector<Vector2d>& uv, const std::vector<int>& usable, std::size_t min_points,
                double max_diameter);

// Candidate bar directions of the usable points: the sharpest projections
// (local maxima of the Radon score, at least min_angle from `avoid` when
// given), best first, those within 80 % of the best's score, at most three,
// each refined to 0.05 deg and with its strips.
std::vector<Family> findFamilies(const std::vector<Vector2d>& uv, const std::vector<int>& usable,
                                 std::optional<double> avoid, double min_angle, std::size_t min_points,
                                 double max_diameter) {
  std::vector<Family> out;
  if (usable.size() < min_points) return out;
  const std::vector<int> sample = strided(usable, 20000);
  Vector2d c = Vector2d::Zero();
  for (int i : sample) c += uv[i];
  c /= double(sample.size());
  std::vector<Vector2d> q;
  q.reserve(sample.size());
  double radius = 1;
  for (int i : sample) {
    q.push_back(uv[i] - c);
    radius = std::max(radius, q.back().norm());
  }
  std::vector<int> hist;
  std::vector<double> score(360, -1);
  for (int k = 0; k < 360; ++k) {
    const double th = k * M_PI / 360;
    if (avoid && angleDistance(th, *avoid) < min_angle) continue;
    score[k] = radonScore(q, th, 1.0, radius, hist);
  }
  // Local maxima only: at the edge of the excluded range the score may
  // still be climbing the first direction's shoulder, which is no direction.
  std::vector<std::pair<double, int>> peaks;
  for (int k = 0; k < 360; ++k) {
    const double l = score[(k + 359) % 360], r = score[(k + 1) % 360];
    if (score[k] < 0 || l < 0 || r < 0 || score[k] < l || score[k] < r) continue;
    peaks.push_back({score[k], k});
  }
  std::sort(peaks.rbegin(), peaks.rend());
  for (std::size_t i = 0; i < peaks.size() && out.size() < 3; ++i) {
    if (peaks[i].first < 0.8 * peaks[0].first) break;
    const double coarse = peaks[i].second * M_PI / 360;
    double best = -1, best_theta = coarse;
    for (int k = -15; k <= 15; ++k) {
      const double th = coarse + k * 0.05 * M_PI / 180;
      if (avoid && angleDistance(th, *avoid) < min_angle) continue;
      const double s = radonScore(q, th, 0.5, radius, hist);
      if (s > best) best = s, best_theta = th;
    }
    out.push_back(familyAt(std::fmod(best_theta + M_PI, M_PI), uv, usable, min_points, max_diameter));
  }
  return out;
}

Family familyAt(double theta, const std::vector<Vector2d>& uv, const std::vector<int>& usable, std::size_t min_points,
                double max_diameter) {
  Family f;
  f.theta = theta;
  // Strips: peaks of the offset histogram of every usable point.
  const Vector2d n(-std::sin(f.theta), std::cos(f.theta));
  double lo = 1e300, hi = -1e300;
  std::vector<double> off(usable.size());
  for (std::size_t k = 0; k < usable.size(); ++k) {
    off[k] = n.dot(uv[usable[k]]);
    lo = std::min(lo, off[k]);
    hi = std::max(hi, off[k]);
  }
  const double bin = 0.5;
  const int nb = int((hi - lo) / bin) + 1;
  std::vector<double> h(std::size_t(nb), 0), hs(std::size_t(nb), 0);
  for (double o : off) h[std::min(nb - 1, int((o - lo) / bin))] += 1;
  const double kernel[5] = {1, 2, 3, 2, 1};
  for (int b = 0; b < nb; ++b) {
    double s = 0, w = 0;
    for (int k = -2; k <= 2; ++k)
      if (b + k >= 0 && b + k < nb) s += kernel[k + 2] * h[b + k], w += kernel[k + 2];
    hs[b] = s / w;
  }
  // Top-hat: bars crossing this direction lay a broad plateau under its
  // bars' narrow peaks; the morphological opening (wider than any bar) is
  // that plateau, and what stands above it are the bars.
  {
    const int half = std::max(2, int(std::ceil(0.75 * max_diameter / bin)));
    std::vector<double> er(static_cast<std::size_t>(nb)), op(static_cast<std::size_t>(nb));
    for (int b = 0; b < nb; ++b) {
      double m = hs[b];
      for (int k = std::max(0, b - half); k <= std::min(nb - 1, b + half); ++k) m = std::min(m, hs[k]);
      er[b] = m;
    }
    for (int b = 0; b < nb; ++b) {
      double m = er[b];
      for (int k = std::max(0, b - half); k <= std::min(nb - 1, b + half); ++k) m = std::max(m, er[k]);
      op[b] = m;
    }
    for (int b = 0; b < nb; ++b) hs[b] -= op[b];
  }
  std::vector<char> claimed(std::size_t(nb), 0);
  double first_peak = 0;
  for (int strip = 0; strip < 64; ++strip) {
    int m = -1;
    for (int b = 0; b < nb; ++b)
      if (!claimed[b] && (m < 0 || hs[b] > hs[m])) m = b;
    if (m < 0) break;
    if (strip == 0) first_peak = hs[m];
    if (hs[m] < 0.2 * first_peak || hs[m] <= 0) break;
    int l = m, r = m;
    while (l > 0 && !claimed[l - 1] && hs[l - 1] >= 0.5 * hs[m]) --l;
    while (r < nb - 1 && !claimed[r + 1] && hs[r + 1] >= 0.5 * hs[m]) ++r;
    const double width = (r - l + 1) * bin;
    if (width > max_diameter) {  // a plateau, not a bar
      for (int b = l; b <= r; ++b) claimed[b] = 1;
      continue;
    }
    const int grow = int(std::ceil((0.25 * width + 1.0) / bin));
    const int l2 = std::max(0, l - grow), r2 = std::min(nb - 1, r + grow);
    for (int b = l2; b <= r2; ++b) claimed[b] = 1;
    double count = 0;
    for (int b = l; b <= r; ++b) count += h[b];
    if (count < 0.25 * double(min_points)) continue;
    // A bar's profile across it is about a half-ellipse (0.66 r wide at
    // three quarters of its height); a block it rests on adds a pedestal
    // that widens the half-height band. The core: that radius, plus what a
    // tilted view may shift and a millimetre.
    int l75 = m, r75 = m;
    while (l75 > l && hs[l75 - 1] >= 0.75 * hs[m]) --l75;
    while (r75 < r && hs[r75 + 1] >= 0.75 * hs[m]) ++r75;
    const double r_est = 0.5 * (r75 - l75 + 1) * bin / 0.66, centre = lo + (0.5 * (l75 + r75) + 0.5) * bin;
    Strip st;
    st.lo = lo + l2 * bin;
    st.hi = lo + (r2 + 1) * bin;
    st.core_lo = std::max(st.lo, centre - 1.25 * r_est - 1.0);
    st.core_hi = std::min(st.hi, centre + 1.25 * r_est + 1.0);
    st.peak = lo + (m + 0.5) * bin;
    f.strips.push_back(st);
  }
  return f;
}

// Flat patches parallel to the background (the tops of the blocks the bars
// rest on, a fixture). In a grid of 1.5 mm cells over the plane, a cell is
// flat when along at least three of four lines through it (0, 45, 90 and
// 135 deg, about 4.5 mm each way) every cell is occupied at its height
// (within 0.35 mm), and along none of them it is a ridge (both ends lower
// by 0.12 mm or more). A bar's top is a ridge across the bar (a 40 mm bar
// drops 0.26 mm 3.2 mm to the side) and its flanks slope; the strip of a
// block top beside a bar, as narrow as 7 mm, is flat along the bar and
// along both diagonals. The flat region then grows into neighbouring cells
// at its seed's height. Returns a mask of the points on flat patches.
std::vector<char> flatPatches(const std::vector<Vector3d>& pts, const std::vector<Vector2d>& uv,
                              const PlaneFrame& frame, double band) {
  std::vector<char> flat(pts.size(), 0);
  if (pts.empty()) return flat;
  const double cell = 1.5, tol = 0.35, ridge = 0.12;
  const int arm = 3;
  Vector2d lo = uv[0], hi = uv[0];
  for (const auto& q : uv) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  const int nx = int((hi.x() - lo.x()) / cell) + 1, ny = int((hi.y() - lo.y()) / cell) + 1;
  if (double(nx) * ny > 4e7) return flat;  // a scan far larger than a mesh view: skip
  std::vector<double> sum(std::size_t(nx) * ny, 0), mn(sum.size(), 1e300), mx(sum.size(), -1e300);
  std::vector<int> cnt(sum.size(), 0), cell_of(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const int a = int((uv[i].x() - lo.x()) / cell), b = int((uv[i].y() - lo.y()) / cell);
    const int c = b * nx + a;
    cell_of[i] = c;
    const double h = (pts[i] - frame.origin).dot(frame.normal);
    sum[c] += h, cnt[c]++, mn[c] = std::min(mn[c], h), mx[c] = std::max(mx[c], h);
  }
  std::vector<double> mean(sum.size(), 0);
  std::vector<char> ok(sum.size(), 0);
  for (std::size_t c = 0; c < sum.size(); ++c)
    if (cnt[c] >= 3 && mx[c] - mn[c] <= band) ok[c] = 1, mean[c] = sum[c] / cnt[c];
  // Diagonal steps are 1.41 cells: two diagonal cells span about what three
  // straight ones do.
  const int steps[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  std::vector<char> is_flat(sum.size(), 0);
  std::vector<int> stack;
  for (int b = arm; b < ny - arm; ++b)
    for (int a = arm; a < nx - arm; ++a) {
      const int c = b * nx + a;
      if (!ok[c]) continue;
      int flat_lines = 0;
      bool is_ridge = false;
      for (int l = 0; l < 4 && !is_ridge; ++l) {
        const int reach = l < 2 ? arm : arm - 1;
        const int e1 = (b + reach * steps[l][1]) * nx + a + reach * steps[l][0];
        const int e2 = (b - reach * steps[l][1]) * nx + a - reach * steps[l][0];
        if (ok[e1] && ok[e2] && mean[e1] < mean[c] - ridge && mean[e2] < mean[c] - ridge) is_ridge = true;
        bool f = true;
        for (int k = -reach; k <= reach && f; ++k) {
          const int d = (b + k * steps[l][1]) * nx + a + k * steps[l][0];
          f = ok[d] && std::abs(mean[d] - mean[c]) <= tol;
        }
        flat_lines += f;
      }
      if (flat_lines >= 3 && !is_ridge) is_flat[c] = 1, stack.push_back(c);
    }
  // Grow at the seed's own height (not from neighbour to neighbour, which
  // would creep down a gentle slope such as a thick bar's top).
  std::vector<double> level(sum.size(), 0);
  for (int c : stack) level[c] = mean[c];
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    const int a = c % nx, b = c / nx;
    for (int db = -1; db <= 1; ++db)
      for (int da = -1; da <= 1; ++da) {
        if (a + da < 0 || a + da >= nx || b + db < 0 || b + db >= ny) continue;
        const int d = (b + db) * nx + a + da;
        if (is_flat[d] || !ok[d] || std::abs(mean[d] - level[c]) > tol) continue;
        is_flat[d] = 1;
        level[d] = level[c];
        stack.push_back(d);
      }
  }
  for (std::size_t i = 0; i < pts.size(); ++i) flat[i] = is_flat[cell_of[i]];
  return flat;
}

struct FittedBar {
  MeshBar bar;
  CylinderModel model;
  double t_min = 0, t_max = 0;
  Vector3d visible_side = Vector3d::Zero();  // mean radial offset of its points: towards the camera
  int family = 0;
  std::vector<int> members;  // candidate indices on the cylinder
  std::vector<int> strip;    // candidate indices of the strip it was fitted in
  double strip_width = 0;    // mm
  Vector3d hint = Vector3d::UnitX();
};

// One bar in a strip (radius fixed when radius > 0), if what the strip
// holds looks like a bar; the reason otherwise.
std::optional<FittedBar> fitBar(const std::vector<int>& idx, double strip_width, const Vector3d& hint,
                                const std::vector<Vector3d>& pts, const PlaneFrame& frame, bool view_known,
                                double radius, std::uint64_t seed, const json& p, std::string& why) {
  const std::size_t min_points = p["min_bar_points"].get<std::size_t>();
  if (idx.size() < min_points) {
    why = std::to_string(idx.size()) + " points";
    return std::nullopt;
  }
  std::vector<Vector3d> sp;
  sp.reserve(idx.size());
  for (int i : idx) sp.push_back(pts[i]);
  CylinderFitOptions o;
  o.radius = radius;
  o.tolerance_mm = p["fit_tolerance_mm"].get<double>();
  o.max_radius = std::max(1.0, std::min(0.75 * strip_width, 0.5 * p["max_bar_diameter_mm"].get<double>()));
  o.seed = seed;
  if (view_known) o.view = frame.normal;
  const CylinderFit fit = fitCylinder(sp, hint, o);
  if (!fit.ok) {
    why = "no cylinder";
    return std::nullopt;
  }
  const double diameter = 2 * fit.model.radius;
  const double length = fit.t_max - fit.t_min;
  const double min_len = std::max(p["min_bar_length_mm"].get<double>(), 3 * diameter);
  const double tilt = std::acos(std::min(1.0, std::abs(fit.model.direction.dot(hint)))) * 180 / M_PI;
  // Points scattered evenly through the band (RMS tol / sqrt 3) are
  // clutter a cylinder happens to cross, not a bar's surface (RMS ~ noise).
  const bool clutter = fit.rms_mm > 0.45 * o.tolerance_mm;
  if (fit.inliers.size() < min_points || length < min_len || fit.arc_span_deg < 60 || tilt > 15 || fit.coverage < 0.5 ||
      clutter) {
    why = std::to_string(fit.inliers.size()) + " points, length " + formatNumber(length) + " mm, covered " +
          formatNumber(std::round(100 * fit.coverage)) + "%, arc " + formatNumber(fit.arc_span_deg) +
          " deg, diameter " + formatNumber(diameter) + " mm, rms " + formatNumber(fit.rms_mm) + " mm";
    return std::nullopt;
  }
  FittedBar b;
  b.model = fit.model;
  b.t_min = fit.t_min;
  b.t_max = fit.t_max;
  b.bar.point = fit.model.point;
  b.bar.direction = fit.model.direction;
  b.bar.fitted_diameter_mm = diameter;
  b.bar.diameter_mm = diameter;
  b.bar.length_mm = length;
  b.bar.points = fit.inliers.size();
  b.bar.rms_mm = fit.rms_mm;
  for (int k : fit.inliers) {
    b.members.push_back(idx[k]);
    const Vector3d w = sp[k] - fit.model.point;
    b.visible_side += w - w.dot(fit.model.direction) * fit.model.direction;
  }
  b.visible_side /= double(fit.inliers.size());
  b.strip = idx;
  b.strip_width = strip_width;
  b.hint = hint;
  return b;
}

// Fits one bar in each strip of a family; keeps the ones that look like
// bars. Each strip is tried whole, then its core; strips that still fail
// are tried once more around their peak with the radius of the bars found.
std::vector<FittedBar> fitFamily(const Family& f, int family_id, const std::vector<Vector3d>& pts,
                                 const std::vector<Vector2d>& uv, const PlaneFrame& frame, bool view_known,
                                 const json& p, std::vector<std::string>& rejected, Progress& progress) {
  std::vector<FittedBar> out;
  const Vector2d n(-std::sin(f.theta), std::cos(f.theta));
  const Vector3d hint = frame.dir3(f.theta);
  std::vector<double> off(uv.size());
  for (std::size_t i = 0; i < uv.size(); ++i) off[i] = n.dot(uv[i]);
  auto within = [&](double lo, double hi) {
    std::vector<int> idx;
    for (std::size_t i = 0; i < uv.size(); ++i)
      if (off[i] >= lo && off[i] <= hi) idx.push_back(int(i));
    return idx;
  };
  std::uint64_t attempt = 0;
  auto tryRange = [&](double lo, double hi, double radius, std::string& why) {
    const std::uint64_t seed =
        p["seed"].get<std::uint64_t>() + (++attempt) * 7919u + std::uint64_t(family_id) * 104729u;
    auto b = fitBar(within(lo, hi), hi - lo, hint, pts, frame, view_known, radius, seed, p, why);
    if (b) b->family = family_id;
    return b;
  };
  std::vector<std::pair<const Strip*, std::string>> failed;
  for (const auto& st : f.strips) {
    progress.checkCancelled();
    std::string why, why_core;
    auto b = tryRange(st.lo, st.hi, 0, why);
    if (!b && st.core_hi - st.core_lo < 0.9 * (st.hi - st.lo)) b = tryRange(st.core_lo, st.core_hi, 0, why_core);
    if (b) {
      out.push_back(std::move(*b));
    } else {
      failed.push_back({&st, "strip at " + formatNumber(st.peak) + " mm: " + why +
                                 (why_core.empty() ? "" : "; its core: " + why_core)});
    }
  }
  if (!out.empty()) {
    std::vector<double> radii;
    for (const auto& b : out) radii.push_back(b.model.radius);
    std::sort(radii.begin(), radii.end());
    const double rf = radii[radii.size() / 2];
    for (auto& [st, why] : failed) {
      std::string why2;
      auto b = tryRange(st->peak - rf - 2, st->peak + rf + 2, 0, why2);
      if (b && std::abs(b->model.radius - rf) < 0.25 * rf)
        out.push_back(std::move(*b));
      else
        rejected.push_back(why + "; around its peak: " + (b ? "diameter " + formatNumber(b->bar.diameter_mm) : why2));
    }
  } else {
    // No bar yet to take a radius from: a few widths around each peak, the
    // best-fitting valid one (other bars crossing under a bar can widen its
    // strip far beyond the bar).
    for (auto& [st, why] : failed) {
      std::optional<FittedBar> best;
      for (double w : {6.0, 10.0, 15.0}) {
        std::string why2;
        auto b = tryRange(st->peak - w, st->peak + w, 0, why2);
        if (b && b->model.radius < w && (!best || b->bar.rms_mm < best->bar.rms_mm)) best = std::move(b);
      }
      if (best)
        out.push_back(std::move(*best));
      else
        rejected.push_back(why);
    }
  }
  // Two bars of one layer cannot overlap: where two cylinders do (the same
  // bar found twice, or a ghost fitted to a bar's flank and strays beside
  // it), the better-supported one stays.
  std::sort(out.begin(), out.end(), [](const FittedBar& a, const FittedBar& b) { return a.bar.points > b.bar.points; });
  std::vector<FittedBar> unique;
  for (auto& b : out) {
    bool overlaps = false;
    for (const auto& u : unique) {
      const Vector3d w = b.model.point - u.model.point;
      const double dist = (w - w.dot(u.model.direction) * u.model.direction).norm();
      if (dist < b.model.radius + u.model.radius) overlaps = true;
    }
    if (overlaps)
      rejected.push_back("bar of " + std::to_string(b.bar.points) + " points overlaps a better-supported one");
    else
      unique.push_back(std::move(b));
  }
  return unique;
}

MeshResult planMeshDefault(const Cloud& cloud, const json& p, Progress& progress) {
  const auto t_start = std::chrono::steady_clock::now();
  MeshResult r;
  r.method = "default";
  const std::string& src = cloud.source.empty() ? std::string("scan") : cloud.source;
  const double bg_dist = p["background_distance_mm"].get<double>();
  const double max_h = p["max_height_mm"].get<double>();
  const std::size_t min_points = p["min_bar_points"].get<std::size_t>();
  const double d_upper = p["upper_diameter_mm"].get<double>(), d_lower = p["lower_diameter_mm"].get<double>();
  if (cloud.size() < min_points)
    throwInput(src, "mesh: no bars found: the scan has only " + std::to_string(cloud.size()) + " points");

  // 1. The background plane (the table), if there is one.
  progress.setStep("background plane");
  auto t0 = std::chrono::steady_clock::now();
  PlaneFitOptions po;
  po.distance_mm = bg_dist;
  po.max_iterations = 1000;
  po.seed = p["seed"].get<std::uint64_t>();
  const PlaneFit plane = fitPlaneFast(InputPoints(cloud), po, progress);
  r.diagnostics["ms_plane_fit"] = msSince(t0);
  const auto& cp = *cloud.points;
  PlaneFrame frame;
  bool background = false;
  if (plane.inliers >= std::max<std::size_t>(100, cloud.size() / 20)) {
    Eigen::Vector4d pl = plane.plane;
    std::size_t above = 0, below = 0;
    std::vector<Vector2d> in_uv;
    frame.setNormal(pl.head<3>());
    frame.origin = -pl(3) * frame.normal;
    const std::size_t stride = std::max<std::size_t>(1, cloud.size() / 200000);
    for (std::size_t i = 0; i < cloud.size(); i += stride) {
      const Vector3d x = cp[i].getVector3fMap().cast<double>();
      const double h = (x - frame.origin).dot(frame.normal);
      if (h > bg_dist)
        ++above;
      else if (h < -bg_dist)
        ++below;
      else
        in_uv.push_back(frame.uv(x));
    }
    // A table fills its outline; a plane through the tops of parallel bars
    // (no table in view) is a few thin strips of it.
    std::vector<double> us, vs;
    us.reserve(in_uv.size());
    vs.reserve(in_uv.size());
    for (const auto& q : in_uv) us.push_back(q.x()), vs.push_back(q.y());
    double fill = 0;
    if (us.size() > 100) {
      auto percentile = [](std::vector<double>& v, double f) {
        auto it = v.begin() + std::ptrdiff_t(f * double(v.size() - 1));
        std::nth_element(v.begin(), it, v.end());
        return *it;
      };
      const double u0 = percentile(us, 0.01), u1 = percentile(us, 0.99);
      const double v0 = percentile(vs, 0.01), v1 = percentile(vs, 0.99);
      const double cell = std::max({2.0, (u1 - u0) / 200, (v1 - v0) / 200});
      const int nu = int((u1 - u0) / cell) + 1, nv = int((v1 - v0) / cell) + 1;
      std::vector<char> occ(std::size_t(nu) * std::size_t(nv), 0);
      for (const auto& q : in_uv) {
        const int a = int((q.x() - u0) / cell), b = int((q.y() - v0) / cell);
        if (a >= 0 && a < nu && b >= 0 && b < nv) occ[std::size_t(b) * nu + a] = 1;
      }
      fill = double(std::count(occ.begin(), occ.end(), 1)) / double(occ.size());
    }
    r.diagnostics["background_fill"] = fill;
    if (fill >= 0.3) {
      background = true;
      if (below > above) {  // the bars lie on the camera's side of the table
        frame.setNormal(-frame.normal);
        pl = -pl;
      }
      r.background_plane =
          Eigen::Vector4d(frame.normal.x(), frame.normal.y(), frame.normal.z(), -frame.normal.dot(frame.origin));
    }
  }
  std::vector<Vector3d> pts;
  if (background) {
    for (const auto& q : cp) {
      const Vector3d x = q.getVector3fMap().cast<double>();
      const double h = (x - frame.origin).dot(frame.normal);
      if (h > bg_dist && h <= max_h) pts.push_back(x);
    }
  } else {
    // No table: the mesh's own plane (smallest spread), its side decided by the bars below.
    Vector3d mean = Vector3d::Zero();
    for (const auto& q : cp) mean += q.getVector3fMap().cast<double>();
    mean /= double(cloud.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& q : cp) {
      const Vector3d w = q.getVector3fMap().cast<double>() - mean;
      cov += w * w.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    frame.setNormal(es.eigenvectors().col(0));
    frame.origin = mean;
    for (const auto& q : cp) pts.push_back(q.getVector3fMap().cast<double>());
  }
  r.diagnostics["background"] = background;
  r.diagnostics["candidate_points"] = pts.size();
  r.diagnostics["ms_background"] = msSince(t0);
  if (pts.size() < min_points)
    throwInput(src, "mesh: no bars found: only " + std::to_string(pts.size()) +
                        " points lie above the background plane (at least " + std::to_string(min_points) +
                        " needed for one bar)");
  progress.setProgress(0.2);

  // 2. The two bar directions and their strips, then a cylinder per strip.
  progress.setStep("bars");
  t0 = std::chrono::steady_clock::now();
  std::vector<Vector2d> uv(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) uv[i] = frame.uv(pts[i]);
  {
    const std::vector<char> flat = flatPatches(pts, uv, frame, 4 * p["fit_tolerance_mm"].get<double>());

    std::size_t keep = 0;
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (!flat[i]) pts[keep] = pts[i], uv[keep] = uv[i], ++keep;
    r.diagnostics["flat_patch_points"] = pts.size() - keep;
    pts.resize(keep);
    uv.resize(keep);
  }
  std::vector<int> usable(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) usable[i] = int(i);
  const double min_angle = p["min_crossing_angle_deg"].get<double>() * M_PI / 180;
  std::vector<std::string> rejected;
  std::vector<FittedBar> bars;
  const double max_d = p["max_bar_diameter_mm"].get<double>();
  // Of the candidate directions, the one whose bars hold the most points.
  auto bestFamily = [&](std::vector<Family> candidates, int id, std::vector<FittedBar>& bars) -> std::optional<Family> {
    std::optional<Family> chosen;
    std::size_t most = 0;
    std::vector<std::string> why;
    for (auto& f : candidates) {
      std::vector<std::string> rej;
      std::vector<FittedBar> b = fitFamily(f, id, pts, uv, frame, background, p, rej, progress);
      std::size_t n = 0;
      for (const auto& x : b) n += x.bar.points;
      if (!chosen || n > most) {
        chosen = f, most = n, bars = std::move(b), why = std::move(rej);
      }
    }
    rejected.insert(rejected.end(), why.begin(), why.end());
    return chosen;
  };
  std::vector<FittedBar> fam1, fam2;
  std::optional<Family> f1 = bestFamily(findFamilies(uv, usable, std::nullopt, min_angle, min_points, max_d), 0, fam1);
  std::optional<Family> f2;
  if (f1) {
    // The second direction from what the first family's bars leave: all
    // points near them, their far sides and strays too.
    std::vector<char> used(pts.size(), 0);
    for (const auto& b : fam1)
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const Vector3d w = pts[i] - b.model.point;
        const double t = w.dot(b.model.direction);
        if (t >= b.t_min - 1 && t <= b.t_max + 1 && (w - t * b.model.direction).norm() <= b.model.radius + 1)
          used[i] = 1;
      }
    std::vector<int> rest;
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (!used[i]) rest.push_back(int(i));
    f2 = bestFamily(findFamilies(uv, rest, f1->theta, min_angle, min_points, max_d), 1, fam2);
  }
  r.diagnostics["ms_bars"] = msSince(t0);
  {
    json fams = json::array();
    if (f1)
      fams.push_back({{"direction_deg", f1->theta * 180 / M_PI}, {"strips", f1->strips.size()}, {"bars", fam1.size()}});
    if (f2)
      fams.push_back({{"direction_deg", f2->theta * 180 / M_PI}, {"strips", f2->strips.size()}, {"bars", fam2.size()}});
    r.diagnostics["directions"] = fams;
  }
  progress.setProgress(0.7);
  if (!rejected.empty()) r.diagnostics["rejected_strips"] = rejected;
  if (fam1.empty() && fam2.empty())
    throwInput(src, "mesh: no bars found: nothing above the background plane is a round bar at least " +
                        formatNumber(p["min_bar_length_mm"].get<double>()) + " mm long with " +
                        std::to_string(min_points) + " points");
  if (fam1.empty() || fam2.empty()) {
    const auto& one = fam1.empty() ? fam2 : fam1;
    double hmin = 1e300, hmax = -1e300, rmax = 0;
    for (const auto& b : one) {
      const double h = (b.model.point - frame.origin).dot(frame.normal);
      hmin = std::min(hmin, h), hmax = std::max(hmax, h), rmax = std::max(rmax, b.model.radius);
    }
    const std::string count = std::to_string(one.size()) + " bar" + (one.size() == 1 ? "" : "s");
    if (hmax - hmin < rmax)
      throwInput(src, "mesh: only one layer of bars found (" + count +
                          ", all parallel and at one height): no crossing to weld");
    throwInput(src, "mesh: the bars are all parallel (" + count +
                        " in one direction, at different heights): no crossing to weld");
  }

  // 3. Up (towards the camera): the visible side of the bars; the table's
  // normal when there is one, checked against it.
  Vector3d vis = Vector3d::Zero();
  for (const auto* fam : {&fam1, &fam2})
    for (const auto& b : *fam) vis += b.visible_side;
  r.up = frame.normal;
  if (vis.dot(r.up) < 0) {
    if (background) r.warnings.push_back("the bars' visible side faces away from the table's normal; using the bars");
    r.up = -r.up;
  }

  // 4. Which family is on top: the sign of MN at the crossings.
  auto crosses = [](const FittedBar& a, const FittedBar& b, double& ta, double& tb) {
    if (!commonPerpendicular(a.model.point, a.model.direction, b.model.point, b.model.direction, ta, tb)) return false;
    // The lower bar hides under the upper one (and beyond its shadow) at the
    // crossing, so its points may stop short of the foot.
    const double ma = b.model.radius + 6, mb = a.model.radius + 6;
    return ta >= a.t_min - ma && ta <= a.t_max + ma && tb >= b.t_min - mb && tb <= b.t_max + mb;
  };
  double vote = 0;
  int crossing_pairs = 0;
  for (const auto& a : fam1)
    for (const auto& b : fam2) {
      double ta, tb;
      if (!crosses(a, b, ta, tb)) continue;
      ++crossing_pairs;
      const Vector3d M = a.model.point + ta * a.model.direction, N = b.model.point + tb * b.model.direction;
      vote += (M - N).dot(r.up) > 0 ? 1 : -1;
    }
  if (crossing_pairs == 0)
    throwInput(src, "mesh: found " + std::to_string(fam1.size()) + " and " + std::to_string(fam2.size()) +
                        " bars in two directions, but none of them cross within their extents: no crossing to weld");
  const bool first_on_top = vote >= 0;
  std::vector<FittedBar>& ups = first_on_top ? fam1 : fam2;
  std::vector<FittedBar>& lows = first_on_top ? fam2 : fam1;
  if (std::abs(vote) < crossing_pairs)
    r.warnings.push_back("the layers are not consistent: some crossings have the other family on top");

  // 5. The diameters. Given ones fix the radius: every bar is fitted again
  // from its strip with its layer's. Fitted ones are checked: a bar whose
  // RMS is far above the scan's typical one has converged on something
  // else (a support's edge beside it) and is fitted again with its
  // layer's diameter (the well-fitted bars' median), or dropped.
  {
    std::vector<double> all_rms;
    for (const auto* fam : {&ups, &lows})
      for (const auto& b : *fam) all_rms.push_back(b.bar.rms_mm);
    std::nth_element(all_rms.begin(), all_rms.begin() + all_rms.size() / 2, all_rms.end());
    const double rms_ref = all_rms[all_rms.size() / 2];
    int refits = 0;
    for (auto* fam : {&ups, &lows}) {
      const std::string layer = fam == &ups ? "upper" : "lower";
      const double given = fam == &ups ? d_upper : d_lower;
      std::vector<double> good_r;
      for (const auto& b : *fam)
        if (b.bar.rms_mm <= 1.8 * rms_ref) good_r.push_back(b.model.radius);
      std::sort(good_r.begin(), good_r.end());
      const double layer_r = given > 0 ? 0.5 * given : good_r.empty() ? 0 : good_r[good_r.size() / 2];
      std::vector<FittedBar> kept;
      for (auto& b : *fam) {
        const bool suspect = b.bar.rms_mm > 1.8 * rms_ref;
        if (given <= 0 && !suspect) {
          kept.push_back(std::move(b));
          continue;
        }
        std::string why = "no diameter to fit it with";
        std::optional<FittedBar> f;
        if (layer_r > 0)
          f = fitBar(b.strip, b.strip_width, b.hint, pts, frame, background, layer_r,
                     p["seed"].get<std::uint64_t>() + 31u * std::uint64_t(++refits), p, why);
        if (f && (given > 0 || f->bar.rms_mm <= 1.5 * rms_ref)) {
          f->family = b.family;
          f->bar.fitted_diameter_mm = b.bar.fitted_diameter_mm;
          if (given <= 0)
            r.warnings.push_back("a " + layer + " bar fitted poorly (RMS " + formatNumber(b.bar.rms_mm) +
                                 " mm); fitted again with its layer's diameter " + formatNumber(2 * layer_r) + " mm");
          kept.push_back(std::move(*f));
        } else {
          r.warnings.push_back("a " + layer + " bar of " + std::to_string(b.bar.points) +
                               " points was dropped: " + (f ? "RMS " + formatNumber(f->bar.rms_mm) + " mm" : why));
        }
      }
      *fam = std::move(kept);
    }
    if (ups.empty() || lows.empty())
      throwInput(src, "mesh: the bars of one layer do not fit round bars" +
                          std::string(d_upper > 0 || d_lower > 0 ? " of the given diameter" : "") +
                          ": no crossing to weld (" + (r.warnings.empty() ? "" : r.warnings.back()) + ")");
  }

  // 6. Bars and crossings.
  int id = 0;
  for (auto& b : ups) b.bar.layer = "upper", b.bar.id = id++;
  for (auto& b : lows) b.bar.layer = "lower", b.bar.id = id++;
  for (const auto& b : ups) r.bars.push_back(b.bar);
  for (const auto& b : lows) r.bars.push_back(b.bar);
  // Directions as the result reports them (the weld points depend on their signs).
  orderAndNumberBars(r);
  {
    // orderAndNumberBars renumbered; find each fitted bar's final entry by its axis point.
    for (auto* fam : {&ups, &lows})
      for (auto& b : *fam)
        for (const auto& rb : r.bars)
          if ((rb.point - b.bar.point).norm() < 1e-9) b.bar.id = rb.id, b.bar.direction = rb.direction;
  }
  const MeshWeldOptions wo = meshWeldOptions(p);
  for (const auto& a : ups)
    for (const auto& b : lows) {
      double ta, tb;
      if (!crosses(a, b, ta, tb)) continue;
      MeshCrossing c;
      c.upper = a.bar.id;
      c.lower = b.bar.id;
      c.M = a.model.point + ta * a.model.direction;
      c.N = b.model.point + tb * b.model.direction;
      const double ru = 0.5 * a.bar.diameter_mm, rl = 0.5 * b.bar.diameter_mm;
      const Vector3d mn = c.M - c.N;
      const double dist = mn.norm();
      const Vector3d m = dist > 1e-12 ? Vector3d(mn / dist) : r.up;
      c.gap_mm = dist - ru - rl;
      if ((c.M - c.N).dot(r.up) < 0)
        r.warnings.push_back("crossing of bars " + std::to_string(c.upper) + " and " + std::to_string(c.lower) +
                             ": the upper bar is below the lower one here");
      if (c.gap_mm < 0)
        r.warnings.push_back("crossing of bars " + std::to_string(c.upper) + " and " + std::to_string(c.lower) +
                             ": the bars overlap by " + formatNumber(-c.gap_mm) + " mm (diameters too large?)");
      c.passes = wo.arc_passes;
      meshWeldPoints(c, a.bar.direction, b.bar.direction, ru, rl, c.N + (rl + 0.5 * c.gap_mm) * m, wo.spot_max_gap_mm,
                     wo.large_gap_mm, wo.large_gap_passes);
      r.crossings.push_back(c);
    }
  std::sort(r.crossings.begin(), r.crossings.end(), [](const MeshCrossing& a, const MeshCrossing& b) {
    return a.upper != b.upper ? a.upper < b.upper : a.lower < b.lower;
  });
  r.diagnostics["ms_total"] = msSince(t_start);
  progress.setProgress(1.0);
  return r;
}

json jv(const Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

// In a steel mesh the upper bars rest on the lower ones: a weld bead bridges
// a gap of a few millimetres, never one wider than the thinner bar. Strips of
// plates and edges that fit as "bars" (a T-joint's plates do) cross with gaps
// of tens of millimetres; when no crossing is bridgeable the scan is not a
// mesh, and planning welds on it would be a silent wrong answer.
constexpr double kMinBarPointFraction = 0.2;

void rejectIfNotAMesh(MeshResult& r, const Cloud& cloud, const json& p) {
  const std::string& source = cloud.source;
  // A steel mesh is bars over a table (or bars alone): the bars hold most of
  // what stands above the background. A T-joint's plates, a box or a fixture
  // are large surfaces of which a few strips or edges fit as "bars"; planning
  // welds on them would be a silent wrong answer (issue 20 §1).
  {
    const double bg_dist = p["background_distance_mm"].get<double>(), max_h = p["max_height_mm"].get<double>();
    std::size_t above = 0, on_bars = 0;
    for (const auto& q : *cloud.points) {
      if (r.background_plane) {
        const double h =
            r.background_plane->head<3>().dot(q.getVector3fMap().cast<double>()) + (*r.background_plane)(3);
        if (h <= bg_dist || h > max_h) continue;
      }
      ++above;
    }
    for (const auto& b : r.bars) on_bars += b.points;
    const double fraction = above > 0 ? double(on_bars) / double(above) : 0.0;
    r.diagnostics["bar_point_fraction"] = fraction;
    // Meshes give 0.4-0.7 (the rest: support blocks, outliers), a T-joint
    // 0.04 with the default method.
    if (fraction < kMinBarPointFraction)
      throwInput(source,
                 "mesh: not a steel mesh: the " + std::to_string(r.bars.size()) + " bar-like strips found hold " +
                     formatNumber(std::round(1000 * fraction) / 10) + " % of the " + std::to_string(above) +
                     " points " + (r.background_plane ? "above the background plane" : "of the scan") + " (at least " +
                     formatNumber(100 * kMinBarPointFraction) + " % in a mesh); the rest is other surfaces (plates?)");
  }
  const auto diameter = [&r](int id) {
    for (const auto& b : r.bars)
      if (b.id == id) return b.diameter_mm;
    return 0.0;
  };
  double smallestExcess = std::numeric_limits<double>::infinity(), gapThere = 0, thinnerThere = 0;
  for (const auto& c : r.crossings) {
    const double thinner = std::min(diameter(c.upper), diameter(c.lower));
    if (c.gap_mm - thinner < smallestExcess) {
      smallestExcess = c.gap_mm - thinner;
      gapThere = c.gap_mm;
      thinnerThere = thinner;
    }
    if (c.gap_mm > thinner)
      r.warnings.push_back("crossing of bars " + std::to_string(c.upper) + " and " + std::to_string(c.lower) +
                           ": the gap, " + formatNumber(c.gap_mm) + " mm, is wider than the thinner bar (" +
                           formatNumber(thinner) + " mm); the bars do not rest on each other there");
  }
  if (!r.crossings.empty() && smallestExcess > 0)
    throwInput(source, "mesh: not a steel mesh: the " + std::to_string(r.bars.size()) +
                           " bar-like strips found do not rest on each other (the smallest gap, " +
                           formatNumber(gapThere) + " mm, is wider than the thinner bar, " +
                           formatNumber(thinnerThere) + " mm)");
}

}  // namespace

MeshResult planMesh(const Cloud& cloud, const json& params, Progress& progress) {
  const json p = validateParams(meshPlannerDecl(), params.is_null() ? json::object() : params, "mesh");
  const auto t0 = std::chrono::steady_clock::now();
  MeshResult r = p["method"].get<std::string>() == "paper" ? planMeshPaper(cloud, p, progress)
                                                           : planMeshDefault(cloud, p, progress);
  r.diagnostics["ms_total"] = msSince(t0);
  rejectIfNotAMesh(r, cloud, p);
  return r;
}

json meshResultToJson(const MeshResult& r) {
  json bars = json::array();
  for (const auto& b : r.bars) {
    json j = {{"id", b.id},
              {"layer", b.layer},
              {"point", jv(b.point)},
              {"direction", jv(b.direction)},
              {"diameter_mm", b.diameter_mm},
              {"length_mm", b.length_mm},
              {"points", b.points},
              {"rms_mm", b.rms_mm}};
    if (b.fitted_diameter_mm > 0) j["fitted_diameter_mm"] = b.fitted_diameter_mm;
    bars.push_back(std::move(j));
  }
  json crossings = json::array();
  for (const auto& c : r.crossings) {
    json path = json::array();
    for (const auto& q : c.path) path.push_back(jv(q));
    crossings.push_back({{"upper", c.upper},
                         {"lower", c.lower},
                         {"gap_mm", c.gap_mm},
                         {"process", weldProcessName(c.process)},
                         {"M", jv(c.M)},
                         {"N", jv(c.N)},
                         {"P", jv(c.P)},
                         {"E1", jv(c.E1)},
                         {"F1", jv(c.F1)},
                         {"G1", jv(c.G1)},
                         {"H1", jv(c.H1)},
                         {"passes", c.passes},
                         {"path", std::move(path)}});
  }
  json j = {
      {"method", r.method},     {"bars", std::move(bars)},      {"crossings", std::move(crossings)}, {"up", jv(r.up)},
      {"warnings", r.warnings}, {"diagnostics", r.diagnostics}, {"background_plane", nullptr}};
  if (r.background_plane) {
    const auto& pl = *r.background_plane;
    j["background_plane"] = {pl(0), pl(1), pl(2), pl(3)};
  }
  return j;
}

Plan meshPlan(const MeshResult& r, const json& params, const PlanFrame& frame) {
  const json p = validateParams(meshPlannerDecl(), params.is_null() ? json::object() : params, "mesh");
  const double tilt = p["torch_tilt_deg"].get<double>() * M_PI / 180;
  Plan plan;
  plan.frame_name = kCameraFrameName;  // the scan's frame; placed below
  plan.tool_name = "torch";
  std::map<int, const MeshBar*> bars;
  for (const auto& b : r.bars) bars[b.id] = &b;
  for (std::size_t k = 0; k < r.crossings.size(); ++k) {
    const MeshCrossing& c = r.crossings[k];
    const Vector3d du = bars.at(c.upper)->direction, dl = bars.at(c.lower)->direction;
    // The torch comes from above, leaning away from the upper bar towards
    // the side E1 lies on (+d_l), tool X along the upper bar (the travel).
    Vector3d side = dl - dl.dot(r.up) * r.up;
    side = side.norm() > 1e-9 ? side.normalized() : r.up.unitOrthogonal();
    const Vector3d z = -(std::cos(tilt) * r.up + std::sin(tilt) * side).normalized();
    Vector3d x = du - du.dot(z) * z;
    x = x.norm() > 1e-9 ? x.normalized() : z.unitOrthogonal();
    Eigen::Matrix3d R;
    R.col(0) = x;
    R.col(1) = z.cross(x);
    R.col(2) = z;
    const Eigen::Quaterniond q(R);
    PlanWeld w;
    w.id = "crossing_" + std::to_string(k + 1) + "_bars_" + std::to_string(c.upper) + "_" + std::to_string(c.lower);
    w.process = c.process;
    for (const auto& pt : c.path) {
      PlanPose pose;
      pose.p = pt;
      pose.q = q.normalized();
      w.poses.push_back(pose);
    }
    if (c.process == WeldProcess::Arc) w.speed_mm_s = p["arc_speed_mm_s"].get<double>();
    plan.welds.push_back(std::move(w));
  }
  return placePlan(plan, frame);
}

}  // namespace wb
