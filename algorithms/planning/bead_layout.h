#pragma once
// The multi-layer, multi-bead layout of a groove's cross-section (seed 003
// §2.2.3), in the section's plane: 2-D points (x across the groove, left
// negative; z up, out of the groove).
//
// The section is the quadrilateral Pt1 (left top edge), Pt2 (left bevel's
// lower end), Pt3 (right bevel's lower end), Pt4 (right top edge). Layers are
// bands between cut lines that run from the left bevel to the right one,
// L(tau) = Pt2 + tau (Pt1 - Pt2), R(tau) = Pt3 + tau (Pt4 - Pt3), tau = 0 at
// the root and 1 at the top (horizontal cuts when the groove is a trapezoid);
// each layer holds as many beads' share of the area as it has beads, and its
// beads split it into pieces of equal area by cuts from its lower edge to its
// upper one. The area of the band below tau (and of the piece left of a cut)
// is a quadratic in the cut's parameter, so every cut is solved exactly:
// "equal number of passes per layer, equal cross-section", the root layer a
// trapezoid (or a triangle without a root gap), the cap a trapezoid.
//
// The torch point of a bead is its centroid; its torch axis (from the wire tip
// up the torch) is perpendicular to the long diagonal for a parallelogram and
// along the centroid line (the middle of its lower edge to the middle of its
// upper edge) for a trapezoid (seed 003 §2.2.3).
//
// The affine map carries a planar model's points A-D onto a section's Pt1-Pt4
// in 3-D (least squares over the four correspondences, seed 003 §2.2.3).
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace wb {

using GrooveQuad = std::array<Eigen::Vector2d, 4>;  // Pt1, Pt2, Pt3, Pt4

// Area of a simple polygon (absolute, shoelace).
double polygonArea(const std::vector<Eigen::Vector2d>& polygon);
Eigen::Vector2d polygonCentroid(const std::vector<Eigen::Vector2d>& polygon);

struct Bead {
  int layer = 1, bead = 1;                // from 1; beads from the left
  std::array<Eigen::Vector2d, 4> corner;  // lower left, lower right, upper right, upper left
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d axis = Eigen::Vector2d::UnitY();  // unit, torch axis in the section
  bool parallelogram = false;
  double area_mm2 = 0;
};

struct BeadLayout {
  std::vector<int> beads_per_layer;
  std::vector<Bead> beads;  // welding order: layer by layer from the root, left to right
  double area_mm2 = 0;      // of the section
};

// The beads of each layer for a section of `area_mm2` and a standard bead of
// `bead_area_mm2`: n = round(area / bead area) beads (at least one, and at
// least one a layer), in `layers` layers (0: the triangular number nearest
// n's, layer k holding about k beads' share), the counts growing from the
// root to the cap. Throws std::invalid_argument for a bead area <= 0.
std::vector<int> beadsPerLayer(double area_mm2, double bead_area_mm2, int layers);

// The layout of `q` (which must be convex, Pt1 and Pt4 above Pt2 and Pt3).
// Throws std::invalid_argument naming the problem for an empty list, a layer
// with no beads, a degenerate or non-convex section.
BeadLayout layoutBeads(const GrooveQuad& q, const std::vector<int>& beads_per_layer);

// x = A u + b, u in a planar model, x in 3-D.
struct AffineMap2To3 {
  Eigen::Matrix<double, 3, 2> A = Eigen::Matrix<double, 3, 2>::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  Eigen::Vector3d point(const Eigen::Vector2d& u) const { return A * u + b; }
  Eigen::Vector3d direction(const Eigen::Vector2d& d) const { return (A * d).normalized(); }
};

// The least-squares affine map of `from` onto `to` (at least three points, not
// all on a line; false otherwise). rms: the residual's RMS, when given.
bool fitAffineMap(const std::vector<Eigen::Vector2d>& from, const std::vector<Eigen::Vector3d>& to, AffineMap2To3& out,
                  double* rms = nullptr);

// Speed compensation (seed 003): v = v_standard S_standard / S_actual when
// S_actual departs from S_standard by more than `threshold` (a fraction), else
// v_standard; then clamped to [v_min, v_max] (clamped is set when it was).
double compensatedSpeed(double v_standard, double area_standard, double area_actual, double threshold, double v_min,
                        double v_max, bool* clamped = nullptr);

}  // namespace wb
