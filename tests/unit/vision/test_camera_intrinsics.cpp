// CameraIntrinsics: projection against cv::projectPoints, back-projection
// against a hand computation and as projection's inverse.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <random>

#include "algorithms/vision/camera_intrinsics.h"
#include "io_test_util.h"

namespace wb::vision {
namespace {

CameraIntrinsics camera(std::vector<double> distortion) {
  CameraIntrinsics c;
  c.K << 1210.5, 0, 1023.25, 0, 1208.75, 771.5, 0, 0, 1;
  c.distortion = std::move(distortion);
  c.width = 2048, c.height = 1536;
  return c;
}

// OpenCV's projection of camera-frame points (no rotation, no translation).
std::vector<cv::Point2d> opencvProject(const CameraIntrinsics& c, const std::vector<cv::Point3d>& pts) {
  cv::Mat K(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) K.at<double>(r, k) = c.K(r, k);
  std::vector<cv::Point2d> uv;
  cv::projectPoints(pts, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, c.distortion, uv);
  return uv;
}

TEST(CameraIntrinsics, ProjectMatchesOpenCvForEveryDistortionModel) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> xy(-180, 180), z(300, 900);
  std::vector<cv::Point3d> pts;
  for (int i = 0; i < 200; ++i) pts.emplace_back(xy(rng), xy(rng), z(rng));
  const std::vector<std::vector<double>> models = {
      {},
      {-0.21, 0.08, 0.0012, -0.0007},
      {-0.21, 0.08, 0.0012, -0.0007, -0.015},
      {0.35, -0.12, 0.0009, 0.0004, 0.02, 0.41, -0.05, 0.03},
  };
  for (const auto& d : models) {
    const CameraIntrinsics c = camera(d);
    const auto uv = opencvProject(c, pts);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector2d ours = c.project({pts[i].x, pts[i].y, pts[i].z});
      EXPECT_NEAR(ours.x(), uv[i].x, 1e-9) << d.size() << " coefficients, point " << i;
      EXPECT_NEAR(ours.y(), uv[i].y, 1e-9) << d.size() << " coefficients, point " << i;
    }
  }
}

TEST(CameraIntrinsics, BackProjectInvertsOpenCvsProjection) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> xy(-150, 150), z(300, 900);
  for (const auto& d : std::vector<std::vector<double>>{{}, {-0.21, 0.08, 0.0012, -0.0007, -0.015}}) {
    const CameraIntrinsics c = camera(d);
    std::vector<cv::Point3d> pts;
    for (int i = 0; i < 200; ++i) pts.emplace_back(xy(rng), xy(rng), z(rng));
    const auto uv = opencvProject(c, pts);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector3d p = c.backProject(uv[i].x, uv[i].y, pts[i].z);
      EXPECT_NEAR(p.x(), pts[i].x, 1e-6) << d.size() << " coefficients, point " << i;
      EXPECT_NEAR(p.y(), pts[i].y, 1e-6) << d.size() << " coefficients, point " << i;
      EXPECT_EQ(p.z(), pts[i].z);
    }
  }
}

TEST(CameraIntrinsics, HandComputedPixelsAndPoints) {
  CameraIntrinsics c;
  c.K << 500, 0, 320, 0, 400, 240, 0, 0, 1;
  c.width = 640, c.height = 480;
  // (u - cx) / fx * z = 100 / 500 * 1000; (v - cy) / fy * z = 100 / 400 * 1000.
  const Eigen::Vector3d p = c.backProject(420, 340, 1000);
  EXPECT_DOUBLE_EQ(p.x(), 200);
  EXPECT_DOUBLE_EQ(p.y(), 250);
  EXPECT_DOUBLE_EQ(p.z(), 1000);
  const Eigen::Vector2d uv = c.project({200, 250, 1000});
  EXPECT_DOUBLE_EQ(uv.x(), 420);
  EXPECT_DOUBLE_EQ(uv.y(), 340);
  // k1 = 0.1 at x/z = 0.1, y = 0: r^2 = 0.01, x_d = 0.1 * (1 + 0.1 * 0.01) = 0.1001, u = 500 * 0.1001 + 320.
  c.distortion = {0.1, 0, 0, 0};
  EXPECT_NEAR(c.project({100, 0, 1000}).x(), 370.05, 1e-12);
  const Eigen::Vector3d q = c.backProject(370.05, 240, 1000);
  EXPECT_NEAR(q.x(), 100, 1e-9);
  EXPECT_NEAR(q.y(), 0, 1e-9);
  // The ray through the principal point is the optical axis.
  EXPECT_EQ(c.ray(320, 240), Eigen::Vector3d(0, 0, 1));
}

TEST(CameraIntrinsics, ValidateNamesTheProblem) {
  CameraIntrinsics c = camera({});
  EXPECT_NO_THROW(c.validate("cam.yaml"));
  c.K(0, 0) = -1;
  EXPECT_NE(test::inputErrorOf([&] { c.validate("cam.yaml"); }).find("cam.yaml: camera_matrix"), std::string::npos);
  c = camera({0.1, 0.2, 0.3});
  EXPECT_NE(test::inputErrorOf([&] { c.validate("cam.yaml"); }).find("4, 5 or 8 values, not 3"), std::string::npos);
  c = camera({});
  c.depth_scale_mm = 0;
  EXPECT_NE(test::inputErrorOf([&] { c.validate("cam.yaml"); }).find("depth_scale_mm"), std::string::npos);
}

}  // namespace
}  // namespace wb::vision
