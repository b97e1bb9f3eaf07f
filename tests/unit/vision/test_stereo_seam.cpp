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

namespace wb::vision {
namespace {

// Seed 004 §3.1.2's grey-level ROI on a drawn image: a bright plate (250) with a dark diagonal seam (30, 3 px
// wide, x 20..180, rows 9..91), a dark blob of 10 x 10 px and a short dark dash; the seam spans the longest
// distance, so the ROI is its bounding box, 10 px wider on each side, clipped (by hand: x 10..190, y 0..101).
TEST(DarkRegionRoi, TheDarkRegionSpanningTheLongestDistanceByHand) {
  cv::Mat image(110, 200, CV_8U, cv::Scalar(250));
  for (int x = 20; x <= 180; ++x)  // y = 10 + (x - 20) / 2, rows y - 1 .. y + 1
    for (int dy = -1; dy <= 1; ++dy) image.at<std::uint8_t>(10 + (x - 20) / 2 + dy, x) = 30;
  image(cv::Rect(5, 95, 10, 10)).setTo(20);
  cv::line(image, {150, 20}, {190, 20}, cv::Scalar(40), 1, cv::LINE_8);
  const cv::Rect roi = darkRegionRoi(image, 80, 10, "drawn.png");
  EXPECT_EQ(roi, cv::Rect(10, 0, 181, 102)) << roi;
  // Within the right half only (the paper's search region), the seam's part there.
  const cv::Rect right = darkRegionRoi(image, 80, 0, "drawn.png", cv::Rect(100, 0, 100, 110));
  EXPECT_EQ(right, cv::Rect(100, 49, 81, 43)) << right;  // x 100..180, rows 49..91
  // No pixel darker than the threshold: an input error naming the image.
  try {
    darkRegionRoi(cv::Mat(50, 50, CV_8U, cv::Scalar(200)), 80, 10, "bright.png");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("bright.png: no pixel darker than 80", 0), 0u) << e.what();
  }
}

// On a pair rendered at high exposure (the plates saturate, the seam stays dark) the rule's ROI holds every
// visible pixel of the true seam in the left image, and the seam found inside it is the whole seam's.
TEST(DarkRegionRoi, HoldsTheRenderedSeam) {
  const SimulatedStereo bright = simulateStereo("narrow-seam", {{"path", "s_curve"}, {"seed", 1}, {"exposure", 2.5}});
  const cv::Rect roi = darkRegionRoi(bright.left.frame.image, 80, 10, "left.png");
  const auto& seam = bright.truth["seams"][0];
  std::size_t inside = 0, visible = 0;
  for (std::size_t i = 0; i < seam["pixels_left"].size(); ++i) {
    if (!seam["visible_left"][i].get<int>()) continue;
    ++visible;
    const cv::Point2d px(seam["pixels_left"][i][0].get<double>(), seam["pixels_left"][i][1].get<double>());
    inside += roi.contains(cv::Point(int(std::lround(px.x)), int(std::lround(px.y))));
  }
  ASSERT_GT(visible, 100u);
  EXPECT_EQ(inside, visible) << roi;
  EXPECT_LT(roi.area(), bright.left.frame.image.size().area());
}

}  // namespace
}  // namespace wb::vision
