// Steel mesh of round bars (seed 000 §3-4): an upper layer crossing a lower
// layer, lower bars on support blocks above a table.
//
// The welding points of seed 000 Figs. 21-22, in 3-D. The paper fits lines AB
// (the upper bar) and CD (the lower bar) and takes their common perpendicular
// MN (M on AB, N on CD). Here the lines are the bars' true axes, so M and N
// are the feet of the common perpendicular of the two axes, and
//   gap   = |MN| - r_upper - r_lower            (the paper's D_FN = D_MN - d_up,
//           whose lines lie on the bars' upper surfaces, is the same number)
//   P     = centre of the gap on MN: the midpoint between the lower bar's
//           surface N + r_lower*m and the upper bar's surface M - r_upper*m,
//           m = unit(N -> M)             (Eq. 11: l_P = (d_up + D_FN/2)/D_MN)
//   E1    = P + r_upper * d_lower         (P moved along NC, i.e. along the
//           lower bar, by the upper bar's radius: beside the upper bar)
//   F1    = P + r_lower * d_upper         (P moved along MB, i.e. along the
//           upper bar, by the lower bar's radius: above the lower bar's edge)
//   G1    = P + r_upper * d_lower + r_lower * d_upper      (E1 moved like F1, Eq. 17)
//   H1    = P + r_upper * d_lower - r_lower * d_upper      (the other end: Table 7
//           has E1 halfway between H1 and G1, |G1 H1| = the lower diameter)
// where d_upper and d_lower are the bars' directions as given in `bars` (the
// paper's B and C are the ends those directions point to). Arc welding runs
// H1 -> E1 -> G1 along the upper bar's side, across the lower bar.
#include <algorithm>
#include <cmath>

#include "algorithms/core/error.h"
#include "algorithms/simulation/sim_shapes.h"

namespace wb::sim {

std::vector<ParamDecl> meshParams() {
  return {
      Param::integer("upper_bars")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Upper bars"))
          .range(1, 20)
          .byDefault(2)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Number of bars in the upper layer.")),
      Param::integer("lower_bars")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Lower bars"))
          .range(1, 20)
          .byDefault(2)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Number of bars in the lower layer.")),
      Param::real("upper_diameter_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Upper bar diameter"))
          .unit("mm")
          .range(1, 100)
          .step(0.5)
          .byDefault(10)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Diameter of the upper bars.")),
      Param::real("lower_diameter_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Lower bar diameter"))
          .unit("mm")
          .range(1, 100)
          .step(0.5)
          .byDefault(12)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Diameter of the lower bars.")),
      Param::real("upper_spacing_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Upper bar spacing"))
          .unit("mm")
          .range(5, 1000)
          .step(5)
          .byDefault(70)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Distance between neighbouring upper bars.")),
      Param::real("lower_spacing_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Lower bar spacing"))
          .unit("mm")
          .range(5, 1000)
          .step(5)
          .byDefault(70)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Distance between neighbouring lower bars.")),
      Param::real("overhang_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Overhang"))
          .unit("mm")
          .range(0, 1000)
          .step(5)
          .byDefault(40)
          .help(QT_TRANSLATE_NOOP("wb::Params", "How far each bar reaches beyond its outermost crossing.")),
      Param::real("crossing_angle_deg")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Crossing angle"))
          .unit("deg")
          .range(30, 150)
          .step(1)
          .byDefault(90)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Angle between the upper and the lower bars, seen from above.")),
      Param::text("gaps_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Gaps"))
          .unit("mm")
          .byDefault("")
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Gap at each crossing, comma-separated, upper bar by upper bar (for each upper bar "
                                  "its gaps over the lower bars in order); they must change linearly along an upper "
                                  "bar. Empty = chosen from the seed, some under 2 mm and some over.")),
      Param::real("support_size_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Support block size"))
          .unit("mm")
          .range(1, 500)
          .step(5)
          .byDefault(30)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Side of the square support blocks under both ends of every lower bar (their "
                                  "height is table_gap_mm).")),
  };
}

namespace {

struct Line {
  Vector3d p, d;
};

// Feet of the common perpendicular of two non-parallel lines (seed 000 Eqs. 5-7).
void commonPerpendicular(const Line& a, const Line& b, Vector3d& on_a, Vector3d& on_b) {
  const Vector3d w = a.p - b.p;
  const double aa = a.d.dot(a.d), ab = a.d.dot(b.d), bb = b.d.dot(b.d), aw = a.d.dot(w), bw = b.d.dot(w);
  const double den = aa * bb - ab * ab;
  const double ka = (ab * bw - bb * aw) / den, kb = (aa * bw - ab * aw) / den;
  on_a = a.p + ka * a.d;
  on_b = b.p + kb * b.d;
}

}  // namespace

ShapeBuild buildMesh(const nlohmann::json& p, std::mt19937_64& rng, const std::string& source) {
  const int nu = p["upper_bars"].get<int>(), nl = p["lower_bars"].get<int>();
  const double ru = 0.5 * p["upper_diameter_mm"].get<double>(), rl = 0.5 * p["lower_diameter_mm"].get<double>();
  const double su = p["upper_spacing_mm"].get<double>(), sl = p["lower_spacing_mm"].get<double>();
  const double overhang = p["overhang_mm"].get<double>();
  const double alpha = p["crossing_angle_deg"].get<double>() * M_PI / 180;
  const double support = p["support_size_mm"].get<double>();
  const double table_gap = p["table_gap_mm"].get<double>();
  if (su < 2 * ru + 2 || sl < 2 * rl + 2)
    badCombination(source, "bar spacing must exceed the bar diameter plus 2 mm (upper " + formatNumber(su) + " vs " +
                               formatNumber(2 * ru) + ", lower " + formatNumber(sl) + " vs " + formatNumber(2 * rl) +
                               ")");

  // Upper bars run along +x (tilted in z to give the gaps).
  const Vector3d el(std::cos(alpha), std::sin(alpha), 0);   // lower bars
  const Vector3d ml(std::sin(alpha), -std::cos(alpha), 0);  // across the lower bars
  std::vector<double> y_upper(nu);
  std::vector<Vector3d> c_lower(nl);
  for (int i = 0; i < nu; ++i) y_upper[i] = (i - 0.5 * (nu - 1)) * su;
  for (int j = 0; j < nl; ++j) c_lower[j] = (j - 0.5 * (nl - 1)) * sl * ml + Vector3d(0, 0, rl);
  // Plan position of crossing (i, j): x on the upper bar, lambda on the lower.
  auto crossingLambda = [&](int i, int j) { return (y_upper[i] - c_lower[j].y()) / std::sin(alpha); };
  auto crossingX = [&](int i, int j) { return c_lower[j].x() + crossingLambda(i, j) * std::cos(alpha); };

  // The requested gaps (or the seed's: per upper bar one end spot, the other arc).
  std::vector<double> gaps;
  const std::string gap_text = p["gaps_mm"].get<std::string>();
  if (!gap_text.empty()) {
    gaps = parseNumberList(gap_text, source, "gaps_mm");
    if (gaps.size() != static_cast<std::size_t>(nu * nl))
      badCombination(source, "gaps_mm has " + std::to_string(gaps.size()) + " values; " + std::to_string(nu) +
                                 " upper x " + std::to_string(nl) + " lower bars need " + std::to_string(nu * nl));
    for (double g : gaps)
      if (g < 0 || g > 50) badCombination(source, "gaps_mm value " + formatNumber(g) + " is outside [0, 50] mm");
  } else {
    gaps.resize(nu * nl);
    const bool spot_first_on_even = uniform01(rng) < 0.5;
    for (int i = 0; i < nu; ++i) {
      const double spot = uniform(rng, 0.4, 1.6), arc = uniform(rng, 2.4, 4.0);
      const bool spot_first = (i % 2 == 0) == spot_first_on_even;  // alternate per bar
      const double g_first = spot_first ? spot : arc, g_last = spot_first ? arc : spot;
      for (int j = 0; j < nl; ++j) gaps[i * nl + j] = nl == 1 ? g_first : g_first + (g_last - g_first) * j / (nl - 1);
    }
  }

  // Upper bar i: the line z = a + slope * x over its crossings. The axis
  // distance at a crossing is the vertical separation times |n_z|, n the
  // common normal, which depends on the slope: a few fixed-point rounds.
  std::vector<Line> upper(nu), lower(nl);
  std::vector<double> upper_len(nu), lower_len(nl);
  for (int j = 0; j < nl; ++j) lower[j] = {c_lower[j], el};
  for (int i = 0; i < nu; ++i) {
    double a = 0, slope = 0;
    for (int round = 0; round < 50; ++round) {
      const Vector3d d = Vector3d(1, 0, slope).normalized();
      const double nz = std::abs(d.cross(el).normalized().z());
      // Least squares z = a + slope x through the required heights.
      double sx = 0, sz = 0, sxx = 0, sxz = 0;
      for (int j = 0; j < nl; ++j) {
        const double x = crossingX(i, j), z = rl + (rl + ru + gaps[i * nl + j]) / nz;
        sx += x;
        sz += z;
        sxx += x * x;
        sxz += x * z;
      }
      const double den = nl * sxx - sx * sx;
      slope = (nl > 1 && std::abs(den) > 1e-12) ? (nl * sxz - sx * sz) / den : 0;
      a = (sz - slope * sx) / nl;
    }
    const Vector3d d = Vector3d(1, 0, slope).normalized();
    double xmin = 1e300, xmax = -1e300;
    for (int j = 0; j < nl; ++j) {
      xmin = std::min(xmin, crossingX(i, j));
      xmax = std::max(xmax, crossingX(i, j));
    }
    xmin -= overhang;
    xmax += overhang;
    const double xc = 0.5 * (xmin + xmax);
    upper[i] = {Vector3d(xc, y_upper[i], a + slope * xc), d};
    upper_len[i] = (xmax - xmin) / d.x();
  }
  for (int j = 0; j < nl; ++j) {
    double lmin = 1e300, lmax = -1e300;
    for (int i = 0; i < nu; ++i) {
      lmin = std::min(lmin, crossingLambda(i, j));
      lmax = std::max(lmax, crossingLambda(i, j));
    }
    lmin -= overhang;
    lmax += overhang;
    lower[j].p = c_lower[j] + 0.5 * (lmin + lmax) * el;
    lower_len[j] = lmax - lmin;
  }
  // Check what straight bars realised.
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nl; ++j) {
      Vector3d m, n;
      commonPerpendicular(upper[i], lower[j], m, n);
      const double g = (m - n).norm() - ru - rl;
      if (std::abs(g - gaps[i * nl + j]) > 1e-6)
        badCombination(source, "gaps_mm: straight bars cannot give these gaps: along upper bar " + std::to_string(i) +
                                   " they must change linearly (crossing " + std::to_string(j) + " would get " +
                                   formatNumber(g) + " mm instead of " + formatNumber(gaps[i * nl + j]) + ")");
      if (m.z() < n.z()) badCombination(source, "gaps_mm: an upper bar would pass under a lower bar");
    }

  ShapeBuild out;
  const int upper_label = out.addLabel("upper_bar");
  const int lower_label = out.addLabel("lower_bar");
  const int support_label = out.addLabel("support");
  for (int i = 0; i < nu; ++i)
    out.scene.primitives.push_back(
        std::make_unique<Cylinder>(upper_label, upper[i].p, upper[i].d, ru, 0.5 * upper_len[i]));
  for (int j = 0; j < nl; ++j)
    out.scene.primitives.push_back(
        std::make_unique<Cylinder>(lower_label, lower[j].p, lower[j].d, rl, 0.5 * lower_len[j]));
  struct Support {
    Vector3d center, size;
  };
  std::vector<Support> supports;
  if (table_gap > 0) {
    Eigen::Matrix3d axes;
    axes.col(0) = el;
    axes.col(1) = ml;
    axes.col(2) = Vector3d::UnitZ();
    for (int j = 0; j < nl; ++j)
      for (int end : {-1, 1}) {
        const double along = 0.5 * lower_len[j] - 0.5 * std::min(support, 0.5 * lower_len[j]);
        Vector3d c = lower[j].p + end * along * el;
        c.z() = -0.5 * table_gap;
        const Vector3d half(0.5 * std::min(support, 0.5 * lower_len[j]), 0.5 * support, 0.5 * table_gap);
        out.scene.primitives.push_back(makeBox(support_label, c, axes, half));
        supports.push_back({c, 2 * half});
      }
  }

  double extent_x = 0, extent_y = 0, top = 0;
  for (int i = 0; i < nu; ++i) {
    for (double e : {-0.5, 0.5}) {
      const Vector3d q = upper[i].p + e * upper_len[i] * upper[i].d;
      extent_x = std::max(extent_x, std::abs(q.x()));
      extent_y = std::max(extent_y, std::abs(q.y()));
      top = std::max(top, q.z() + ru);
    }
  }
  for (int j = 0; j < nl; ++j)
    for (double e : {-0.5, 0.5}) {
      const Vector3d q = lower[j].p + e * lower_len[j] * el;
      extent_x = std::max(extent_x, std::abs(q.x()));
      extent_y = std::max(extent_y, std::abs(q.y()));
    }
  out.target = Vector3d(0, 0, rl);
  // Image columns run along the part's y for azimuth 0, rows along x.
  out.fov_width = 2 * extent_y + 40;
  out.fov_height = 2 * extent_x + 40;
  out.table_z = -table_gap;
  out.radius = std::sqrt(extent_x * extent_x + extent_y * extent_y + std::pow(top + table_gap, 2)) + 5;

  out.truth = [=](const ScanFrame& f) {
    nlohmann::json t;
    nlohmann::json bars = nlohmann::json::array();
    for (int i = 0; i < nu; ++i)
      bars.push_back({{"id", i},
                      {"layer", "upper"},
                      {"point", f.jpoint(upper[i].p)},
                      {"direction", f.jdir(upper[i].d)},
                      {"diameter_mm", 2 * ru},
                      {"length_mm", upper_len[i]}});
    for (int j = 0; j < nl; ++j)
      bars.push_back({{"id", nu + j},
                      {"layer", "lower"},
                      {"point", f.jpoint(lower[j].p)},
                      {"direction", f.jdir(lower[j].d)},
                      {"diameter_mm", 2 * rl},
                      {"length_mm", lower_len[j]}});
    nlohmann::json crossings = nlohmann::json::array();
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nl; ++j) {
        Vector3d m, n;
        commonPerpendicular(upper[i], lower[j], m, n);
        const Vector3d mn = (m - n).normalized();
        const double gap = (m - n).norm() - ru - rl;
        const Vector3d P = 0.5 * ((n + rl * mn) + (m - ru * mn));
        const Vector3d du = upper[i].d, dl = lower[j].d;
        crossings.push_back({{"upper", i},
                             {"lower", nu + j},
                             {"gap_mm", gap},
                             {"process", gap < 2.0 ? "spot" : "arc"},
                             {"M", f.jpoint(m)},
                             {"N", f.jpoint(n)},
                             {"P", f.jpoint(P)},
                             {"E1", f.jpoint(P + ru * dl)},
                             {"F1", f.jpoint(P + rl * du)},
                             {"G1", f.jpoint(P + ru * dl + rl * du)},
                             {"H1", f.jpoint(P + ru * dl - rl * du)}});
      }
    nlohmann::json sup = nlohmann::json::array();
    for (const auto& s : supports) sup.push_back({{"center", f.jpoint(s.center)}, {"size_mm", jvec(s.size)}});
    t["bars"] = std::move(bars);
    t["crossings"] = std::move(crossings);
    t["supports"] = std::move(sup);
    t["upper_diameter_mm"] = 2 * ru;
    t["lower_diameter_mm"] = 2 * rl;
    return t;
  };
  return out;
}

}  // namespace wb::sim
