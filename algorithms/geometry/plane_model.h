#pragma once
// The plane model: n . p + d = 0 with n unit. Minimal sample: three points;
// least-squares refit: the smallest principal axis of the inliers' moments.
#include <Eigen/Core>

namespace wb::geometry {

struct PlaneModel {
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();  // unit normal
  double d = 0;
  // Signed distance (positive on the normal's side).
  double distance(const Eigen::Vector3d& p) const { return n.dot(p) + d; }
};

// The plane through a, b, c; false when they are collinear or coincide.
bool planeFromPoints(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, PlaneModel& out);

// Sums for a least-squares plane (of points relative to an origin near them).
struct PlaneMoments {
  double count = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();  // sum of p p^T
  double sqDist = 0;                                // sum of squared distances to the scoring plane (optional)
  void add(const Eigen::Vector3d& p) {
    count += 1;
    sum += p;
    outer += p * p.transpose();
  }
  void merge(const PlaneMoments& m) {
    count += m.count;
    sum += m.sum;
    outer += m.outer;
    sqDist += m.sqDist;
  }
};

// The least-squares plane of the moments (PCA), in the moments'
// coordinates; false when degenerate (fewer than 3 points, all collinear).
// sigma: the RMS distance of the points to it; cov: their covariance.
bool planeFromMoments(const PlaneMoments& m, PlaneModel& out, double* sigma = nullptr, Eigen::Matrix3d* cov = nullptr);

}  // namespace wb::geometry
