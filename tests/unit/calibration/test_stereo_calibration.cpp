// Stereo calibration from images (issue 14 item 3): chessboard pairs rendered
// through a rig of known baseline and rotation are calibrated again; the
// truth is the rig the images were rendered with. Baseline within 0.1 %,
// rotation within 0.01°, the rectification putting the truth corners of both
// images on one row within 0.2 px; the rectification round trip through
// stereo.yaml; bad inputs named.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "algorithms/core/error.h"
#include "calibration/handeye/handeye_images.h"
#include "calibration/pose/rigid.h"
#include "calibration/stereo/stereo_calibration.h"
#include "tests/unit/calibration/stereo_rig_sim.h"

#include <opencv2/core/eigen.hpp>  // after Eigen (opencv issue 17366)

namespace wb::calib {
namespace {

namespace fs = std::filesystem;

double angleDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() * 180 / M_PI;
}

// The rectified pixel of a camera's pixel, through that camera's estimated intrinsics and its R_i, P_i.
cv::Point2d rectified(const cv::Point2d& px, const vision::CameraIntrinsics& c, const Eigen::Matrix3d& Ri,
                      const Eigen::Matrix<double, 3, 4>& Pi) {
  std::vector<cv::Point2d> in{px}, out;
  cv::Mat K, R, P;
  cv::eigen2cv(c.K, K), cv::eigen2cv(Ri, R), cv::eigen2cv(Pi, P);
  cv::undistortPoints(in, out, K, cv::Mat(c.distortion), R, P);
  return out[0];
}

class StereoCalibrationTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("wb_stereo_calib_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    std::ofstream l(dir_ / "left.txt"), r(dir_ / "right.txt");
    l << "# left camera\n";
    for (std::size_t i = 0; i < views().left.size(); ++i) {
      const std::string a = "L" + std::to_string(i) + ".png", b = "R" + std::to_string(i) + ".png";
      cv::imwrite((dir_ / a).string(), views().left[i]);
      cv::imwrite((dir_ / b).string(), views().right[i]);
      l << a << "\n";
      r << b << "\n";
    }
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::vector<std::string> list(const char* name) { return readImageList((dir_ / name).string()); }
  static fs::path dir_;
};
fs::path StereoCalibrationTest::dir_;

TEST_F(StereoCalibrationTest, RecoversTheRenderedRig) {
  const StereoCalibrationResult r =
      calibrateStereoFromImages(list("left.txt"), list("right.txt"), kGrid, false, "left.txt");
  ASSERT_EQ(r.per_view.size(), 12u);
  EXPECT_TRUE(r.skipped.empty());
  const double baseline = kRightTLeft.translation().norm();
  EXPECT_LT(std::fabs(r.baselineMm() - baseline) / baseline, 1e-3) << r.baselineMm() << " vs " << baseline;
  EXPECT_LT(angleDeg(r.stereo.R, kRightTLeft.linear()), 0.01);
  EXPECT_LT((r.stereo.T - kRightTLeft.translation()).norm(), 0.15);
  EXPECT_LT(r.rms_px, 0.2);
  for (const auto& v : r.per_view) {
    EXPECT_LT(v.left_rms_px, 0.3) << v.left;
    EXPECT_LT(v.right_rms_px, 0.3) << v.right;
    EXPECT_FALSE(v.left.empty());
  }
  EXPECT_NEAR(r.stereo.left.fx(), kStereoCamera.fx, 2.0);
  EXPECT_NEAR(r.stereo.right.cy(), kStereoCamera.cy, 2.0);

  // Bouguet's rectification puts each truth corner's two images on one row.
  ASSERT_TRUE(r.stereo.rectification);
  const vision::StereoRectification& q = *r.stereo.rectification;
  double worst = 0;
  for (const auto& lt : views().left_T_target)
    for (int row = 0; row < kGrid.rows; ++row)
      for (int col = 0; col < kGrid.cols; ++col) {
        const Eigen::Vector3d pl = lt * Eigen::Vector3d(col * kGrid.pitch_mm, row * kGrid.pitch_mm, 0);
        const Eigen::Vector3d pr = kRightTLeft * pl;
        const Eigen::Vector2d ul = projectPoint(kStereoCamera, pl), ur = projectPoint(kStereoCamera, pr);
        const cv::Point2d a = rectified({ul.x(), ul.y()}, r.stereo.left, q.R1, q.P1);
        const cv::Point2d b = rectified({ur.x(), ur.y()}, r.stereo.right, q.R2, q.P2);
        worst = std::max(worst, std::fabs(a.y - b.y));
      }
  EXPECT_LT(worst, 0.2) << "worst row difference " << worst << " px";
  std::printf(
      "stereo calibration of 12 rendered pairs: baseline %.4f mm (truth %.4f, %.4f %%), rotation off by %.5f deg, "
      "T off by %.4f mm, RMS %.3f px, worst rectified row difference %.3f px\n",
      r.baselineMm(), baseline, 100 * std::fabs(r.baselineMm() - baseline) / baseline,
      angleDeg(r.stereo.R, kRightTLeft.linear()), (r.stereo.T - kRightTLeft.translation()).norm(), r.rms_px, worst);
}

TEST_F(StereoCalibrationTest, RectificationRoundTripsThroughTheYaml) {
  vision::StereoCalibration s;
  for (auto* c : {&s.left, &s.right}) {
    c->K << 1400, 0, 640, 0, 1400, 480, 0, 0, 1;
    c->distortion = {0.01, -0.02, 0, 0, 0};
    c->width = 1280, c->height = 960;
  }
  s.R = kRightTLeft.linear();
  s.T = kRightTLeft.translation();
  vision::StereoRectification q;
  q.R1 = expRotation(Eigen::Vector3d(0.01, 0.02, 0.03));
  q.R2 = expRotation(Eigen::Vector3d(-0.01, 0.02, -0.03));
  q.P1 << 1400, 0, 600, 0, 0, 1400, 470, 0, 0, 0, 1, 0;
  q.P2 = q.P1;
  q.P2(0, 3) = -140000.0 / 3;
  q.Q << 1, 0, 0, -600, 0, 1, 0, -470, 0, 0, 0, 1400, 0, 0, 0.03, 0;
  s.rectification = q;
  const std::string path = (dir_ / "stereo.yaml").string();
  vision::writeStereo(s, path);
  const vision::StereoCalibration back = vision::readStereo(path);
  ASSERT_TRUE(back.rectification);
  EXPECT_LT((back.rectification->R1 - q.R1).norm(), 1e-12);
  EXPECT_LT((back.rectification->P2 - q.P2).norm(), 1e-9);
  EXPECT_LT((back.rectification->Q - q.Q).norm(), 1e-12);
  // Without the rectification the file reads as before; half of it is an error naming the key.
  s.rectification.reset();
  vision::writeStereo(s, path);
  EXPECT_FALSE(vision::readStereo(path).rectification);
  std::ofstream(path, std::ios::app) << "R1: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                                        "   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]\n";
  try {
    vision::readStereo(path);
    FAIL() << "half a rectification was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("missing key R2"), std::string::npos) << e.what();
  }
}

TEST_F(StereoCalibrationTest, BadInputsNameTheFile) {
  std::vector<std::string> left = list("left.txt"), right = list("right.txt");
  // Lists of different lengths.
  right.pop_back();
  try {
    calibrateStereoFromImages(left, right, kGrid, false, "left.txt");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("must pair line by line"), std::string::npos) << e.what();
  }
  // A pair whose right image shows no target (a grey image): named, unless pairs without it are skipped.
  right = list("right.txt");
  const std::string blank = (dir_ / "blank.png").string();
  cv::imwrite(blank, cv::Mat(960, 1280, CV_8U, cv::Scalar(128)));
  right[4] = blank;
  try {
    calibrateStereoFromImages(left, right, kGrid, false, "left.txt");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(blank, 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("no chessboard 6x9 target found"), std::string::npos) << e.what();
  }
  const StereoCalibrationResult skipped = calibrateStereoFromImages(left, right, kGrid, true, "left.txt");
  ASSERT_EQ(skipped.skipped.size(), 1u);
  EXPECT_EQ(skipped.per_view.size(), 11u);
  EXPECT_EQ(skipped.per_view[4].left, left[5]);  // the pairs after the skipped one keep their names
  // Fewer than three pairs with the target.
  const std::vector<std::string> two(left.begin(), left.begin() + 2), twoRight(right.begin(), right.begin() + 2);
  try {
    calibrateStereoFromImages(two, twoRight, kGrid, false, "left.txt");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 3"), std::string::npos) << e.what();
  }
  // Images of another size than the first.
  const std::string small = (dir_ / "small.png").string();
  cv::imwrite(small, cv::Mat(480, 640, CV_8U, cv::Scalar(128)));
  right = list("right.txt");
  right[1] = small;
  try {
    calibrateStereoFromImages(left, right, kGrid, false, "left.txt");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(small, 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace wb::calib
