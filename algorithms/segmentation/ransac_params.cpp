#include "algorithms/segmentation/ransac_params.h"

namespace wb {

namespace {
OptionsDecl<RansacParams> ransacOptions(double distanceDefaultMm) {
  OptionsDecl<RansacParams> o;
  o.bind(&RansacParams::distance_mm,
         Param::real("distance_mm")
             .role(ParamRole::InlierThreshold)
             .label(QT_TRANSLATE_NOOP("wb::Params", "Distance threshold"))
             .unit("mm")
             .range(0, 1000, Bound::Exclusive)
             .logScale(0.01, 100)  // scanner noise of hundredths of a millimetre up to a bar's width
             .byDefault(distanceDefaultMm)
             .help(QT_TRANSLATE_NOOP("wb::Params", "Points this close to the model are its inliers.")))
      .bind(&RansacParams::max_iterations,
            Param::integer("max_iterations")
                .label(QT_TRANSLATE_NOOP("wb::Params", "Maximum iterations"))
                .range(1, 1e7)
                .step(100)
                .help(QT_TRANSLATE_NOOP("wb::Params",
                                        "Upper limit on the hypotheses drawn per model (fewer when the model is "
                                        "clear).")))
      .bind(
          &RansacParams::keep,
          Param::choice("keep", {"inliers", "outliers"})
              .label(QT_TRANSLATE_NOOP("wb::Params", "Keep"))
              .help(QT_TRANSLATE_NOOP("wb::Params", "inliers: keep the models' points; outliers: remove the models.")))
      .bind(&RansacParams::max_models, Param::integer("max_models")
                                           .label(QT_TRANSLATE_NOOP("wb::Params", "Models"))
                                           .range(1, 100)
                                           .help(QT_TRANSLATE_NOOP("wb::Params",
                                                                   "How many models to extract one after another, "
                                                                   "each from the points the earlier ones left; each "
                                                                   "gets its own id.")))
      .bind(&RansacParams::min_inliers,
            Param::integer("min_inliers")
                .label(QT_TRANSLATE_NOOP("wb::Params", "Minimum inliers"))
                .range(1, 1e9)
                .step(10)
                .help(QT_TRANSLATE_NOOP("wb::Params", "A second or later model with fewer inliers ends the search.")))
      .bind(&RansacParams::seed,
            Param::integer("seed")
                .label(QT_TRANSLATE_NOOP("wb::Params", "Random seed"))
                .range(0, 2147483647)
                .help(QT_TRANSLATE_NOOP("wb::Params",
                                        "Seed of the random sampling; the same seed gives the same model.")));
  return o;
}
}  // namespace

std::vector<ParamDecl> ransacParams(double distanceDefaultMm) { return ransacOptions(distanceDefaultMm).params(); }

RansacParams readRansacParams(const nlohmann::json& validated) {
  static const OptionsDecl<RansacParams> reader = ransacOptions(1.0);  // the setters; defaults do not matter here
  return reader.read(validated);
}

}  // namespace wb
