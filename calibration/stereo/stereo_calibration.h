#pragma once
// Stereo calibration from image pairs of a calibration target (issue 14
// item 3, seed 004 §3.1.3): the target found in both images of every pair
// (the kinds hand-eye detects: chessboard, circle grids, ChArUco), each
// camera's intrinsics by cv::calibrateCamera, the pair by cv::stereoCalibrate
// (first with the intrinsics fixed, then everything refined together from
// there), and Bouguet's rectification by cv::stereoRectify. The result is the
// stereo.yaml the stereo seam reads (K1 D1 K2 D2 R T) with the rectification
// (R1 R2 P1 P2 Q) beside it in the same file.
#include <string>
#include <vector>

#include "algorithms/core/progress.h"
#include "algorithms/vision/frame_io.h"
#include "calibration/target/grid_target.h"

namespace wb::calib {

struct StereoViewError {
  std::string left, right;  // the pair's images (empty from detections)
  double left_rms_px = 0, right_rms_px = 0;
};

struct StereoCalibrationResult {
  vision::StereoCalibration stereo;  // right_T_left (R, T in mm) and the rectification
  double rms_px = 0;                 // cv::stereoCalibrate's RMS over both images of every pair
  double left_intrinsics_rms_px = 0, right_intrinsics_rms_px = 0;
  std::vector<StereoViewError> per_view;  // the used pairs, in input order
  std::vector<std::string> skipped;       // "L.png + R.png: no chessboard 6x9 target found in L.png"
  std::vector<std::string> warnings;
  double baselineMm() const { return stereo.T.norm(); }
};

// The smallest number of pairs with the target accepted.
constexpr int kMinStereoPairs = 3;

// From detections made already: left[i] and right[i] see the same target
// pose; the points common to both (by object point) are used. Throws
// InputError naming `source` for too few pairs or a failed calibration.
StereoCalibrationResult calibrateStereoFromDetections(const std::vector<TargetDetection>& left,
                                                      const std::vector<TargetDetection>& right, int width, int height,
                                                      const std::string& source, Progress& progress = Progress::none());

// From two image lists of equal length (one path per line, relative to the
// list's folder: readImageList). A pair whose images miss the target is an
// error naming the image, unless `skip_undetected`. Throws InputError.
StereoCalibrationResult calibrateStereoFromImages(const std::vector<std::string>& left,
                                                  const std::vector<std::string>& right, const GridSpec& grid,
                                                  bool skip_undetected, const std::string& source,
                                                  Progress& progress = Progress::none());

}  // namespace wb::calib
