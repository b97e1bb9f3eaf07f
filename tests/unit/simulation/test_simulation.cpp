// The scan simulator's geometry, checked against hand formulas and against
// its own truth from independent directions (points on truth surfaces, truth
// quantities recomputed from truth primitives, invariance under pose).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

#include "algorithms/core/error.h"
#include "algorithms/simulation/scan_simulator.h"
#include "truth_json.h"

#ifdef _OPENMP
#include <omp.h>
#endif

using Eigen::Vector3d;
using nlohmann::json;

namespace {

constexpr double kDeg = M_PI / 180;

using wb::test::pose;
using wb::test::vec;

double planeDistance(const json& plane, const Vector3d& p) {
  return plane[0].get<double>() * p.x() + plane[1].get<double>() * p.y() + plane[2].get<double>() * p.z() +
         plane[3].get<double>();
}

Vector3d planeNormal(const json& plane) { return Vector3d(plane[0], plane[1], plane[2]); }

double lineDistance(const Vector3d& p, const Vector3d& a, const Vector3d& d) {
  const Vector3d w = p - a;
  return (w - w.dot(d) * d).norm();
}

std::vector<Vector3d> points(const wb::SimulatedScan& s) {
  std::vector<Vector3d> out;
  for (const auto& q : *s.cloud->points) out.emplace_back(q.x, q.y, q.z);
  return out;
}

// Points in the part frame (through the truth's camera_T_part).
std::vector<Vector3d> partPoints(const wb::SimulatedScan& s) {
  const Eigen::Isometry3d part_T_scan = pose(s.truth["camera_T_part"]).inverse();
  std::vector<Vector3d> out;
  for (const auto& q : *s.cloud->points) out.push_back(part_T_scan * Vector3d(q.x, q.y, q.z));
  return out;
}

// Fraction of the values whose magnitude is below `limit`.
double fractionWithin(const std::vector<double>& v, double limit) {
  if (v.empty()) return 0;
  return double(std::count_if(v.begin(), v.end(), [&](double d) { return std::abs(d) < limit; })) / v.size();
}

json tjointParams(json extra = json::object()) {
  json p = {{"seed", 7}, {"spacing_mm", 0.6}, {"noise_mm", 0.03}, {"outlier_fraction", 0.0}};
  p.update(extra);
  return p;
}

}  // namespace

// ---- declarations -----------------------------------------------------------------------------------------------

TEST(Simulator, ShapesAndDeclarations) {
  const std::vector<std::string> expected = {"tjoint",  "mesh", "cones",       "saddle",
                                             "vgroove", "pipe", "narrow-seam", "curved-vgroove"};
  EXPECT_EQ(wb::simulatorShapes(), expected);
  for (const auto& shape : expected) {
    const auto& d = wb::simulatorDecl(shape);
    std::set<std::string> keys;
    for (const auto& p : d.params) EXPECT_TRUE(keys.insert(p.key).second) << shape << ": " << p.key << " twice";
    for (const char* k : {"seed", "noise_mm", "outlier_fraction", "spacing_mm", "distance_mm", "background",
                          "table_gap_mm", "random_pose", "dropout", "fov_width_mm", "fov_height_mm"})
      EXPECT_TRUE(keys.count(k)) << shape << " lacks " << k;
    EXPECT_NO_THROW(wb::validateParams(d, d.defaults(), "test"));
    EXPECT_DOUBLE_EQ(d.find("noise_mm")->default_value.get<double>(), 0.03);
    EXPECT_DOUBLE_EQ(d.find("outlier_fraction")->default_value.get<double>(), 0.01);
    EXPECT_DOUBLE_EQ(d.find("spacing_mm")->default_value.get<double>(), 0.15);
  }
  EXPECT_THROW(wb::simulatorDecl("teapot"), wb::InputError);
  EXPECT_THROW(wb::simulate("teapot", json::object()), wb::InputError);
}

TEST(Simulator, BadValuesAreInputErrors) {
  auto message = [](const std::string& shape, const json& p) -> std::string {
    try {
      wb::simulate(shape, p);
    } catch (const wb::InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message("tjoint", {{"leg_heigth_mm", 5}}).find("unknown key 'leg_heigth_mm'"), std::string::npos);
  EXPECT_NE(message("tjoint", {{"noise_mm", -1}}).find("noise_mm"), std::string::npos);
  EXPECT_NE(message("tjoint", {{"spacing_mm", 5}, {"leg_height_mm", 70}}).find("rib_height_mm"), std::string::npos);
  EXPECT_NE(message("tjoint", {{"spacing_mm", 5}, {"convexity_mm", 4}}).find("convexity_mm"), std::string::npos);
  EXPECT_NE(message("saddle", {{"spacing_mm", 5}, {"branch_radius_mm", 60}}).find("branch_radius_mm"),
            std::string::npos);
  EXPECT_NE(message("mesh", {{"spacing_mm", 5}, {"gaps_mm", "1,x,2,3"}}).find("gaps_mm"), std::string::npos);
  EXPECT_NE(message("mesh", {{"spacing_mm", 5}, {"gaps_mm", "1,2,3"}}).find("need 4"), std::string::npos);
  // Three lower bars under one straight upper bar: the gaps must be linear.
  EXPECT_NE(
      message("mesh", {{"spacing_mm", 5}, {"upper_bars", 1}, {"lower_bars", 3}, {"gaps_mm", "1,3,1"}}).find("linearly"),
      std::string::npos);
  EXPECT_NE(message("cones", {{"spacing_mm", 5}, {"positions", "0,0;10,0;50,50"}}).find("overlap"), std::string::npos);
  EXPECT_NE(message("cones", {{"spacing_mm", 5}, {"cone_depth_mm", 25}}).find("opening radius"), std::string::npos);
  EXPECT_NE(message("tjoint", {{"distance_mm", 60}}).find("distance_mm"), std::string::npos);
}

// ---- T-joint truth against hand formulas ------------------------------------------------------------------------

TEST(SimulatorTJoint, ThroatMatchesHandFormula) {
  // 90 deg, h = b = 6: throat = h / sqrt(2).
  auto a = wb::simulate("tjoint", {{"spacing_mm", 5}, {"leg_height_mm", 6}, {"leg_width_mm", 6}});
  EXPECT_NEAR(a.truth["throat_mm"].get<double>(), 6 / std::sqrt(2.0), 1e-9);
  // 90 deg, h = 4, b = 8: throat = h b / sqrt(h^2 + b^2) = 32 / sqrt(80).
  auto b = wb::simulate("tjoint", {{"spacing_mm", 5}, {"leg_height_mm", 4}, {"leg_width_mm", 8}});
  EXPECT_NEAR(b.truth["throat_mm"].get<double>(), 32 / std::sqrt(80.0), 1e-9);
  EXPECT_NEAR(b.truth["leg_height_mm"].get<double>(), 4, 1e-12);
  EXPECT_NEAR(b.truth["leg_width_mm"].get<double>(), 8, 1e-12);
  // 80 deg, h = 5, b = 7: the toe-to-toe chord is sqrt(25 + 49 - 70 cos 80) = 7.86413 mm,
  // the throat h b sin 80 / chord = 34.46827 / 7.86413 = 4.38297 mm.
  auto c = wb::simulate("tjoint", {{"spacing_mm", 5}, {"leg_height_mm", 5}, {"leg_width_mm", 7}, {"angle_deg", 80}});
  EXPECT_NEAR(c.truth["throat_mm"].get<double>(), 4.38297, 1e-5);
  EXPECT_NEAR(c.truth["angle_deg"].get<double>(), 80, 1e-12);
}

TEST(SimulatorTJoint, LegsVaryLinearlyAlongTheWeld) {
  auto s = wb::simulate("tjoint", {{"spacing_mm", 5},
                                   {"weld_length_mm", 100},
                                   {"leg_height_mm", 4},
                                   {"leg_height_end_mm", 8},
                                   {"leg_width_mm", 6},
                                   {"convexity_mm", 0.3}});
  const auto& slices = s.truth["slices"];
  ASSERT_EQ(slices.size(), 101u);  // every 1 mm, both ends
  EXPECT_NEAR(s.truth["leg_height_mm"].get<double>(), 6, 1e-12);
  for (const auto& sl : slices) {
    const double sm = sl["s_mm"], h = 4 + 4 * sm / 100;
    EXPECT_NEAR(sl["leg_height_mm"].get<double>(), h, 1e-9);
    EXPECT_NEAR(sl["leg_width_mm"].get<double>(), 6, 1e-12);
    EXPECT_NEAR(sl["throat_mm"].get<double>(), h * 6 / std::sqrt(h * h + 36), 1e-9);
    EXPECT_NEAR(sl["convexity_mm"].get<double>(), 0.3, 1e-12);
    // Toes lie on their planes at the leg distances from the root.
    const Vector3d root = vec(sl["root"]), tr = vec(sl["toe_rib"]), tb = vec(sl["toe_base"]);
    EXPECT_NEAR((tr - root).norm(), h, 1e-9);
    EXPECT_NEAR((tb - root).norm(), 6, 1e-9);
    EXPECT_NEAR(planeDistance(s.truth["rib_plane"], tr), 0, 1e-9);
    EXPECT_NEAR(planeDistance(s.truth["base_plane"], tb), 0, 1e-9);
    EXPECT_NEAR((root - vec(s.truth["joint_line"]["point"])).norm(), sm, 1e-9);
  }
  // Mean throat: the integral of h*6/sqrt(h^2+36) for h from 4 to 8, over 4, is
  // (6/4) [sqrt(h^2+36)] from 4 to 8 = 1.5 (10 - sqrt(52)) = 4.18335.
  EXPECT_NEAR(s.truth["throat_mm"].get<double>(), 1.5 * (10 - std::sqrt(52.0)), 1e-7);
}

TEST(SimulatorTJoint, WeldingAngleFromTruthPlanes) {
  for (double angle : {80.0, 90.0, 100.0}) {
    auto s = wb::simulate("tjoint", {{"spacing_mm", 5}, {"angle_deg", angle}});
    // Both normals point out of the material, so the angle inside the weld is
    // 180 deg minus the angle between them.
    const double between = std::acos(planeNormal(s.truth["rib_plane"]).dot(planeNormal(s.truth["base_plane"])));
    EXPECT_NEAR(180 - between / kDeg, angle, 1e-9);
    const Vector3d dir = vec(s.truth["joint_line"]["direction"]), pt = vec(s.truth["joint_line"]["point"]);
    EXPECT_NEAR(planeDistance(s.truth["rib_plane"], pt), 0, 1e-9);
    EXPECT_NEAR(planeDistance(s.truth["base_plane"], pt), 0, 1e-9);
    EXPECT_NEAR(planeNormal(s.truth["rib_plane"]).dot(dir), 0, 1e-12);
    EXPECT_NEAR(planeNormal(s.truth["base_plane"]).dot(dir), 0, 1e-12);
  }
}

// ---- T-joint points -----------------------------------------------------------------------------------------------

namespace {

// Plate points (part frame, generous regions away from the bead, the edges
// and the table) must lie on the truth planes within 5 sigma.
void expectPlatesOnTruthPlanes(const wb::SimulatedScan& s, double angle_deg, double sigma) {
  const double a = angle_deg * kDeg;
  const Vector3d u_rib(std::cos(a), 0, std::sin(a));
  const auto part = partPoints(s);
  const auto scan = points(s);
  std::vector<double> base_d, rib_d;
  for (std::size_t i = 0; i < part.size(); ++i) {
    const Vector3d& q = part[i];
    if (std::abs(q.y()) > 70) continue;
    if (q.x() > 12 && q.x() < 55 && std::abs(q.z()) < 1)
      base_d.push_back(planeDistance(s.truth["base_plane"], scan[i]));
    const double up = q.dot(u_rib), off = q.x() * std::sin(a) - q.z() * std::cos(a);
    if (up > 12 && up < 55 && std::abs(off) < 1) rib_d.push_back(planeDistance(s.truth["rib_plane"], scan[i]));
  }
  EXPECT_GT(base_d.size(), 500u);
  EXPECT_GT(rib_d.size(), 500u);
  EXPECT_GE(fractionWithin(base_d, 5 * sigma), 0.99);
  EXPECT_GE(fractionWithin(rib_d, 5 * sigma), 0.99);
}

}  // namespace

TEST(SimulatorTJoint, PlatePointsLieOnTruthPlanes) {
  for (double angle : {85.0, 90.0, 100.0}) {
    auto s = wb::simulate("tjoint", tjointParams({{"angle_deg", angle}}));
    expectPlatesOnTruthPlanes(s, angle, 0.03);
  }
}

TEST(SimulatorTJoint, BeadPointsLieOnTheArcThroughTheToes) {
  struct Case {
    double angle, conv;
  };
  for (const Case k : {Case{90, 0.8}, Case{80, 0.5}, Case{100, -0.6}}) {
    const double h0 = 5, h1 = 8, b = 6, L = 150, a = k.angle * kDeg;
    auto s = wb::simulate("tjoint", tjointParams({{"spacing_mm", 0.3},
                                                  {"fov_width_mm", 160},
                                                  {"fov_height_mm", 40},
                                                  {"angle_deg", k.angle},
                                                  {"leg_height_mm", h0},
                                                  {"leg_height_end_mm", h1},
                                                  {"leg_width_mm", b},
                                                  {"convexity_mm", k.conv}}));
    std::vector<double> d;
    int inside = 0, air = 0;  // between the toes: under the arc (material) or above it (air)
    for (const auto& q : partPoints(s)) {
      const double sm = q.y() + 0.5 * L;
      if (sm < 2 || sm > L - 2) continue;
      // The arc in this cross-section from the requested legs: through the
      // toes, sagitta |conv| at the chord's middle, bulging away from the
      // root when conv > 0.
      const double h = h0 + (h1 - h0) * sm / L;
      const Eigen::Vector2d tb(b, 0), tr(h * std::cos(a), h * std::sin(a)), m = 0.5 * (tb + tr);
      const Eigen::Vector2d chord = tr - tb;
      Eigen::Vector2d n(chord.y(), -chord.x());
      n.normalize();
      if (n.dot(tb) < 0) n = -n;
      const double c = std::abs(k.conv), rho = (chord.squaredNorm() / 4 + c * c) / (2 * c);
      const Eigen::Vector2d o = k.conv > 0 ? Eigen::Vector2d(m + (c - rho) * n) : Eigen::Vector2d(m + (rho - c) * n);
      const Eigen::Vector2d x(q.x(), q.z());
      const double along = (x - tb).dot(chord) / chord.squaredNorm();
      const double off_rib = x.x() * std::sin(a) - x.y() * std::cos(a);
      if (along < 0.05 || along > 0.95 || x.y() < 0.3 || off_rib < 0.3) continue;
      // Signed distance from the arc, positive in the air.
      const double sd = k.conv > 0 ? (x - o).norm() - rho : rho - (x - o).norm();
      if (std::abs(sd) < 1) d.push_back(sd);
      if (sd < -0.2) ++inside;
      if (sd > 0.2 && sd < 3) ++air;
    }
    EXPECT_GT(d.size(), 2000u) << k.angle;
    EXPECT_GE(fractionWithin(d, 0.15), 0.99) << k.angle;
    EXPECT_EQ(inside, 0) << k.angle;
    EXPECT_EQ(air, 0) << k.angle;
  }
}

TEST(SimulatorTJoint, HiddenSurfacesAreAbsent) {
  // Seen from the weld side: nothing of the rib's far face nor of the far bead.
  auto s = wb::simulate("tjoint", tjointParams({{"both_sides", true}, {"noise_mm", 0.0}}));
  const double tr = 8, b = 6;
  int far_face = 0, far_bead = 0, near_face = 0;
  for (const auto& q : partPoints(s)) {
    if (std::abs(q.y()) > 74) continue;
    if (std::abs(q.x() + tr) < 0.2 && q.z() > 0.5 && q.z() < 59) ++far_face;
    if (q.x() < -tr - 0.2 && q.x() > -tr - b && q.z() > 0.2 && q.z() < 6) ++far_bead;
    if (std::abs(q.x()) < 0.2 && q.z() > 8 && q.z() < 59) ++near_face;
  }
  EXPECT_EQ(far_face, 0);
  EXPECT_EQ(far_bead, 0);
  EXPECT_GT(near_face, 1000);
  // Seen from the other side (azimuth 180) the far face is visible instead.
  auto o = wb::simulate("tjoint", tjointParams({{"both_sides", true}, {"noise_mm", 0.0}, {"view_azimuth_deg", 180}}));
  int seen = 0;
  for (const auto& q : partPoints(o))
    if (std::abs(q.y()) < 74 && std::abs(q.x() + tr) < 0.2 && q.z() > 8 && q.z() < 59) ++seen;
  EXPECT_GT(seen, 1000);
}

TEST(SimulatorTJoint, TablePlaneBelowTheBasePlate) {
  auto s = wb::simulate("tjoint", tjointParams({{"table_gap_mm", 2.0}}));
  ASSERT_TRUE(s.truth.contains("table_plane"));
  // Base bottom at z = -8, the table 2 mm lower.
  EXPECT_NEAR(planeDistance(s.truth["table_plane"], Vector3d(0, 0, -10)), 0, 1e-9);
  std::vector<double> d;
  for (const auto& q : partPoints(s))
    if (q.z() < -9 && q.z() > -11) d.push_back(q.z() + 10);
  EXPECT_GT(d.size(), 1000u);
  EXPECT_GE(fractionWithin(d, 0.15), 0.99);
  auto none = wb::simulate("tjoint", tjointParams({{"background", false}}));
  EXPECT_FALSE(none.truth.contains("table_plane"));
  for (const auto& q : partPoints(none)) EXPECT_GT(q.z(), -8.5);
}

TEST(SimulatorTJoint, ClampsAndSpatterWhereDeclared) {
  // Default base: 120 mm wide, its weld-side edge at x = 56 (rib 8 mm thick,
  // centred): pads from x = 36 to 61, 15 mm high, 20 mm long, three along the
  // 150 mm weld (centres y = -50, 0, 50); spatter from the toes + 2 mm.
  auto s = wb::simulate("tjoint", tjointParams({{"spacing_mm", 0.4}, {"clamps", 3}, {"spatter", 200}}));
  const auto& names = s.truth["labels"];
  int clamp = -1, spatter = -1;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (names[k] == "clamp") clamp = int(k);
    if (names[k] == "spatter") spatter = int(k);
  }
  ASSERT_GE(clamp, 0);
  ASSERT_GE(spatter, 0);
  const auto pts = partPoints(s);
  ASSERT_EQ(pts.size(), s.labels.size());
  int on_clamps = 0, on_spatter = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vector3d& q = pts[i];
    if (s.labels[i] == clamp) {
      ++on_clamps;
      EXPECT_GT(q.x(), 36 - 0.2);
      EXPECT_LT(q.x(), 61 + 0.2);
      EXPECT_GT(q.z(), -0.2);
      EXPECT_LT(q.z(), 15.2);
      const double dy = std::min({std::abs(q.y() + 50), std::abs(q.y()), std::abs(q.y() - 50)});
      EXPECT_LT(dy, 10.2);
    }
    if (s.labels[i] == spatter) {
      ++on_spatter;
      // On the base top beyond the toe (x >= 8), or on the rib face (x = 0) above its toe (z >= 8).
      const bool on_base = q.z() > -0.2 && q.z() < 0.9 && q.x() > 8 - 0.9 && q.x() < 34.2;
      const bool on_rib = q.x() > -0.2 && q.x() < 0.9 && q.z() > 8 - 0.9 && q.z() < 58.2;
      EXPECT_TRUE(on_base || on_rib) << q.transpose();
    }
  }
  EXPECT_GT(on_clamps, 1000);
  EXPECT_GT(on_spatter, 100);
  // None by default: the same scan as before, no extra labels.
  const auto plain = wb::simulate("tjoint", tjointParams({{"spacing_mm", 0.4}}));
  for (const auto& n : plain.truth["labels"]) EXPECT_TRUE(n != "clamp" && n != "spatter");
  // Pads need plate beside the bead.
  EXPECT_THROW(wb::simulate("tjoint", tjointParams({{"spacing_mm", 2}, {"clamps", 2}, {"base_width_mm", 30}})),
               wb::InputError);
}

// ---- determinism and pose ---------------------------------------------------------------------------------------

TEST(Simulator, SameSeedSameCloudOtherSeedOtherCloud) {
  const json p = {{"spacing_mm", 1.0}, {"seed", 3}};
  auto a = wb::simulate("tjoint", p), b = wb::simulate("tjoint", p);
  ASSERT_EQ(a.cloud->size(), b.cloud->size());
  EXPECT_EQ(std::memcmp(a.cloud->points->data(), b.cloud->points->data(), a.cloud->size() * sizeof(pcl::PointXYZ)), 0);
  EXPECT_EQ(a.labels, b.labels);
  json q = p;
  q["seed"] = 4;
  auto c = wb::simulate("tjoint", q);
  bool differ = c.cloud->size() != a.cloud->size();
  for (std::size_t i = 0; !differ && i < a.cloud->size(); ++i)
    differ = (*a.cloud->points)[i].z != (*c.cloud->points)[i].z;
  EXPECT_TRUE(differ);
  // Seed-driven geometry too.
  auto m1 = wb::simulate("mesh", {{"spacing_mm", 5}, {"seed", 1}});
  auto m2 = wb::simulate("mesh", {{"spacing_mm", 5}, {"seed", 2}});
  EXPECT_NE(m1.truth["crossings"][0]["gap_mm"], m2.truth["crossings"][0]["gap_mm"]);
}

#ifdef _OPENMP
TEST(Simulator, SameCloudWithAnyNumberOfThreads) {
  const json p = {{"spacing_mm", 0.8}, {"seed", 9}, {"random_pose", true}, {"outlier_fraction", 0.05}};
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  auto one = wb::simulate("tjoint", p);
  omp_set_num_threads(3);
  auto three = wb::simulate("tjoint", p);
  omp_set_num_threads(before);
  ASSERT_EQ(one.cloud->size(), three.cloud->size());
  EXPECT_EQ(
      std::memcmp(one.cloud->points->data(), three.cloud->points->data(), one.cloud->size() * sizeof(pcl::PointXYZ)),
      0);
  EXPECT_EQ(one.labels, three.labels);
}
#endif

TEST(Simulator, RandomPoseKeepsDistancesAndMovesTheTruthWithTheScan) {
  const json base = tjointParams({{"angle_deg", 95}, {"leg_width_mm", 7}});
  json posed = base;
  posed["random_pose"] = true;
  auto a = wb::simulate("tjoint", base), b = wb::simulate("tjoint", posed);
  const Eigen::Isometry3d T = pose(b.truth["camera_T_part"]);
  const Eigen::Matrix3d R = T.linear();
  EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
  EXPECT_NEAR(R.determinant(), 1, 1e-12);
  EXPECT_GT((R - Eigen::Matrix3d::Identity()).norm(), 0.1);  // really another frame
  for (const char* k : {"angle_deg", "leg_height_mm", "leg_width_mm", "throat_mm", "convexity_mm", "weld_length_mm"})
    EXPECT_NEAR(a.truth[k].get<double>(), b.truth[k].get<double>(), 1e-9) << k;
  // The posed planes are the part's planes moved by camera_T_part.
  for (const char* k : {"rib_plane", "base_plane"}) {
    const Vector3d n = planeNormal(a.truth[k]);
    const Vector3d on = -a.truth[k][3].get<double>() * n;
    EXPECT_NEAR((R * n - planeNormal(b.truth[k])).norm(), 0, 1e-9) << k;
    EXPECT_NEAR(planeDistance(b.truth[k], T * on), 0, 1e-9) << k;
  }
  EXPECT_NEAR((T * vec(a.truth["joint_line"]["point"]) - vec(b.truth["joint_line"]["point"])).norm(), 0, 1e-9);
  // The posed scan's plate points lie on the posed planes.
  expectPlatesOnTruthPlanes(b, 95, 0.03);
  // And its axes are not the part's: the base normal is not a coordinate axis.
  EXPECT_LT(planeNormal(b.truth["base_plane"]).cwiseAbs().maxCoeff(), 0.999);
}

// ---- realism --------------------------------------------------------------------------------------------------

TEST(Simulator, OutlierFractionIsNearTheRequestedOne) {
  // V-groove seen from above: the visible surfaces are the top plane, the two
  // bevels, the root faces and the table; every other point is an outlier.
  const double f = 0.05;
  auto s = wb::simulate("vgroove", {{"seed", 11}, {"spacing_mm", 0.6}, {"outlier_fraction", f}, {"noise_mm", 0.02}});
  const double half = 22.5 * kDeg, d = 10, g = 1, th = 12;
  int off = 0;
  const auto part = partPoints(s);
  for (const auto& q : part) {
    const Vector3d ql(q.x() + 0.5 * g, 0, q.z() + d), qr(q.x() - 0.5 * g, 0, q.z() + d);
    const double dl = std::cos(half) * ql.x() + std::sin(half) * ql.z();
    const double dr = -std::cos(half) * qr.x() + std::sin(half) * qr.z();
    double best = std::min(
        {std::abs(q.z()), std::abs(q.z() + th), std::abs(dl), std::abs(dr), std::abs(std::abs(q.x()) - 0.5 * g)});
    if (best > 0.12) ++off;
  }
  const double measured = double(off) / part.size();
  EXPECT_NEAR(measured, f, 0.2 * f);
  EXPECT_NEAR(s.truth["outliers"].get<double>() / s.truth["points"].get<double>(), f, 0.1 * f);
  EXPECT_EQ(std::count(s.labels.begin(), s.labels.end(), -1), s.truth["outliers"].get<long>());
}

TEST(Simulator, DropoutThinsSteepSurfaces) {
  // Tilt 30 deg: the base is seen at about 30 deg incidence, the rib face at about 60 deg.
  const json on = tjointParams({{"view_tilt_deg", 30}, {"noise_mm", 0.0}, {"fov_width_mm", 60}, {"fov_height_mm", 60}});
  json off = on;
  off["dropout"] = false;
  // Counts base-top and rib-face points (part frame) and, for the expected
  // keep rate cos(incidence), their mean cosine seen from the viewpoint.
  struct Count {
    int base = 0, rib = 0;
    double base_cos = 0, rib_cos = 0;
  };
  auto count = [](const wb::SimulatedScan& s) {
    Count c;
    const Vector3d eye = pose(s.truth["camera_T_part"]).inverse() * vec(s.truth["viewpoint"]);
    for (const auto& q : partPoints(s)) {
      const Vector3d to_eye = (eye - q).normalized();
      if (std::abs(q.z()) < 0.05 && q.x() > 8) {
        ++c.base;
        c.base_cos += to_eye.z();
      }
      if (std::abs(q.x()) < 0.05 && q.z() > 8 && q.z() < 55) {
        ++c.rib;
        c.rib_cos += to_eye.x();
      }
    }
    return c;
  };
  const Count with = count(wb::simulate("tjoint", on)), without = count(wb::simulate("tjoint", off));
  ASSERT_GT(without.base, 1000);
  ASSERT_GT(without.rib, 1000);
  const double base_expected = without.base_cos / without.base, rib_expected = without.rib_cos / without.rib;
  EXPECT_NEAR(base_expected, std::cos(30 * kDeg), 0.05);
  EXPECT_NEAR(rib_expected, std::cos(60 * kDeg), 0.06);
  EXPECT_NEAR(double(with.base) / without.base, base_expected, 0.03);
  EXPECT_NEAR(double(with.rib) / without.rib, rib_expected, 0.03);
  // Beyond the maximum incidence there are no returns: from 5 deg tilt the
  // rib face is seen at about 85 deg.
  json steep = on;
  steep["view_tilt_deg"] = 5;
  steep["fov_width_mm"] = 30;
  steep["fov_height_mm"] = 30;
  const Count s5 = count(wb::simulate("tjoint", steep));
  EXPECT_GT(s5.base, 500);
  EXPECT_EQ(s5.rib, 0);
  steep["dropout"] = false;
  EXPECT_GT(count(wb::simulate("tjoint", steep)).rib, 50);
}

// ---- other shapes -------------------------------------------------------------------------------------------------

TEST(SimulatorCones, ConePointsSatisfyTheConeEquation) {
  for (bool posed : {false, true}) {
    auto s = wb::simulate(
        "cones",
        {{"seed", 5}, {"spacing_mm", 0.5}, {"outlier_fraction", 0.0}, {"random_pose", posed}, {"half_angle_deg", 40}});
    const auto& cones = s.truth["cones"];
    ASSERT_EQ(cones.size(), 3u);
    const auto pts = points(s);
    for (const auto& c : cones) {
      const Vector3d apex = vec(c["apex"]), axis = vec(c["axis"]);
      const double half = c["half_angle_deg"].get<double>() * kDeg, depth = c["depth_mm"];
      EXPECT_NEAR(c["half_angle_deg"].get<double>(), 40, 1e-12);
      const double r_open = depth * std::tan(half);
      std::vector<double> d;
      for (const auto& p : pts) {
        const Vector3d w = p - apex;
        const double along = w.dot(axis), radial = (w - along * axis).norm();
        if (radial > r_open - 0.5 || along > depth - 0.3 || along < -1) continue;
        // Distance from the cone in the meridian plane (PV.u = |PV| cos(half), Eq. 7).
        d.push_back(radial * std::cos(half) - along * std::sin(half));
      }
      EXPECT_GT(d.size(), 300u);
      EXPECT_GE(fractionWithin(d, 0.15), 0.99);
    }
    // The user frame: origin PA, X towards PB, Z up along the blocks' axes.
    const Eigen::Isometry3d ucs = pose(s.truth["camera_T_ucs"]);
    const Vector3d pa = vec(cones[0]["apex"]), pb = vec(cones[1]["apex"]), pc = vec(cones[2]["apex"]);
    EXPECT_NEAR((ucs.translation() - pa).norm(), 0, 1e-9);
    EXPECT_NEAR((ucs.linear().col(0) - (pb - pa).normalized()).norm(), 0, 1e-9);
    EXPECT_NEAR(ucs.linear().col(2).dot(vec(cones[0]["axis"])), 1, 1e-9);
    EXPECT_GT(((pb - pa).cross(pc - pa)).dot(ucs.linear().col(2)), 0);
    const auto& sides = s.truth["triangle_sides_mm"];
    EXPECT_GE(std::abs(sides[0].get<double>() - sides[1].get<double>()), 10);
    EXPECT_GE(std::abs(sides[1].get<double>() - sides[2].get<double>()), 10);
    EXPECT_GE(std::abs(sides[2].get<double>() - sides[0].get<double>()), 10);
  }
}

TEST(SimulatorCones, GivenPositionsAreUsed) {
  auto s = wb::simulate(
      "cones",
      {{"spacing_mm", 5}, {"positions", "0,0; 120,10; 40,90"}, {"block_height_mm", 30}, {"cone_depth_mm", 12}});
  const auto& c = s.truth["cones"];
  EXPECT_NEAR((vec(c[0]["apex"]) - Vector3d(0, 0, 18)).norm(), 0, 1e-9);
  EXPECT_NEAR((vec(c[1]["apex"]) - Vector3d(120, 10, 18)).norm(), 0, 1e-9);
  EXPECT_NEAR((vec(c[2]["apex"]) - Vector3d(40, 90, 18)).norm(), 0, 1e-9);
}

TEST(SimulatorMesh, BarPointsAtTheirRadiusAndGapsByFormula) {
  const std::vector<double> gaps = {1.0, 3.0, 0.5, 2.5};
  auto s = wb::simulate("mesh", {{"seed", 2},
                                 {"spacing_mm", 0.4},
                                 {"outlier_fraction", 0.0},
                                 {"gaps_mm", "1.0, 3.0, 0.5, 2.5"},
                                 {"upper_diameter_mm", 10},
                                 {"lower_diameter_mm", 12}});
  const auto& bars = s.truth["bars"];
  ASSERT_EQ(bars.size(), 4u);
  const auto pts = points(s);
  for (const auto& bar : bars) {
    const Vector3d a = vec(bar["point"]), d = vec(bar["direction"]);
    const double r = 0.5 * bar["diameter_mm"].get<double>(), half_len = 0.5 * bar["length_mm"].get<double>();
    EXPECT_NEAR(d.norm(), 1, 1e-12);
    EXPECT_DOUBLE_EQ(r, bar["layer"] == "upper" ? 5.0 : 6.0);
    std::vector<double> dist;
    for (const auto& p : pts) {
      if (std::abs((p - a).dot(d)) > half_len - 1) continue;  // not the end caps
      const double rad = lineDistance(p, a, d);
      if (rad > r + 1) continue;
      bool near_other = false;  // skip where another bar is close
      for (const auto& o : bars)
        if (o["id"] != bar["id"] && lineDistance(p, vec(o["point"]), vec(o["direction"])) < 12) near_other = true;
      if (!near_other) dist.push_back(rad - r);
    }
    EXPECT_GT(dist.size(), 1000u) << "bar " << bar["id"];
    EXPECT_GE(fractionWithin(dist, 0.15), 0.99) << "bar " << bar["id"];
  }
  const auto& crossings = s.truth["crossings"];
  ASSERT_EQ(crossings.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& c = crossings[k];
    const auto& up = bars[c["upper"].get<int>()];
    const auto& lo = bars[c["lower"].get<int>()];
    EXPECT_EQ(up["layer"], "upper");
    EXPECT_EQ(lo["layer"], "lower");
    const Vector3d pu = vec(up["point"]), du = vec(up["direction"]), pl = vec(lo["point"]), dl = vec(lo["direction"]);
    const double ru = 5, rl = 6;
    // Distance between skew lines: |(pl - pu) . (du x dl)| / |du x dl|.
    const Vector3d n = du.cross(dl);
    const double axis_distance = std::abs((pl - pu).dot(n)) / n.norm();
    EXPECT_NEAR(c["gap_mm"].get<double>(), axis_distance - ru - rl, 1e-9);
    EXPECT_NEAR(c["gap_mm"].get<double>(), gaps[k], 1e-6);
    EXPECT_EQ(c["process"], gaps[k] < 2 ? "spot" : "arc");
    // P: the gap's centre, gap/2 from both bar surfaces.
    const Vector3d P = vec(c["P"]);
    EXPECT_NEAR(lineDistance(P, pl, dl), rl + 0.5 * gaps[k], 1e-6);
    EXPECT_NEAR(lineDistance(P, pu, du), ru + 0.5 * gaps[k], 1e-6);
    // E1, F1, G1, H1 of seed 000: offsets along the bars' directions.
    EXPECT_NEAR((vec(c["E1"]) - (P + ru * dl)).norm(), 0, 1e-9);
    EXPECT_NEAR((vec(c["F1"]) - (P + rl * du)).norm(), 0, 1e-9);
    EXPECT_NEAR((vec(c["G1"]) - (P + ru * dl + rl * du)).norm(), 0, 1e-9);
    EXPECT_NEAR((vec(c["H1"]) - (P + ru * dl - rl * du)).norm(), 0, 1e-9);
    EXPECT_NEAR((vec(c["G1"]) - vec(c["H1"])).norm(), 12, 1e-9);  // the lower diameter, as in Table 7
  }
}

TEST(SimulatorMesh, SeedGapsMixSpotAndArc) {
  for (int seed : {1, 2, 3}) {
    auto s = wb::simulate("mesh", {{"seed", seed}, {"spacing_mm", 5}});
    int spot = 0, arc = 0;
    for (const auto& c : s.truth["crossings"]) (c["process"] == "spot" ? spot : arc)++;
    EXPECT_GT(spot, 0);
    EXPECT_GT(arc, 0);
  }
}

TEST(SimulatorSaddle, CurveLiesOnBothCylindersAndPointsOnThePipes) {
  auto s = wb::simulate("saddle", {{"seed", 4},
                                   {"spacing_mm", 0.8},
                                   {"outlier_fraction", 0.0},
                                   {"random_pose", true},
                                   {"main_radius_mm", 50},
                                   {"branch_radius_mm", 30}});
  const Vector3d ma = vec(s.truth["main_axis"]["point"]), md = vec(s.truth["main_axis"]["direction"]);
  const Vector3d ba = vec(s.truth["branch_axis"]["point"]), bd = vec(s.truth["branch_axis"]["direction"]);
  EXPECT_NEAR(md.dot(bd), 0, 1e-12);
  const auto& curve = s.truth["curve"];
  ASSERT_EQ(curve.size(), 360u);
  for (const auto& c : curve) {
    EXPECT_NEAR(lineDistance(vec(c), ma, md), 50, 1e-9);
    EXPECT_NEAR(lineDistance(vec(c), ba, bd), 30, 1e-9);
    EXPECT_GE((vec(c) - ma).dot(bd), 0);  // the upper half: where the branch sits
  }
  EXPECT_NEAR(s.truth["saddle_drop_mm"].get<double>(), 50 - 40, 1e-9);
  std::vector<double> main_d, branch_d;
  for (const auto& p : points(s)) {
    const double up = (p - ba).dot(bd), along = (p - ma).dot(md);
    const double dm = lineDistance(p, ma, md) - 50, db = lineDistance(p, ba, bd) - 30;
    if (std::abs(along) > 40 && std::abs(along) < 140 && std::abs(dm) < 1) main_d.push_back(dm);
    if (up > 55 && up < 115 && std::abs(db) < 1) branch_d.push_back(db);
  }
  EXPECT_GT(main_d.size(), 1000u);
  EXPECT_GT(branch_d.size(), 1000u);
  EXPECT_GE(fractionWithin(main_d, 0.15), 0.99);
  EXPECT_GE(fractionWithin(branch_d, 0.15), 0.99);
}

TEST(SimulatorVGroove, TruthAndBevelPoints) {
  auto s = wb::simulate("vgroove", {{"seed", 2},
                                    {"spacing_mm", 0.3},
                                    {"outlier_fraction", 0.0},
                                    {"opening_angle_deg", 60},
                                    {"depth_mm", 10},
                                    {"root_face_mm", 2},
                                    {"root_gap_mm", 1.5},
                                    {"fov_width_mm", 40}});
  const auto& t = s.truth;
  const Vector3d nl = planeNormal(t["side_planes"][0]), nr = planeNormal(t["side_planes"][1]);
  EXPECT_NEAR(180 - std::acos(nl.dot(nr)) / kDeg, 60, 1e-9);
  const Vector3d p1 = vec(t["corner_points"]["Pt1"]), p2 = vec(t["corner_points"]["Pt2"]);
  const Vector3d p3 = vec(t["corner_points"]["Pt3"]), p4 = vec(t["corner_points"]["Pt4"]);
  EXPECT_NEAR((p3 - p2).norm(), 1.5, 1e-9);
  EXPECT_NEAR((p4 - p1).norm(), 1.5 + 2 * 10 * std::tan(30 * kDeg), 1e-9);
  EXPECT_NEAR(planeDistance(t["top_plane"], p1), 0, 1e-9);
  EXPECT_NEAR(planeDistance(t["top_plane"], p2), -10, 1e-9);
  EXPECT_NEAR(planeDistance(t["side_planes"][0], p1), 0, 1e-9);
  EXPECT_NEAR(planeDistance(t["side_planes"][1], p4), 0, 1e-9);
  EXPECT_NEAR(t["groove_area_mm2"].get<double>(), 10 * (1.5 + 10 * std::tan(30 * kDeg)) + 2 * 1.5, 1e-9);
  // Bevel points: between the top and the root face, on their side plane.
  std::vector<double> left, right;
  const Vector3d top_n = planeNormal(t["top_plane"]);
  for (const auto& p : points(s)) {
    const double depth = -planeDistance(t["top_plane"], p);
    if (depth < 1 || depth > 9) continue;
    const double dl = planeDistance(t["side_planes"][0], p), dr = planeDistance(t["side_planes"][1], p);
    if (std::abs(dl) < 1) left.push_back(dl);
    if (std::abs(dr) < 1) right.push_back(dr);
  }
  (void)top_n;
  EXPECT_GT(left.size(), 300u);
  EXPECT_GT(right.size(), 300u);
  EXPECT_GE(fractionWithin(left, 0.15), 0.99);
  EXPECT_GE(fractionWithin(right, 0.15), 0.99);
}

TEST(Simulator, CancelledProgressStopsTheScan) {
  wb::CancellableProgress progress;
  progress.cancel();
  EXPECT_THROW(wb::simulate("tjoint", {{"spacing_mm", 1.0}}, progress), wb::Cancelled);
}

TEST(Simulator, TruthHasTheCommonKeys) {
  for (const auto& shape : wb::simulatorShapes()) {
    auto s = wb::simulate(shape, {{"spacing_mm", 3}});
    for (const char* k : {"shape", "options", "camera_T_part", "viewpoint", "optical_axis", "image_size", "points",
                          "outliers", "labels", "table_plane"})
      EXPECT_TRUE(s.truth.contains(k)) << shape << " lacks " << k;
    EXPECT_EQ(s.truth["points"].get<std::size_t>(), s.cloud->size());
    EXPECT_EQ(s.labels.size(), s.cloud->size());
    EXPECT_GT(s.cloud->size(), 100u) << shape;
    for (int l : s.labels) ASSERT_LT(l, static_cast<int>(s.truth["labels"].size()));
  }
}
