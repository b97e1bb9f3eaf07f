// The stereo seam (seed 004 §3): NCC and triangulation by hand, and the seam of rendered narrow-seam pairs
// against the simulator's truth curve in the left camera frame. Issue 15's goal, twice seed 004's Tables 1-3:
// per-axis RMSE at most 0.21 / 0.18 / 0.34 mm, largest distance at most 0.6 mm.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "algorithms/core/error.h"
#include "algorithms/simulation/frame_simulator.h"
#include "algorithms/vision/stereo_seam.h"

namespace wb::vision {
namespace {

using Eigen::Vector3d;

TEST(StereoSeam, NccOfAShiftedPatchPeaksAtTheShiftWithOne) {
  cv::Mat left(41, 121, CV_32F);
  cv::RNG rng(7);
  rng.fill(left, cv::RNG::UNIFORM, 0, 255);
  constexpr int kShift = 17;
  cv::Mat right(left.size(), CV_32F, cv::Scalar(0));
  // right(x) = left(x + kShift): the left pixel x is at x - kShift on the right, disparity kShift.
  left(cv::Rect(kShift, 0, left.cols - kShift, left.rows)).copyTo(right(cv::Rect(0, 0, left.cols - kShift, left.rows)));
  const cv::Point p(80, 20);
  const std::vector<float> s = nccAlongRow(left, right, p, 5, 40, 5);
  ASSERT_EQ(s.size(), 36u);
  int best = -1;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (std::isfinite(s[i]) && (best < 0 || s[i] > s[std::size_t(best)])) best = int(i);
  EXPECT_EQ(best + 5, kShift);
  EXPECT_NEAR(s[std::size_t(best)], 1.0, 1e-5);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (int(i) != best && std::isfinite(s[i])) {
      EXPECT_LT(s[i], 0.6) << i;  // random texture: no second peak
    }
  }
}

TEST(StereoSeam, NccIsOpenCvsZeroMeanNormalisedCorrelation) {
  // Eq. 7 is TM_CCOEFF_NORMED: compare every disparity of two unrelated random images.
  cv::Mat left(31, 90, CV_32F), right(31, 90, CV_32F);
  cv::RNG rng(11);
  rng.fill(left, cv::RNG::UNIFORM, 0, 255);
  rng.fill(right, cv::RNG::UNIFORM, 0, 255);
  const int half = 4;
  const cv::Point p(70, 15);
  const std::vector<float> s = nccAlongRow(left, right, p, 0, 80, half);
  const cv::Mat tmpl = left(cv::Rect(p.x - half, p.y - half, 2 * half + 1, 2 * half + 1));
  for (int d = 0; d <= 80; ++d) {
    const int xr = p.x - d;
    if (xr - half < 0) {
      EXPECT_TRUE(std::isnan(s[std::size_t(d)])) << d;  // the right window leaves the image
      continue;
    }
    cv::Mat r;
    cv::matchTemplate(right(cv::Rect(xr - half, p.y - half, 2 * half + 1, 2 * half + 1)), tmpl, r,
                      cv::TM_CCOEFF_NORMED);
    EXPECT_NEAR(s[std::size_t(d)], r.at<float>(0, 0), 1e-4) << d;
  }
}

TEST(StereoSeam, TriangulationOfADisparityByHandAndByOpenCv) {
  // Two parallel pinhole cameras 60 mm apart: rectification is the identity, Z = f b / d (Eq. 4).
  StereoCalibration c;
  c.left.K << 1000, 0, 320, 0, 1000, 240, 0, 0, 1;
  c.left.width = 640, c.left.height = 480;
  c.right = c.left;
  c.T = Vector3d(-60, 0, 0);
  const Rectification r = rectifyStereo(c, {640, 480}, "pair");
  const double u = 400, v = 300, d = 150;
  const Vector3d X = triangulateRectified(r.Q, u, v, d);
  const double Z = 1000.0 * 60 / d;  // 400 mm
  EXPECT_NEAR(X.z(), Z, 1e-6);
  EXPECT_NEAR(X.x(), Z * (u - 320) / 1000, 1e-6);  // Eq. 5
  EXPECT_NEAR(X.y(), Z * (v - 240) / 1000, 1e-6);  // Eq. 6
  cv::Mat h;
  cv::triangulatePoints(r.P1, r.P2, cv::Mat(cv::Point2d(u, v)), cv::Mat(cv::Point2d(u - d, v)), h);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(X(i), h.at<double>(i) / h.at<double>(3), 1e-6);
}

TEST(StereoSeam, PairsThatCannotBeRectifiedAreInputErrors) {
  StereoCalibration c;
  c.left.K << 1000, 0, 320, 0, 1000, 240, 0, 0, 1;
  c.left.width = 640, c.left.height = 480;
  c.right = c.left;
  EXPECT_THROW(rectifyStereo(c, {640, 480}, "pair"), InputError);  // T = 0
  c.T = Vector3d(0, -60, 0);
  EXPECT_THROW(rectifyStereo(c, {640, 480}, "pair"), InputError);  // vertical
}

struct Accuracy {
  Vector3d rmse = Vector3d::Zero();
  double max = 0, length = 0, visible = 0;
  std::size_t matches = 0;
};

// Per-axis error of each seam point against its nearest point on the truth polyline.
Accuracy run(const SimulatedStereo& s, const std::string& method) {
  const auto& seam = s.truth["seams"][0];
  std::vector<Vector3d> curve;
  for (const auto& p : seam["points"]) curve.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  Accuracy a;
  for (std::size_t i = 0; i + 1 < curve.size(); ++i)
    if (seam["visible_left"][i].get<int>() && seam["visible_left"][i + 1].get<int>())
      a.visible += (curve[i + 1] - curve[i]).norm();
  StereoPair pair;
  pair.left = s.left.frame.image, pair.right = s.right.frame.image;
  pair.calibration.left = s.left.frame.intrinsics, pair.calibration.right = s.right.frame.intrinsics;
  pair.calibration.R = s.R, pair.calibration.T = s.T;
  const StereoSeamOptions o =
      stereoSeamOptionsFrom(validateParams(stereoSeamDecl(), {{"method", method}}, "test"),
                            validateParams(traj::bsplineFitDecl(), nlohmann::json::object(), "test"));
  const StereoSeam found = findStereoSeam(pair, o, "pair");
  for (const Vector3d& x : found.points) {
    double best = 1e300;
    Vector3d e = Vector3d::Zero();
    for (std::size_t i = 0; i + 1 < curve.size(); ++i) {
      const Vector3d ab = curve[i + 1] - curve[i];
      const double t = std::clamp((x - curve[i]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      const Vector3d f = curve[i] + t * ab;
      if ((x - f).norm() < best) best = (x - f).norm(), e = x - f;
    }
    a.rmse += e.cwiseAbs2();
    a.max = std::max(a.max, best);
  }
  a.rmse = (a.rmse / double(found.points.size())).cwiseSqrt();
  a.length = found.length_mm;
  a.matches = found.matches;
  return a;
}

TEST(StereoSeamAccuracy, NarrowSeamPairsAgainstTruth) {
  std::cout << "| path | seed | method | RMSE x | RMSE y | RMSE z | max | length / visible (mm) | matches |\n";
  for (const std::string path : {"s_curve", "straight"})
    for (int seed : {1, 2}) {
      const SimulatedStereo s = simulateStereo("narrow-seam", {{"path", path}, {"seed", seed}});
      for (const std::string method : {"default", "paper004"}) {
        const Accuracy a = run(s, method);
        std::cout << "| " << path << " | " << seed << " | " << method << " | " << a.rmse.x() << " | " << a.rmse.y()
                  << " | " << a.rmse.z() << " | " << a.max << " | " << a.length << " / " << a.visible << " | "
                  << a.matches << " |\n";
        const std::string what = path + " seed " + std::to_string(seed) + " " + method;
        EXPECT_LE(a.rmse.x(), 0.21) << what;
        EXPECT_LE(a.rmse.y(), 0.18) << what;
        EXPECT_LE(a.rmse.z(), 0.34) << what;
        EXPECT_LE(a.max, 0.6) << what;
        EXPECT_GE(a.length, 0.9 * a.visible) << what;
      }
    }
}

}  // namespace
}  // namespace wb::vision
