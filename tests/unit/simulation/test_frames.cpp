// Rendered frames and stereo pairs: their geometry against closed forms
// computed here (pinhole projection by hand, the cylinders' equations, seed
// 001's Eqs. 4-7, the straight and S-shaped seam's image line), the image
// against its own cloud, and determinism.
// WB_SIM_FRAME_DIR=DIR saves the rendered images there to look at.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <opencv2/imgcodecs.hpp>

#include "algorithms/core/error.h"
#include "algorithms/simulation/frame_simulator.h"
#include "algorithms/simulation/scan_simulator.h"
#include "truth_json.h"

#ifdef _OPENMP
#include <omp.h>
#endif

using Eigen::Vector2d;
using Eigen::Vector3d;
using nlohmann::json;

namespace {

using wb::test::pose;
using wb::test::vec;

Eigen::Matrix3d mat3(const json& m) {
  Eigen::Matrix3d a;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) a(r, c) = m[r][c].get<double>();
  return a;
}

// The pinhole by hand: u = fx x / z + cx, v = fy y / z + cy.
Vector2d pinhole(const Eigen::Matrix3d& K, const Vector3d& p) {
  return {K(0, 0) * p.x() / p.z() + K(0, 2), K(1, 1) * p.y() / p.z() + K(1, 2)};
}

double lineDistance(const Vector3d& p, const json& line) {
  const Vector3d a = vec(line["point"]), d = vec(line["direction"]).normalized();
  const Vector3d w = p - a;
  return (w - w.dot(d) * d).norm();
}

void save(const std::string& name, const cv::Mat& image) {
  if (const char* dir = std::getenv("WB_SIM_FRAME_DIR")) cv::imwrite(std::string(dir) + "/" + name + ".png", image);
}

int grey(const cv::Mat& im, const Vector2d& px) {
  return im.at<std::uint8_t>(static_cast<int>(std::lround(px.y())), static_cast<int>(std::lround(px.x())));
}

bool inside(const cv::Mat& im, const Vector2d& px, int margin = 0) {
  return px.x() >= margin && px.y() >= margin && px.x() < im.cols - 1 - margin && px.y() < im.rows - 1 - margin;
}

// Mean grey on the seam's truth pixels and beside them (`offset_px` across the
// seam on both sides, on pixels of the part), over the visible seam points.
struct SeamContrast {
  double on = 0, beside = 0;
  int samples = 0;
};
SeamContrast seamContrast(const cv::Mat& image, const cv::Mat& labels, const json& pixels, const json& visible,
                          double offset_px, int stride = 5) {
  SeamContrast c;
  double beside_sum = 0;
  int beside_n = 0;
  const int n = static_cast<int>(pixels.size());
  for (int i = stride; i + stride < n; i += stride) {
    if (!visible[i].get<int>() || !visible[i - stride].get<int>() || !visible[i + stride].get<int>()) continue;
    const Vector2d p(pixels[i][0], pixels[i][1]);
    const Vector2d t =
        Vector2d(pixels[i + stride][0], pixels[i + stride][1]) - Vector2d(pixels[i - stride][0], pixels[i - stride][1]);
    if (t.norm() < 1e-9 || !inside(image, p)) continue;
    const Vector2d across = Vector2d(-t.y(), t.x()).normalized();
    for (int side : {-1, 1}) {
      const Vector2d q = p + side * offset_px * across;
      if (!inside(image, q) || labels.at<std::uint8_t>(std::lround(q.y()), std::lround(q.x())) < 2) continue;
      beside_sum += grey(image, q);
      ++beside_n;
    }
    c.on += grey(image, p);
    ++c.samples;
  }
  if (c.samples) c.on /= c.samples;
  if (beside_n) c.beside = beside_sum / beside_n;
  return c;
}

json pipeParams(json extra = json::object()) {
  json p = {{"seed", 5}, {"spacing_mm", 0.3}};
  p.update(extra);
  return p;
}

}  // namespace

// ---- the pipe intersection curve ------------------------------------------------------------------------------------

TEST(SimulatorPipe, CurveLiesOnBothCylindersForEveryKind) {
  struct Case {
    double angle, offset;
    const char* kind;
  };
  for (const Case& c :
       {Case{90, 0, "orthogonal"}, Case{60, 0, "oblique"}, Case{90, 12, "offset"}, Case{65, -8, "oblique_offset"}}) {
    // random_pose: the truth is then in a camera frame unrelated to the part's axes.
    const auto s = wb::simulate("pipe", {{"spacing_mm", 5},
                                         {"axis_angle_deg", c.angle},
                                         {"offset_mm", c.offset},
                                         {"random_pose", true},
                                         {"kind", c.kind}});
    const json& t = s.truth;
    EXPECT_EQ(t["kind"], c.kind);
    const double R = t["main_radius_mm"], r = t["branch_radius_mm"];
    ASSERT_GE(t["curve"].size(), 3600u);
    double worst_main = 0, worst_branch = 0;
    for (const auto& q : t["curve"]) {
      worst_main = std::max(worst_main, std::abs(lineDistance(vec(q), t["main_axis"]) - R));
      worst_branch = std::max(worst_branch, std::abs(lineDistance(vec(q), t["branch_axis"]) - r));
    }
    EXPECT_LE(worst_main, 1e-6) << c.kind;
    EXPECT_LE(worst_branch, 1e-6) << c.kind;
    // The axes: angle between them and their distance (common perpendicular) as asked.
    const Vector3d a = vec(t["main_axis"]["direction"]), b = vec(t["branch_axis"]["direction"]);
    EXPECT_NEAR(std::acos(std::abs(a.dot(b))) * 180 / M_PI, c.angle, 1e-9) << c.kind;
    const Vector3d n = a.cross(b).normalized();
    EXPECT_NEAR(std::abs((vec(t["branch_axis"]["point"]) - vec(t["main_axis"]["point"])).dot(n)), std::abs(c.offset),
                1e-9)
        << c.kind;
  }
}

TEST(SimulatorPipe, OrthogonalCurveIsSeed001Eqs4To7) {
  const auto s = wb::simulate("pipe", {{"spacing_mm", 5}, {"main_radius_mm", 40}, {"branch_radius_mm", 25}});
  const Eigen::Isometry3d part_T_scan = pose(s.truth["camera_T_part"]).inverse();
  const double r1 = 25, r2 = 40;  // branch (vertical, axis z) and main (axis y), the paper's names
  double worst = 0;
  for (const auto& q : s.truth["curve"]) {
    const Vector3d p = part_T_scan * vec(q);
    const double alpha = std::atan2(p.y(), p.x());
    // Eq. 5: x = r1 cos a, y = r1 sin a; Eq. 6: z = sqrt(r2^2 - (r1 cos a)^2).
    worst = std::max(worst, std::abs(p.x() - r1 * std::cos(alpha)));
    worst = std::max(worst, std::abs(p.y() - r1 * std::sin(alpha)));
    worst = std::max(worst, std::abs(p.z() - std::sqrt(r2 * r2 - std::pow(r1 * std::cos(alpha), 2))));
  }
  EXPECT_LE(worst, 1e-6);
  EXPECT_EQ(s.truth["kind"], "orthogonal");
}

TEST(SimulatorPipe, BadCombinationsAreInputErrors) {
  auto message = [](const json& p) -> std::string {
    try {
      wb::simulate("pipe", p);
    } catch (const wb::InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message({{"spacing_mm", 5}, {"kind", "oblique"}}).find("kind"), std::string::npos);
  EXPECT_NE(message({{"spacing_mm", 5}, {"kind", "teapot"}}).find("teapot"), std::string::npos);
  EXPECT_NE(message({{"spacing_mm", 5}, {"offset_mm", 25}}).find("offset_mm"), std::string::npos);
  const std::string oblique = message({{"spacing_mm", 5}, {"axis_angle_deg", 20}, {"branch_radius_mm", 45}});
  EXPECT_NE(oblique.find("branch_length_mm"), std::string::npos) << oblique;  // the seam reaches 270 mm out
  EXPECT_THROW(wb::simulateFrame("pipe", pipeParams({{"exposure", -1}})), wb::InputError);
  EXPECT_THROW(wb::simulateFrame("pipe", pipeParams({{"exposre", 1}})), wb::InputError);
  EXPECT_THROW(wb::simulate("narrow-seam", {{"spacing_mm", 5}, {"path", "zigzag"}}), wb::InputError);
}

// ---- frames ---------------------------------------------------------------------------------------------------------

TEST(SimulatorFrame, PipeSeamPixelsProjectFromTheCurveAndTheSeamIsDark) {
  const auto f = wb::simulateFrame("pipe", pipeParams());
  save("pipe", f.frame.image);
  const json& t = f.truth;
  const Eigen::Matrix3d K = mat3(t["camera_matrix"]);
  EXPECT_TRUE(K.isApprox(f.frame.intrinsics.K));
  EXPECT_EQ(f.frame.image.cols, f.frame.intrinsics.width);
  EXPECT_EQ(f.frame.image.rows, f.frame.intrinsics.height);
  // The camera as the scan defines it: f = distance / spacing, centre of the image.
  EXPECT_DOUBLE_EQ(K(0, 0), 400 / 0.3);
  EXPECT_DOUBLE_EQ(K(0, 2), 0.5 * (f.frame.image.cols - 1));
  const json& seam = t["seams"][0];
  ASSERT_EQ(seam["points"].size(), seam["pixels"].size());
  int visible = 0, weld_labelled = 0;
  double worst = 0;
  std::vector<double> gaps;
  for (std::size_t i = 0; i < seam["points"].size(); ++i) {
    const Vector3d p = vec(seam["points"][i]);
    const Vector2d px(seam["pixels"][i][0], seam["pixels"][i][1]);
    worst = std::max(worst, (pinhole(K, p) - px).norm());
    if (!seam["visible"][i].get<int>()) continue;
    ++visible;
    const int u = std::lround(px.x()), v = std::lround(px.y());
    weld_labelled += f.labels.at<std::uint8_t>(v, u) == 1;
    const auto& q = f.frame.points.at(u, v);
    if (std::isfinite(q.x)) gaps.push_back((Vector3d(q.x, q.y, q.z) - p).norm());
  }
  EXPECT_LE(worst, 0.5);
  // Seen obliquely from above, most of the saddle faces the camera; the far side hides behind the branch.
  EXPECT_GT(visible, 1500);
  EXPECT_LT(visible, 3600);
  EXPECT_GT(weld_labelled, 0.95 * visible);
  // The organised point at the seam pixel is the surface next to the seam point.
  ASSERT_GT(gaps.size(), 0.5 * visible);  // the rest dropped at grazing incidence
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  EXPECT_LT(gaps[gaps.size() / 2], 2 * 0.3);

  // Darker along the seam than 6 px beside it (the band is 1.5 mm = 5 px wide).
  const SeamContrast c = seamContrast(f.frame.image, f.labels, seam["pixels"], seam["visible"], 6);
  ASSERT_GT(c.samples, 200);
  EXPECT_LT(c.on, 0.5 * c.beside) << c.on << " vs " << c.beside;
  // A negative contrast makes it brighter instead (a polished bead).
  const auto b = wb::simulateFrame("pipe", pipeParams({{"seam_contrast", -0.8}}));
  const SeamContrast cb = seamContrast(b.frame.image, b.labels, seam["pixels"], seam["visible"], 6);
  EXPECT_GT(cb.on, 1.3 * cb.beside) << cb.on << " vs " << cb.beside;
}

TEST(SimulatorFrame, DistortedLensMovesThePixelsAsOpenCVsModelSays) {
  const double k1 = -0.6, k2 = 0.3;
  // The S-shaped seam reaches 75 mm from the optical axis at 400 mm: r^2 ~ 0.035 there.
  const auto f = wb::simulateFrame(
      "narrow-seam",
      {{"seed", 3}, {"spacing_mm", 0.2}, {"path", "s_curve"}, {"distortion_k1", k1}, {"distortion_k2", k2}});
  save("narrow_distorted", f.frame.image);
  const Eigen::Matrix3d K = mat3(f.truth["camera_matrix"]);
  ASSERT_EQ(f.truth["distortion_coefficients"].size(), 5u);
  EXPECT_DOUBLE_EQ(f.truth["distortion_coefficients"][0].get<double>(), k1);
  // OpenCV's radial model by hand: (x, y) / z scaled by 1 + k1 r^2 + k2 r^4.
  auto distorted = [&](const Vector3d& p) {
    const double x = p.x() / p.z(), y = p.y() / p.z(), r2 = x * x + y * y, s = 1 + k1 * r2 + k2 * r2 * r2;
    return Vector2d(K(0, 0) * s * x + K(0, 2), K(1, 1) * s * y + K(1, 2));
  };
  const json& seam = f.truth["seams"][0];
  double worst = 0, moved = 0;
  for (std::size_t i = 0; i < seam["points"].size(); ++i) {
    const Vector3d p = vec(seam["points"][i]);
    const Vector2d px(seam["pixels"][i][0], seam["pixels"][i][1]);
    worst = std::max(worst, (distorted(p) - px).norm());
    moved = std::max(moved, (pinhole(K, p) - px).norm());
  }
  EXPECT_LE(worst, 0.5);
  EXPECT_GT(moved, 5);  // the lens visibly bends the seam
  const SeamContrast c = seamContrast(f.frame.image, f.labels, seam["pixels"], seam["visible"], 8, 20);
  ASSERT_GT(c.samples, 100);
  EXPECT_LT(c.on, 0.5 * c.beside) << c.on << " vs " << c.beside;
  // Every point still projects to its own pixel, through the distortion.
  int off = 0, n = 0;
  for (int v = 0; v < f.frame.image.rows; v += 3)
    for (int u = 0; u < f.frame.image.cols; u += 3) {
      const auto& q = f.frame.points.at(u, v);
      if (!std::isfinite(q.x)) continue;
      ++n;
      off += (distorted(Vector3d(q.x, q.y, q.z)) - Vector2d(u, v)).norm() > 1e-3;
    }
  EXPECT_GT(n, 20000);
  EXPECT_EQ(off, 0);
}

TEST(SimulatorFrame, CloudAndImageAgreePixelForPixel) {
  for (const std::string& shape : wb::simulatorShapes()) {  // every shape the simulator scans
    const double spacing = shape == "mesh" || shape == "cones" ? 1.0 : 0.5;
    const auto f = wb::simulateFrame(
        shape,
        {{"seed", 2}, {"spacing_mm", spacing}, {"background", false}, {"dropout", false}, {"outlier_fraction", 0.0}});
    const auto& cloud = f.frame.points;
    ASSERT_EQ(cloud.width, static_cast<std::uint32_t>(f.frame.image.cols));
    ASSERT_EQ(cloud.height, static_cast<std::uint32_t>(f.frame.image.rows));
    const Eigen::Matrix3d K = f.frame.intrinsics.K;
    int mismatched = 0, off_pixel = 0, lit_background = 0, points = 0;
    for (int v = 0; v < f.frame.image.rows; ++v)
      for (int u = 0; u < f.frame.image.cols; ++u) {
        const auto& q = cloud.at(u, v);
        const bool has_point = std::isfinite(q.x);
        const bool part = f.labels.at<std::uint8_t>(v, u) != 0;
        mismatched += has_point != part;
        if (has_point) {
          ++points;
          off_pixel += (pinhole(K, Vector3d(q.x, q.y, q.z)) - Vector2d(u, v)).norm() > 1e-3;
        } else {
          lit_background += f.frame.image.at<std::uint8_t>(v, u) > 12;  // nothing there: only read noise
        }
      }
    EXPECT_EQ(mismatched, 0) << shape;
    EXPECT_EQ(off_pixel, 0) << shape;
    EXPECT_EQ(lit_background, 0) << shape;
    EXPECT_GT(points, 2000) << shape;
    EXPECT_EQ(f.truth["points"].get<int>(), points) << shape;
  }
  // With the table, dropout and outliers every point still lies on its pixel's ray.
  const auto f = wb::simulateFrame("pipe", pipeParams({{"outlier_fraction", 0.05}}));
  int off_pixel = 0, points = 0;
  for (int v = 0; v < f.frame.image.rows; ++v)
    for (int u = 0; u < f.frame.image.cols; ++u) {
      const auto& q = f.frame.points.at(u, v);
      if (!std::isfinite(q.x)) continue;
      ++points;
      off_pixel += (pinhole(f.frame.intrinsics.K, Vector3d(q.x, q.y, q.z)) - Vector2d(u, v)).norm() > 1e-3;
    }
  EXPECT_EQ(off_pixel, 0);
  EXPECT_GT(f.truth["outliers"].get<int>(), 0.03 * points);
}

TEST(SimulatorFrame, NarrowSeamIsADarkLineOnTheClosedFormPathAndAlmostAbsentFromTheCloud) {
  for (const char* path : {"straight", "s_curve"}) {
    const double spacing = 0.15, A = 12, L = 150;
    const json p = {{"seed", 3}, {"spacing_mm", spacing}, {"path", path}, {"gap_mm", 0.3}, {"s_amplitude_mm", A}};
    const auto f = wb::simulateFrame("narrow-seam", p);
    save(std::string("narrow_") + path, f.frame.image);
    const json& seam = f.truth["seams"][0];
    const Eigen::Matrix3d K = f.frame.intrinsics.K;
    // Seen straight from above (tilt 0, azimuth 90: camera x = part -x, camera y = part y, the camera
    // distance_mm above z = 0, f = distance_mm / spacing), the centre line x = A sin(2 pi y / L) on z = 0
    // maps to u = cx - x / spacing, v = cy + y / spacing.
    const double amp = std::string(path) == "s_curve" ? A : 0;
    double worst = 0;
    for (std::size_t i = 0; i < seam["pixels"].size(); ++i) {
      const double y = -0.5 * L + L * double(i) / double(seam["pixels"].size() - 1);
      const Vector2d expected(K(0, 2) - amp * std::sin(2 * M_PI * y / L) / spacing, K(1, 2) + y / spacing);
      worst = std::max(worst, (Vector2d(seam["pixels"][i][0], seam["pixels"][i][1]) - expected).norm());
      EXPECT_TRUE(seam["visible"][i].get<int>()) << path << " " << i;
    }
    EXPECT_LE(worst, 0.5) << path;
    const SeamContrast c = seamContrast(f.frame.image, f.labels, seam["pixels"], seam["visible"], 8, 20);
    ASSERT_GT(c.samples, 100) << path;
    EXPECT_LT(c.on, 0.5 * c.beside) << path << ": " << c.on << " vs " << c.beside;
    // The cloud: below the top surface only where rays fall into the gap, well under 1 % of the points.
    const Eigen::Isometry3d part_T_camera = pose(f.truth["camera_T_part"]).inverse();
    int points = 0, below = 0;
    for (const auto& q : f.frame.points) {
      if (!std::isfinite(q.x)) continue;
      const Vector3d x = part_T_camera * Vector3d(q.x, q.y, q.z);
      if (std::abs(x.x()) > 55 || std::abs(x.y()) > 70) continue;  // the plates, not the table beside them
      ++points;
      below += x.z() < -0.3;
    }
    EXPECT_GT(points, 300000) << path;
    EXPECT_LT(below, 0.01 * points) << path;

    // Seed 004's high grey-expectation capture: the plates saturate, the seam stays under its threshold 80.
    json high = p;
    high["exposure"] = 2.5;
    const auto h = wb::simulateFrame("narrow-seam", high);
    save(std::string("narrow_") + path + "_high", h.frame.image);
    const SeamContrast ch = seamContrast(h.frame.image, h.labels, seam["pixels"], seam["visible"], 8, 20);
    EXPECT_LT(ch.on, 80) << path;
    EXPECT_GT(ch.beside, 240) << path;
  }
}

TEST(SimulatorFrame, ExposureScalesTheGreyValuesAndSaturatesAt255) {
  // Without noise, grey = round(exposure * radiance) until it clips: exposure 2 doubles exposure 1's values
  // (within the rounding of both), and 4 saturates everything that was above 255 / 4 (plus rounding).
  const json quiet = {{"read_noise", 0.0}, {"shot_noise", 0.0}};
  json p1 = pipeParams(quiet), p2 = p1, p4 = p1;
  p2["exposure"] = 2;
  p4["exposure"] = 4;
  const cv::Mat a = wb::simulateFrame("pipe", p1).frame.image, b = wb::simulateFrame("pipe", p2).frame.image,
                c = wb::simulateFrame("pipe", p4).frame.image;
  int checked = 0, wrong = 0, saturated = 0, not_saturated = 0;
  for (int v = 0; v < a.rows; ++v)
    for (int u = 0; u < a.cols; ++u) {
      const int ga = a.at<std::uint8_t>(v, u), gb = b.at<std::uint8_t>(v, u), gc = c.at<std::uint8_t>(v, u);
      if (ga < 120) {
        ++checked;
        wrong += std::abs(gb - 2 * ga) > 1;
      }
      if (ga >= 65) {  // radiance >= 64.5: 4 x >= 258
        ++saturated;
        not_saturated += gc != 255;
      }
    }
  EXPECT_GT(checked, 100000);
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(saturated, 10000);
  EXPECT_EQ(not_saturated, 0);
}

TEST(SimulatorFrame, SameSeedSameBytesWithAnyThreadCount) {
  auto bytes = [](const wb::SimulatedFrame& f) {
    std::string b(reinterpret_cast<const char*>(f.frame.image.data), f.frame.image.total());
    b.append(reinterpret_cast<const char*>(f.labels.data), f.labels.total());
    b.append(reinterpret_cast<const char*>(f.frame.points.points.data()),
             f.frame.points.size() * sizeof(pcl::PointXYZ));
    return b;
  };
  const json p = pipeParams({{"motion_blur_px", 3}, {"axis_angle_deg", 70}});
#ifdef _OPENMP
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
#endif
  const std::string one = bytes(wb::simulateFrame("pipe", p));
#ifdef _OPENMP
  omp_set_num_threads(std::max(2, threads));
#endif
  const std::string many = bytes(wb::simulateFrame("pipe", p));
#ifdef _OPENMP
  omp_set_num_threads(threads);
#endif
  EXPECT_TRUE(one == many);
  json other = p;
  other["seed"] = 6;
  EXPECT_FALSE(bytes(wb::simulateFrame("pipe", other)) == one);
  const auto a = wb::simulateFrame("pipe", p);
  EXPECT_EQ(a.truth.dump(), wb::simulateFrame("pipe", p).truth.dump());
}

// ---- stereo pairs ---------------------------------------------------------------------------------------------------

TEST(SimulatorStereo, SeamPointsReprojectIntoBothImagesThroughRAndT) {
  const json p = {{"seed", 4}, {"spacing_mm", 0.2}, {"path", "s_curve"}, {"baseline_mm", 80}, {"toe_in_deg", 6}};
  const auto s = wb::simulateStereo("narrow-seam", p);
  save("stereo_left", s.left.frame.image);
  save("stereo_right", s.right.frame.image);
  const json& t = s.truth;
  const Eigen::Matrix3d R = mat3(t["R"]), K = mat3(t["camera_matrix"]);
  const Vector3d T = vec(t["T"]);
  EXPECT_TRUE(R.isApprox(s.R, 1e-12));
  EXPECT_TRUE(T.isApprox(s.T, 1e-12));
  // A rotation; the right camera's centre (-R^T T in the left frame) 80 mm away, along the left's +x
  // turned by half the toe-in (3 deg); the cameras turned by the toe-in (6 deg) plus a jitter within
  // 0.3 deg about the other two axes.
  EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
  EXPECT_NEAR(R.determinant(), 1, 1e-12);
  const Vector3d right_centre = -R.transpose() * T;
  EXPECT_NEAR(right_centre.norm(), 80, 1e-9);
  EXPECT_NEAR(std::acos(right_centre.normalized().x()) * 180 / M_PI, 3, 1e-9);
  const double angle = Eigen::AngleAxisd(R).angle() * 180 / M_PI;
  EXPECT_GT(angle, 5.9);
  EXPECT_LT(angle, 6.0 + 0.3 * std::sqrt(2.0) + 1e-9);

  const json& seam = t["seams"][0];
  int both = 0;
  double worst_left = 0, worst_right = 0;
  for (std::size_t i = 0; i < seam["points"].size(); ++i) {
    const Vector3d xl = vec(seam["points"][i]);
    const Vector3d xr = R * xl + T;
    worst_left =
        std::max(worst_left, (pinhole(K, xl) - Vector2d(seam["pixels_left"][i][0], seam["pixels_left"][i][1])).norm());
    worst_right = std::max(worst_right,
                           (pinhole(K, xr) - Vector2d(seam["pixels_right"][i][0], seam["pixels_right"][i][1])).norm());
    both += seam["visible_left"][i].get<int>() && seam["visible_right"][i].get<int>();
  }
  EXPECT_LE(worst_left, 0.5);
  EXPECT_LE(worst_right, 0.5);
  EXPECT_GT(both, 0.8 * seam["points"].size());
  // The right image shows the seam where the right pixels say: dark there.
  const SeamContrast cr =
      seamContrast(s.right.frame.image, s.right.labels, seam["pixels_right"], seam["visible_right"], 8, 20);
  ASSERT_GT(cr.samples, 100);
  EXPECT_LT(cr.on, 0.5 * cr.beside) << cr.on << " vs " << cr.beside;
  // The right cloud is in the right camera's frame: its points project to their own right pixels.
  int off = 0, n = 0;
  for (int v = 0; v < s.right.frame.image.rows; v += 7)
    for (int u = 0; u < s.right.frame.image.cols; u += 7) {
      const auto& q = s.right.frame.points.at(u, v);
      if (!std::isfinite(q.x)) continue;
      ++n;
      off += (pinhole(K, Vector3d(q.x, q.y, q.z)) - Vector2d(u, v)).norm() > 1e-3;
    }
  EXPECT_GT(n, 1000);
  EXPECT_EQ(off, 0);
}

// ---- curved V-groove ------------------------------------------------------------------------------------------------

TEST(SimulatorCurvedVGroove, GroovePointsOnTheBevelsAndWeldLabelsAsWideAsTheGroove) {
  const double spacing = 0.2, A = 10, L = 150, d = 10, g0 = 1, g1 = 3, tan_half = std::tan(22.5 * M_PI / 180);
  const auto f = wb::simulateFrame("curved-vgroove", {{"seed", 8},
                                                      {"spacing_mm", spacing},
                                                      {"noise_mm", 0.0},
                                                      {"outlier_fraction", 0.0},
                                                      {"curve_amplitude_mm", A},
                                                      {"root_gap_mm", g0},
                                                      {"root_gap_end_mm", g1}});
  save("curved_vgroove", f.frame.image);
  const Eigen::Isometry3d part_T_camera = pose(f.truth["camera_T_part"]).inverse();
  auto centre = [&](double y) { return A * std::sin(2 * M_PI * y / L); };
  auto gap = [&](double y) { return g0 + (g1 - g0) * (y + 0.5 * L) / L; };
  // Every weld-labelled point on a bevel (above the root faces' top) is on x = c(y) -+ (g/2 + (z + d) tan(a/2)).
  double worst = 0;
  int bevel_points = 0;
  for (int v = 0; v < f.frame.image.rows; ++v)
    for (int u = 0; u < f.frame.image.cols; ++u) {
      const auto& q = f.frame.points.at(u, v);
      if (!std::isfinite(q.x) || f.labels.at<std::uint8_t>(v, u) != 1) continue;
      const Vector3d x = part_T_camera * Vector3d(q.x, q.y, q.z);
      if (x.z() < -d + 0.05 || x.z() > -0.05 || std::abs(x.y()) > 0.5 * L - 1) continue;
      ++bevel_points;
      const double half = 0.5 * gap(x.y()) + (x.z() + d) * tan_half;
      worst = std::max(worst, std::abs(std::abs(x.x() - centre(x.y())) - half));
    }
  EXPECT_GT(bevel_points, 8000);  // steep bevels: dropout keeps cos(67.5 deg) of them
  EXPECT_LT(worst, 1e-3);
  // Seen from above (camera x = part -x, y = part y, the top plane D = 395 mm from the camera: f = 400 mm /
  // spacing), the row of y holds the groove's top width g + 2 d tan(a/2), the root gap included, in pixels:
  // width * (400 / spacing) / D.
  const double D = 400 - 0.5 * d;
  EXPECT_NEAR(std::abs(f.truth["top_plane"][3].get<double>()), D, 1e-9);
  for (double y : {-60.0, -20.0, 0.0, 30.0, 70.0}) {
    const int v = static_cast<int>(std::lround(f.frame.intrinsics.cy() + y * 400 / (D * spacing)));
    int weld = 0;
    for (int u = 0; u < f.frame.image.cols; ++u) weld += f.labels.at<std::uint8_t>(v, u) == 1;
    EXPECT_NEAR(weld, (gap(y) + 2 * d * tan_half) * 400 / (D * spacing), 2) << y;
  }
}
