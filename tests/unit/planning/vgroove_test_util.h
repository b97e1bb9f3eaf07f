#pragma once
// V-groove tests' shared pieces: a simulated curved groove, and the errors of
// a groove plan against the simulator's truth (its Pt1..Pt4 curves, computed
// by the simulator from the part's geometry, cut here by each of the
// planner's section planes).
#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "algorithms/planning/bead_layout.h"
#include "algorithms/planning/vgroove_planner.h"
#include "algorithms/simulation/scan_simulator.h"

namespace wbtest {

struct GrooveCase {
  double opening_deg = 45, noise_mm = 0.03, gap0_mm = 1, gap1_mm = 3, depth0_mm = 10, depth1_mm = 8;
  double length_mm = 150, amplitude_mm = 10, spacing_mm = 0.15;
  double distance_mm = 0;  // working distance; 0 = the simulator's
  int seed = 7;
  bool camera_frame = true;  // the scan in the (randomly rolled) camera's frame, else in the part's
};

inline wb::SimulatedScan simulateGroove(const GrooveCase& c) {
  nlohmann::json p = {{"opening_angle_deg", c.opening_deg},
                      {"noise_mm", c.noise_mm},
                      {"root_gap_mm", c.gap0_mm},
                      {"root_gap_end_mm", c.gap1_mm},
                      {"depth_mm", c.depth0_mm},
                      {"depth_end_mm", c.depth1_mm},
                      {"weld_length_mm", c.length_mm},
                      {"curve_amplitude_mm", c.amplitude_mm},
                      {"spacing_mm", c.spacing_mm},
                      {"seed", c.seed},
                      {"random_pose", c.camera_frame}};
  if (c.distance_mm > 0) p["distance_mm"] = c.distance_mm;
  return wb::simulate("curved-vgroove", p);
}

inline Eigen::Vector3d jvec3(const nlohmann::json& j) {
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

// Where the plane through `c` with normal `n` cuts the polyline (the crossing
// nearest to c), false when it does not.
inline bool cutPolyline(const std::vector<Eigen::Vector3d>& poly, const Eigen::Vector3d& c, const Eigen::Vector3d& n,
                        Eigen::Vector3d& out) {
  bool found = false;
  double best = 1e300;
  for (std::size_t i = 1; i < poly.size(); ++i) {
    const double a = (poly[i - 1] - c).dot(n), b = (poly[i] - c).dot(n);
    if (a * b > 0 || a == b) continue;
    const Eigen::Vector3d x = poly[i - 1] + a / (a - b) * (poly[i] - poly[i - 1]);
    if ((x - c).norm() < best) {
      best = (x - c).norm();
      out = x;
      found = true;
    }
  }
  return found;
}

struct GrooveErrors {
  double vertex_mae_mm = 0, bottom_mae_mm = 0;  // Pt1 and Pt4; Pt2 and Pt3
  double vertex_max_mm = 0, bottom_max_mm = 0;
  double area_max_rel = 0, area_mean_rel = 0;  // |area - true| / true
  double bead_rms_mm = 0;                      // bead centres against the layout of the true section
  std::size_t sections = 0;
};

// The truth of every section the planner cut: the four truth curves met by
// its plane, in its own 2-D frame (x across, z up), roles by position (the
// planner's left may be the part's right when it runs the other way).
inline bool truthQuad(const nlohmann::json& truth, const wb::GrooveSection& g, wb::GrooveQuad& q) {
  std::vector<Eigen::Vector2d> top, bottom;
  for (const char* k : {"Pt1", "Pt4", "Pt2", "Pt3"}) {
    std::vector<Eigen::Vector3d> poly;
    for (const auto& p : truth["edges"][k]) poly.push_back(jvec3(p));
    Eigen::Vector3d x;
    if (!cutPolyline(poly, g.centre, g.tangent, x)) return false;
    const Eigen::Vector2d u((x - g.centre).dot(g.across), (x - g.centre).dot(g.up));
    (k == std::string("Pt1") || k == std::string("Pt4") ? top : bottom).push_back(u);
  }
  auto byX = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x(); };
  std::sort(top.begin(), top.end(), byX);
  std::sort(bottom.begin(), bottom.end(), byX);
  q = {top[0], bottom[0], bottom[1], top[1]};
  return true;
}

inline GrooveErrors grooveErrors(const wb::VGrooveResult& r, const nlohmann::json& truth) {
  GrooveErrors e;
  double vs = 0, bs = 0, as = 0, bead_sq = 0;
  std::size_t bead_n = 0;
  for (std::size_t k = 0; k < r.sections.size(); ++k) {
    const wb::GrooveSection& g = r.sections[k];
    wb::GrooveQuad t;
    if (!truthQuad(truth, g, t)) continue;
    ++e.sections;
    for (int f = 0; f < 4; ++f) {
      const double d = (g.profile_pt[std::size_t(f)] - t[std::size_t(f)]).norm();
      if (f == 0 || f == 3) {
        vs += d;
        e.vertex_max_mm = std::max(e.vertex_max_mm, d);
      } else {
        bs += d;
        e.bottom_max_mm = std::max(e.bottom_max_mm, d);
      }
    }
    const double area = wb::polygonArea({t[0], t[1], t[2], t[3]});
    const double rel = std::abs(g.area_mm2 - area) / area;
    as += rel;
    e.area_max_rel = std::max(e.area_max_rel, rel);
    // The true layout: the same rule on the true section.
    const wb::BeadLayout truth_layout = wb::layoutBeads(t, r.beads_per_layer);
    for (std::size_t b = 0; b < r.beads.size(); ++b) {
      for (const auto& pose : r.beads[b].poses) {
        if (pose.section != k) continue;
        const Eigen::Vector2d c = truth_layout.beads[b].centre;
        const Eigen::Vector3d want = g.centre + c.x() * g.across + c.y() * g.up;
        bead_sq += (pose.pose.p - want).squaredNorm();
        ++bead_n;
      }
    }
  }
  const double n = double(std::max<std::size_t>(1, e.sections));
  e.vertex_mae_mm = vs / (2 * n);
  e.bottom_mae_mm = bs / (2 * n);
  e.area_mean_rel = as / n;
  e.bead_rms_mm = bead_n ? std::sqrt(bead_sq / double(bead_n)) : 0;
  return e;
}

}  // namespace wbtest
