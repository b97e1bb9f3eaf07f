#include "calibration/handeye/handeye_images.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/vision/frame_io.h"
#include "calibration/handeye/handeye_ceres.h"

namespace wb::calib {

namespace {

// Reprojection of one target point: u = project(X^-1 M^-1 Z p).
struct ReprojectionCost {
  ReprojectionCost(const Pose& M, const Eigen::Vector3d& p, const Eigen::Vector2d& uv, const Intrinsics& k)
      : p_(p), uv_(uv), k_(k) {
    q_m_inv_ = Eigen::Quaterniond(M.linear()).conjugate().normalized();
    t_m_ = M.translation();
  }

  template <typename T>
  bool operator()(const T* qx, const T* tx, const T* qz, const T* tz, T* out) const {
    using Vec3 = Eigen::Matrix<T, 3, 1>;
    using Quat = Eigen::Quaternion<T>;
    const Eigen::Map<const Quat> q_x(qx);
    const Eigen::Map<const Vec3> t_x(tx);
    const Eigen::Map<const Quat> q_z(qz);
    const Eigen::Map<const Vec3> t_z(tz);
    const Vec3 a = q_z * p_.cast<T>() + t_z;
    const Vec3 b = q_m_inv_.cast<T>() * (a - t_m_.cast<T>());
    const Vec3 c = q_x.conjugate() * (b - t_x);
    const T x = c.x() / c.z(), y = c.y() / c.z();
    const T r2 = x * x + y * y;
    const T radial = T(1) + T(k_.dist[0]) * r2 + T(k_.dist[1]) * r2 * r2 + T(k_.dist[4]) * r2 * r2 * r2;
    const T xd = x * radial + T(2 * k_.dist[2]) * x * y + T(k_.dist[3]) * (r2 + T(2) * x * x);
    const T yd = y * radial + T(k_.dist[2]) * (r2 + T(2) * y * y) + T(2 * k_.dist[3]) * x * y;
    out[0] = T(k_.fx) * xd + T(k_.cx) - T(uv_.x());
    out[1] = T(k_.fy) * yd + T(k_.cy) - T(uv_.y());
    return true;
  }

  Eigen::Vector3d p_;
  Eigen::Vector2d uv_;
  Intrinsics k_;
  Eigen::Quaterniond q_m_inv_;
  Eigen::Vector3d t_m_;
};

struct ReprojectionFit {
  Pose X, Z;
  Eigen::Matrix<double, 12, 12> covariance = Eigen::Matrix<double, 12, 12>::Zero();
  bool covariance_ok = false;
  int iterations = 0;
};

ReprojectionFit refineReprojection(const MotionSet& m, const std::vector<TargetDetection>& det, const Intrinsics& k,
                                   const Pose& X0, const Pose& Z0, const std::vector<bool>& use, double huber_px,
                                   bool covariance) {
  HandEyeParameters p(X0, Z0);
  ceres::Problem::Options popts;
  popts.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(popts);
  ceres::HuberLoss huber(huber_px > 0 ? huber_px : 1.0);
  for (std::size_t i = 0; i < det.size(); ++i) {
    if (!use[i]) continue;
    for (std::size_t j = 0; j < det[i].image_points.size(); ++j) {
      auto* cost = new ceres::AutoDiffCostFunction<ReprojectionCost, 2, 4, 3, 4, 3>(
          new ReprojectionCost(m.M[i], det[i].object_points[j], det[i].image_points[j], k));
      problem.AddResidualBlock(cost, huber_px > 0 ? &huber : nullptr, p.qx, p.tx, p.qz, p.tz);
    }
  }
  p.setManifolds(problem);
  const ceres::Solver::Summary summary = solveHandEyeProblem(problem, 1e-15);
  ReprojectionFit f;
  f.iterations = static_cast<int>(summary.iterations.size());
  f.X = p.X();
  f.Z = p.Z();
  if (covariance) f.covariance_ok = handEyeCovariance(problem, p, f.covariance);
  return f;
}

// Per-image reprojection RMS and the squared residual sum / count over `use`.
std::vector<double> imageRms(const MotionSet& m, const std::vector<TargetDetection>& det, const Intrinsics& k,
                             const Pose& X, const Pose& Z) {
  std::vector<double> out;
  for (std::size_t i = 0; i < det.size(); ++i) {
    const Pose P = X.inverse() * m.M[i].inverse() * Z;
    out.push_back(reprojectionRms(det[i], k, P));
  }
  return out;
}

double overallRms(const std::vector<TargetDetection>& det, const std::vector<double>& rms, const std::vector<bool>& use,
                  double* sum_sq = nullptr, int* points = nullptr) {
  double s = 0;
  int n = 0;
  for (std::size_t i = 0; i < det.size(); ++i) {
    if (!use[i]) continue;
    s += rms[i] * rms[i] * det[i].image_points.size();
    n += static_cast<int>(det[i].image_points.size());
  }
  if (sum_sq) *sum_sq = s;
  if (points) *points = n;
  return n ? std::sqrt(s / n) : 0;
}

double medianOf(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

const char* paramAxis(int k) {
  static const char* names[6] = {"rx", "ry", "rz", "tx", "ty", "tz"};
  return names[k % 6];
}

}  // namespace

std::vector<std::string> readImageList(const std::string& list_path, std::vector<int>* lines) {
  const std::string text = readFile(list_path);
  const std::filesystem::path dir = std::filesystem::path(list_path).parent_path();
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto a = line.find_first_not_of(" \t");
    if (a == std::string::npos || line[a] == '#') continue;
    const auto b = line.find_last_not_of(" \t");
    const std::string p = line.substr(a, b - a + 1);
    const std::filesystem::path path(p);
    out.push_back(path.is_absolute() ? p : (dir / path).string());
    if (lines) lines->push_back(n);
  }
  if (out.empty()) throwInput(list_path, "lists no images (expected one image path per line)");
  return out;
}

ImageHandEyeResult solveHandEyeFromDetections(HandEyeSetup setup, const PoseList& base_T_gripper,
                                              const std::vector<TargetDetection>& detections,
                                              std::optional<Intrinsics> intrinsics, int width, int height,
                                              const HandEyeOptions& options, const std::string& source,
                                              Progress& progress) {
  ImageHandEyeResult out;
  if (base_T_gripper.size() != detections.size())
    throwInput(source, std::to_string(base_T_gripper.size()) + " robot poses but " + std::to_string(detections.size()) +
                           " images");
  out.detections = detections;
  if (out.used.empty())
    for (std::size_t i = 0; i < detections.size(); ++i) out.used.push_back(static_cast<int>(i));
  if (detections.size() < 3)
    throwInput(source, "hand-eye calibration needs at least 3 images with the target (got " +
                           std::to_string(detections.size()) + ")");
  if (intrinsics) {
    out.intrinsics = *intrinsics;
  } else {
    progress.setStep("camera intrinsics");
    out.intrinsics = calibrateIntrinsics(detections, width, height, &out.intrinsics_rms_px);
    out.intrinsics_calibrated = true;
  }
  const Intrinsics& k = out.intrinsics;

  // Camera poses by PnP, then the pose problem for the start.
  HandEyeData data;
  data.setup = setup;
  data.base_T_gripper = base_T_gripper;
  data.source = source;
  for (const auto& d : detections) data.camera_T_target.push_back(solveTargetPose(d, k));
  SubProgress pose_progress(progress, 0.1, 0.5);
  out.pose_stage = solveHandEye(data, options, pose_progress);
  HandEyeResult& r = out.result;
  r = out.pose_stage;
  if (!options.refine) {
    // Closed form only: report the reprojection error of that result.
    const MotionSet m = toMotionSet(data);
    const auto rms = imageRms(m, detections, k, r.hand_eye, r.world);
    std::vector<bool> use(detections.size());
    for (std::size_t i = 0; i < use.size(); ++i) use[i] = !r.residuals[i].outlier;
    r.reprojection_rms_px = overallRms(detections, rms, use);
    for (std::size_t i = 0; i < rms.size(); ++i) r.residuals[i].reprojection_rms_px = rms[i];
    for (auto& c : r.initial)
      c.reprojection_rms_px = overallRms(detections, imageRms(m, detections, k, c.hand_eye, c.world), use);
    for (std::size_t i = 0; i < r.residuals.size(); ++i) r.residuals[i].index = out.used[i];
    return out;
  }

  progress.setStep("reprojection refinement");
  const MotionSet m = toMotionSet(data);
  const std::size_t n = detections.size();
  std::vector<bool> use(n, true);
  Pose X = r.hand_eye, Z = r.world;
  // Robust pass: Huber at about 3 sigma of the current per-point error.
  for (int pass = 0; pass < 2; ++pass) {
    const auto rms = imageRms(m, detections, k, X, Z);
    const double sigma = std::max(medianOf(rms) / std::sqrt(2.0), 0.1);
    const ReprojectionFit f = refineReprojection(m, detections, k, X, Z, use, 3.0 * sigma, false);
    r.iterations += f.iterations;
    X = f.X;
    Z = f.Z;
  }
  progress.setProgress(0.7);
  // Image outliers: an image whose RMS is far above the typical image's.
  std::vector<bool> flagged(n, false);
  ReprojectionFit fit;
  for (int round = 0; round < 4; ++round) {
    const auto rms = imageRms(m, detections, k, X, Z);
    std::vector<double> used_rms;
    for (std::size_t i = 0; i < n; ++i)
      if (use[i]) used_rms.push_back(rms[i]);
    const double typical = std::max(medianOf(used_rms), 0.2);
    std::vector<bool> out_flags(n);
    std::size_t n_out = 0;
    for (std::size_t i = 0; i < n; ++i) n_out += out_flags[i] = rms[i] > 3.0 * typical;
    if (n - n_out < std::max<std::size_t>(3, (n + 1) / 2)) std::fill(out_flags.begin(), out_flags.end(), false);
    flagged = out_flags;
    std::vector<bool> next(n, true);
    if (options.reject_outliers)
      for (std::size_t i = 0; i < n; ++i) next[i] = !out_flags[i];
    if (round > 0 && next == use) break;
    use = next;
    fit = refineReprojection(m, detections, k, X, Z, use, 0, true);
    r.iterations += fit.iterations;
    X = fit.X;
    Z = fit.Z;
  }
  progress.setProgress(0.9);

  r.hand_eye = X;
  r.world = Z;
  r.method = r.start_method + "+ceres-reprojection";
  r.refined = true;
  const auto rms = imageRms(m, detections, k, X, Z);
  double ssr = 0;
  int points = 0;
  r.reprojection_rms_px = overallRms(detections, rms, use, &ssr, &points);
  r.outliers = 0;
  double sr = 0, st = 0;
  int n_in = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto res6 = poseResidual(m.M[i], m.B[i], X, Z);
    PoseResidual& p = r.residuals[i];
    p.rotation_deg = deg(res6.head<3>().norm());
    p.translation_mm = res6.tail<3>().norm();
    p.reprojection_rms_px = rms[i];
    p.normalized = rms[i] / std::max(r.reprojection_rms_px, 1e-12);
    p.outlier = flagged[i];
    p.index = out.used[i];
    r.outliers += flagged[i];
    if (use[i]) sr += p.rotation_deg * p.rotation_deg, st += p.translation_mm * p.translation_mm, ++n_in;
  }
  r.rms_rotation_deg = n_in ? std::sqrt(sr / n_in) : 0;
  r.rms_translation_mm = n_in ? std::sqrt(st / n_in) : 0;
  // Each closed form's reprojection error on the same detections and images.
  for (auto& c : r.initial)
    if (c.ok) c.reprojection_rms_px = overallRms(detections, imageRms(m, detections, k, c.hand_eye, c.world), use);

  // Uncertainty from the reprojection problem, scaled by the observed pixel noise.
  r.max_correlation = 0;
  r.max_correlation_between.clear();
  r.warnings.erase(std::remove_if(r.warnings.begin(), r.warnings.end(),
                                  [](const std::string& w) {
                                    return w.find("correlated") != std::string::npos ||
                                           w.find("times the given noise") != std::string::npos;
                                  }),
                   r.warnings.end());
  if (fit.covariance_ok) {
    r.variance_factor = points * 2 > 12 ? ssr / (2.0 * points - 12.0) : 1.0;
    r.covariance = fit.covariance * r.variance_factor;
    const Eigen::Matrix<double, 12, 1> sd = r.covariance.diagonal().cwiseMax(0).cwiseSqrt();
    r.hand_eye_std.std_rotation_deg = sd.segment<3>(0) * 180.0 / kPi;
    r.hand_eye_std.std_translation_mm = sd.segment<3>(3);
    r.world_std.std_rotation_deg = sd.segment<3>(6) * 180.0 / kPi;
    r.world_std.std_translation_mm = sd.segment<3>(9);
    for (int a = 0; a < 12; ++a)
      for (int b = a + 1; b < 12; ++b) {
        if (sd[a] <= 0 || sd[b] <= 0) continue;
        const double rho = r.covariance(a, b) / (sd[a] * sd[b]);
        if (std::abs(rho) > std::abs(r.max_correlation)) {
          r.max_correlation = rho;
          r.max_correlation_between = std::string(a < 6 ? handEyeKey(setup) : worldKey(setup)) + "." + paramAxis(a) +
                                      " / " + (b < 6 ? handEyeKey(setup) : worldKey(setup)) + "." + paramAxis(b);
        }
      }
    if (std::abs(r.max_correlation) > 0.98)
      r.warnings.push_back("parameters " + r.max_correlation_between + " are strongly correlated (" +
                           std::to_string(r.max_correlation).substr(0, 6) +
                           "): the poses are not varied enough to separate them");
  } else {
    r.warnings.push_back("the covariance could not be computed (the problem is nearly singular)");
  }
  if (r.reprojection_rms_px > 3.0)
    r.warnings.push_back(
        "the reprojection RMS is " + std::to_string(r.reprojection_rms_px).substr(0, 5) +
        " px: check the intrinsics, the grid size and pitch, and the setup (eye-in-hand or eye-to-hand)");
  progress.setProgress(1.0);
  return out;
}

ImageHandEyeResult solveHandEyeFromImages(const ImageHandEyeData& data, const HandEyeOptions& options,
                                          Progress& progress) {
  const std::size_t n = data.image_paths.size();
  if (n != data.base_T_gripper.size())
    throwInput(data.source, "lists " + std::to_string(n) + " images but the robot file has " +
                                std::to_string(data.base_T_gripper.size()) + " poses; they must be aligned row by row");
  progress.setStep("finding the target");
  std::vector<TargetDetection> detections;
  PoseList poses;
  std::vector<int> used;
  std::vector<std::string> skipped;
  int width = 0, height = 0;
  for (std::size_t i = 0; i < n; ++i) {
    progress.checkCancelled();
    const std::string& path = data.image_paths[i];
    const std::string where =
        data.list_lines.size() == n ? " (line " + std::to_string(data.list_lines[i]) + " of " + data.source + ")" : "";
    if (!std::filesystem::exists(path)) throwInput(path, "cannot open the image" + where);
    // Size-checked before decoding: a 389 KB PNG claiming 20000 x 20000 pixels ran past a minute at 2.3 GB.
    cv::Mat image;
    try {
      image = vision::readGreyImage(path);
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) + where);
    }
    if (width == 0) {
      width = image.cols, height = image.rows;
    } else if (image.cols != width || image.rows != height) {
      throwInput(path, "is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                           " but the first image is " + std::to_string(width) + "x" + std::to_string(height) + where);
    }
    auto d = detectTarget(image, data.grid);
    if (!d) {
      const std::string problem = "no " + gridKindName(data.grid.kind) + " " + std::to_string(data.grid.rows) + "x" +
                                  std::to_string(data.grid.cols) + " target found" + where;
      if (!data.skip_undetected)
        throwInput(path, problem + " (remove the image from the list, or skip images without the target)");
      skipped.push_back(path + ": " + problem);
      continue;
    }
    detections.push_back(*d);
    poses.push_back(data.base_T_gripper[i]);
    used.push_back(static_cast<int>(i));
    progress.setProgress(0.1 * (i + 1) / n);
  }
  SubProgress rest(progress, 0.1, 1.0);
  ImageHandEyeResult out;
  // The pose-count check names the list file.
  if (detections.size() < 3)
    throwInput(data.source, "the target was found in " + std::to_string(detections.size()) + " of " +
                                std::to_string(n) + " images; hand-eye calibration needs at least 3");
  out = solveHandEyeFromDetections(data.setup, poses, detections, data.intrinsics, width, height, options, data.source,
                                   rest);
  out.used = used;
  for (std::size_t i = 0; i < out.result.residuals.size(); ++i) out.result.residuals[i].index = used[i];
  out.skipped = skipped;
  for (const auto& s : skipped) out.result.warnings.push_back("skipped " + s);
  return out;
}

}  // namespace wb::calib
