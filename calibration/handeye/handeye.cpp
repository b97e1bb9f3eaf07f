#include "calibration/handeye/handeye.h"
#include "algorithms/core/robust_stats.h"

#include "calibration/handeye/handeye_ceres.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <random>

#include "algorithms/core/error.h"
#include "algorithms/core/pose_convention.h"
#include "algorithms/geometry/ransac.h"

namespace wb::calib {

namespace {

using WhiteningList = std::vector<Whitening, Eigen::aligned_allocator<Whitening>>;

// Median of chi-square with 6 degrees of freedom: turns a median squared
// whitened residual into a noise scale.
constexpr double kChi2Median6 = 5.348;
// Outliers are judged against the larger of the given noise and the observed
// (robust) noise: the given noise is a floor, so that a low median on a few
// poses, or noise-free data, does not flag ordinary poses.
constexpr double kMinNoiseScale = 1.0;

std::string fmt(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// ---- Ceres cost: whitened pose residual of one observation ----------------
struct PoseCost {
  PoseCost(const Pose& M, const Pose& B, const Whitening& W) : W_(W) {
    const Eigen::Quaterniond qM(M.linear());
    q_m_inv_ = qM.conjugate().normalized();
    t_m_ = M.translation();
    q_b_inv_ = Eigen::Quaterniond(B.linear()).conjugate().normalized();
    t_b_ = B.translation();
  }

  template <typename T>
  bool operator()(const T* qx, const T* tx, const T* qz, const T* tz, T* out) const {
    using Vec3 = Eigen::Matrix<T, 3, 1>;
    using Quat = Eigen::Quaternion<T>;
    const Eigen::Map<const Quat> q_x(qx);
    const Eigen::Map<const Vec3> t_x(tx);
    const Eigen::Map<const Quat> q_z(qz);
    const Eigen::Map<const Vec3> t_z(tz);
    // P = X^-1 M^-1 Z (the predicted camera_T_target).
    const Quat q_mi = q_m_inv_.cast<T>();
    const Quat q_xi = q_x.conjugate();
    const Vec3 t_mz = q_mi * (t_z - t_m_.cast<T>());
    const Quat q_p = q_xi * (q_mi * q_z);
    const Vec3 t_p = q_xi * (t_mz - t_x);
    const Quat q_e = q_b_inv_.cast<T>() * q_p;
    T q[4] = {q_e.w(), q_e.x(), q_e.y(), q_e.z()};
    if (q[0] < T(0))
      for (T& c : q) c = -c;
    T aa[3];
    ceres::QuaternionToAngleAxis(q, aa);
    Eigen::Matrix<T, 6, 1> r;
    r << aa[0], aa[1], aa[2], t_p - t_b_.cast<T>();
    Eigen::Map<Eigen::Matrix<T, 6, 1>> residual(out);
    residual = W_.cast<T>() * r;
    return true;
  }

  Whitening W_;
  Eigen::Quaterniond q_m_inv_, q_b_inv_;
  Eigen::Vector3d t_m_, t_b_;
};

Pose robotToMotion(HandEyeSetup setup, const Pose& base_T_gripper) {
  return setup == HandEyeSetup::kEyeInHand ? base_T_gripper : base_T_gripper.inverse();
}

Pose perturb(const Pose& p, const Eigen::Vector3d& rot, const Eigen::Vector3d& trans) {
  return makePose(p.linear() * expRotation(rot), p.translation() + trans);
}

struct Scored {
  std::vector<double> e;  // squared whitened residual per pose
  double median_e = 0;
};

Scored scorePoses(const MotionSet& m, const Pose& X, const Pose& Z, const WhiteningList& W) {
  Scored s;
  s.e.resize(m.M.size());
  for (std::size_t i = 0; i < m.M.size(); ++i) s.e[i] = (W[i] * poseResidual(m.M[i], m.B[i], X, Z)).squaredNorm();
  s.median_e = median(s.e);
  return s;
}

void rmsOf(const MotionSet& m, const Pose& X, const Pose& Z, const std::vector<bool>* use, double& rms_rot_deg,
           double& rms_t_mm) {
  double sr = 0, st = 0;
  int n = 0;
  for (std::size_t i = 0; i < m.M.size(); ++i) {
    if (use && !(*use)[i]) continue;
    const auto r = poseResidual(m.M[i], m.B[i], X, Z);
    sr += std::pow(deg(r.head<3>().norm()), 2);
    st += r.tail<3>().squaredNorm();
    ++n;
  }
  rms_rot_deg = n ? std::sqrt(sr / n) : 0;
  rms_t_mm = n ? std::sqrt(st / n) : 0;
}

std::vector<cv::Mat> toCvR(const PoseList& poses) {
  std::vector<cv::Mat> out;
  for (const auto& p : poses) {
    cv::Mat R;
    const Eigen::Matrix3d r = p.linear();
    cv::eigen2cv(r, R);
    out.push_back(R);
  }
  return out;
}
std::vector<cv::Mat> toCvT(const PoseList& poses) {
  std::vector<cv::Mat> out;
  for (const auto& p : poses) {
    cv::Mat t;
    const Eigen::Vector3d v = p.translation();
    cv::eigen2cv(v, t);
    out.push_back(t);
  }
  return out;
}
Pose fromCv(const cv::Mat& R, const cv::Mat& t) {
  Eigen::Matrix3d r;
  Eigen::Vector3d v;
  cv::cv2eigen(R, r);
  cv::cv2eigen(t, v);
  return makePose(orthonormalize(r), v);
}

// OpenCV's pairwise closed forms (Tsai, Park, Horaud, Andreff, Daniilidis)
// take every pair of poses: 1,000 poses were 500,000 motions, 27 s and 1.5 GB.
// They are only starts for Ceres, which uses every pose, so they see at most
// this many poses spread evenly over the list (robots are taught in order, so
// even spacing keeps the rotations' variety); the pose-set checks pair each
// pose with as many anchors. Both keep everything linear in the pose count.
constexpr std::size_t kClosedFormPoses = 48;

// min(n, k) indices spread evenly over 0..n-1, ascending; all of them when n <= k.
std::vector<int> spreadIndices(std::size_t n, std::size_t k) {
  std::vector<int> idx;
  const std::size_t c = std::min(n, k);
  for (std::size_t j = 0; j < c; ++j) idx.push_back(static_cast<int>(c == n ? j : j * (n - 1) / (c - 1)));
  return idx;
}

MotionSet subset(const MotionSet& m, const std::vector<int>& idx) {
  MotionSet s;
  for (int i : idx) {
    s.M.push_back(m.M[i]);
    s.B.push_back(m.B[i]);
  }
  return s;
}

const char* paramName(int k) {
  static const char* names[12] = {"rx", "ry", "rz", "tx", "ty", "tz", "rx", "ry", "rz", "tx", "ty", "tz"};
  return names[k];
}

}  // namespace

// ---- Names ----------------------------------------------------------------

const char* setupName(HandEyeSetup s) { return s == HandEyeSetup::kEyeInHand ? "eye-in-hand" : "eye-to-hand"; }
const char* handEyeKey(HandEyeSetup s) { return s == HandEyeSetup::kEyeInHand ? "gripper_T_camera" : "base_T_camera"; }
const char* worldKey(HandEyeSetup s) { return s == HandEyeSetup::kEyeInHand ? "base_T_target" : "gripper_T_target"; }

HandEyeSetup parseSetup(const std::string& text, const std::string& source) {
  std::string t = text;
  std::replace(t.begin(), t.end(), '_', '-');
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
  if (t == "eye-in-hand" || t == "eih") return HandEyeSetup::kEyeInHand;
  if (t == "eye-to-hand" || t == "eth") return HandEyeSetup::kEyeToHand;
  throwInput(source, "unknown setup '" + text + "' (expected eye-in-hand or eye-to-hand)");
}

const std::vector<std::string>& closedFormNames() {
  static const std::vector<std::string> names = {"tsai", "park", "horaud", "andreff", "daniilidis", "shah", "li"};
  return names;
}

// ---- Building blocks ------------------------------------------------------

MotionSet toMotionSet(const HandEyeData& data) {
  MotionSet m;
  for (std::size_t i = 0; i < data.base_T_gripper.size(); ++i) {
    m.M.push_back(robotToMotion(data.setup, data.base_T_gripper[i]));
    m.B.push_back(data.camera_T_target[i]);
  }
  return m;
}

Eigen::Matrix<double, 6, 1> poseResidual(const Pose& M, const Pose& B, const Pose& X, const Pose& Z) {
  const Pose P = X.inverse() * M.inverse() * Z;
  Eigen::Matrix<double, 6, 1> r;
  r.head<3>() = logRotation(B.linear().transpose() * P.linear());
  r.tail<3>() = P.translation() - B.translation();
  return r;
}

Pose worldFromHandEye(const MotionSet& m, const Pose& X, const std::vector<int>& use) {
  std::vector<Eigen::Matrix3d> rotations;
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  int n = 0;
  std::vector<bool> in(m.M.size(), use.empty());
  for (int i : use) in[static_cast<std::size_t>(i)] = true;
  for (std::size_t i = 0; i < m.M.size(); ++i) {
    if (!in[i]) continue;
    const Pose Zi = m.M[i] * X * m.B[i];
    rotations.push_back(Zi.linear());
    t += Zi.translation();
    ++n;
  }
  return makePose(meanRotation(rotations), t / std::max(n, 1));
}

void runClosedForm(const std::string& method, const MotionSet& m, Pose& X, Pose& Z) {
  static const std::map<std::string, cv::HandEyeCalibrationMethod> hand_eye = {
      {"tsai", cv::CALIB_HAND_EYE_TSAI},
      {"park", cv::CALIB_HAND_EYE_PARK},
      {"horaud", cv::CALIB_HAND_EYE_HORAUD},
      {"andreff", cv::CALIB_HAND_EYE_ANDREFF},
      {"daniilidis", cv::CALIB_HAND_EYE_DANIILIDIS}};
  static const std::map<std::string, cv::RobotWorldHandEyeCalibrationMethod> robot_world = {
      {"shah", cv::CALIB_ROBOT_WORLD_HAND_EYE_SHAH}, {"li", cv::CALIB_ROBOT_WORLD_HAND_EYE_LI}};
  cv::Mat R, t;
  if (auto it = hand_eye.find(method); it != hand_eye.end()) {
    // calibrateHandEye: gripper2base = M, target2cam = B, result cam2gripper = X.
    const MotionSet few = m.M.size() > kClosedFormPoses ? subset(m, spreadIndices(m.M.size(), kClosedFormPoses)) : m;
    cv::calibrateHandEye(toCvR(few.M), toCvT(few.M), toCvR(few.B), toCvT(few.B), R, t, it->second);
    X = fromCv(R, t);
    Z = worldFromHandEye(m, X);
  } else if (auto it2 = robot_world.find(method); it2 != robot_world.end()) {
    // calibrateRobotWorldHandEye solves A X' = Z' B with A = world2cam (= B here),
    // B = base2gripper (= M^-1), X' = base2world (= Z^-1), Z' = gripper2cam (= X^-1).
    PoseList Minv;
    for (const auto& p : m.M) Minv.push_back(p.inverse());
    cv::Mat Rw, tw;
    cv::calibrateRobotWorldHandEye(toCvR(m.B), toCvT(m.B), toCvR(Minv), toCvT(Minv), Rw, tw, R, t, it2->second);
    X = fromCv(R, t).inverse();
    Z = fromCv(Rw, tw).inverse();
  } else {
    throw std::runtime_error("unknown closed form '" + method + "'");
  }
  if (!X.matrix().allFinite() || !Z.matrix().allFinite()) throw std::runtime_error("result is not finite");
}

WhiteningList whitenings(const HandEyeData& data, const Pose& X, const Pose& Z, const PoseNoise& noise) {
  const double sigma[4] = {rad(noise.robot_rotation_deg), noise.robot_translation_mm, rad(noise.target_rotation_deg),
                           noise.target_translation_mm};
  WhiteningList out;
  out.reserve(data.base_T_gripper.size());
  for (std::size_t i = 0; i < data.base_T_gripper.size(); ++i) {
    const Pose& A = data.base_T_gripper[i];
    const Pose& B = data.camera_T_target[i];
    // Numerical Jacobian of the residual with respect to the 12 noise terms:
    // the residual is smooth and these are a few 4x4 products, so central
    // differences are exact enough and need no per-setup algebra.
    auto residualAt = [&](const Eigen::Matrix<double, 12, 1>& d) {
      const Pose Ap = perturb(A, d.segment<3>(0), d.segment<3>(3));
      const Pose Bp = perturb(B, d.segment<3>(6), d.segment<3>(9));
      return poseResidual(robotToMotion(data.setup, Ap), Bp, X, Z);
    };
    Eigen::Matrix<double, 6, 12> J;
    for (int k = 0; k < 12; ++k) {
      const double h = 1e-6;
      Eigen::Matrix<double, 12, 1> d = Eigen::Matrix<double, 12, 1>::Zero();
      d[k] = h;
      const auto rp = residualAt(d);
      d[k] = -h;
      const auto rm = residualAt(d);
      J.col(k) = (rp - rm) / (2 * h);
    }
    Eigen::Matrix<double, 12, 1> var;
    for (int k = 0; k < 12; ++k) var[k] = sigma[k / 3] * sigma[k / 3];
    Eigen::Matrix<double, 6, 6> S = J * var.asDiagonal() * J.transpose();
    S = 0.5 * (S + S.transpose());
    const Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt(S);
    Whitening Wi;
    if (llt.info() == Eigen::Success) {
      Wi = llt.matrixL().solve(Eigen::Matrix<double, 6, 6>::Identity());
    } else {  // cannot happen with positive target noise; fall back to a diagonal weight
      Wi = Whitening::Zero();
      for (int k = 0; k < 3; ++k) Wi(k, k) = 1.0 / sigma[2], Wi(k + 3, k + 3) = 1.0 / sigma[3];
    }
    out.push_back(Wi);
  }
  return out;
}

RefineOutcome refinePoseProblem(const HandEyeData& data, const Pose& X0, const Pose& Z0, const WhiteningList& W,
                                const std::vector<bool>& use, double cauchy_scale, bool covariance) {
  const MotionSet m = toMotionSet(data);
  HandEyeParameters p(X0, Z0);
  ceres::Problem problem;
  for (std::size_t i = 0; i < m.M.size(); ++i) {
    if (!use[i]) continue;
    auto* cost = new ceres::AutoDiffCostFunction<PoseCost, 6, 4, 3, 4, 3>(new PoseCost(m.M[i], m.B[i], W[i]));
    problem.AddResidualBlock(cost, cauchy_scale > 0 ? new ceres::CauchyLoss(cauchy_scale) : nullptr, p.qx, p.tx, p.qz,
                             p.tz);
  }
  p.setManifolds(problem);
  const ceres::Solver::Summary summary = solveHandEyeProblem(problem);

  RefineOutcome out;
  out.iterations = static_cast<int>(summary.iterations.size());
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  out.X = p.X();
  out.Z = p.Z();
  if (covariance) out.covariance_ok = handEyeCovariance(problem, p, out.covariance);
  return out;
}

// ---- Pose-set checks ------------------------------------------------------

std::vector<std::string> checkPoseSet(const HandEyeData& data) {
  const std::string& src = data.source;
  const std::size_t n = data.base_T_gripper.size();
  if (n != data.camera_T_target.size())
    throwInput(src, std::to_string(n) + " robot poses but " + std::to_string(data.camera_T_target.size()) +
                        " target observations; each robot pose needs exactly one observation");
  if (n < 3)
    throwInput(src, "hand-eye calibration needs at least 3 poses (got " + std::to_string(n) +
                        "); 10-30 poses rotated about different axes are recommended");
  // Finite and within a cell before any solver sees them: 1e200 mm crashed
  // Ceres' covariance. The pose files refuse these with their line; this
  // guards the other callers (GUI, 3-D points, images).
  for (std::size_t i = 0; i < n; ++i) {
    if (!data.base_T_gripper[i].matrix().allFinite() || !data.camera_T_target[i].matrix().allFinite())
      throwInput(src, "pose " + std::to_string(i + 1) + " has a value that is not a finite number");
    const double far = std::max(data.base_T_gripper[i].translation().cwiseAbs().maxCoeff(),
                                data.camera_T_target[i].translation().cwiseAbs().maxCoeff());
    if (far > kMaxPoseTranslationMm)
      throwInput(src, "pose " + std::to_string(i + 1) + ": translation " + formatNumber(far) + " mm is beyond the " +
                          formatNumber(kMaxPoseTranslationMm) + " mm (10 km) a robot cell can hold");
  }
  const MotionSet m = toMotionSet(data);
  double max_angle = 0;
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  std::vector<double> mismatch;
  // Each pose against the anchors (every pair once when all poses are anchors).
  const std::vector<int> anchors = spreadIndices(n, kClosedFormPoses);
  std::vector<bool> is_anchor(n, false);
  for (int a : anchors) is_anchor[static_cast<std::size_t>(a)] = true;
  for (std::size_t i = 0; i < n; ++i) {
    for (int aj : anchors) {
      const auto j = static_cast<std::size_t>(aj);
      if (j == i || (is_anchor[i] && j < i)) continue;
      const Eigen::Vector3d w = logRotation(m.M[i].linear().transpose() * m.M[j].linear());
      const double a = w.norm();
      max_angle = std::max(max_angle, a);
      if (a > rad(1.0)) S += w * w.transpose() / a * std::sin(a / 2);  // axis scatter, weighted by rotation size
      const double b = logRotation(m.B[i].linear() * m.B[j].linear().transpose()).norm();
      mismatch.push_back(std::abs(deg(a) - deg(b)));
    }
  }
  std::vector<std::string> warnings;
  if (deg(max_angle) < 2.0)
    throwInput(src, "the robot rotations differ by at most " + fmt(deg(max_angle), 2) +
                        " deg between poses; hand-eye calibration needs rotations of several degrees (10-30 deg "
                        "recommended) about at least two different axes");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S);
  const Eigen::Vector3d ev = es.eigenvalues();  // ascending
  const double spread = deg(std::atan(std::sqrt(std::max(ev[1], 0.0) / std::max(ev[2], 1e-300))));
  if (spread < 2.0)
    throwInput(src, "all rotations between poses are about nearly the same axis (spread " + fmt(spread, 2) +
                        " deg); the translation along that axis cannot be determined: rotate the flange about at "
                        "least two different axes");
  if (spread < 5.0)
    warnings.push_back("rotation axes between poses spread only " + fmt(spread, 1) +
                       " deg; add poses rotated about another axis for a better translation estimate");
  if (deg(max_angle) < 10.0)
    warnings.push_back("the largest rotation between poses is only " + fmt(deg(max_angle), 1) +
                       " deg; expect a poor estimate (10-30 deg recommended)");
  const double med = median(mismatch);
  if (med > 2.0)
    warnings.push_back(
        "robot and camera rotations between poses differ by a median of " + fmt(med, 1) +
        " deg (they are equal for a rigid set-up): check the robot pose convention, the angle units and that the "
        "robot poses are base_T_gripper");
  return warnings;
}

// ---- The solver -----------------------------------------------------------

HandEyeResult solveHandEye(const HandEyeData& data, const HandEyeOptions& options, Progress& progress) {
  const std::string& src = data.source;
  HandEyeResult res;
  res.setup = data.setup;
  res.warnings = checkPoseSet(data);
  const PoseNoise& nz = options.noise;
  if (!(nz.target_rotation_deg > 0) || !(nz.target_translation_mm > 0) || !(nz.robot_rotation_deg >= 0) ||
      !(nz.robot_translation_mm >= 0))
    throwInput(src, "noise levels must be positive (target) and not negative (robot)");
  if (options.method != "auto" &&
      std::find(closedFormNames().begin(), closedFormNames().end(), options.method) == closedFormNames().end())
    throwInput(src, "unknown method '" + options.method +
                        "' (expected auto, tsai, park, horaud, andreff, "
                        "daniilidis, shah or li)");

  const MotionSet m = toMotionSet(data);
  const std::size_t n = m.M.size();
  progress.setStep("closed-form starts");

  // Candidates: the closed forms (or the caller's start), plus least-median triplets.
  auto evaluate = [&](ClosedFormResult& c) {
    const WhiteningList W = whitenings(data, c.hand_eye, c.world, nz);
    const Scored s = scorePoses(m, c.hand_eye, c.world, W);
    c.median_normalized = std::sqrt(s.median_e);
    rmsOf(m, c.hand_eye, c.world, nullptr, c.rms_rotation_deg, c.rms_translation_mm);
  };
  if (options.start_hand_eye) {
    ClosedFormResult c;
    c.method = "given";
    c.ok = true;
    c.hand_eye = *options.start_hand_eye;
    c.world = options.start_world ? *options.start_world : worldFromHandEye(m, c.hand_eye);
    evaluate(c);
    res.initial.push_back(c);
  } else {
    for (const auto& name : closedFormNames()) {
      if (options.method != "auto" && name != options.method) continue;
      ClosedFormResult c;
      c.method = name;
      try {
        runClosedForm(name, m, c.hand_eye, c.world);
        c.ok = true;
        evaluate(c);
      } catch (const std::exception& e) {
        c.ok = false;
        c.error = e.what();
      }
      res.initial.push_back(c);
      progress.checkCancelled();
    }
    if (options.method == "auto" && options.lmeds_subsets > 0 && n >= 6) {
      // Least median of squares over random triplets: a start that one or two
      // corrupted poses cannot spoil (every closed form above uses all poses).
      // The hypotheses are the Park closed forms of random triplets (a
      // partial Fisher-Yates draw), scored by the median whitened error of
      // every pose (lower is better); every subset is tried.
      std::mt19937 rng(options.seed);
      struct Start {
        Pose X, Z;
      };
      geometry::RansacOptions ro;
      ro.maxIterations = options.lmeds_subsets;
      ro.confidence = 0;
      ro.sampleSize = 3;
      WhiteningList W0;
      const auto search = geometry::Ransac<Start>(ro).search(
          rng, n,
          [&](std::mt19937& r, auto&& emit) {
            std::vector<int> idx(n);
            std::iota(idx.begin(), idx.end(), 0);
            for (std::size_t j = 0; j < 3; ++j) std::swap(idx[j], idx[j + r() % (n - j)]);
            idx.resize(3);
            Start start;
            try {
              runClosedForm("park", subset(m, idx), start.X, start.Z);
            } catch (const std::exception&) {
              return;
            }
            emit(start);
          },
          [&](const Start& start, double) {
            if (W0.empty()) W0 = whitenings(data, start.X, start.Z, nz);  // weights vary little between starts
            const double e = scorePoses(m, start.X, start.Z, W0).median_e;
            const double inf = std::numeric_limits<double>::infinity();
            return geometry::RansacScore{e < inf ? -e : -inf, 0};
          });
      ClosedFormResult best;
      best.method = "lmeds";
      if (!search.empty() && search.best[0].score.value > -std::numeric_limits<double>::infinity()) {
        best.hand_eye = search.best[0].model.X;
        best.world = search.best[0].model.Z;
        best.ok = true;
      }
      if (best.ok) {
        // Re-solve on the poses that agree with the best triplet.
        const WhiteningList W = whitenings(data, best.hand_eye, best.world, nz);
        const Scored s = scorePoses(m, best.hand_eye, best.world, W);
        std::vector<int> agree;
        for (std::size_t i = 0; i < n; ++i)
          if (s.e[i] <= 4 * s.median_e) agree.push_back(static_cast<int>(i));
        if (agree.size() >= 3) {
          try {
            Pose X, Z;
            runClosedForm("park", subset(m, agree), X, Z);
            best.hand_eye = X;
            best.world = worldFromHandEye(m, X, agree);
          } catch (const std::exception&) {
          }
        }
        evaluate(best);
        res.initial.push_back(best);
      }
    }
  }

  const ClosedFormResult* start = nullptr;
  for (const auto& c : res.initial)
    if (c.ok && (!start || c.median_normalized < start->median_normalized)) start = &c;
  if (!start) throwInput(src, "every closed-form solver failed: " + res.initial.front().error);
  res.start_method = start->method;
  Pose X = start->hand_eye, Z = start->world;
  progress.setProgress(0.3);

  std::vector<bool> use(n, true);
  WhiteningList W = whitenings(data, X, Z, nz);
  RefineOutcome fit;
  if (options.refine) {
    progress.setStep("Ceres refinement");
    // Two robust passes: the first from the closed form, the second with
    // weights and loss scale re-linearised at the better estimate.
    for (int pass = 0; pass < 2; ++pass) {
      const double scale = std::max(std::sqrt(scorePoses(m, X, Z, W).median_e / kChi2Median6), kMinNoiseScale);
      fit = refinePoseProblem(data, X, Z, W, use, 3.0 * std::sqrt(6.0) * scale, false);
      res.iterations += fit.iterations;
      X = fit.X;
      Z = fit.Z;
      W = whitenings(data, X, Z, nz);
    }
  }
  progress.setProgress(0.6);

  // The residual test: squared whitened residuals against the robust noise
  // scale of the poses in use (median, corrected for the 12 fitted parameters).
  std::vector<bool> flagged(n, false);
  auto flagOutliers = [&](const Pose& Xc, const Pose& Zc, const std::vector<bool>& in_use) {
    W = whitenings(data, Xc, Zc, nz);
    const Scored s = scorePoses(m, Xc, Zc, W);
    std::vector<double> used_e;
    for (std::size_t i = 0; i < n; ++i)
      if (in_use[i]) used_e.push_back(s.e[i]);
    const double dof = std::max(6.0 * used_e.size() - 12.0, 1.0);
    res.noise_scale = std::sqrt(median(used_e) / kChi2Median6 * 6.0 * used_e.size() / dof);
    const double s_eff = std::max(res.noise_scale, kMinNoiseScale);
    std::vector<bool> out(n);
    std::size_t n_out = 0;
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = s.e[i] > options.outlier_chi2 * s_eff * s_eff;
      n_out += out[i];
    }
    if (n - n_out < std::max<std::size_t>(3, (n + 1) / 2)) {
      res.warnings.push_back(
          std::to_string(n_out) + " of " + std::to_string(n) +
          " poses disagree with the rest; none were removed. Check the setup (eye-in-hand or eye-to-hand), the "
          "robot pose convention and the pose directions (robot base_T_gripper, target camera_T_target)");
      std::fill(out.begin(), out.end(), false);
    }
    return out;
  };
  auto inliersOf = [&](const std::vector<bool>& out) {
    std::vector<bool> u(n, true);
    if (options.reject_outliers)
      for (std::size_t i = 0; i < n; ++i) u[i] = !out[i];
    return u;
  };

  if (!options.refine) {
    // Closed form only: flag, then recompute the same closed form without the outliers.
    flagged = flagOutliers(X, Z, use);
    use = inliersOf(flagged);
    if (std::count(use.begin(), use.end(), false) > 0 && res.start_method != "given") {
      std::vector<int> keep;
      for (std::size_t i = 0; i < n; ++i)
        if (use[i]) keep.push_back(static_cast<int>(i));
      const std::string method = res.start_method == "lmeds" ? "park" : res.start_method;
      try {
        runClosedForm(method, subset(m, keep), X, Z);
        if (method != "shah" && method != "li") Z = worldFromHandEye(m, X, keep);
      } catch (const std::exception&) {
      }
    }
  } else {
    // Least squares on the inliers, re-flagged until the flags settle.
    for (int round = 0; round < 5; ++round) {
      flagged = flagOutliers(X, Z, use);
      const std::vector<bool> next_use = inliersOf(flagged);
      if (round > 0 && next_use == use) break;
      use = next_use;
      fit = refinePoseProblem(data, X, Z, W, use, 0, true);
      res.iterations += fit.iterations;
      X = fit.X;
      Z = fit.Z;
    }
  }
  progress.setProgress(0.9);

  res.hand_eye = X;
  res.world = Z;
  res.refined = options.refine;
  res.method = options.refine ? res.start_method + "+ceres" : res.start_method;
  W = whitenings(data, X, Z, nz);
  const Scored s = scorePoses(m, X, Z, W);
  const double s_eff = std::max(res.noise_scale, kMinNoiseScale);
  double sum_e = 0;
  int n_in = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = poseResidual(m.M[i], m.B[i], X, Z);
    PoseResidual pr;
    pr.rotation_deg = deg(r.head<3>().norm());
    pr.translation_mm = r.tail<3>().norm();
    pr.normalized = std::sqrt(s.e[i]) / s_eff;
    pr.outlier = flagged[i];
    res.outliers += flagged[i];
    res.residuals.push_back(pr);
    if (use[i]) sum_e += s.e[i], ++n_in;
  }
  rmsOf(m, X, Z, &use, res.rms_rotation_deg, res.rms_translation_mm);
  if (res.outliers > 0 && !options.reject_outliers)
    res.warnings.push_back(std::to_string(res.outliers) +
                           " poses fail the residual test but were kept (outlier "
                           "rejection is off)");

  // Uncertainty: covariance of the least-squares fit scaled by the observed
  // noise level (a-posteriori variance factor).
  if (options.refine && fit.covariance_ok) {
    const double dof = 6.0 * n_in - 12.0;
    res.variance_factor = dof > 0 ? sum_e / dof : 1.0;
    res.covariance = fit.covariance * res.variance_factor;
    const Eigen::Matrix<double, 12, 1> sd = res.covariance.diagonal().cwiseMax(0).cwiseSqrt();
    res.hand_eye_std.std_rotation_deg = sd.segment<3>(0) * 180.0 / kPi;
    res.hand_eye_std.std_translation_mm = sd.segment<3>(3);
    res.world_std.std_rotation_deg = sd.segment<3>(6) * 180.0 / kPi;
    res.world_std.std_translation_mm = sd.segment<3>(9);
    for (int a = 0; a < 12; ++a) {
      for (int b = a + 1; b < 12; ++b) {
        if (sd[a] <= 0 || sd[b] <= 0) continue;
        const double rho = res.covariance(a, b) / (sd[a] * sd[b]);
        if (std::abs(rho) > std::abs(res.max_correlation)) {
          res.max_correlation = rho;
          res.max_correlation_between = std::string(a < 6 ? handEyeKey(data.setup) : worldKey(data.setup)) + "." +
                                        paramName(a) + " / " + (b < 6 ? handEyeKey(data.setup) : worldKey(data.setup)) +
                                        "." + paramName(b);
        }
      }
    }
    if (std::abs(res.max_correlation) > 0.98)
      res.warnings.push_back("parameters " + res.max_correlation_between + " are strongly correlated (" +
                             fmt(res.max_correlation, 3) +
                             "): the poses are not varied enough to separate them; add poses with larger and more "
                             "varied rotations");
  } else if (options.refine) {
    res.warnings.push_back("the covariance could not be computed (the problem is nearly singular)");
  }

  // Direction check: residuals far above the given noise often mean a pose
  // direction or the setup is wrong. Try the alternatives with Park's closed form.
  if (res.noise_scale > 5) {
    struct Alt {
      const char* what;
      bool other_setup, invert_target;
    };
    const Alt alts[] = {{"the other setup (or the robot poses inverted)", true, false},
                        {"target poses inverted (target_T_camera instead of camera_T_target)", false, true},
                        {"both the setup and the target direction changed", true, true}};
    double best_ratio = 1;
    std::string best_what;
    for (const auto& alt : alts) {
      HandEyeData d = data;
      if (alt.other_setup)
        d.setup = data.setup == HandEyeSetup::kEyeInHand ? HandEyeSetup::kEyeToHand : HandEyeSetup::kEyeInHand;
      if (alt.invert_target)
        for (auto& b : d.camera_T_target) b = b.inverse();
      try {
        const MotionSet ma = toMotionSet(d);
        Pose Xa, Za;
        runClosedForm("park", ma, Xa, Za);
        const double sc = std::sqrt(scorePoses(ma, Xa, Za, whitenings(d, Xa, Za, nz)).median_e / kChi2Median6);
        const double ratio = sc / res.noise_scale;
        if (ratio < best_ratio) best_ratio = ratio, best_what = alt.what;
      } catch (const std::exception&) {
      }
    }
    if (best_ratio < 0.2)
      res.warnings.push_back("the residuals are " + fmt(res.noise_scale, 0) + " times the assumed pose noise; with " +
                             best_what + " they would be " + fmt(1 / best_ratio, 0) +
                             " times smaller: check the pose directions and the setup (eye-in-hand or eye-to-hand)");
    else
      res.warnings.push_back(
          "the residuals are " + fmt(res.noise_scale, 0) +
          " times the assumed pose noise: check the robot pose convention, the units and the assumed noise "
          "levels");
  }
  // The residual test may have repeated a warning across rounds.
  std::vector<std::string> unique;
  for (const auto& w : res.warnings)
    if (std::find(unique.begin(), unique.end(), w) == unique.end()) unique.push_back(w);
  res.warnings = unique;
  progress.setProgress(1.0);
  return res;
}

}  // namespace wb::calib
