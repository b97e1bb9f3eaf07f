#pragma once
// Calibration targets seen in images: chessboards, symmetric and asymmetric
// circle grids, the "modified" circle grid with one large origin dot
// (robot_cal_tools / industrial_calibration), and ChArUco boards.
//
// Grid text (the CLI's --grid): KIND:ROWSxCOLS:PITCH_MM[:MARKER_MM[:DICTIONARY]]
//   chessboard  ROWSxCOLS inner corners, PITCH = square side. Target frame at the
//               first inner corner, x along a row, y down the columns. Use one even
//               and one odd count so that the board's colours fix its orientation.
//   circles     ROWSxCOLS dots, PITCH = centre distance, frame at OpenCV's first dot.
//               A symmetric grid's orientation is ambiguous by 180 deg: prefer modified.
//   acircles    ROWSxCOLS as OpenCV's asymmetric grid (COLS dots per row), PITCH =
//               OpenCV's squareSize: object point (2c + r%2, r) * PITCH.
//   modified    ROWSxCOLS dots, one of them larger: the large dot is the origin, +x runs
//               along its row, +y along its column, +z out of the board (towards the
//               camera), as industrial_calibration's ModifiedCircleGridTarget.
//   charuco     ROWSxCOLS squares, PITCH = square side, MARKER_MM (default 0.75 PITCH),
//               DICTIONARY (default DICT_6X6_250); OpenCV's ChArUco corner frame.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace cv {
class Mat;
}

namespace wb::calib {

enum class GridKind { kChessboard, kCircles, kAsymmetricCircles, kModifiedCircles, kCharuco };

struct GridSpec {
  GridKind kind = GridKind::kChessboard;
  int rows = 0, cols = 0;
  double pitch_mm = 0;
  double marker_mm = 0;                     // ChArUco only
  std::string dictionary = "DICT_6X6_250";  // ChArUco only
  std::string text;                         // as given, for messages
};

// Throws InputError naming `source` with the expected form.
GridSpec parseGridSpec(const std::string& text, const std::string& source);
std::string gridKindName(GridKind k);

// Camera intrinsics: pinhole K and OpenCV's k1,k2,p1,p2,k3 distortion.
struct Intrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double dist[5] = {0, 0, 0, 0, 0};
};

// The intrinsics as OpenCV takes them: the 3x3 camera matrix and the 1x5 distortion (k1 k2 p1 p2 k3), CV_64F.
cv::Mat cameraMatrix(const Intrinsics& k);
cv::Mat distCoeffs(const Intrinsics& k);

// "fx,fy,cx,cy[,k1,k2,p1,p2,k3]" or a YAML file: OpenCV FileStorage
// (camera_matrix / distortion_coefficients, as calibrateCamera tools write) or
// industrial_calibration's `intrinsics: {fx, fy, cx, cy}`. Throws InputError.
Intrinsics parseIntrinsics(const std::string& text_or_path, const std::string& source);

struct TargetDetection {
  std::vector<Eigen::Vector2d> image_points;   // pixels
  std::vector<Eigen::Vector3d> object_points;  // mm, in the target frame
};

// Finds the target in an 8-bit grey or colour image; nullopt when it is not
// found completely (ChArUco: fewer than 6 corners).
std::optional<TargetDetection> detectTarget(const cv::Mat& image, const GridSpec& spec);

// Camera pose from one detection: camera_T_target, translation in mm.
Eigen::Isometry3d solveTargetPose(const TargetDetection& d, const Intrinsics& k);

// Reprojection RMS in pixels of a detection seen from camera_T_target.
double reprojectionRms(const TargetDetection& d, const Intrinsics& k, const Eigen::Isometry3d& camera_T_target);
Eigen::Vector2d projectPoint(const Intrinsics& k, const Eigen::Vector3d& p_camera);

// Intrinsic calibration from several detections (cv::calibrateCamera); returns
// the RMS reprojection error in pixels through `rms_px`.
Intrinsics calibrateIntrinsics(const std::vector<TargetDetection>& detections, int width, int height, double* rms_px);

}  // namespace wb::calib
