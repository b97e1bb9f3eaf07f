#include "algorithms/simulation/sim_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wb::sim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

// ---- ConvexPolyhedron ---------------------------------------------------------------------------------------------

void ConvexPolyhedron::addHalfSpace(const Vector3d& n, const Vector3d& p) {
  const Vector3d u = n.normalized();
  n_.push_back(u);
  d_.push_back(-u.dot(p));
}

bool ConvexPolyhedron::contains(const Vector3d& p, double eps) const {
  for (std::size_t i = 0; i < n_.size(); ++i)
    if (n_[i].dot(p) + d_[i] > eps) return false;
  return true;
}

// Slab clipping (Cyrus-Beck): the entry is the last plane the ray enters.
bool ConvexPolyhedron::intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const {
  double t0 = tmin, t1 = tmax;
  int entry = -1;
  for (std::size_t i = 0; i < n_.size(); ++i) {
    const double denom = n_[i].dot(ray.d);
    const double dist = n_[i].dot(ray.o) + d_[i];  // > 0: origin outside this half-space
    if (std::abs(denom) < 1e-15) {
      if (dist > 0) return false;
      continue;
    }
    const double t = -dist / denom;
    if (denom < 0) {
      if (t > t0) {
        t0 = t;
        entry = static_cast<int>(i);
      }
    } else if (t < t1) {
      t1 = t;
    }
    if (t0 > t1) return false;
  }
  if (entry < 0) return false;  // the solid is entered before tmin (or the origin is inside)
  hit.t = t0;
  hit.n = n_[entry];
  return true;
}

std::unique_ptr<ConvexPolyhedron> makeBox(int label, const Vector3d& center, const Eigen::Matrix3d& axes,
                                          const Vector3d& half) {
  auto box = std::make_unique<ConvexPolyhedron>(label);
  for (int k = 0; k < 3; ++k) {
    const Vector3d a = axes.col(k).normalized();
    box->addHalfSpace(a, center + half[k] * a);
    box->addHalfSpace(-a, center - half[k] * a);
  }
  return box;
}

// ---- Cylinder -----------------------------------------------------------------------------------------------------

// The solid is the intersection of an infinite cylinder and a slab, both
// convex: the entry is the later of the two entries.
bool Cylinder::intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const {
  const Vector3d w = ray.o - c_;
  const double du = ray.d.dot(u_), wu = w.dot(u_);
  // Slab |axial| <= hl.
  double tz0 = -kInf, tz1 = kInf;
  if (std::abs(du) < 1e-15) {
    if (std::abs(wu) > hl_) return false;
  } else {
    tz0 = (-hl_ - wu) / du;
    tz1 = (hl_ - wu) / du;
    if (tz0 > tz1) std::swap(tz0, tz1);
  }
  // Radial |perp| <= r.
  const Vector3d dp = ray.d - du * u_, wp = w - wu * u_;
  const double a = dp.squaredNorm(), b = 2 * dp.dot(wp), c = wp.squaredNorm() - r_ * r_;
  double ts0 = -kInf, ts1 = kInf;
  if (a < 1e-15) {
    if (c > 0) return false;
  } else {
    const double disc = b * b - 4 * a * c;
    if (disc < 0) return false;
    const double sq = std::sqrt(disc);
    // Numerically stable roots.
    const double q = -0.5 * (b + (b >= 0 ? sq : -sq));
    double r0 = q / a, r1 = (q != 0) ? c / q : r0;
    if (r0 > r1) std::swap(r0, r1);
    ts0 = r0;
    ts1 = r1;
  }
  const double t0 = std::max(tz0, ts0), t1 = std::min(tz1, ts1);
  if (t0 > t1 || t0 <= tmin || t0 >= tmax) return false;
  hit.t = t0;
  if (ts0 >= tz0) {
    const Vector3d p = w + t0 * ray.d;
    hit.n = (p - p.dot(u_) * u_).normalized();
  } else {
    hit.n = du < 0 ? u_ : Vector3d(-u_);
  }
  return true;
}

// ---- Sphere -------------------------------------------------------------------------------------------------------

bool Sphere::intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const {
  const Vector3d w = ray.o - c_;
  const double b = w.dot(ray.d), c = w.squaredNorm() - r_ * r_;
  const double disc = b * b - c;
  if (disc < 0) return false;
  const double t0 = -b - std::sqrt(disc);  // the entry (the camera is outside)
  if (t0 <= tmin || t0 >= tmax) return false;
  hit.t = t0;
  hit.n = (w + t0 * ray.d).normalized();
  return true;
}

// ---- ConeBlock ----------------------------------------------------------------------------------------------------

ConeBlock::ConeBlock(int label, const Vector3d& bottom_center, const Vector3d& axis, double radius, double height,
                     double depth, double half_angle_rad)
    : Primitive(label),
      body_(label, bottom_center + 0.5 * height * axis.normalized(), axis, radius, 0.5 * height),
      b_(bottom_center),
      u_(axis.normalized()),
      r_(radius),
      h_(height),
      depth_(depth) {
  apex_ = b_ + (h_ - depth_) * u_;
  cos_ = std::cos(half_angle_rad);
  sin_ = std::sin(half_angle_rad);
  cos2_ = cos_ * cos_;
  r_open_ = depth_ * std::tan(half_angle_rad);
}

// A ray that enters the cylinder through the top face inside the opening is
// in the cavity (air) and goes on to the cone surface; any other entry is
// into material (the cavity never reaches the side wall: r_open <= r).
bool ConeBlock::intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const {
  Hit body;
  if (!body_.intersect(ray, tmin, tmax, body)) return false;
  const Vector3d p = ray.o + body.t * ray.d;
  const Vector3d q = p - apex_;
  const double qu = q.dot(u_);
  const bool top = body.n.dot(u_) > 0.5;
  if (!top || (q - qu * u_).norm() >= r_open_) {
    hit = body;
    return true;
  }
  // Cone (x - apex).u = |x - apex| cos(half angle), upper nappe.
  const Vector3d w = ray.o - apex_;
  const double du = ray.d.dot(u_), wu = w.dot(u_);
  const double a = du * du - cos2_;
  const double b = 2 * (du * wu - cos2_ * ray.d.dot(w));
  const double c = wu * wu - cos2_ * w.squaredNorm();
  double roots[2];
  int nroots = 0;
  if (std::abs(a) < 1e-12) {
    if (std::abs(b) > 1e-15) roots[nroots++] = -c / b;
  } else {
    const double disc = b * b - 4 * a * c;
    if (disc >= 0) {
      const double sq = std::sqrt(disc);
      const double qq = -0.5 * (b + (b >= 0 ? sq : -sq));
      roots[nroots++] = qq / a;
      if (qq != 0) roots[nroots++] = c / qq;
    }
  }
  double best = kInf;
  for (int k = 0; k < nroots; ++k) {
    const double t = roots[k];
    if (t <= body.t || t >= tmax) continue;
    const double axial = wu + t * du;
    if (axial < -1e-9 || axial > depth_ + 1e-9) continue;
    best = std::min(best, t);
  }
  if (!std::isfinite(best)) {  // numerically degenerate (through the apex): keep the top face
    hit = body;
    return true;
  }
  hit.t = best;
  const Vector3d x = w + best * ray.d;
  Vector3d radial = x - x.dot(u_) * u_;
  const double rn = radial.norm();
  radial = rn > 1e-12 ? Vector3d(radial / rn) : Vector3d(-ray.d - (-ray.d).dot(u_) * u_).normalized();
  hit.n = (sin_ * u_ - cos_ * radial).normalized();
  hit.label = label();
  return true;
}

// ---- FilletBead ---------------------------------------------------------------------------------------------------

double BeadShape::legHeight(double s) const {
  const double f = length > 0 ? std::clamp(s / length, 0.0, 1.0) : 0.0;
  return h0 + (h1 - h0) * f;
}
double BeadShape::legWidth(double s) const {
  const double f = length > 0 ? std::clamp(s / length, 0.0, 1.0) : 0.0;
  return b0 + (b1 - b0) * f;
}

FilletBead::FilletBead(int label, const BeadShape& shape) : Primitive(label), s_(shape) {
  const double hm = std::max(s_.h0, s_.h1), bm = std::max(s_.b0, s_.b1), c = std::abs(s_.convexity);
  const double ca = std::cos(s_.angle_rad), sa = std::sin(s_.angle_rad);
  ca_ = ca;
  sa_ = sa;
  const double margin = 0.05;
  const double xi_lo = std::min(0.0, hm * ca) - c - margin, xi_hi = std::max(bm, hm * ca) + c + margin;
  const double x_a = s_.x_root + s_.side * xi_lo, x_b = s_.x_root + s_.side * xi_hi;
  box_min_ = Vector3d(std::min(x_a, x_b), s_.y0 - margin, -margin);
  box_max_ = Vector3d(std::max(x_a, x_b), s_.y0 + s_.length + margin, hm * sa + c + margin);
  // How fast the field can change along a unit step: 1 in the cross-section
  // plus the drift of the toes (and so of the chord and arc) along the weld.
  const double slope = s_.length > 0 ? std::max(std::abs(s_.h1 - s_.h0), std::abs(s_.b1 - s_.b0)) / s_.length : 0;
  lipschitz_ = 1.0 + 12.0 * slope;
}

double FilletBead::field(const Vector3d& p) const {
  const double s = p.y() - s_.y0;
  const double xi = s_.side * (p.x() - s_.x_root), ze = p.z();
  const double h = s_.legHeight(s), b = s_.legWidth(s);
  const double ca = ca_, sa = sa_;
  const double f_end = std::max(-s, s - s_.length);
  const double f_base = -ze;
  const double f_rib = -(sa * xi - ca * ze);
  const Eigen::Vector2d q(xi, ze), tb(b, 0), tr(h * ca, h * sa);
  const Eigen::Vector2d ch = tr - tb;
  const double lc = ch.norm();
  Eigen::Vector2d nc(ch.y() / lc, -ch.x() / lc);
  if (nc.dot(tb) < 0) nc = -nc;  // away from the root
  const double f_chord = nc.dot(q - tb);
  double inner = f_chord;
  const double c = s_.convexity;
  if (std::abs(c) > 1e-9) {
    const double ac = std::abs(c);
    const double rho = (0.25 * lc * lc + ac * ac) / (2 * ac);
    const Eigen::Vector2d m = 0.5 * (tb + tr);
    if (c > 0) {  // bead = triangle plus the circular segment beyond the chord
      const Eigen::Vector2d o = m + (ac - rho) * nc;
      inner = std::min(f_chord, (q - o).norm() - rho);
    } else {  // triangle minus the circular segment inside the chord
      const Eigen::Vector2d o = m + (rho - ac) * nc;
      inner = std::max(f_chord, rho - (q - o).norm());
    }
  }
  return std::max(std::max(f_end, f_base), std::max(f_rib, inner));
}

// Sphere tracing inside the bounding box with the field as a conservative
// distance, then bisection on the bracket; the normal is the field's gradient.
bool FilletBead::intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const {
  double t0 = tmin, t1 = tmax;
  for (int k = 0; k < 3; ++k) {
    const double dk = ray.d[k], ok = ray.o[k];
    if (std::abs(dk) < 1e-15) {
      if (ok < box_min_[k] || ok > box_max_[k]) return false;
      continue;
    }
    double a = (box_min_[k] - ok) / dk, b = (box_max_[k] - ok) / dk;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  auto at = [&](double t) { return field(ray.o + t * ray.d); };
  double t = t0, g = at(t);
  bool found = g <= 0;
  double lo = t, hi = t;
  constexpr double kMinStep = 2e-4;
  for (int it = 0; !found && it < 20000; ++it) {
    const double step = std::max(0.9 * g / lipschitz_, kMinStep);
    const double tn = t + step;
    if (tn > t1) {
      // Last look at the far end of the box.
      if (t < t1 && at(t1) <= 0) {
        lo = t;
        hi = t1;
        found = true;
      }
      break;
    }
    const double gn = at(tn);
    if (gn <= 0) {
      lo = t;
      hi = tn;
      found = true;
      break;
    }
    t = tn;
    g = gn;
  }
  if (!found) return false;
  if (hi > lo) {
    // Illinois (regula falsi that halves the stale end's weight): keeps the
    // bracket like bisection but converges superlinearly; to 1e-9 mm.
    double g_lo = at(lo), g_hi = at(hi);
    int side = 0;
    for (int it = 0; it < 60 && hi - lo > 1e-9; ++it) {
      double mid = (g_lo > g_hi) ? (lo * g_hi - hi * g_lo) / (g_hi - g_lo) : 0.5 * (lo + hi);
      if (!(mid > lo && mid < hi)) mid = 0.5 * (lo + hi);
      const double gm = at(mid);
      if (gm <= 0) {
        hi = mid;
        g_hi = gm;
        if (side == -1) g_lo *= 0.5;
        side = -1;
      } else {
        lo = mid;
        g_lo = gm;
        if (side == 1) g_hi *= 0.5;
        side = 1;
      }
      if (gm == 0) break;
    }
  }
  if (hi <= tmin || hi >= tmax) return false;
  hit.t = hi;
  const Vector3d p = ray.o + hi * ray.d;
  const double e = 1e-6;
  Vector3d grad;
  for (int k = 0; k < 3; ++k) {
    Vector3d a = p, b = p;
    a[k] += e;
    b[k] -= e;
    grad[k] = (field(a) - field(b)) / (2 * e);
  }
  const double gn = grad.norm();
  hit.n = gn > 1e-12 ? Vector3d(grad / gn) : Vector3d(-ray.d);
  return true;
}

// ---- Scene --------------------------------------------------------------------------------------------------------

// ---- SeamPlate ----------------------------------------------------------------------------------------------------

double SeamPlateShape::c(double y) const {
  return amplitude == 0 ? 0.0 : amplitude * std::sin(2 * M_PI * y / wavelength);
}
double SeamPlateShape::dc(double y) const {
  return amplitude == 0 ? 0.0 : amplitude * 2 * M_PI / wavelength * std::cos(2 * M_PI * y / wavelength);
}

SeamPlate::SeamPlate(int label, const SeamPlateShape& shape)
    : Primitive(label),
      s_(shape),
      box_(label),
      slope_y_(std::abs(shape.amplitude) * 2 * M_PI / shape.wavelength +
               std::abs(shape.gap1 - shape.gap0) / (4 * shape.half_length) +
               (shape.bevel_depth_end < 0 ? 0.0
                                          : std::abs(shape.bevel_depth_end - shape.bevel_depth) * shape.bevel_tan /
                                                (2 * shape.half_length))) {
  box_.addHalfSpace(Vector3d::UnitZ(), Vector3d::Zero());
  box_.addHalfSpace(-Vector3d::UnitZ(), Vector3d(0, 0, -shape.thickness));
  box_.addHalfSpace(Vector3d::UnitY(), Vector3d(0, shape.half_length, 0));
  box_.addHalfSpace(-Vector3d::UnitY(), Vector3d(0, -shape.half_length, 0));
  box_.addHalfSpace(Vector3d(shape.side, 0, 0), Vector3d(shape.side * shape.outer, 0, 0));
}

bool SeamPlate::intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const {
  // Entry and exit of the convex part; the solid is that part where wall() <= 0.
  Hit entry;
  if (!box_.intersect(ray, tmin, tmax, entry)) return false;
  // The exit: the first plane the ray leaves through.
  double t1 = tmax;
  auto clip = [&](double o, double d, double lo, double hi) {
    if (std::abs(d) < 1e-15) return;
    const double ta = (lo - o) / d, tb = (hi - o) / d;
    t1 = std::min(t1, std::max(ta, tb));
  };
  clip(ray.o.z(), ray.d.z(), -s_.thickness, 0);
  clip(ray.o.y(), ray.d.y(), -s_.half_length, s_.half_length);
  clip(ray.o.x(), ray.d.x(), s_.side < 0 ? -s_.outer : -1e300, s_.side < 0 ? 1e300 : s_.outer);
  double t = entry.t;
  double f = wall(ray.o + t * ray.d);
  if (f <= 0) {
    hit = entry;
    return true;
  }
  // |d wall / dt| <= |d.x| + slope_y |d.y| + bevel_tan |d.z|.
  const double lip = std::abs(ray.d.x()) + slope_y_ * std::abs(ray.d.y()) + s_.bevel_tan * std::abs(ray.d.z()) + 1e-12;
  if (f > lip * (t1 - t)) return false;  // cannot reach the wall inside the plate
  for (int it = 0; it < 200 && t <= t1; ++it) {
    if (f <= 1e-9) break;
    t += f / lip;
    f = wall(ray.o + t * ray.d);
  }
  if (f > 1e-9 || t > t1 || t >= tmax) return false;
  const Vector3d p = ray.o + t * ray.d;
  hit.t = t;
  const double dgap = (s_.gap1 - s_.gap0) / (2 * s_.half_length);
  const bool on_bevel = p.z() > -s_.depth(p.y());
  const double dz = on_bevel ? s_.bevel_tan : 0.0;
  const double ddepth = on_bevel && s_.bevel_depth_end >= 0
                            ? (s_.bevel_depth_end - s_.bevel_depth) / (2 * s_.half_length) * s_.bevel_tan
                            : 0.0;
  hit.n = Vector3d(-s_.side, 0.5 * dgap + ddepth + s_.side * s_.dc(p.y()), dz).normalized();
  return true;
}

bool Scene::intersect(const Ray& ray, double tmax, Hit& hit) const {
  bool any = false;
  double best = tmax;
  for (const auto& prim : primitives) {
    Hit h;
    if (prim->intersect(ray, 1e-9, best, h)) {
      best = h.t;
      hit = h;
      hit.label = prim->label();
      any = true;
    }
  }
  return any;
}

}  // namespace wb::sim
