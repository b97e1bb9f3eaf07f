#include "algorithms/filters/crop_box_stage.h"

#include <Eigen/Geometry>
#include <cmath>

#include "algorithms/filters/stage_support.h"

namespace wb {

namespace {
nlohmann::json identity4() { return {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}; }
}  // namespace

const StageDecl& CropBoxStage::decl() const {
  static const StageDecl d{
      "crop_box",
      QT_TRANSLATE_NOOP("wb::Params", "Crop box"),
      QT_TRANSLATE_NOOP("wb::Params", "Keeps the points inside an oriented box."),
      {
          Param::vector3("min")
              .role(ParamRole::BoxMin)
              .label(QT_TRANSLATE_NOOP("wb::Params", "Box minimum"))
              .unit("mm")
              .range(-1e6, 1e6)
              .step(0.1)
              .byDefault({-1e6, -1e6, -1e6})
              .help(QT_TRANSLATE_NOOP("wb::Params", "Lower corner of the box, in the box's frame.")),
          Param::vector3("max")
              .role(ParamRole::BoxMax)
              .label(QT_TRANSLATE_NOOP("wb::Params", "Box maximum"))
              .unit("mm")
              .range(-1e6, 1e6)
              .step(0.1)
              .byDefault({1e6, 1e6, 1e6})
              .help(QT_TRANSLATE_NOOP("wb::Params", "Upper corner of the box, in the box's frame.")),
          Param::matrix4("pose")
              .role(ParamRole::BoxPose)
              .label(QT_TRANSLATE_NOOP("wb::Params", "Box pose"))
              .unit("mm")
              .byDefault(identity4())
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "The box's frame in cloud coordinates (cloud_T_box, 4x4 row-major, rigid).")),
          Param::boolean("negative")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Keep outside"))
              .byDefault(false)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Keep the points outside the box instead of inside.")),
      },
      {{"min", "max"}}};
  return d;
}

// Written by hand rather than with pcl::CropBox: one fused transform-and-test
// loop over the input indices, the same arithmetic CropBox does (bench_stages
// compares the two).
StageResult CropBoxStage::run(const InputPoints& input, const nlohmann::json& params, Progress& progress) const {
  using namespace stage_support;
  const Cloud& cloud = input.cloud();
  requirePoints(input, "crop_box", 1);
  const Eigen::Vector3d lo = vec3(params["min"]), hi = vec3(params["max"]);
  const Eigen::Matrix4d cloud_T_box = mat4(params["pose"]);
  const Eigen::Matrix3d R = cloud_T_box.topLeftCorner<3, 3>();
  const double orthogonality = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality > 1e-4 || R.determinant() < 0)
    throwInput(cloud.source,
               "crop_box: key 'pose' is not a rigid transform (its rotation part must be orthonormal with "
               "determinant +1; |R^T R - I| = " +
                   formatNumber(orthogonality) + ", det = " + formatNumber(R.determinant()) + ")");
  // box_T_cloud = inverse(cloud_T_box), in float for the per-point loop.
  const Eigen::Matrix3f Rt = R.transpose().cast<float>();
  const Eigen::Vector3f t = (-R.transpose() * cloud_T_box.topRightCorner<3, 1>()).cast<float>();
  const Eigen::Array3f flo = lo.cast<float>().array(), fhi = hi.cast<float>().array();
  const bool negative = params["negative"].get<bool>();

  StageResult r;
  const std::size_t n = input.size();
  r.kept.reserve(n);
  const auto& pts = *cloud.points;
  for (std::size_t k = 0; k < n; ++k) {
    if ((k % kCheckEvery) == 0) {
      progress.checkCancelled();
      progress.setProgress(double(k) / double(n));
    }
    const int i = input[k];
    const Eigen::Array3f q = (Rt * pts[i].getVector3fMap() + t).array();
    const bool inside = (q >= flo).all() && (q <= fhi).all();
    if (inside != negative) r.kept.push_back(i);
  }
  r.diagnostics = {{"removed", n - r.kept.size()}};
  return r;
}

}  // namespace wb
