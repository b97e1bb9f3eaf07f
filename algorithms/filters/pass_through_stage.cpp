#include "algorithms/filters/pass_through_stage.h"

#include "algorithms/filters/stage_support.h"

namespace wb {

const StageDecl& PassThroughStage::decl() const {
  static const StageDecl d{
      "pass_through",
      QT_TRANSLATE_NOOP("wb::Params", "Pass-through"),
      QT_TRANSLATE_NOOP("wb::Params", "Keeps the points whose field value lies between the limits."),
      {
          Param::text("field")
              .role(ParamRole::RangeField)
              .label(QT_TRANSLATE_NOOP("wb::Params", "Field"))
              .byDefault("z")
              .help(QT_TRANSLATE_NOOP(
                  "wb::Params", "The field to cut: x, y, z, intensity, r, g, b, normal_x/y/z, label or distance.")),
          Param::real("min")
              .role(ParamRole::RangeMin)
              .unitFrom("field")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Minimum"))
              .unit("mm")
              .range(-1e6, 1e6)
              .step(0.1)
              .byDefault(-1e6)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Lower limit (inclusive), in the field's unit.")),
          Param::real("max")
              .role(ParamRole::RangeMax)
              .unitFrom("field")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Maximum"))
              .unit("mm")
              .range(-1e6, 1e6)
              .step(0.1)
              .byDefault(1e6)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Upper limit (inclusive), in the field's unit.")),
          Param::boolean("negative")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Keep outside"))
              .byDefault(false)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Keep the points outside the limits instead of inside.")),
      },
      {{"min", "max"}}};
  return d;
}

// Written by hand rather than with pcl::PassThrough: our intensity, colour and
// normal fields live beside the PointXYZ cloud, where PassThrough<PointXYZ>
// cannot see them, and a single index loop is what PassThrough does anyway
// (bench_stages compares the two).
StageResult PassThroughStage::run(const InputPoints& input, const nlohmann::json& params, Progress& progress) const {
  const Cloud& cloud = input.cloud();
  stage_support::requirePoints(input, "pass_through", 1);
  const std::string field = params["field"].get<std::string>();
  if (!cloud.hasField(field)) {
    std::string known;
    for (const auto& f : cloud.fieldNames()) known += (known.empty() ? "" : ", ") + f;
    throwInput(cloud.source, "pass_through: the cloud has no field '" + field + "' (it has " + known + ")");
  }
  const double lo = params["min"].get<double>();
  const double hi = params["max"].get<double>();
  const bool negative = params["negative"].get<bool>();
  const float flo = static_cast<float>(lo), fhi = static_cast<float>(hi);

  StageResult r;
  const std::size_t n = input.size();
  r.kept.reserve(n);
  auto keepIf = [&](auto value) {
    for (std::size_t k = 0; k < n; ++k) {
      if ((k & 0xfffff) == 0) {
        progress.checkCancelled();
        progress.setProgress(double(k) / double(n));
      }
      const int i = input[k];
      const float v = value(i);
      const bool inside = v >= flo && v <= fhi;
      if (inside != negative) r.kept.push_back(i);
    }
  };
  const auto& pts = *cloud.points;
  if (field == "x")
    keepIf([&](int i) { return pts[i].x; });
  else if (field == "y")
    keepIf([&](int i) { return pts[i].y; });
  else if (field == "z")
    keepIf([&](int i) { return pts[i].z; });
  else
    keepIf([&](int i) { return cloud.field(field, std::size_t(i)); });
  r.diagnostics = {{"removed", n - r.kept.size()}};
  return r;
}

}  // namespace wb
