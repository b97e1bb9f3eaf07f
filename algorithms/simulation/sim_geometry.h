#pragma once
// Analytic solids for the scan simulator's ray cast (internal header).
// Every primitive is a closed solid; the camera is outside all of them, so the
// first surface a ray meets is the smallest entry distance over the solids
// (the visible surface of their union). Normals point out of the material.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <memory>
#include <vector>

namespace wb::sim {

using Eigen::Vector3d;

struct Ray {
  Vector3d o;  // origin
  Vector3d d;  // unit direction
};

struct Hit {
  double t = 0;    // distance along the ray
  Vector3d n;      // unit outward normal at the hit
  int label = -1;  // surface id of the primitive
};

class Primitive {
 public:
  explicit Primitive(int label) : label_(label) {}
  virtual ~Primitive() = default;
  // The first entry into the solid with tmin < t < tmax; fills `hit` (t, n).
  virtual bool intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const = 0;
  int label() const { return label_; }

 private:
  int label_;
};

// Intersection of half-spaces n.x + d <= 0 (n unit): plates, blocks, bevels.
class ConvexPolyhedron : public Primitive {
 public:
  explicit ConvexPolyhedron(int label) : Primitive(label) {}
  // Adds the half-space n.x <= n.p (n is normalised here).
  void addHalfSpace(const Vector3d& n, const Vector3d& p);
  bool intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const override;
  bool contains(const Vector3d& p, double eps = 0) const;

 private:
  std::vector<Vector3d> n_;
  std::vector<double> d_;
};

// An axis-aligned-in-its-own-frame box: centre, unit axes (columns), half sizes.
std::unique_ptr<ConvexPolyhedron> makeBox(int label, const Vector3d& center, const Eigen::Matrix3d& axes,
                                          const Vector3d& half);

// A finite solid cylinder with flat caps: axis through `center`, unit `axis`.
class Cylinder : public Primitive {
 public:
  Cylinder(int label, const Vector3d& center, const Vector3d& axis, double radius, double half_length)
      : Primitive(label), c_(center), u_(axis.normalized()), r_(radius), hl_(half_length) {}
  bool intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const override;

 private:
  Vector3d c_, u_;
  double r_, hl_;
};

// A solid sphere (weld spatter).
class Sphere : public Primitive {
 public:
  Sphere(int label, const Vector3d& center, double radius) : Primitive(label), c_(center), r_(radius) {}
  bool intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const override;

 private:
  Vector3d c_;
  double r_;
};

// A cone calibration block (seed 003 Fig. 26): a solid cylinder standing on
// `bottom_center` along the unit `axis`, whose top face has a concave conical
// cavity with its apex `depth` below the top and half-angle `half_angle_rad`
// (opening radius depth*tan(half_angle) <= radius).
class ConeBlock : public Primitive {
 public:
  ConeBlock(int label, const Vector3d& bottom_center, const Vector3d& axis, double radius, double height, double depth,
            double half_angle_rad);
  bool intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const override;
  Vector3d apex() const { return apex_; }

 private:
  Cylinder body_;
  Vector3d b_, u_, apex_;
  double r_, h_, depth_, cos2_, sin_, cos_, r_open_;
};

// A fillet bead of a T-joint, extruded along the part's y axis from y0 to
// y0 + length. In its cross-section (local xi = side * (x - x_root), zeta = z)
// the root is at the origin, the base runs along +xi (zeta = 0) and the rib
// face along (cos a, sin a); the toes are at b(s) on the base and h(s) on the
// rib (linear in s = y - y0) and the bead surface is the circular arc through
// them with sagitta `convexity` (> 0 bulging outward, < 0 concave).
struct BeadShape {
  double x_root = 0, side = 1, angle_rad = 0;
  double y0 = 0, length = 0;
  double h0 = 0, h1 = 0, b0 = 0, b1 = 0, convexity = 0;
  double legHeight(double s) const;
  double legWidth(double s) const;
};

class FilletBead : public Primitive {
 public:
  FilletBead(int label, const BeadShape& shape);
  bool intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const override;
  // Signed inside function: <= 0 inside the bead, a lower bound of the
  // distance (up to the factor lipschitz_) outside.
  double field(const Vector3d& p) const;

 private:
  BeadShape s_;
  Vector3d box_min_, box_max_;  // bound in the part frame
  double lipschitz_;
  double ca_, sa_;  // cos and sin of the angle between base and rib
};

// A plate z in [-thickness, 0], |y| <= half_length, bounded on one side by a
// seam or groove wall and on the other by a plane. The seam's centre line is
// x = c(y) = amplitude * sin(2 pi y / wavelength) (amplitude 0: straight); at
// height z its half-opening is H(y, z) = g(y) / 2 + max(0, z + d(y)) *
// bevel_tan, g(y) going linearly from gap0 at y = -L/2 to gap1 at y = +L/2
// and the bevel depth d(y) from bevel_depth to bevel_depth_end (< 0: constant)
// (bevel_depth 0: a butt seam's plain gap; else a V-groove's bevel above a
// root face). side = -1 is the plate x <= c(y) - H, x >= -outer; side = +1
// the plate x >= c(y) + H, x <= outer. The wall is found by sphere tracing a
// Lipschitz bound of side * (x - c(y)) - H along the ray.
struct SeamPlateShape {
  int side = -1;
  double gap0 = 0, gap1 = 0, amplitude = 0, wavelength = 1, half_length = 0, outer = 0, thickness = 0;
  double bevel_depth = 0, bevel_tan = 0, bevel_depth_end = -1;
  double c(double y) const;
  double dc(double y) const;  // c'(y)
  double gap(double y) const { return gap0 + (gap1 - gap0) * (y + half_length) / (2 * half_length); }
  double depth(double y) const {
    return bevel_depth_end < 0 ? bevel_depth
                               : bevel_depth + (bevel_depth_end - bevel_depth) * (y + half_length) / (2 * half_length);
  }
  double halfOpening(double y, double z) const { return 0.5 * gap(y) + std::max(0.0, z + depth(y)) * bevel_tan; }
};

class SeamPlate : public Primitive {
 public:
  SeamPlate(int label, const SeamPlateShape& shape);
  bool intersect(const Ray& ray, double tmin, double tmax, Hit& hit) const override;

 private:
  // <= 0 inside the seam side of the plate (ignoring the planes).
  double wall(const Vector3d& p) const { return s_.halfOpening(p.y(), p.z()) - s_.side * (p.x() - s_.c(p.y())); }
  SeamPlateShape s_;
  ConvexPolyhedron box_;  // the planes: top, bottom, ends, outer edge
  double slope_y_;        // bound of |d wall / dy|
};

struct Scene {
  std::vector<std::unique_ptr<Primitive>> primitives;
  bool intersect(const Ray& ray, double tmax, Hit& hit) const;
};

}  // namespace wb::sim
