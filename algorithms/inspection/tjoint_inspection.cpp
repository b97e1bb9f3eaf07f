// The default T-joint inspection (see tjoint_inspection.h): no hand-set
// ranges, any camera frame, every slice along the weld.
#include "algorithms/inspection/tjoint_inspection.h"
#include "algorithms/core/stopwatch.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <unordered_set>

#include "algorithms/core/error.h"
#include "algorithms/geometry/plane_model.h"
#include "algorithms/geometry/ransac.h"
#include "algorithms/inspection/weld_profile.h"

namespace wb {

namespace tjoint_params {
const ParamDecl& method() {
  static const ParamDecl d =
      Param::choice("method", {"default", "paper"})
          .label(QT_TRANSLATE_NOOP("wb::Params", "Method"))
          .choiceLabels({QT_TRANSLATE_NOOP("wb::Params", "Default (no hand-set ranges)"),
                         QT_TRANSLATE_NOOP("wb::Params", "Region growing and FPFH (for comparison)")})
          .byDefault("default")
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "default: plates found in any camera frame, every slice along the weld; paper: seed "
                                  "002 as published (hand-set pass-through ranges, FPFH weld line), for comparison."));
  return d;
}
const ParamDecl& sliceStep() {
  static const ParamDecl d =
      Param::real("slice_step_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Slice step"))
          .unit("mm")
          .range(0.05, 1000)
          .step(0.1)
          .byDefault(1.0)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Distance between neighbouring slices along the weld."));
  return d;
}
}  // namespace tjoint_params

bool isPaperMethod(const std::string& method) { return method == tjoint_params::method().choices.at(1); }

const StageDecl& tjointDecl() {
  static const StageDecl d{
      "tjoint",
      QT_TRANSLATE_NOOP("wb::Params", "T-joint inspection"),
      QT_TRANSLATE_NOOP("wb::Params",
                        "Finds the base and the rib plate in a raw scan, the root line where they meet, and measures "
                        "the fillet weld in slices along its whole length."),
      {
          tjoint_params::method(),
          tjoint_params::sliceStep(),
          Param::real("slice_width_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Slice width"))
              .unit("mm")
              .range(0, 100)
              .step(0.1)
              .byDefault(0.0)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Thickness of the band of points measured in each slice; 0 = the slice step.")),
          Param::real("toe_k_sigma")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Toe threshold"))
              .range(1, 100)
              .step(0.5)
              .byDefault(4.0)
              .help(QT_TRANSLATE_NOOP(
                  "wb::Params",
                  "The profile leaves a plate where it rises more than this many noise sigmas (of the "
                  "plate fit) above it.")),
          Param::real("toe_sustain_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Toe sustain length"))
              .unit("mm")
              .range(0.05, 20)
              .step(0.1)
              .byDefault(0.5)
              .help(QT_TRANSLATE_NOOP(
                  "wb::Params",
                  "A departure from the plate counts as the toe only when it lasts this long towards the "
                  "root (single outliers do not).")),
          Param::real("plane_distance_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Plane distance"))
              .unit("mm")
              .range(0, 100)
              .step(0.05)
              .byDefault(0.0)
              .help(QT_TRANSLATE_NOOP(
                  "wb::Params",
                  "RANSAC inlier distance when finding the plates; 0 = six times the noise measured on the "
                  "largest plane.")),
          Param::choice("base", {"auto", "+x", "-x", "+y", "-y", "+z", "-z"})
              .label(QT_TRANSLATE_NOOP("wb::Params", "Base plate"))
              .byDefault("auto")
              .help(QT_TRANSLATE_NOOP(
                  "wb::Params",
                  "Which plate is the base: auto (the plate with a surface behind it, such as the table, "
                  "or reaching beyond the rib), or the plate whose normal is nearest this scan axis.")),
          Param::integer("max_planes")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Planes sought"))
              .range(2, 30)
              .byDefault(8)
              .help(QT_TRANSLATE_NOOP(
                  "wb::Params",
                  "How many dominant planes (plates, table, plate edges) are extracted before the joint "
                  "is chosen among them.")),
          Param::integer("sample_points")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Detection sample"))
              .range(5000, 1e7)
              .step(1000)
              .byDefault(60000)
              .help(QT_TRANSLATE_NOOP(
                  "wb::Params",
                  "Points of the scan used to find the plates; the measurement itself uses every point.")),
          Param::integer("seed")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Random seed"))
              .range(0, 2147483647)
              .byDefault(1)
              .help(
                  QT_TRANSLATE_NOOP("wb::Params", "Seed of the RANSAC sampling; the same seed gives the same result.")),
      }};
  return d;
}

const std::vector<std::string>& tjointSliceMetricKeys() {
  static const std::vector<std::string> k = {
      "leg_height_mm",      "leg_width_mm",      "throat_mm",         "convexity_mm", "face_width_mm",
      "toe_angle_base_deg", "toe_angle_rib_deg", "toe_angle_min_deg", "area_mm2",     "asymmetry_mm"};
  return k;
}

double sliceMetric(const TJointSlice& s, const std::string& key) {
  if (key == "leg_height_mm") return s.leg_height_mm;
  if (key == "leg_width_mm") return s.leg_width_mm;
  if (key == "throat_mm") return s.throat_mm;
  if (key == "convexity_mm") return s.convexity_mm;
  if (key == "face_width_mm") return s.face_width_mm;
  if (key == "toe_angle_base_deg") return s.toe_angle_base_deg;
  if (key == "toe_angle_rib_deg") return s.toe_angle_rib_deg;
  if (key == "toe_angle_min_deg") return std::min(s.toe_angle_base_deg, s.toe_angle_rib_deg);
  if (key == "area_mm2") return s.area_mm2;
  if (key == "asymmetry_mm") return s.asymmetry_mm;
  return std::nan("");
}

void summarise(TJointResult& r) {
  r.summary.clear();
  for (const auto& key : tjointSliceMetricKeys()) {
    MetricSummary m;
    double sum = 0, sq = 0;
    for (const auto& s : r.slices) {
      if (!s.valid) continue;
      const double v = sliceMetric(s, key);
      if (!std::isfinite(v)) continue;
      if (m.n == 0) m.min = m.max = v;
      m.min = std::min(m.min, v);
      m.max = std::max(m.max, v);
      sum += v;
      ++m.n;
    }
    if (m.n == 0) continue;
    m.mean = sum / m.n;
    for (const auto& s : r.slices) {
      if (!s.valid) continue;
      const double v = sliceMetric(s, key);
      if (std::isfinite(v)) sq += (v - m.mean) * (v - m.mean);
    }
    m.std = m.n > 1 ? std::sqrt(sq / (m.n - 1)) : 0.0;
    r.summary[key] = m;
  }
}

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kDeg = M_PI / 180.0;

using Plane = geometry::PlaneModel;
using Moments = geometry::PlaneMoments;  // relative to an origin near the data

struct PlaneLsq {
  bool ok = false;
  Plane plane;       // in cloud coordinates
  double sigma = 0;  // RMS distance of the points to the plane
  double count = 0;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
};

PlaneLsq fitMoments(const Moments& m, const Eigen::Vector3d& origin, const Eigen::Vector3d& orient) {
  PlaneLsq r;
  if (m.count < 10) return r;
  Plane local;
  if (!geometry::planeFromMoments(m, local, &r.sigma, &r.cov)) return r;
  Eigen::Vector3d n = local.n;
  if (n.dot(orient) < 0) n = -n;
  r.plane.n = n;
  r.plane.d = -n.dot(m.sum / m.count + origin);
  r.count = m.count;
  r.ok = true;
  return r;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  const std::size_t k = std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  return v[k];
}

// RANSAC on the detection sample, serial (a few tens of thousands of points:
// thread start-up would cost more than it saves): hypotheses from three
// points scored on a fixed random subset, adaptive stop, the best few
// re-scored on all points, then least-squares refits on the inliers.
class SampleRansac {
 public:
  SampleRansac(const std::vector<Eigen::Vector3d>& pts, std::uint64_t seed) : pts_(pts), rng_(seed) {}

  Plane fit(const std::vector<int>& idx, double t) {
    const std::size_t n = idx.size();
    Plane none;
    if (n < 3) return none;
    const std::size_t m = std::min<std::size_t>(n, 2048);
    std::vector<Eigen::Vector3d> sub(m);
    const std::vector<std::uint32_t> subset = geometry::drawSubset(rng_, n, m);
    for (std::size_t k = 0; k < m; ++k) sub[k] = pts_[std::size_t(idx[subset[k]])];
    geometry::RansacOptions ro;
    ro.maxIterations = 2000;
    ro.confidence = 0.999;
    ro.sampleSize = 3;
    ro.candidates = 3;
    const auto search = geometry::Ransac<Plane>(ro).search(
        rng_, m,
        [&](geometry::RansacRng& r, auto&& emit) {
          std::uint32_t i[3];
          Plane pl;
          if (geometry::drawSample(r, m, 3, i) && geometry::planeFromPoints(sub[i[0]], sub[i[1]], sub[i[2]], pl))
            emit(pl);
        },
        [&](const Plane& pl, double) {
          std::size_t score = 0;
          for (const auto& q : sub) score += std::abs(pl.distance(q)) <= t;
          return geometry::RansacScore{double(score), score};
        });
    if (search.empty()) return none;
    std::vector<std::size_t> full;
    for (const auto& c : search.best) {
      std::size_t s = 0;
      for (int i : idx) s += std::abs(c.model.distance(pts_[std::size_t(i)])) <= t;
      full.push_back(s);
    }
    Plane pick = search.best[geometry::bestOf(full)].model;
    geometry::refine(pick, 3, [&](const Plane& current, Plane& next) {
      Moments mo;
      const Eigen::Vector3d o = pts_[std::size_t(idx[0])];
      for (int i : idx)
        if (std::abs(current.distance(pts_[std::size_t(i)])) <= t) mo.add(pts_[std::size_t(i)] - o);
      const PlaneLsq f = fitMoments(mo, o, current.n);
      if (!f.ok) return geometry::RefitStep::Stop;
      next = f.plane;
      return geometry::RefitStep::Continue;
    });
    return pick;
  }

 private:
  const std::vector<Eigen::Vector3d>& pts_;
  geometry::RansacRng rng_;
};

// A plane found by RANSAC on the detection sample, with its inliers.
struct Found {
  Plane plane;
  std::vector<int> members;  // indices into the sample
};

// One way of reading a pair of planes as a joint: the rays from the line of
// intersection along each plane towards its points, the corner between them.
struct Corner {
  int a = -1, b = -1;                 // indices into the found planes
  Eigen::Vector3d m, u;               // the line
  Eigen::Vector3d ra, rb;             // rays in the planes, perpendicular to u
  double gap_a = 0, gap_b = 0;        // typical distance from the line to the plates' first points
  double gap_a_hi = 0, gap_b_hi = 0;  // largest such distance along the line
  int bead = 0;                       // sample points off both plates inside the corner
  bool intruded = false;              // another large surface lies inside the corner
  std::string intruder;
};

// Whether a plane's members inside a region (in_region, per sample point) lie
// within `gap` of its members outside it: one surface reaching into the
// region, not a separate patch that happens to share the plane.
bool touchesRest(const std::vector<Eigen::Vector3d>& sp, const std::vector<int>& members,
                 const std::vector<char>& in_region, double gap) {
  std::unordered_set<std::int64_t> outside;
  auto key = [&](const Eigen::Vector3d& q, int dx, int dy, int dz) {
    const std::int64_t x = std::int64_t(std::floor(q.x() / gap)) + dx, y = std::int64_t(std::floor(q.y() / gap)) + dy,
                       z = std::int64_t(std::floor(q.z() / gap)) + dz;
    return (x & 0x1fffff) | ((y & 0x1fffff) << 21) | ((z & 0x1fffff) << 42);
  };
  for (int i : members)
    if (!in_region[std::size_t(i)]) outside.insert(key(sp[std::size_t(i)], 0, 0, 0));
  if (outside.empty()) return false;
  for (int i : members) {
    if (!in_region[std::size_t(i)]) continue;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
          if (outside.count(key(sp[std::size_t(i)], dx, dy, dz))) return true;
  }
  return false;
}

// Typical and largest (90th percentile over 5 mm bins along the line) gap
// between the line and the plate's points on one side.
void plateGaps(const std::vector<Eigen::Vector3d>& pts, const Found& f, const Eigen::Vector3d& m,
               const Eigen::Vector3d& u, const Eigen::Vector3d& ray, double& typical, double& high) {
  struct Item {
    double s, t;
  };
  std::vector<Item> items;
  for (int i : f.members) {
    const Eigen::Vector3d q = pts[std::size_t(i)] - m;
    const double t = q.dot(ray);
    if (t > 0) items.push_back({q.dot(u), t});
  }
  typical = high = std::nan("");
  if (items.size() < 10) return;
  double lo = items[0].s, hi = items[0].s;
  for (const auto& it : items) lo = std::min(lo, it.s), hi = std::max(hi, it.s);
  const double bin = 5.0;
  const int nb = std::max(1, int(std::ceil((hi - lo) / bin)));
  std::vector<std::vector<double>> per(static_cast<std::size_t>(nb));
  for (const auto& it : items) per[std::size_t(std::min(nb - 1, int((it.s - lo) / bin)))].push_back(it.t);
  std::vector<double> gaps;
  for (auto& v : per) {
    if (v.size() < 5) continue;
    std::nth_element(v.begin(), v.begin() + 1, v.end());
    gaps.push_back(v[1]);  // the second nearest: one stray point does not decide
  }
  if (gaps.empty()) return;
  typical = quantile(gaps, 0.5);
  high = quantile(gaps, 0.9);
}

// Where a plate's points end, from the detection sample: its extent along
// the joint and, per 5 mm bin along it, its farthest reach from the line.
// Points near those edges are left out of the plane fit: a thin band about
// the plane also catches the edge of the face that turns away there (the
// plate's side, the rib's top), which tilts a least-squares plane.
struct PlateExtent {
  double s_lo = 0, s_hi = 0, bin = 5;
  std::vector<double> t_max;
  bool awayFromEdges(double s, double t, double margin) const {
    if (s < s_lo + margin || s > s_hi - margin) return false;
    const std::size_t k = std::min(t_max.size() - 1, std::size_t(std::max(0.0, (s - s_lo) / bin)));
    return t < t_max[k] - margin;
  }
};

PlateExtent plateExtent(const std::vector<Eigen::Vector3d>& pts, const Found& f, const Eigen::Vector3d& m,
                        const Eigen::Vector3d& u, const Eigen::Vector3d& ray) {
  PlateExtent e;
  e.s_lo = 1e300, e.s_hi = -1e300;
  for (int i : f.members) {
    const double s = (pts[std::size_t(i)] - m).dot(u);
    e.s_lo = std::min(e.s_lo, s), e.s_hi = std::max(e.s_hi, s);
  }
  // Per bin the third farthest point: a stray point in the plane's band
  // (an outlier) does not move the edge.
  const std::size_t nb = std::size_t(std::max(1.0, std::ceil((e.s_hi - e.s_lo) / e.bin)));
  std::vector<std::array<double, 3>> far(nb, {-1e300, -1e300, -1e300});
  for (int i : f.members) {
    const Eigen::Vector3d q = pts[std::size_t(i)] - m;
    const std::size_t k = std::min(nb - 1, std::size_t(std::max(0.0, (q.dot(u) - e.s_lo) / e.bin)));
    double t = q.dot(ray);
    for (auto& slot : far[k])
      if (t > slot) std::swap(t, slot);
  }
  e.t_max.resize(nb);
  for (std::size_t k = 0; k < nb; ++k) e.t_max[k] = far[k][2];
  // A bin with fewer than three points takes a neighbour's reach.
  for (std::size_t k = 1; k < nb; ++k)
    if (e.t_max[k] < -1e299) e.t_max[k] = e.t_max[k - 1];
  for (std::size_t k = nb - 1; k-- > 0;)
    if (e.t_max[k] < -1e299) e.t_max[k] = e.t_max[k + 1];
  return e;
}

Eigen::Vector3d axisOf(const std::string& name) {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  a[name[1] - 'x'] = name[0] == '-' ? -1 : 1;
  return a;
}

[[noreturn]] void fail(const Cloud& cloud, const std::string& problem) {
  throwInput(cloud.source.empty() ? std::string("scan") : cloud.source, "tjoint: " + problem);
}

}  // namespace

TJointResult inspectTJoint(const Cloud& cloud, const nlohmann::json& p, Progress& progress) {
  const auto t_start = Clock::now();
  TJointResult res;
  res.method = "default";
  res.source = cloud.source;
  res.points_in = cloud.size();
  const std::size_t n = cloud.size();
  if (n < 1000) fail(cloud, "the scan has " + std::to_string(n) + " points; a T-joint scan needs at least 1000");
  const auto& pts = *cloud.points;

  // ---- 1. detection sample: evenly spread points of the raw scan ----
  auto t0 = Clock::now();
  progress.setStep("finding the plates");
  const std::size_t m = std::min<std::size_t>(n, std::size_t(p["sample_points"].get<long long>()));
  std::vector<Eigen::Vector3d> sp(m);
  for (std::size_t k = 0; k < m; ++k)
    sp[k] =
        pts[std::min(n - 1, std::size_t((double(k) + 0.5) * double(n) / double(m)))].getVector3fMap().cast<double>();
  res.timing_ms.emplace_back("sample", msSince(t0));

  // ---- 2. dominant planes ----
  t0 = Clock::now();
  SampleRansac ransac(sp, std::uint64_t(p["seed"].get<long long>()));
  double t_plane = p["plane_distance_mm"].get<double>();
  double probe_sigma = 0;
  if (t_plane <= 0) {
    // Probe the noise on the largest plane with a generous threshold.
    std::vector<int> all(m);
    for (std::size_t k = 0; k < m; ++k) all[k] = int(k);
    const Plane probe = ransac.fit(all, 1.0);
    std::vector<double> dev;
    for (const auto& q : sp) {
      const double dd = std::abs(probe.distance(q));
      if (dd <= 1.0) dev.push_back(dd);
    }
    probe_sigma = 1.4826 * quantile(dev, 0.5);
    t_plane = std::clamp(6.0 * probe_sigma, 0.05, 2.0);
  }
  std::vector<Found> found;
  std::vector<int> label(m, -1);
  {
    std::vector<int> remaining(m);
    for (std::size_t k = 0; k < m; ++k) remaining[k] = int(k);
    // Small planes count: a base plate lying on a table that fills most of
    // the view shows only the strip beside the bead (1-2 % of the sample),
    // and the joint must still be found between it and the rib, with the
    // table behind it, not between the table and the rib (issue 20 §1).
    const std::size_t min_inliers = std::max<std::size_t>(30, m / 500);
    const int max_planes = p["max_planes"].get<int>();
    geometry::fitInRow(max_planes, [&](int) {
      if (remaining.size() < min_inliers) return false;
      progress.checkCancelled();
      Found fp;
      fp.plane = ransac.fit(remaining, t_plane);
      std::vector<int> rest;
      rest.reserve(remaining.size());
      for (int i : remaining) {
        if (std::abs(fp.plane.distance(sp[std::size_t(i)])) <= t_plane)
          fp.members.push_back(i);
        else
          rest.push_back(i);
      }
      if (fp.members.size() < min_inliers) return false;
      for (int i : fp.members) label[std::size_t(i)] = int(found.size());
      found.push_back(std::move(fp));
      remaining.swap(rest);
      return true;
    });
  }
  res.diagnostics["plane_distance_mm"] = t_plane;
  if (probe_sigma > 0) res.diagnostics["probe_noise_mm"] = probe_sigma;
  res.diagnostics["planes_found"] = found.size();
  {
    nlohmann::json pl = nlohmann::json::array();
    for (const auto& f : found)
      pl.push_back(
          {{"plane", {f.plane.n.x(), f.plane.n.y(), f.plane.n.z(), f.plane.d}}, {"sample_inliers", f.members.size()}});
    res.diagnostics["planes"] = pl;
  }
  if (found.empty()) fail(cloud, "no plane found in the scan; a T-joint needs a base plate and a rib");
  if (found.size() < 2)
    fail(cloud, "found only one plane (" + std::to_string(found[0].members.size()) + " of " + std::to_string(m) +
                    " sampled points); a T-joint needs a second plate (the rib) meeting the first at an angle");
  res.timing_ms.emplace_back("planes", msSince(t0));

  // ---- 3. the joint: the pair of plates whose corner holds the bead ----
  t0 = Clock::now();
  progress.setStep("finding the joint");
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& q : sp) centroid += q;
  centroid /= double(m);
  std::vector<Corner> corners;
  int pairs_at_angle = 0;
  const double cos_parallel = std::cos(30 * kDeg);
  for (std::size_t a = 0; a < found.size(); ++a) {
    for (std::size_t b = a + 1; b < found.size(); ++b) {
      const Plane& A = found[a].plane;
      const Plane& B = found[b].plane;
      if (std::abs(A.n.dot(B.n)) > cos_parallel) continue;
      ++pairs_at_angle;
      Eigen::Vector3d u = A.n.cross(B.n).normalized();
      Eigen::Matrix3d M;
      M.row(0) = A.n.transpose();
      M.row(1) = B.n.transpose();
      M.row(2) = u.transpose();
      const Eigen::Vector3d line_m = M.inverse() * Eigen::Vector3d(-A.d, -B.d, u.dot(centroid));
      const Eigen::Vector3d ea = u.cross(A.n).normalized(), eb = u.cross(B.n).normalized();
      // Which sides of the line each plate's points lie on.
      auto sides = [&](const Found& f, const Eigen::Vector3d& e) {
        int pos = 0, neg = 0;
        for (int i : f.members) (((sp[std::size_t(i)] - line_m).dot(e) > 0) ? pos : neg) += 1;
        std::vector<double> out;
        const int big = std::max(pos, neg);
        if (pos >= std::max(20, big / 5)) out.push_back(1.0);
        if (neg >= std::max(20, big / 5)) out.push_back(-1.0);
        return out;
      };
      for (double sa : sides(found[a], ea)) {
        for (double sb : sides(found[b], eb)) {
          Corner c;
          c.a = int(a);
          c.b = int(b);
          c.m = line_m;
          c.u = u;
          c.ra = sa * ea;
          c.rb = sb * eb;
          plateGaps(sp, found[a], c.m, u, c.ra, c.gap_a, c.gap_a_hi);
          plateGaps(sp, found[b], c.m, u, c.rb, c.gap_b, c.gap_b_hi);
          if (!std::isfinite(c.gap_a) || !std::isfinite(c.gap_b)) continue;
          // The corner region: inside the triangle (line, toe on a, toe on b),
          // widened for a convex face; points there must be off both plates.
          const double ga = std::max(c.gap_a_hi, 3 * t_plane), gb = std::max(c.gap_b_hi, 3 * t_plane);
          const double sa_n = c.rb.dot(A.n) > 0 ? 1 : -1, sb_n = c.ra.dot(B.n) > 0 ? 1 : -1;
          const Eigen::Vector2d ra2(c.ra.dot(c.ra), c.ra.dot(c.rb)), rb2(c.rb.dot(c.ra), c.rb.dot(c.rb));
          Eigen::Matrix2d G;
          G << ra2.x(), rb2.x(), ra2.y(), rb2.y();
          const Eigen::Matrix2d Gi = G.inverse();
          std::vector<int> in_region_per_plane(found.size(), 0);
          std::vector<char> in_region(m, 0);
          for (std::size_t k = 0; k < m; ++k) {
            const Eigen::Vector3d q = sp[k] - c.m;
            const double da = sa_n * A.n.dot(q), db = sb_n * B.n.dot(q);
            if (da <= t_plane || db <= t_plane) continue;
            const Eigen::Vector2d ab = Gi * Eigen::Vector2d(q.dot(c.ra), q.dot(c.rb));
            if (ab.x() <= 0 || ab.y() <= 0 || ab.x() / ga + ab.y() / gb > 1.6) continue;
            in_region[k] = 1;
            if (label[k] < 0)
              ++c.bead;
            else
              ++in_region_per_plane[std::size_t(label[k])];
          }
          // Another plane inside the corner is a strip of a flat bead face
          // when it lies mostly there and is inclined to both plates;
          // otherwise it is a surface (a plate, the table, a step) and the
          // corner is not the weld's.
          // A parallel plane far smaller than both plates is no surface
          // either: a band through the bead and the tops of spatter beside it.
          const double cos_inclined = std::cos(10 * kDeg);
          const double smaller_plate = double(std::min(found[a].members.size(), found[b].members.size()));
          for (std::size_t k = 0; k < found.size(); ++k) {
            if (k == a || k == b || in_region_per_plane[k] < 20) continue;
            const double size = double(found[k].members.size()), inside = in_region_per_plane[k];
            const bool parallel = std::abs(found[k].plane.n.dot(A.n)) > cos_inclined ||
                                  std::abs(found[k].plane.n.dot(B.n)) > cos_inclined;
            // A parallel plane's points in the corner that do not touch the
            // rest of it (a second part's top whose RANSAC band also cuts
            // through the bead) are weighed as what they are, a band, when they
            // are few beside the bead (issue 20 §1).
            const bool surface =
                parallel ? size >= smaller_plate / 20 &&
                               (inside >= 0.25 * c.bead || touchesRest(sp, found[k].members, in_region, 2.5))
                         : inside < 0.6 * size;
            if (surface) {
              c.intruded = true;
              c.intruder = "plane " + std::to_string(k);
            } else {
              c.bead += in_region_per_plane[k];
            }
          }
          corners.push_back(c);
        }
      }
    }
  }
  if (pairs_at_angle == 0)
    fail(cloud, "found " + std::to_string(found.size()) +
                    " planes but no two meet at an angle (all within 30 deg of parallel): the scan shows one plate "
                    "(and perhaps the table) but no rib");
  const int min_bead = std::max(15, int(m / 1000));
  const Corner* best = nullptr;
  for (const auto& c : corners)
    if (!c.intruded && c.bead >= min_bead && (!best || c.bead > best->bead)) best = &c;
  {
    nlohmann::json cj = nlohmann::json::array();
    for (const auto& c : corners)
      cj.push_back(
          {{"planes", {c.a, c.b}}, {"gaps_mm", {c.gap_a, c.gap_b}}, {"bead_points", c.bead}, {"intruded", c.intruded}});
    res.diagnostics["corners"] = cj;
  }
  if (!best) {
    int most = 0;
    for (const auto& c : corners)
      if (!c.intruded) most = std::max(most, c.bead);
    fail(cloud, "the plates meet but no corner between them holds a weld bead (at most " + std::to_string(most) +
                    " sampled points off both plates near the root line, at least " + std::to_string(min_bead) +
                    " needed)");
  }
  const Corner corner = *best;

  // Which plate is the base.
  int base = corner.a, rib = corner.b;
  std::string base_reason;
  const std::string base_choice = p["base"].get<std::string>();
  if (base_choice != "auto") {
    const Eigen::Vector3d axis = axisOf(base_choice);
    if (std::abs(found[std::size_t(corner.b)].plane.n.dot(axis)) >
        std::abs(found[std::size_t(corner.a)].plane.n.dot(axis)))
      std::swap(base, rib);
    base_reason = "normal nearest the given axis " + base_choice;
  } else {
    // (1) a large parallel surface behind the plate (table, fixture), (2) the
    // plate reaching beyond the other one.
    auto behind = [&](int plate, const Eigen::Vector3d& other_ray) {
      const Plane& P = found[std::size_t(plate)].plane;
      const double front = other_ray.dot(P.n) > 0 ? 1 : -1;
      for (std::size_t k = 0; k < found.size(); ++k) {
        if (int(k) == corner.a || int(k) == corner.b) continue;
        if (std::abs(found[k].plane.n.dot(P.n)) < std::cos(5 * kDeg)) continue;
        if (found[k].members.size() < found[std::size_t(plate)].members.size() / 10) continue;
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (int i : found[k].members) c += sp[std::size_t(i)];
        c /= double(found[k].members.size());
        const double off = front * P.distance(c);
        if (off < -t_plane && off > -300) return true;
      }
      return false;
    };
    auto beyond = [&](int plate, const Eigen::Vector3d& own_ray, int other) {
      const Plane& O = found[std::size_t(other)].plane;
      const double front = own_ray.dot(O.n) > 0 ? 1 : -1;
      int count = 0;
      for (int i : found[std::size_t(plate)].members)
        if (front * O.distance(sp[std::size_t(i)]) < -2 * t_plane) ++count;
      return count >= std::max<int>(20, int(found[std::size_t(plate)].members.size() / 20));
    };
    const bool behind_a = behind(corner.a, corner.rb), behind_b = behind(corner.b, corner.ra);
    const bool beyond_a = beyond(corner.a, corner.ra, corner.b), beyond_b = beyond(corner.b, corner.rb, corner.a);
    if (behind_a != behind_b) {
      if (behind_b) std::swap(base, rib);
      base_reason = "a parallel surface (table or fixture) lies behind it";
    } else if (beyond_a != beyond_b) {
      if (beyond_b) std::swap(base, rib);
      base_reason = "it reaches beyond the rib";
    } else {
      if (found[std::size_t(corner.b)].members.size() > found[std::size_t(corner.a)].members.size())
        std::swap(base, rib);
      base_reason =
          "assumed: the larger plate (no table behind either plate and neither reaches beyond the other; "
          "set base to an axis to choose)";
      res.warnings.push_back(
          "the base and the rib could not be told apart (no surface behind either, neither reaches beyond the "
          "other): the larger plate in view was taken as the base; if that is wrong, h and b are swapped. Set "
          "--base to the scan axis nearest the base plate's normal to choose.");
    }
  }
  res.diagnostics["base_choice"] = base_reason;
  const Eigen::Vector3d ray_base = base == corner.a ? corner.ra : corner.rb;
  const Eigen::Vector3d ray_rib = base == corner.a ? corner.rb : corner.ra;
  const double gap_base_hi = base == corner.a ? corner.gap_a_hi : corner.gap_b_hi;
  const double gap_rib_hi = base == corner.a ? corner.gap_b_hi : corner.gap_a_hi;
  // Normals out of the material into the corner.
  Plane base_pl = found[std::size_t(base)].plane, rib_pl = found[std::size_t(rib)].plane;
  if (base_pl.n.dot(ray_rib) < 0) base_pl.n = -base_pl.n, base_pl.d = -base_pl.d;
  if (rib_pl.n.dot(ray_base) < 0) rib_pl.n = -rib_pl.n, rib_pl.d = -rib_pl.d;
  res.timing_ms.emplace_back("joint", msSince(t0));

  // ---- 4. refine both planes on every point away from the bead ----
  t0 = Clock::now();
  progress.setStep("refining the planes");
  const double reach = 1.5 * std::max(gap_base_hi, gap_rib_hi) + 3.0;  // the bead and the plates near the toes
  const Eigen::Vector3d origin = corner.m;
  const double skip_base = gap_base_hi + std::max(1.0, 0.25 * gap_base_hi);
  const double skip_rib = gap_rib_hi + std::max(1.0, 0.25 * gap_rib_hi);
  const PlateExtent ext_base = plateExtent(sp, found[std::size_t(base)], corner.m, corner.u, ray_base);
  const PlateExtent ext_rib = plateExtent(sp, found[std::size_t(rib)], corner.m, corner.u, ray_rib);
  const double edge = 2.0;  // mm kept clear of a plate's edges (the sample's edge is good to about 1 mm)
  PlaneLsq fit_base, fit_rib;
  {
    double thr_base = t_plane, thr_rib = t_plane;
    for (int pass = 0; pass < 2; ++pass) {
      progress.checkCancelled();
      Moments mb, mr;
      const double base_off = base_pl.n.dot(origin) + base_pl.d, rib_off = rib_pl.n.dot(origin) + rib_pl.d;
      for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d q = pts[i].getVector3fMap().cast<double>() - origin;
        const double db = base_pl.n.dot(q) + base_off, dr = rib_pl.n.dot(q) + rib_off;
        if (std::abs(db) <= thr_base && dr > t_plane) {
          const double t = q.dot(ray_base);
          if (t > skip_base && ext_base.awayFromEdges(q.dot(corner.u), t, edge)) mb.add(q);
        }
        if (std::abs(dr) <= thr_rib && db > t_plane) {
          const double t = q.dot(ray_rib);
          if (t > skip_rib && ext_rib.awayFromEdges(q.dot(corner.u), t, edge)) mr.add(q);
        }
      }
      fit_base = fitMoments(mb, origin, base_pl.n);
      fit_rib = fitMoments(mr, origin, rib_pl.n);
      if (!fit_base.ok || !fit_rib.ok)
        fail(cloud, std::string("too few points on the ") + (fit_base.ok ? "rib" : "base") +
                        " plate away from the bead to fit its plane");
      base_pl = fit_base.plane;
      rib_pl = fit_rib.plane;
      thr_base = std::max(4.0 * fit_base.sigma, 1e-3);
      thr_rib = std::max(4.0 * fit_rib.sigma, 1e-3);
    }
  }
  const double sigma_base = fit_base.sigma, sigma_rib = fit_rib.sigma;
  res.noise_mm = std::sqrt(0.5 * (sigma_base * sigma_base + sigma_rib * sigma_rib));
  res.diagnostics["noise_base_mm"] = sigma_base;
  res.diagnostics["noise_rib_mm"] = sigma_rib;
  res.diagnostics["refit_points"] = {{"base", fit_base.count}, {"rib", fit_rib.count}};
  res.timing_ms.emplace_back("refine", msSince(t0));

  // ---- 5. the root line and the points near it ----
  t0 = Clock::now();
  progress.setStep("slicing the weld");
  const double cos_normals = std::clamp(base_pl.n.dot(rib_pl.n), -1.0, 1.0);
  res.angle_deg = 180.0 - std::acos(cos_normals) / kDeg;
  const Eigen::Vector3d u = base_pl.n.cross(rib_pl.n).normalized();
  const Eigen::Vector3d e_base = (rib_pl.n - cos_normals * base_pl.n).normalized();  // along the base, to the weld
  const double th = res.angle_deg * kDeg;
  const Eigen::Vector3d e_rib = std::cos(th) * e_base + std::sin(th) * base_pl.n;  // up the rib from the root
  Eigen::Matrix3d M;
  M.row(0) = base_pl.n.transpose();
  M.row(1) = rib_pl.n.transpose();
  M.row(2) = u.transpose();
  const Eigen::Vector3d line_m = M.inverse() * Eigen::Vector3d(-base_pl.d, -rib_pl.d, u.dot(origin));
  // Statistical 1-sigma of the welding angle: each normal's tilt about the
  // joint line from its fit (noise / sqrt(N * spread across the line)).
  {
    auto tilt = [&](const PlaneLsq& f, const Eigen::Vector3d& across) {
      const double spread = across.dot(f.cov * across);
      return spread > 0 ? f.sigma / std::sqrt(f.count * spread) : 0.0;
    };
    const double ta = tilt(fit_base, e_base), tb = tilt(fit_rib, e_rib);
    res.angle_uncertainty_deg = std::sqrt(ta * ta + tb * tb) / kDeg;
  }
  struct Near {
    float s, x, y;
  };
  std::vector<Near> near;
  near.reserve(n / 8);
  const double margin = 0.5;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d q = pts[i].getVector3fMap().cast<double>() - line_m;
    const double y = base_pl.n.dot(q);
    if (y < -margin || y > reach) continue;
    const double dr = rib_pl.n.dot(q);
    if (dr < -margin || dr > reach) continue;
    near.push_back({float(q.dot(u)), float(q.dot(e_base)), float(y)});
  }
  // Extent of the bead along the line: 1 mm bins of points off both plates.
  const double off_base = 6 * sigma_base + 0.02, off_rib = 6 * sigma_rib + 0.02;
  const double sin_th = std::sin(th), cos_th = std::cos(th);
  std::vector<float> bead_s;
  for (const auto& q : near) {
    const double dr = q.x * sin_th - q.y * cos_th;  // distance from the rib plane
    if (q.y > off_base && dr > off_rib) bead_s.push_back(q.s);
  }
  if (bead_s.size() < 50)
    fail(cloud,
         "no weld bead along the root line (" + std::to_string(bead_s.size()) + " points off both plates near it)");
  std::sort(bead_s.begin(), bead_s.end());
  const double s_lo = bead_s.front(), s_hi = bead_s.back();
  const int nbins = std::max(1, int(std::ceil(s_hi - s_lo)));
  std::vector<int> hist(static_cast<std::size_t>(nbins), 0);
  for (float s : bead_s) hist[std::size_t(std::min(nbins - 1, int(s - s_lo)))] += 1;
  std::vector<double> nonzero;
  for (int h : hist)
    if (h > 0) nonzero.push_back(h);
  const double need = 0.3 * quantile(nonzero, 0.5);
  // A stretch where the scan sees the base plate beside the bead no more
  // than the bead itself (a clamp or another part in front of the joint hides
  // both) does not end the weld: the bead runs on behind it. A run of bead
  // bins may cross such hidden bins, not bins that show the plate near the
  // root without a bead (the weld's end).
  std::vector<int> plate_seen(static_cast<std::size_t>(nbins), 0);
  for (const auto& q : near) {
    if (q.s < s_lo || q.s > s_hi || q.y > off_base || q.x * sin_th - q.y * cos_th <= off_rib) continue;
    plate_seen[std::size_t(std::min(nbins - 1, int(q.s - s_lo)))] += 1;
  }
  std::vector<double> plate_nonzero;
  for (int c : plate_seen)
    if (c > 0) plate_nonzero.push_back(c);
  const double hidden_below = plate_nonzero.empty() ? 0.0 : 0.1 * quantile(plate_nonzero, 0.5);
  const auto isBead = [&](int k) { return hist[std::size_t(k)] >= need; };
  const auto isHidden = [&](int k) { return !isBead(k) && plate_seen[std::size_t(k)] < hidden_below; };
  int run_a = 0, run_len = 0;
  for (int k = 0; k < nbins;) {
    if (!isBead(k)) {
      ++k;
      continue;
    }
    int e = k, last_bead = k;
    while (e < nbins && (isBead(e) || isHidden(e))) {
      if (isBead(e)) last_bead = e;
      ++e;
    }
    if (last_bead + 1 - k > run_len) run_a = k, run_len = last_bead + 1 - k;
    k = last_bead + 1;
  }
  // The run's ends at the first and last bead point inside its end bins.
  const double bin_a = s_lo + run_a, bin_b = s_lo + run_a + run_len;
  const auto first = std::lower_bound(bead_s.begin(), bead_s.end(), float(bin_a));
  const auto last = std::upper_bound(bead_s.begin(), bead_s.end(), float(bin_b)) - 1;
  const double weld_a = *first, weld_b = std::max(double(*last), weld_a);
  res.weld_length_mm = weld_b - weld_a;
  res.joint_point = line_m + weld_a * u;
  res.joint_direction = u;
  res.base_plane = Eigen::Vector4d(base_pl.n.x(), base_pl.n.y(), base_pl.n.z(), base_pl.d);
  res.rib_plane = Eigen::Vector4d(rib_pl.n.x(), rib_pl.n.y(), rib_pl.n.z(), rib_pl.d);
  // Point spacing on the base from its density: a uniform spread of length
  // L has variance L^2 / 12, so the refit region covers about
  // sqrt(12 var_across) x sqrt(12 var_along).
  {
    const double area =
        12.0 * std::sqrt(std::max(0.0, e_base.dot(fit_base.cov * e_base)) * std::max(0.0, u.dot(fit_base.cov * u)));
    res.spacing_mm = fit_base.count > 0 ? std::sqrt(area / fit_base.count) : 0;
  }

  // Slices centred along the weld.
  const double step = p["slice_step_mm"].get<double>();
  const double width = p["slice_width_mm"].get<double>() > 0 ? p["slice_width_mm"].get<double>() : step;
  const double len = res.weld_length_mm;
  int count = len >= width ? int(std::floor((len - width) / step + 1e-9)) + 1 : 1;
  const double c0 = count > 1 || len >= width ? 0.5 * width + 0.5 * (len - width - (count - 1) * step) : 0.5 * len;
  std::vector<std::vector<Eigen::Vector2d>> bucket(static_cast<std::size_t>(count));
  for (const auto& q : near) {
    const double s = q.s - weld_a;
    const int k_lo = std::max(0, int(std::ceil((s - c0 - 0.5 * width) / step - 1e-9)));
    const int k_hi = std::min(count - 1, int(std::floor((s - c0 + 0.5 * width) / step + 1e-9)));
    for (int k = k_lo; k <= k_hi; ++k) bucket[std::size_t(k)].emplace_back(q.x, q.y);
  }
  res.diagnostics["near_joint_points"] = near.size();
  res.diagnostics["reach_mm"] = reach;
  res.timing_ms.emplace_back("slices", msSince(t0));

  // ---- 6. every slice's profile ----
  t0 = Clock::now();
  progress.setStep("measuring the profiles");
  ProfileOptions po;
  po.toe.k_sigma = p["toe_k_sigma"].get<double>();
  po.toe.sustain_mm = p["toe_sustain_mm"].get<double>();
  po.toe.x_max_mm = reach;
  res.slices.resize(std::size_t(count));
  auto setMetrics = [&](TJointSlice& sl, const ProfileMetrics& pm) {
    sl.valid = pm.ok;
    sl.problem = pm.problem;
    sl.face.clear();
    if (!pm.ok) return;
    sl.leg_height_mm = pm.leg_height_mm;
    sl.leg_width_mm = pm.leg_width_mm;
    sl.throat_mm = pm.throat_mm;
    sl.convexity_mm = pm.convexity_mm;
    sl.face_width_mm = pm.face_width_mm;
    sl.toe_angle_base_deg = pm.toe_angle_base_deg;
    sl.toe_angle_rib_deg = pm.toe_angle_rib_deg;
    sl.area_mm2 = pm.area_mm2;
    sl.asymmetry_mm = pm.asymmetry_mm;
    sl.bead_rms_mm = pm.bead_rms_mm;
    sl.toe_base = sl.root + pm.leg_width_mm * e_base;
    sl.toe_rib = sl.root + pm.leg_height_mm * e_rib;
    for (const auto& c : pm.face.curve) sl.face.emplace_back(float(c.x()), float(c.y()));
  };
  std::atomic<bool> cancelled{false};
#ifdef _OPENMP
#pragma omp parallel for schedule(dynamic, 4)
#endif
  for (int k = 0; k < count; ++k) {
    if (cancelled.load(std::memory_order_relaxed)) continue;
    if (progress.isCancelled()) {
      cancelled = true;
      continue;
    }
    TJointSlice& sl = res.slices[std::size_t(k)];
    const auto& b = bucket[std::size_t(k)];
    sl.s_mm = c0 + k * step;
    sl.points = int(b.size());
    sl.root = res.joint_point + sl.s_mm * u;
    setMetrics(sl, measureProfile(b, res.angle_deg, sigma_base, sigma_rib, po));
    const std::size_t keep = 400, stride = std::max<std::size_t>(1, (b.size() + keep - 1) / keep);
    for (std::size_t i = 0; i < b.size(); i += stride) sl.profile.emplace_back(float(b[i].x()), float(b[i].y()));
  }
  if (cancelled) throw Cancelled();
  // Legs are continuous along a weld. Spatter or a tack close beside a toe
  // can still pass for the toe in a slice (its leg jumps by millimetres): a
  // slice whose leg is more than 1 mm from the median of its neighbours (5 mm
  // either side) is measured again with the toes sought no farther than the
  // neighbours' legs + 1 mm, and left unmeasured if it still jumps.
  {
    const std::vector<TJointSlice> first = res.slices;
    int remeasured = 0, dropped = 0;
    for (std::size_t k = 0; k < first.size(); ++k) {
      if (!first[k].valid) continue;
      std::vector<double> hs, bs;
      for (std::size_t j = 0; j < first.size(); ++j)
        if (j != k && first[j].valid && std::abs(first[j].s_mm - first[k].s_mm) <= 5.0 + 1e-9)
          hs.push_back(first[j].leg_height_mm), bs.push_back(first[j].leg_width_mm);
      if (hs.size() < 4) continue;
      const double mh = quantile(hs, 0.5), mb = quantile(bs, 0.5);
      const auto jumps = [&](const TJointSlice& sl) {
        return std::abs(sl.leg_height_mm - mh) > 1.0 || std::abs(sl.leg_width_mm - mb) > 1.0;
      };
      if (!jumps(first[k])) continue;
      ProfileOptions near_po = po;
      near_po.toe.x_max_mm = std::min(reach, std::max(mh, mb) + 1.0);
      TJointSlice& sl = res.slices[k];
      setMetrics(sl, measureProfile(bucket[k], res.angle_deg, sigma_base, sigma_rib, near_po));
      ++remeasured;
      if (sl.valid && jumps(sl)) {
        sl.valid = false;
        sl.problem = "its legs (" + formatNumber(sl.leg_height_mm) + ", " + formatNumber(sl.leg_width_mm) +
                     " mm) jump from its neighbours' (" + formatNumber(mh) + ", " + formatNumber(mb) +
                     " mm): spatter or a tack beside the bead?";
      }
      if (!sl.valid) ++dropped;
    }
    res.diagnostics["slices_remeasured"] = remeasured;
    res.diagnostics["slices_dropped_as_jumps"] = dropped;
  }
  summarise(res);
  int valid = 0;
  std::string first_problem;
  for (const auto& s : res.slices) {
    if (s.valid)
      ++valid;
    else if (first_problem.empty())
      first_problem = "at s = " + formatNumber(s.s_mm) + " mm: " + s.problem;
  }
  res.diagnostics["slices_valid"] = valid;
  res.diagnostics["slices_invalid"] = int(res.slices.size()) - valid;
  if (valid == 0) fail(cloud, "no slice along the weld shows both toes (" + first_problem + ")");
  res.timing_ms.emplace_back("profiles", msSince(t0));
  res.timing_ms.emplace_back("total", msSince(t_start));
  return res;
}

}  // namespace wb
