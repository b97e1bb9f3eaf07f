#pragma once
// A stereo rig of known baseline and rotation and twelve views of a
// chessboard through it (rendered by board_render.h): the truth of the stereo
// calibration tests, library and command line.
#include <Eigen/Geometry>
#include <vector>

#include "calibration/pose/rigid.h"
#include "tests/unit/calibration/board_render.h"

namespace wb::calib {

inline const Intrinsics kStereoCamera = [] {
  Intrinsics k;
  k.fx = 1400, k.fy = 1400, k.cx = 640, k.cy = 480;
  return k;
}();

// The rig: the right camera 100 mm to the right of the left one (0.5 mm up,
// 1 mm back), turned in by 3° with a little roll and pitch.
inline const Eigen::Isometry3d kRightTLeft = [] {
  const Eigen::Matrix3d R = expRotation(Eigen::Vector3d(rad(0.5), rad(-3.0), rad(0.3)));
  return makePose(R, -R * Eigen::Vector3d(100, -0.5, 1));
}();

inline const GridSpec kGrid = parseGridSpec("chessboard:6x9:25", "test");

// The board's centre (inner corners) at `centre` in the left camera's frame, tilted and spun.
inline Eigen::Isometry3d leftTTarget(const Eigen::Vector3d& centre, const Eigen::Vector3d& tiltDeg, double spinDeg) {
  const Eigen::Vector3d middle((kGrid.cols - 1) * kGrid.pitch_mm / 2, (kGrid.rows - 1) * kGrid.pitch_mm / 2, 0);
  const Eigen::Matrix3d R =
      expRotation(tiltDeg * M_PI / 180) * Eigen::AngleAxisd(rad(spinDeg), Eigen::Vector3d::UnitZ());
  return makePose(R, centre - R * middle);
}

struct Views {
  std::vector<Eigen::Isometry3d> left_T_target;
  std::vector<cv::Mat> left, right;
};

inline Views renderViews() {
  const Board board = drawBoard(kGrid, 60);
  Views v;
  const double tilts[][3] = {{0, 0, 0},    {25, 0, 10},    {-25, 0, -10}, {0, 25, 5},    {0, -25, -5},  {20, 20, 20},
                             {-20, 20, 0}, {20, -20, -15}, {-20, -20, 8}, {30, 10, -20}, {10, -30, 15}, {-30, -5, 0}};
  for (int i = 0; i < 12; ++i) {
    const Eigen::Vector3d centre(50 + 15 * (i % 3 - 1), 20 * (i % 2) - 10, 560 + 20 * (i % 4));
    const Eigen::Isometry3d lt = leftTTarget(centre, Eigen::Vector3d(tilts[i][0], tilts[i][1], 0), tilts[i][2]);
    v.left_T_target.push_back(lt);
    v.left.push_back(render(board, kStereoCamera, lt));
    v.right.push_back(render(board, kStereoCamera, kRightTLeft * lt));
  }
  return v;
}

inline const Views& views() {
  static const Views v = renderViews();
  return v;
}

}  // namespace wb::calib
