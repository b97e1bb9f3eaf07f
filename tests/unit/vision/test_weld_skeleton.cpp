// The post-processing of a weld mask (seed 003 §2.1.3): Zhang-Suen thinning,
// the main path, equal path-length sampling, smoothing, the 3x3 median depth,
// back-projection and the ROI crop, on drawn masks and hand-made clouds whose
// results are worked out by hand in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <set>

#include "algorithms/core/error.h"
#include "algorithms/vision/frame_io.h"
#include "algorithms/vision/weld_skeleton.h"

namespace wb::vision {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// No 2x2 block of set pixels: the skeleton is one pixel wide.
bool onePixelWide(const cv::Mat& s) {
  for (int y = 0; y + 1 < s.rows; ++y)
    for (int x = 0; x + 1 < s.cols; ++x)
      if (s.at<uchar>(y, x) && s.at<uchar>(y + 1, x) && s.at<uchar>(y, x + 1) && s.at<uchar>(y + 1, x + 1))
        return false;
  return true;
}

int components8(const cv::Mat& s) {
  cv::Mat labels;
  return cv::connectedComponents(s, labels, 8) - 1;  // label 0 is the background
}

TEST(WeldSkeleton, ThinningABarLeavesItsMiddleRow) {
  // A bar 7 px tall (rows 10-16) and 40 px long (columns 10-49). Each Zhang-Suen
  // iteration peels the bottom row (first sub-iteration) and the top row
  // (second): rows 11-15, 12-14, then 13 alone, the middle row.
  cv::Mat m = cv::Mat::zeros(30, 60, CV_8UC1);
  cv::rectangle(m, cv::Rect(10, 10, 40, 7), 255, cv::FILLED);
  const cv::Mat s = zhangSuenThinning(m);
  ASSERT_EQ(s.type(), CV_8UC1);
  EXPECT_TRUE(onePixelWide(s));
  EXPECT_EQ(components8(s), 1);
  // Away from the ends (more than the half height, 3 px, plus a margin), each column once, on row 13.
  for (int x = 17; x <= 42; ++x) {
    EXPECT_EQ(cv::countNonZero(s.col(x)), 1) << "column " << x;
    EXPECT_EQ(s.at<uchar>(13, x), 255) << "column " << x;
  }
  // Nothing outside the bar.
  EXPECT_EQ(cv::countNonZero(s(cv::Rect(0, 0, 60, 10))), 0);
  EXPECT_EQ(cv::countNonZero(s(cv::Rect(0, 17, 60, 13))), 0);
}

TEST(WeldSkeleton, ThinningARingKeepsItsLoop) {
  // A rectangular ring 5 px thick: outer box x 10-49, y 10-39; its sides' middle lines are
  // row 12 (top), row 37 (bottom), column 12 (left) and column 47 (right).
  cv::Mat m = cv::Mat::zeros(50, 60, CV_8UC1);
  cv::rectangle(m, cv::Rect(10, 10, 40, 30), 255, cv::FILLED);
  cv::rectangle(m, cv::Rect(15, 15, 30, 20), 0, cv::FILLED);
  const cv::Mat s = zhangSuenThinning(m);
  EXPECT_TRUE(onePixelWide(s));
  EXPECT_EQ(components8(s), 1);
  for (int x = 20; x <= 39; ++x) {
    EXPECT_EQ(cv::countNonZero(s(cv::Rect(x, 0, 1, 25))), 1) << "top, column " << x;
    EXPECT_EQ(s.at<uchar>(12, x), 255) << "top, column " << x;
    EXPECT_EQ(s.at<uchar>(37, x), 255) << "bottom, column " << x;
  }
  for (int y = 20; y <= 29; ++y) {
    EXPECT_EQ(s.at<uchar>(y, 12), 255) << "left, row " << y;
    EXPECT_EQ(s.at<uchar>(y, 47), 255) << "right, row " << y;
  }
  // Still a loop: the centre is not connected to the image border through the background.
  cv::Mat bg = 255 - s;
  cv::floodFill(bg, cv::Point(0, 0), 0);
  EXPECT_EQ(bg.at<uchar>(25, 30), 255);
}

TEST(WeldSkeleton, ThinningAnLShape) {
  // Two bars 7 px thick meeting at the top-left: rows 10-16 x columns 10-49 and columns 10-16 x rows 10-49;
  // the middle lines are row 13 and column 13.
  cv::Mat m = cv::Mat::zeros(60, 60, CV_8UC1);
  cv::rectangle(m, cv::Rect(10, 10, 40, 7), 255, cv::FILLED);
  cv::rectangle(m, cv::Rect(10, 10, 7, 40), 255, cv::FILLED);
  const cv::Mat s = zhangSuenThinning(m);
  EXPECT_TRUE(onePixelWide(s));
  EXPECT_EQ(components8(s), 1);
  for (int k = 22; k <= 42; ++k) {
    EXPECT_EQ(cv::countNonZero(s.col(k)), 1) << "column " << k;
    EXPECT_EQ(s.at<uchar>(13, k), 255) << "column " << k;
    EXPECT_EQ(cv::countNonZero(s.row(k)), 1) << "row " << k;
    EXPECT_EQ(s.at<uchar>(k, 13), 255) << "row " << k;
  }
}

TEST(WeldSkeleton, SparseThinningEqualsXimgproc) {
  // OpenCV's thinning is the peer: the same pixels on drawn shapes, a blob touching the image border and noise.
  std::vector<cv::Mat> masks;
  cv::Mat m = cv::Mat::zeros(120, 160, CV_8UC1);
  cv::rectangle(m, cv::Rect(10, 10, 40, 7), 255, cv::FILLED);
  cv::rectangle(m, cv::Rect(60, 20, 60, 40), 255, cv::FILLED);
  cv::rectangle(m, cv::Rect(70, 30, 40, 20), 0, cv::FILLED);
  cv::ellipse(m, cv::Point(60, 90), cv::Size(50, 20), 15, 0, 300, 255, 9);
  cv::circle(m, cv::Point(150, 110), 15, 255, cv::FILLED);  // cut by the border
  masks.push_back(m);
  cv::Mat noise(100, 100, CV_8UC1);
  cv::RNG rng(3);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 3);
  masks.push_back(noise > 128);
  for (const auto& mask : masks) {
    const cv::Mat a = zhangSuenThinning(mask), b = zhangSuenThinningSparse(mask);
    EXPECT_GT(cv::countNonZero(a), 50);
    EXPECT_EQ(cv::countNonZero(a != b), 0);
  }
}

TEST(WeldSkeleton, MainPathOfATIsItsLongBranch) {
  // Row 20 from x = 5 to 54 (50 px) with a 5 px spur down from x = 30 (rows 21-25).
  cv::Mat s = cv::Mat::zeros(40, 60, CV_8UC1);
  for (int x = 5; x <= 54; ++x) s.at<uchar>(20, x) = 255;
  for (int y = 21; y <= 25; ++y) s.at<uchar>(y, 30) = 255;
  double length = 0;
  const auto path = skeletonMainPath(s, &length);
  ASSERT_EQ(path.size(), 50u);
  EXPECT_DOUBLE_EQ(length, 49.0);
  const cv::Point a = path.front(), b = path.back();
  EXPECT_TRUE((a == cv::Point(5, 20) && b == cv::Point(54, 20)) || (a == cv::Point(54, 20) && b == cv::Point(5, 20)));
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_EQ(path[i].y, 20);
    if (i) {
      EXPECT_EQ(std::abs(path[i].x - path[i - 1].x), 1);
    }
  }
}

TEST(WeldSkeleton, MainPathTakesTheLargestComponentAndDiagonalSteps) {
  // A short line (10 px) and a longer one with a diagonal part: (5,30)-(24,30) along the row, then
  // (25,31)...(34,40) down the diagonal: 20 + 10 pixels, length 19 + 10 sqrt(2); a 3 px spur
  // up from (15,30) (rows 27-29) is dropped.
  cv::Mat s = cv::Mat::zeros(50, 50, CV_8UC1);
  for (int x = 5; x <= 14; ++x) s.at<uchar>(5, x) = 255;
  for (int x = 5; x <= 24; ++x) s.at<uchar>(30, x) = 255;
  for (int k = 1; k <= 10; ++k) s.at<uchar>(30 + k, 24 + k) = 255;
  for (int y = 27; y <= 29; ++y) s.at<uchar>(y, 15) = 255;
  double length = 0;
  const auto path = skeletonMainPath(s, &length);
  ASSERT_EQ(path.size(), 30u);
  EXPECT_NEAR(length, 19 + 10 * std::sqrt(2.0), 1e-12);
  const cv::Point a = path.front(), b = path.back();
  EXPECT_TRUE((a == cv::Point(5, 30) && b == cv::Point(34, 40)) || (a == cv::Point(34, 40) && b == cv::Point(5, 30)));
  EXPECT_TRUE(skeletonMainPath(cv::Mat::zeros(10, 10, CV_8UC1)).empty());
}

TEST(WeldSkeleton, MainPathOfALoopIsASimplePathAcrossIt) {
  // A closed loop has no ends: the two sweeps find two pixels about half the loop apart, and the path
  // between them is one of the two halves, no pixel twice. The 40 x 30 ring's skeleton (middle lines
  // x 12-47, y 12-37) is about 2 (35 + 25) = 120 px round.
  cv::Mat m = cv::Mat::zeros(50, 60, CV_8UC1);
  cv::rectangle(m, cv::Rect(10, 10, 40, 30), 255, cv::FILLED);
  cv::rectangle(m, cv::Rect(15, 15, 30, 20), 0, cv::FILLED);
  const cv::Mat s = zhangSuenThinning(m);
  double length = 0;
  const auto path = skeletonMainPath(s, &length);
  std::set<std::pair<int, int>> seen;
  for (const auto& p : path) EXPECT_TRUE(seen.insert({p.x, p.y}).second) << p;
  EXPECT_GT(length, 50.0);
  EXPECT_LT(length, 75.0);
  for (std::size_t i = 1; i < path.size(); ++i)
    EXPECT_LE(std::max(std::abs(path[i].x - path[i - 1].x), std::abs(path[i].y - path[i - 1].y)), 1);
}

TEST(WeldSkeleton, EqualLengthSamplingOnADiagonal) {
  // The segment (0,0)-(30,40), length 50, given with vertices at (3,4) and (12,16): 21 samples are
  // 2.5 apart, sample k at (1.5 k, 2 k).
  const std::vector<cv::Point2d> p = {{0, 0}, {3, 4}, {12, 16}, {30, 40}};
  EXPECT_DOUBLE_EQ(polylineLength(p), 50.0);
  const auto s = resampleEqualLength(p, 21);
  ASSERT_EQ(s.size(), 21u);
  for (int k = 0; k < 21; ++k) {
    EXPECT_NEAR(s[k].x, 1.5 * k, 1e-9);
    EXPECT_NEAR(s[k].y, 2.0 * k, 1e-9);
    if (k) {
      EXPECT_NEAR(cv::norm(s[k] - s[k - 1]), 2.5, 2.5e-6);
    }
  }
  EXPECT_EQ(s.front(), p.front());
  EXPECT_EQ(s.back(), p.back());
}

TEST(WeldSkeleton, EqualLengthSamplingOnAnArc) {
  // 91 vertices on a circle of radius 100 at 0, 1, ..., 90 deg: 90 equal chords of 200 sin(0.5 deg).
  // 31 samples are 3 chords apart, at the vertices of 0, 3, ..., 90 deg; and the samples between
  // vertices (8 samples: 90/7 chords apart) are equally far apart along the polyline.
  std::vector<cv::Point2d> p;
  for (int d = 0; d <= 90; ++d) p.emplace_back(100 * std::cos(d * M_PI / 180), 100 * std::sin(d * M_PI / 180));
  const double chord = 200 * std::sin(0.5 * M_PI / 180);
  EXPECT_NEAR(polylineLength(p), 90 * chord, 1e-9);
  const auto s = resampleEqualLength(p, 31);
  ASSERT_EQ(s.size(), 31u);
  for (int k = 0; k < 31; ++k) {
    EXPECT_NEAR(s[k].x, 100 * std::cos(3 * k * M_PI / 180), 1e-9);
    EXPECT_NEAR(s[k].y, 100 * std::sin(3 * k * M_PI / 180), 1e-9);
  }
  // Along the polyline: sample k lies on the chord from vertex floor(90k/7); its path length is
  // that vertex's (index * chord) plus its distance from the vertex.
  const auto e = resampleEqualLength(p, 8);
  ASSERT_EQ(e.size(), 8u);
  for (int k = 0; k < 8; ++k) {
    const double at = 90.0 * k / 7;
    const int v = std::min(89, static_cast<int>(std::floor(at)));
    const double pathLength = v * chord + cv::norm(e[k] - p[v]);
    EXPECT_NEAR(pathLength, at * chord, 1e-6 * at * chord + 1e-12) << k;
    EXPECT_NEAR(std::hypot(e[k].x, e[k].y), 100, 100 * (1 - std::cos(0.5 * M_PI / 180)) + 1e-9);
  }
  EXPECT_EQ(e.front(), p.front());
  EXPECT_EQ(e.back(), p.back());
}

// Distance of q to the nearest point of a dense polyline.
double distanceTo(const std::vector<cv::Point2d>& curve, const cv::Point2d& q) {
  double best = 1e300;
  for (std::size_t i = 1; i < curve.size(); ++i) {
    const cv::Point2d a = curve[i - 1], d = curve[i] - a;
    const double t = std::clamp((q - a).dot(d) / d.dot(d), 0.0, 1.0);
    best = std::min(best, cv::norm(q - (a + t * d)));
  }
  return best;
}

// A band `thickness` px wide along the curve (round caps), drawn with 1/16 px precision.
cv::Mat drawBand(const std::vector<cv::Point2d>& curve, cv::Size size, int thickness) {
  cv::Mat m = cv::Mat::zeros(size, CV_8UC1);
  std::vector<cv::Point> fixed;
  for (const auto& p : curve) fixed.emplace_back(cvRound(p.x * 16), cvRound(p.y * 16));
  cv::polylines(m, std::vector<std::vector<cv::Point>>{fixed}, false, 255, thickness, cv::LINE_8, 4);
  return m;
}

double rmsDistance(const std::vector<cv::Point2d>& curve, const std::vector<cv::Point2d>& samples, double* max) {
  double ss = 0;
  *max = 0;
  for (const auto& s : samples) {
    const double d = distanceTo(curve, s);
    ss += d * d;
    *max = std::max(*max, d);
  }
  return std::sqrt(ss / samples.size());
}

TEST(WeldSkeleton, DefaultSmoothingFollowsAnSCurve) {
  // y = 200 + 60 sin(2 pi (x - 100) / 400) for x in [100, 700] (one and a half periods), a band 13 px wide.
  std::vector<cv::Point2d> truth;
  for (int i = 0; i <= 6000; ++i) {
    const double x = 100 + 0.1 * i;
    truth.emplace_back(x, 200 + 60 * std::sin(2 * M_PI * (x - 100) / 400));
  }
  const cv::Mat m = drawBand(truth, {800, 400}, 13);
  for (const auto method : {SkeletonSmoothing::Default, SkeletonSmoothing::Paper003}) {
    WeldSkeletonOptions o;
    o.method = method;
    const WeldSkeleton w = extractWeldSkeleton(m, nullptr, o);
    ASSERT_EQ(w.samples.size(), 100u);
    EXPECT_GT(w.path_length_px, 700.0);  // the S is about 810 px long, less the ends' half widths
    double max = 0;
    const double rms = rmsDistance(truth, w.samples, &max);
    const char* name = method == SkeletonSmoothing::Default ? "default" : "paper003";
    std::printf("S curve, %s: RMS %.3f px, max %.3f px from the centre line (%zu skeleton px, path %.1f px)\n", name,
                rms, max, w.skeleton_px, w.path_length_px);
    if (method == SkeletonSmoothing::Default) {
      EXPECT_LE(rms, 0.5);
      // Equal arc length: neighbouring samples equally far apart (to the curve's curvature between them).
      for (std::size_t i = 2; i < w.samples.size(); ++i)
        EXPECT_NEAR(cv::norm(w.samples[i] - w.samples[i - 1]), cv::norm(w.samples[1] - w.samples[0]), 0.05);
    }
    if (method != SkeletonSmoothing::Default) continue;  // one cubic cannot reach the ends of an S
    // The ends are within the caps' radius (6.5 px) and a pixel of the centre line's ends.
    const cv::Point2d a = w.samples.front(), b = w.samples.back(), A = truth.front(), B = truth.back();
    EXPECT_LE(std::min(cv::norm(a - A) + cv::norm(b - B), cv::norm(a - B) + cv::norm(b - A)), 2 * 7.5);
  }
}

TEST(WeldSkeleton, BothSmoothingsFollowAGentleArc) {
  // A circle of radius 2000 px round (400, 2200), x from 150 to 650 (sagitta about 16 px), 13 px wide.
  std::vector<cv::Point2d> truth;
  const double a0 = std::acos((150.0 - 400) / 2000), a1 = std::acos((650.0 - 400) / 2000);
  for (int i = 0; i <= 5000; ++i) {
    const double t = a0 + (a1 - a0) * i / 5000;
    truth.emplace_back(400 + 2000 * std::cos(t), 2200 - 2000 * std::sin(t));
  }
  const cv::Mat m = drawBand(truth, {800, 300}, 13);
  for (const auto method : {SkeletonSmoothing::Default, SkeletonSmoothing::Paper003}) {
    WeldSkeletonOptions o;
    o.method = method;
    const WeldSkeleton w = extractWeldSkeleton(m, nullptr, o);
    double max = 0;
    const double rms = rmsDistance(truth, w.samples, &max);
    std::printf("arc, %s: RMS %.3f px, max %.3f px\n", method == SkeletonSmoothing::Default ? "default" : "paper003",
                rms, max);
    EXPECT_LE(rms, method == SkeletonSmoothing::Default ? 0.5 : 1.0);
  }
}

TEST(WeldSkeleton, CubicFitRecoversACubicAndItsRegulariser) {
  // Points on x = 2u^3 - u^2 + 3u + 4, y = u (no curvature in y): plain least squares (lambda 0) gives
  // the coefficients back; with lambda the y fit is unchanged (its P'' is 0 already).
  std::vector<cv::Point2d> p;
  std::vector<double> u;
  for (int i = 0; i <= 20; ++i) {
    const double t = i / 20.0;
    u.push_back(t);
    p.emplace_back(2 * t * t * t - t * t + 3 * t + 4, t);
  }
  Eigen::Vector4d ax, ay;
  fitCubicArcLength(p, u, 0, ax, ay);
  EXPECT_NEAR(ax[0], 2, 1e-9);
  EXPECT_NEAR(ax[1], -1, 1e-9);
  EXPECT_NEAR(ax[2], 3, 1e-9);
  EXPECT_NEAR(ax[3], 4, 1e-9);
  fitCubicArcLength(p, u, kPaper003Lambda, ax, ay);
  EXPECT_NEAR(ay[0], 0, 1e-9);
  EXPECT_NEAR(ay[1], 0, 1e-9);
  EXPECT_NEAR(ay[2], 1, 1e-9);
  EXPECT_NEAR(ay[3], 0, 1e-9);
  // The regulariser lowers integral_0^1 x''(u)^2 du = 12 a0^2 + 12 a0 a1 + 4 a1^2, 48 - 24 + 4 = 28 without it.
  EXPECT_LT(12 * ax[0] * ax[0] + 12 * ax[0] * ax[1] + 4 * ax[1] * ax[1], 28.0);
}

// The 5 x 5 organised cloud z = 100 + 10 y + x, with NaN at (1,1), (2,1), (3,3), (4,4), z = 0 at (1,2)
// and z = -5 at (0,4) (both invalid depths, though finite points).
pcl::PointCloud<pcl::PointXYZ> handCloud() {
  pcl::PointCloud<pcl::PointXYZ> c(5, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x) c.at(x, y) = pcl::PointXYZ(float(x), float(y), float(100 + 10 * y + x));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const auto& [x, y] : std::vector<std::pair<int, int>>{{1, 1}, {2, 1}, {3, 3}, {4, 4}})
    c.at(x, y) = pcl::PointXYZ(nan, nan, nan);
  c.at(1, 2).z = 0;
  c.at(0, 4).z = -5;
  c.is_dense = false;
  return c;
}

TEST(WeldSkeleton, MedianDepthOfTheValidNeighbours) {
  const auto c = handCloud();
  // (2,2): 113 122 123 131 132 valid (NaN at (1,1), (2,1), (3,3); 0 at (1,2)): five, median 123.
  EXPECT_DOUBLE_EQ(medianDepth3x3(c, 2, 2), 123);
  EXPECT_DOUBLE_EQ(medianDepth3x3(c, 2.4, 1.6), 123);  // rounded to (2,2)
  // (1,1): 100 101 102 110 120 122: six; an even count takes the mean of the two middle ones, (102 + 110) / 2.
  EXPECT_DOUBLE_EQ(medianDepth3x3(c, 1, 1), 106);
  // Corner (0,0): only 100 101 110 are in the image: 101.
  EXPECT_DOUBLE_EQ(medianDepth3x3(c, 0, 0), 101);
  // Corner (4,4), itself NaN: 134 and 143 (133's pixel (3,3) is NaN): 138.5.
  EXPECT_DOUBLE_EQ(medianDepth3x3(c, 4, 4), 138.5);
  // (0,4): 130 131 141 (its own z = -5 is no depth): 131.
  EXPECT_DOUBLE_EQ(medianDepth3x3(c, 0, 4), 131);
  // Outside the image: the neighbourhood of (-2, 2) has no pixel in it.
  EXPECT_TRUE(std::isnan(medianDepth3x3(c, -2, 2)));
  // All NaN.
  pcl::PointCloud<pcl::PointXYZ> empty(3, 3, pcl::PointXYZ(kNaN, kNaN, kNaN));
  EXPECT_TRUE(std::isnan(medianDepth3x3(empty, 1, 1)));
}

TEST(WeldSkeleton, CropCountsTheFinitePointsInTheRectangle) {
  Frame frame;
  frame.points = handCloud();
  const auto c = frameCloud(frame);  // the finite points, each with its pixel
  // Columns 1-3, rows 1-3: nine pixels less the NaN at (1,1), (2,1), (3,3) = 6 (z = 0 at (1,2) is a finite point).
  EXPECT_EQ(roiPointIndices(*c, cv::Rect(1, 1, 3, 3)).size(), 6u);
  // Clipped to the cloud: columns 3-4, rows 3-4 less (3,3) and (4,4) = 2: z 134 and 143.
  const auto corner = c->subset(roiPointIndices(*c, cv::Rect(3, 3, 10, 10)));
  ASSERT_EQ(corner->size(), 2u);
  EXPECT_FLOAT_EQ((*corner->points)[0].z, 134);
  EXPECT_FLOAT_EQ((*corner->points)[1].z, 143);
  EXPECT_EQ(corner->points->height, 1u);
  // With a mask of row 2 only: five points, all finite.
  cv::Mat mask = cv::Mat::zeros(5, 5, CV_8UC1);
  mask.row(2).setTo(255);
  EXPECT_EQ(roiPointIndices(*c, cv::Rect(0, 0, 5, 5), mask).size(), 5u);
  EXPECT_EQ(roiPointIndices(*c, cv::Rect(10, 10, 2, 2)).size(), 0u);
  EXPECT_THROW(roiPointIndices(*c, cv::Rect(0, 0, 5, 5), cv::Mat::zeros(4, 5, CV_8UC1)), wb::InputError);
}

// A plane at z = 250 mm seen by fx 500, fy 400, cx 20, cy 15 (40 x 30 px): pixel (u, v) sees
// ((u - 20) 250 / 500, (v - 15) 250 / 400, 250).
Frame planeFrame() {
  Frame f;
  f.intrinsics.K << 500, 0, 20, 0, 400, 15, 0, 0, 1;
  f.intrinsics.width = 40, f.intrinsics.height = 30;
  f.points = pcl::PointCloud<pcl::PointXYZ>(40, 30);
  for (int v = 0; v < 30; ++v)
    for (int u = 0; u < 40; ++u)
      f.points.at(u, v) = pcl::PointXYZ(float((u - 20) * 0.5), float((v - 15) * 0.625), 250.f);
  return f;
}

TEST(WeldSkeleton, SamplesBackProjectOntoThePlane) {
  Frame f = planeFrame();
  // A band 5 px tall (rows 13-17) from column 5 to 34: its skeleton runs along row 15.
  cv::Mat m = cv::Mat::zeros(30, 40, CV_8UC1);
  cv::rectangle(m, cv::Rect(5, 13, 30, 5), 255, cv::FILLED);
  WeldSkeletonOptions o;
  o.samples = 10;
  o.min_path_px = 5;
  const WeldSkeleton w = extractWeldSkeleton(m, &f, o);
  ASSERT_EQ(w.samples.size(), 10u);
  ASSERT_EQ(w.points.size(), 10u);
  EXPECT_EQ(w.no_depth, 0u);
  for (std::size_t i = 0; i < w.points.size(); ++i) {
    const cv::Point2d s = w.samples[w.point_sample[i]];
    EXPECT_NEAR(s.y, 15, 1e-9);
    // K^-1 (u, v, 1) z by hand.
    EXPECT_NEAR(w.points[i].x(), (s.x - 20) / 500 * 250, 1e-9);
    EXPECT_NEAR(w.points[i].y(), (s.y - 15) / 400 * 250, 1e-9);
    EXPECT_NEAR(w.points[i].z(), 250, 1e-12);
  }
  EXPECT_TRUE(w.timing_ms.count("thinning") && w.timing_ms.count("lifting"));

  // No depth from column 25 on: a sample whose pixel rounds to column 26 or more has no valid neighbour.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < 30; ++v)
    for (int u = 25; u < 40; ++u) f.points.at(u, v) = pcl::PointXYZ(nan, nan, nan);
  const WeldSkeleton h = extractWeldSkeleton(m, &f, o);
  std::size_t expectDropped = 0;
  for (const auto& s : h.samples) expectDropped += std::lround(s.x) >= 26;
  EXPECT_GT(expectDropped, 0u);
  EXPECT_EQ(h.no_depth, expectDropped);
  EXPECT_EQ(h.points.size() + h.no_depth, h.samples.size());
  for (const auto& p : h.points) EXPECT_NEAR(p.z(), 250, 1e-12);
}

TEST(WeldSkeleton, BadInputIsRefused) {
  const WeldSkeletonOptions o;
  EXPECT_THROW(extractWeldSkeleton(cv::Mat(), nullptr, o), InputError);
  EXPECT_THROW(zhangSuenThinning(cv::Mat()), InputError);
  EXPECT_THROW(extractWeldSkeleton(cv::Mat::zeros(20, 20, CV_32FC1), nullptr, o), InputError);
  EXPECT_THROW(zhangSuenThinning(cv::Mat::zeros(20, 20, CV_8UC3)), InputError);
  for (const cv::Mat& m : {cv::Mat(cv::Mat::zeros(40, 40, CV_8UC1)), [] {
                             cv::Mat small = cv::Mat::zeros(40, 40, CV_8UC1);
                             cv::rectangle(small, cv::Rect(10, 10, 8, 5), 255, cv::FILLED);  // a skeleton of a few px
                             return small;
                           }()}) {
    try {
      extractWeldSkeleton(m, nullptr, o);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("the mask has no skeleton longer than 20 px"), std::string::npos)
          << e.what();
    }
  }
  // A frame of another size than the mask.
  Frame f = planeFrame();
  cv::Mat m = cv::Mat::zeros(20, 20, CV_8UC1);
  cv::rectangle(m, cv::Rect(2, 8, 16, 3), 255, cv::FILLED);
  EXPECT_THROW(extractWeldSkeleton(m, &f, o), InputError);
}

TEST(WeldSkeleton, DeclaredDefaultsAreSeed003s) {
  const auto o = weldSkeletonOptionsFrom(validateParams(weldSkeletonDecl(), nlohmann::json::object(), "test"));
  EXPECT_EQ(o.samples, 100);
  EXPECT_EQ(o.method, SkeletonSmoothing::Default);
  EXPECT_DOUBLE_EQ(o.min_path_px, 20);
  const auto p = weldSkeletonOptionsFrom(
      validateParams(weldSkeletonDecl(), {{"method", "paper003"}, {"samples", 50}, {"min_path_px", 8}}, "test"));
  EXPECT_EQ(p.method, SkeletonSmoothing::Paper003);
  EXPECT_EQ(p.samples, 50);
  EXPECT_THROW(validateParams(weldSkeletonDecl(), {{"samples", 1}}, "test"), InputError);
}

}  // namespace
}  // namespace wb::vision
