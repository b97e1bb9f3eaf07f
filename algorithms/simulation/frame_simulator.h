#pragma once
// Rendered frames and stereo pairs of the simulator's shapes (DESIGN §4.1, §5),
// for testing the image pipelines (seeds 001, 003, 004) against ground truth.
//
// The camera is the scan's (simulatorDecl: distance, view, spacing, field of
// view, random pose), written as a vision::CameraIntrinsics: fx = fy =
// distance_mm / spacing_mm, cx = (width - 1) / 2, cy = (height - 1) / 2, and
// OpenCV's k1, k2 when distortion_k1/k2 are set (0: an ideal pinhole, the
// scan's camera); each pixel looks along CameraIntrinsics::ray(u, v).
// Everything a frame holds is in that camera's optical frame (x right, y down,
// z forward, mm), whatever random_pose says.
//
// Per pixel the first hit of the pixel's ray gives the organised point (with
// the scan's range noise, dropout and outliers, so the point stays on the
// pixel's ray; NaN where the scanner returns nothing) and the grey value:
//   exposure * gain * (albedo * texture * seam * (ambient + (1 - ambient) * lit * n.l)
//                      + lit * specular * (n.h)^shininess) * vignetting
// with a point lamp beside the camera (`light_offset_mm`), `lit` = 0 in a
// cast shadow, the specular lobe on metal only (the table is matte), the
// albedo texture a deterministic 3-D noise with brushing streaks and
// scratches fixed to the part (so both cameras of a pair see the same
// texture), `seam` the dark (or, with a negative seam_contrast, bright) band
// of the shape's seams, and vignetting falling with the squared distance from
// the image centre. Then optional motion blur, shot noise (variance
// shot_noise * value) and Gaussian read noise, and clipping to 8 bits, so an
// over-exposed highlight saturates at 255.
//
// Pixel labels (`labels`, PixelClass values): background (the table and empty
// space), weld (the seam band: the pipe's weld line, the narrow seam's gap,
// whatever is seen through it included; a groove's faces and root gap; a
// T-joint's bead), plate A and plate B (the two parts the seam joins, per
// shape: pipe and saddle main / branch, narrow-seam, vgroove and
// curved-vgroove left / right, tjoint base / rib).
//
// Truth (in the camera frame; for a pair, the left camera's): the shape's
// truth as simulate() writes it, the common keys, and
//   `camera_matrix` (3x3), `distortion_coefficients` (empty or k1 k2 p1 p2 k3),
//   `image_size` ([width, height]), `camera_T_part`,
//   `label_classes` ({"background": 0, "weld": 1, "plate_a": 2, "plate_b": 3}),
//   `label_counts` (pixels per class), `render` (the validated rendering options),
//   `seams`: each {`name`, `width_mm` (or `widths_mm` per point), `points` (3-D, in order along the seam),
//   `pixels` ([u, v] of each point, projected through the intrinsics),
//   `visible` (1 where the point is in the image and not hidden)}; a pair has
//   `pixels_left`/`visible_left` and `pixels_right`/`visible_right` instead,
//   and `R`, `T`, `baseline_mm`.
// Determinism: per-row random streams derived from the seed, as the scan.
#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>

#include "algorithms/core/params.h"
#include "algorithms/core/progress.h"
#include "algorithms/vision/frame.h"

namespace wb {

enum class PixelClass : std::uint8_t { Background = 0, Weld = 1, PlateA = 2, PlateB = 3 };

struct SimulatedFrame {
  vision::Frame frame;  // CV_8UC1 image, organised cloud, intrinsics
  cv::Mat labels;       // CV_8UC1, PixelClass per pixel
  nlohmann::json truth;
};

struct SimulatedStereo {
  SimulatedFrame left, right;  // each cloud in its own camera's frame; left.truth = truth
  // cv::stereoCalibrate's convention: x_right = R * x_left + T (mm).
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d T = Eigen::Vector3d::Zero();
  nlohmann::json truth;  // left camera frame, seam pixels in both images
};

// The rendering options (exposure, light, texture, noise, blur, stereo
// baseline), declared once and shared by every shape.
const StageDecl& frameRenderDecl();

// `params` holds the shape's options (simulatorDecl) and the rendering options
// (frameRenderDecl) side by side. Throws InputError for bad values, Cancelled.
SimulatedFrame simulateFrame(const std::string& shape, const nlohmann::json& params,
                             Progress& progress = Progress::none());
SimulatedStereo simulateStereo(const std::string& shape, const nlohmann::json& params,
                               Progress& progress = Progress::none());

}  // namespace wb
