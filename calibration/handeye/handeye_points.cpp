#include "calibration/handeye/handeye_points.h"

#include <ceres/ceres.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/number_text.h"
#include "calibration/handeye/handeye_ceres.h"
#include "calibration/pose/pose_csv.h"

namespace wb::calib {

namespace {

// 3-D residual of one feature: X^-1 M^-1 Z p_target - p_camera (mm).
struct PointCost {
  PointCost(const Pose& M, const Eigen::Vector3d& p, const Eigen::Vector3d& c) : p_(p), c_(c) {
    q_m_inv_ = Eigen::Quaterniond(M.linear()).conjugate().normalized();
    t_m_ = M.translation();
  }
  template <typename T>
  bool operator()(const T* qx, const T* tx, const T* qz, const T* tz, T* out) const {
    using Vec3 = Eigen::Matrix<T, 3, 1>;
    using Quat = Eigen::Quaternion<T>;
    const Eigen::Map<const Quat> q_x(qx), q_z(qz);
    const Eigen::Map<const Vec3> t_x(tx), t_z(tz);
    const Vec3 a = q_z * p_.cast<T>() + t_z;
    const Vec3 b = q_m_inv_.cast<T>() * (a - t_m_.cast<T>());
    const Vec3 c = q_x.conjugate() * (b - t_x);
    for (int k = 0; k < 3; ++k) out[k] = c[k] - T(c_[k]);
    return true;
  }
  Eigen::Vector3d p_, c_;
  Eigen::Quaterniond q_m_inv_;
  Eigen::Vector3d t_m_;
};

struct Fit {
  Pose X, Z;
  Eigen::Matrix<double, 12, 12> covariance = Eigen::Matrix<double, 12, 12>::Zero();
  bool covariance_ok = false;
  int iterations = 0;
};

Fit refinePoints(const MotionSet& m, const std::vector<PointObservation>& obs, const Pose& X0, const Pose& Z0,
                 const std::vector<bool>& use, double huber_mm, bool covariance) {
  HandEyeParameters p(X0, Z0);
  ceres::Problem::Options popts;
  popts.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(popts);
  ceres::HuberLoss huber(huber_mm > 0 ? huber_mm : 1.0);
  for (std::size_t i = 0; i < obs.size(); ++i) {
    if (!use[i]) continue;
    for (std::size_t j = 0; j < obs[i].target.size(); ++j)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PointCost, 3, 4, 3, 4, 3>(
                                   new PointCost(m.M[i], obs[i].target[j], obs[i].camera[j])),
                               huber_mm > 0 ? &huber : nullptr, p.qx, p.tx, p.qz, p.tz);
  }
  p.setManifolds(problem);
  const ceres::Solver::Summary summary = solveHandEyeProblem(problem, 1e-16);
  Fit f;
  f.iterations = static_cast<int>(summary.iterations.size());
  f.X = p.X();
  f.Z = p.Z();
  if (covariance) f.covariance_ok = handEyeCovariance(problem, p, f.covariance);
  return f;
}

std::vector<double> poseRms(const MotionSet& m, const std::vector<PointObservation>& obs, const Pose& X,
                            const Pose& Z) {
  std::vector<double> out;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const Pose P = X.inverse() * m.M[i].inverse() * Z;
    double s = 0;
    for (std::size_t j = 0; j < obs[i].target.size(); ++j) s += (P * obs[i].target[j] - obs[i].camera[j]).squaredNorm();
    out.push_back(std::sqrt(s / std::max<std::size_t>(1, obs[i].target.size())));
  }
  return out;
}

double overall(const std::vector<PointObservation>& obs, const std::vector<double>& rms, const std::vector<bool>& use,
               double* ssr, int* n_points) {
  double s = 0;
  int n = 0;
  for (std::size_t i = 0; i < obs.size(); ++i)
    if (use[i]) s += rms[i] * rms[i] * obs[i].target.size(), n += static_cast<int>(obs[i].target.size());
  if (ssr) *ssr = s;
  if (n_points) *n_points = n;
  return n ? std::sqrt(s / n) : 0;
}

double medianOf(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

std::vector<PointObservation> parsePointObservationsCsv(const std::string& text, const std::string& source,
                                                        std::size_t poses) {
  std::vector<PointObservation> out(poses);
  std::vector<std::string> header;
  int line_no = 0, data_lines = 0;
  std::size_t begin = 0;
  int col[7];
  const char* names[7] = {"pose", "target_x", "target_y", "target_z", "camera_x", "camera_y", "camera_z"};
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto a = line.find_first_not_of(" \t");
    if (a == std::string::npos || line[a] == '#') continue;
    auto fields = splitCsvLine(line);
    if (header.empty()) {
      header = fields;
      for (auto& h : header)
        std::transform(h.begin(), h.end(), h.begin(), [](unsigned char c) { return std::tolower(c); });
      for (int k = 0; k < 7; ++k) {
        const auto it = std::find(header.begin(), header.end(), names[k]);
        if (it == header.end())
          throwInput(source, std::string("missing column '") + names[k] +
                                 "' (expected pose,target_x,target_y,target_z,camera_x,camera_y,camera_z)");
        col[k] = static_cast<int>(it - header.begin());
      }
      continue;
    }
    const std::string where = "line " + std::to_string(line_no);
    if (fields.size() < header.size())
      throwInput(source, where + " has " + std::to_string(fields.size()) + " values but the header has " +
                             std::to_string(header.size()) + " columns");
    double v[7];
    for (int k = 0; k < 7; ++k) {
      const std::string& f = fields[col[k]];
      if (!parseNumberText(f, v[k]) || !std::isfinite(v[k]))
        throwInput(source, where + ", column " + names[k] + ": '" + f + "' is not a finite number");
      if (std::abs(v[k]) > kMaxPoseTranslationMm)
        throwInput(source, where + ", column " + names[k] + ": " + f + " mm is beyond the " +
                               formatNumber(kMaxPoseTranslationMm) + " mm (10 km) a robot cell can hold");
    }
    if (v[0] != std::floor(v[0]) || v[0] < 1 || v[0] > static_cast<double>(poses))
      throwInput(source, where + ": pose " + fields[col[0]] + " is not a robot row 1.." + std::to_string(poses));
    PointObservation& o = out[static_cast<std::size_t>(v[0]) - 1];
    o.target.emplace_back(v[1], v[2], v[3]);
    o.camera.emplace_back(v[4], v[5], v[6]);
    ++data_lines;
  }
  if (header.empty() || data_lines == 0)
    throwInput(source, "no point observations (a header and one feature per line)");
  return out;
}

std::vector<PointObservation> readPointObservationsCsv(const std::string& path, std::size_t poses) {
  return parsePointObservationsCsv(readFile(path), path, poses);
}

PointHandEyeResult solveHandEyeFromPoints(HandEyeSetup setup, const PoseList& base_T_gripper,
                                          const std::vector<PointObservation>& obs, const HandEyeOptions& options,
                                          const std::string& source, Progress& progress) {
  if (obs.size() != base_T_gripper.size())
    throwInput(source, std::to_string(obs.size()) + " point sets but " + std::to_string(base_T_gripper.size()) +
                           " robot poses");
  HandEyeData data;
  data.setup = setup;
  data.base_T_gripper = base_T_gripper;
  data.source = source;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const auto& o = obs[i];
    const std::string which = "pose " + std::to_string(i + 1);
    if (o.target.size() < 3)
      throwInput(source, which + " has " + std::to_string(o.target.size()) +
                             " features; at least 3 not on one line are needed");
    Eigen::Matrix3Xd src(3, o.target.size()), dst(3, o.target.size());
    for (std::size_t j = 0; j < o.target.size(); ++j) src.col(j) = o.target[j], dst.col(j) = o.camera[j];
    // Non-collinear: the second singular value of the centred target points must not vanish.
    const Eigen::Matrix3Xd centred = src.colwise() - src.rowwise().mean();
    const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(centred);
    if (svd.singularValues()[1] < 1e-6 * std::max(1.0, svd.singularValues()[0]))
      throwInput(source, which + ": the target features are on one line; the pose is not determined");
    Pose B = Pose::Identity();
    B.matrix() = Eigen::umeyama(src, dst, false);
    data.camera_T_target.push_back(B);
  }
  PointHandEyeResult out;
  SubProgress pose_progress(progress, 0, 0.4);
  out.pose_stage = solveHandEye(data, options, pose_progress);
  HandEyeResult& r = out.result;
  r = out.pose_stage;
  const MotionSet m = toMotionSet(data);
  const std::size_t n = obs.size();
  std::vector<bool> use(n, true);
  Pose X = r.hand_eye, Z = r.world;
  if (options.refine) {
    progress.setStep("3-D point refinement");
    for (int pass = 0; pass < 2; ++pass) {
      const double sigma = std::max(medianOf(poseRms(m, obs, X, Z)) / std::sqrt(3.0), 1e-3);
      const Fit f = refinePoints(m, obs, X, Z, use, 3.0 * sigma, false);
      r.iterations += f.iterations;
      X = f.X, Z = f.Z;
    }
  }
  std::vector<bool> flagged(n, false);
  Fit fit;
  for (int round = 0; round < 4; ++round) {
    const auto rms = poseRms(m, obs, X, Z);
    std::vector<double> used;
    for (std::size_t i = 0; i < n; ++i)
      if (use[i]) used.push_back(rms[i]);
    const double typical = std::max(medianOf(used), 1e-3);
    std::vector<bool> f(n);
    std::size_t n_out = 0;
    for (std::size_t i = 0; i < n; ++i) n_out += f[i] = rms[i] > 3.0 * typical;
    if (n - n_out < std::max<std::size_t>(3, (n + 1) / 2)) std::fill(f.begin(), f.end(), false);
    flagged = f;
    std::vector<bool> next(n, true);
    if (options.reject_outliers)
      for (std::size_t i = 0; i < n; ++i) next[i] = !f[i];
    if (!options.refine || (round > 0 && next == use)) {
      use = next;
      break;
    }
    use = next;
    fit = refinePoints(m, obs, X, Z, use, 0, true);
    r.iterations += fit.iterations;
    X = fit.X, Z = fit.Z;
  }
  progress.setProgress(0.9);
  r.hand_eye = X;
  r.world = Z;
  if (options.refine) r.method = r.start_method + "+ceres-points";
  const auto rms = poseRms(m, obs, X, Z);
  double ssr = 0;
  int points = 0;
  r.point_rms_mm = overall(obs, rms, use, &ssr, &points);
  r.outliers = 0;
  double sr = 0, st = 0;
  int n_in = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto e = poseResidual(m.M[i], m.B[i], X, Z);
    PoseResidual& p = r.residuals[i];
    p.rotation_deg = deg(e.head<3>().norm());
    p.translation_mm = e.tail<3>().norm();
    p.point_rms_mm = rms[i];
    p.normalized = rms[i] / std::max(r.point_rms_mm, 1e-12);
    p.outlier = flagged[i];
    r.outliers += flagged[i];
    if (use[i]) sr += p.rotation_deg * p.rotation_deg, st += p.translation_mm * p.translation_mm, ++n_in;
  }
  r.rms_rotation_deg = n_in ? std::sqrt(sr / n_in) : 0;
  r.rms_translation_mm = n_in ? std::sqrt(st / n_in) : 0;
  for (auto& c : r.initial)
    if (c.ok) c.point_rms_mm = overall(obs, poseRms(m, obs, c.hand_eye, c.world), use, nullptr, nullptr);
  if (options.refine && fit.covariance_ok) {
    r.variance_factor = 3 * points > 12 ? ssr / (3.0 * points - 12.0) : 1.0;
    r.covariance = fit.covariance * r.variance_factor;
    const Eigen::Matrix<double, 12, 1> sd = r.covariance.diagonal().cwiseMax(0).cwiseSqrt();
    r.hand_eye_std.std_rotation_deg = sd.segment<3>(0) * 180.0 / kPi;
    r.hand_eye_std.std_translation_mm = sd.segment<3>(3);
    r.world_std.std_rotation_deg = sd.segment<3>(6) * 180.0 / kPi;
    r.world_std.std_translation_mm = sd.segment<3>(9);
  }
  // The pose stage's noise-level and correlation remarks refer to its own weights.
  r.warnings.erase(
      std::remove_if(r.warnings.begin(), r.warnings.end(),
                     [](const std::string& w) { return w.find("times the given noise") != std::string::npos; }),
      r.warnings.end());
  progress.setProgress(1.0);
  return out;
}

}  // namespace wb::calib
