#pragma once
// Model seams written from their formulas (not from the matcher), and
// observations of them: a stretch of the seam, moved rigidly, with noise and
// outliers, as a camera would see a part placed anywhere in the cell.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "algorithms/planning/seam_model_library.h"

namespace wb::test {

constexpr double kPi = 3.14159265358979323846;

// The narrow butt seam of seed 004's S-shaped part (the simulator's
// narrow-seam shape): x = A sin(2 pi y / L), y in [-L/2, L/2], z = 0.
inline std::vector<Eigen::Vector3d> sSeam(double amplitude, double length, double spacing = 0.5) {
  std::vector<Eigen::Vector3d> out;
  const int n = int(std::ceil(length / spacing));
  for (int i = 0; i <= n; ++i) {
    const double y = -length / 2 + length * i / n;
    out.emplace_back(amplitude * std::sin(2 * kPi * y / length), y, 0);
  }
  return out;
}

// A pipe saddle: the main pipe (radius R) along x, the branch (radius r <= R)
// along z, its axis offset by e along y: x = r cos(phi), y = e + r sin(phi),
// z = sqrt(R^2 - y^2). Closed; `count` points round the branch.
inline std::vector<Eigen::Vector3d> saddleSeam(double R, double r, double e = 0, int count = 400) {
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < count; ++i) {
    const double phi = 2 * kPi * i / count;
    const double y = e + r * std::sin(phi);
    out.emplace_back(r * std::cos(phi), y, std::sqrt(R * R - y * y));
  }
  return out;
}

inline std::vector<Eigen::Vector3d> straightSeam(double length, double spacing = 0.5) {
  std::vector<Eigen::Vector3d> out;
  const int n = int(std::ceil(length / spacing));
  for (int i = 0; i <= n; ++i) out.emplace_back(0, -length / 2 + length * i / n, 0);
  return out;
}

// A circular arc of radius rho over `angle_deg` in z = 0.
inline std::vector<Eigen::Vector3d> arcSeam(double rho, double angle_deg, double spacing = 0.5) {
  std::vector<Eigen::Vector3d> out;
  const double a = angle_deg * kPi / 180;
  const int n = int(std::ceil(rho * a / spacing));
  for (int i = 0; i <= n; ++i) out.emplace_back(rho * std::cos(a * i / n), rho * std::sin(a * i / n), 0);
  return out;
}

// Two legs at a right angle joined by a quarter circle of radius `bend`, in z = 0.
inline std::vector<Eigen::Vector3d> cornerSeam(double leg, double bend, double spacing = 0.5) {
  std::vector<Eigen::Vector3d> out;
  for (double y = -leg; y < 0; y += spacing) out.emplace_back(0, y, 0);
  const int n = int(std::ceil(bend * kPi / 2 / spacing));
  for (int i = 0; i < n; ++i) {
    const double t = kPi / 2 * i / n;
    out.emplace_back(bend - bend * std::cos(t), bend * std::sin(t), 0);
  }
  for (double x = bend; x <= bend + leg + 1e-9; x += spacing) out.emplace_back(x, bend, 0);
  return out;
}

// A seam that leaves the plane: the S with a rise, x = A sin(2 pi y / L), z = B (1 - cos(2 pi y / L)).
inline std::vector<Eigen::Vector3d> spatialSeam(double A, double B, double length, double spacing = 0.5) {
  std::vector<Eigen::Vector3d> out;
  const int n = int(std::ceil(length / spacing));
  for (int i = 0; i <= n; ++i) {
    const double y = -length / 2 + length * i / n;
    out.emplace_back(A * std::sin(2 * kPi * y / length), y, B * (1 - std::cos(2 * kPi * y / length)));
  }
  return out;
}

inline SeamModel model(const std::string& name, std::vector<Eigen::Vector3d> pts, bool closed = false) {
  SeamModel m;
  m.name = name;
  m.points = std::move(pts);
  m.closed = closed;
  return m;
}

// Eleven models with near-duplicates: the S at three amplitudes and two
// lengths, saddles of three radius pairs and an offset, a straight seam, an
// arc, a corner and a spatial S.
inline SeamModelLibrary testLibrary() {
  SeamModelLibrary lib;
  lib.source = "test library";
  lib.models = {model("S150-A12", sSeam(12, 150)),
                model("S150-A10", sSeam(10, 150)),
                model("S150-A14", sSeam(14, 150)),
                model("S200-A12", sSeam(12, 200)),
                model("saddle-R50-r25", saddleSeam(50, 25), true),
                model("saddle-R50-r30", saddleSeam(50, 30), true),
                model("saddle-R60-r25", saddleSeam(60, 25), true),
                model("saddle-R50-r25-e10", saddleSeam(50, 25, 10), true),
                model("straight-150", straightSeam(150)),
                model("arc-R80-120", arcSeam(80, 120)),
                model("corner-60", cornerSeam(60, 5)),
                model("spatial-S150", spatialSeam(12, 8, 150))};
  return lib;
}

struct Observed {
  std::vector<Eigen::Vector3d> points;
  Eigen::Isometry3d observed_T_model = Eigen::Isometry3d::Identity();  // the truth
  std::vector<bool> outlier;
};

// `fraction` of the model's polyline from `start` (a fraction of its
// length), `count` points at equal arc length, moved by a rotation of
// `angle_deg` about a random axis and a translation of `shift_mm` in a random
// direction, Gaussian noise `sigma_mm` per axis, `outliers` of the points
// thrown 2-20 mm off.
inline Observed observe(const SeamModel& m, double start, double fraction, std::size_t count, double angle_deg,
                        double shift_mm, double sigma_mm, double outliers, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0, 1);
  std::uniform_real_distribution<double> uni(0, 1);
  std::vector<double> s{0};
  const std::size_t n = m.points.size();
  const std::size_t segs = m.closed ? n : n - 1;
  for (std::size_t i = 0; i < segs; ++i) s.push_back(s.back() + (m.points[(i + 1) % n] - m.points[i]).norm());
  const double L = s.back();
  auto at = [&](double t) {
    t = m.closed ? std::fmod(t + 10 * L, L) : std::clamp(t, 0.0, L);
    std::size_t j = std::size_t(std::upper_bound(s.begin(), s.end(), t) - s.begin());
    j = std::clamp<std::size_t>(j, 1, s.size() - 1);
    const double f = (t - s[j - 1]) / (s[j] - s[j - 1]);
    return Eigen::Vector3d(m.points[j - 1] + f * (m.points[j % n] - m.points[j - 1]));
  };
  Observed o;
  Eigen::Vector3d axis(gauss(rng), gauss(rng), gauss(rng));
  Eigen::Vector3d dir(gauss(rng), gauss(rng), gauss(rng));
  // The camera looks down on the part (its z into the scene is the part's -z), then the part is turned.
  o.observed_T_model.linear() = Eigen::AngleAxisd(angle_deg * kPi / 180, axis.normalized()).toRotationMatrix() *
                                Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  o.observed_T_model.translation() = shift_mm * dir.normalized() + Eigen::Vector3d(0, 0, 400);
  for (std::size_t i = 0; i < count; ++i) {
    const double t = L * (start + fraction * double(i) / double(count - 1));
    Eigen::Vector3d p = o.observed_T_model * at(t);
    p += sigma_mm * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
    const bool out = uni(rng) < outliers;
    if (out) p += (2 + 18 * uni(rng)) * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
    o.points.push_back(p);
    o.outlier.push_back(out);
  }
  return o;
}

struct PathError {
  Eigen::Vector3d rmse_axis = Eigen::Vector3d::Zero();  // per camera axis
  double rms = 0, max = 0;
};

// Each model point moved by the estimate against the true curve (the model
// moved by the truth): the nearest point of the true polyline. A symmetric
// model (the S, a saddle) fits a symmetric placement as well as the true
// one; the path is then the same curve, welded from another start.
inline PathError pathError(const SeamModel& m, const Eigen::Isometry3d& est_observed_T_model,
                           const Eigen::Isometry3d& true_observed_T_model) {
  std::vector<Eigen::Vector3d> truth;
  for (const auto& p : m.points) truth.push_back(true_observed_T_model * p);
  const std::size_t n = truth.size(), segs = m.closed ? n : n - 1;
  PathError e;
  for (const auto& p : m.points) {
    const Eigen::Vector3d x = est_observed_T_model * p;
    Eigen::Vector3d best = truth[0];
    for (std::size_t j = 0; j < segs; ++j) {
      const Eigen::Vector3d a = truth[j], d = truth[(j + 1) % n] - a;
      const double u = std::clamp((x - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
      if ((a + u * d - x).squaredNorm() < (best - x).squaredNorm()) best = a + u * d;
    }
    const Eigen::Vector3d d = x - best;
    e.rmse_axis += d.cwiseAbs2();
    e.rms += d.squaredNorm();
    e.max = std::max(e.max, d.norm());
  }
  e.rmse_axis = (e.rmse_axis / double(m.points.size())).cwiseSqrt();
  e.rms = std::sqrt(e.rms / double(m.points.size()));
  return e;
}

}  // namespace wb::test
