// Narrow butt seams (seed 004 §4.1): two coplanar plates whose edges leave a
// gap of a few tenths of a millimetre along a straight or an S-shaped line.
// Part frame: the plates' top surface is z = 0, their bottom z = -thickness;
// the seam runs along y from -L/2 to L/2 and its centre line is
// x = s(y) = A sin(2 pi y / L) (A = 0 for the straight seam; one full period
// over the length makes the S). Plate A is the left one (x < s(y)), plate B
// the right one. The gap shows as a dark line in the image; in the cloud it
// is a few rays that fall through to the gap walls or the table. The camera
// looks from above with the seam along the image's columns (camera x = part
// -x, camera y = part y).
#include <cmath>

#include "algorithms/core/error.h"
#include "algorithms/simulation/sim_shapes.h"

namespace wb::sim {

std::vector<ParamDecl> narrowSeamParams() {
  return {
      Param::text("path")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Seam path"))
          .byDefault("straight")
          .help(QT_TRANSLATE_NOOP("wb::Params", "straight or s_curve (one sine period over the seam's length).")),
      Param::real("gap_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Gap"))
          .unit("mm")
          .range(0, 5)
          .step(0.05)
          .byDefault(0.3)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Width of the gap between the two plates' edges.")),
      Param::real("s_amplitude_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "S amplitude"))
          .unit("mm")
          .range(0, 500)
          .step(1)
          .byDefault(12)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Sideways amplitude of the S-shaped seam.")),
      Param::real("seam_length_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Seam length"))
          .unit("mm")
          .range(10, 2000)
          .step(10)
          .byDefault(150)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Length of the plates along the seam.")),
      Param::real("plate_width_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Plate width"))
          .unit("mm")
          .range(5, 2000)
          .step(5)
          .byDefault(60)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Width of each plate, from the seam outwards.")),
      Param::real("plate_thickness_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Plate thickness"))
          .unit("mm")
          .range(0.5, 100)
          .step(0.5)
          .byDefault(4)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Thickness of both plates.")),
  };
}

ShapeBuild buildNarrowSeam(const nlohmann::json& p, std::mt19937_64& rng, const std::string& source) {
  const std::string path = p["path"].get<std::string>();
  if (path != "straight" && path != "s_curve")
    badCombination(source, "path = '" + path + "': expected straight or s_curve");
  const double gap = p["gap_mm"].get<double>();
  const double A = path == "s_curve" ? p["s_amplitude_mm"].get<double>() : 0.0;
  const double L = p["seam_length_mm"].get<double>(), wp = p["plate_width_mm"].get<double>();
  const double th = p["plate_thickness_mm"].get<double>(), table_gap = p["table_gap_mm"].get<double>();
  if (A + 0.5 * gap + 5 > wp)
    badCombination(source,
                   "plate_width_mm = " + formatNumber(wp) + " must exceed s_amplitude_mm + half the gap by 5 mm");

  ShapeBuild out;
  const int a_label = out.addLabel("plate_a");
  const int b_label = out.addLabel("plate_b");
  out.pixel_classes = {2, 3};
  SeamPlateShape shape;
  shape.gap0 = shape.gap1 = gap;
  shape.amplitude = A;
  shape.wavelength = L;
  shape.half_length = 0.5 * L;
  shape.outer = wp;
  shape.thickness = th;
  for (int side : {-1, 1}) {
    shape.side = side;
    out.scene.primitives.push_back(std::make_unique<SeamPlate>(side < 0 ? a_label : b_label, shape));
  }
  // The centre line on the top surface, every 0.05 mm of y. The cut edges are
  // broken by about 0.1 mm each, unevenly (three slow waves drawn from the
  // seed), so the line looks a little wider than the gap and not equally so
  // everywhere.
  SeamCurve seam{"seam", {}, gap + 2 * 0.1, {}};
  double period[3], phase[3];
  for (int k = 0; k < 3; ++k) {
    period[k] = uniform(rng, 8, 40);
    phase[k] = uniform(rng, 0, 2 * M_PI);
  }
  const int n = static_cast<int>(std::ceil(L / 0.05));
  for (int k = 0; k <= n; ++k) {
    const double y = -0.5 * L + L * k / n;
    double wave = 0;
    for (int j = 0; j < 3; ++j) wave += std::sin(2 * M_PI * y / period[j] + phase[j]) / 3;
    seam.points.emplace_back(shape.c(y), y, 0);
    seam.widths.push_back(gap + 2 * 0.1 * (1 + 0.6 * wave));
  }
  const std::vector<Vector3d> line = seam.points;
  out.seams.push_back(std::move(seam));
  out.target = Vector3d(0, 0, 0);
  // Seen with the seam along the image's columns (view azimuth 90 deg), so that
  // a stereo pair's baseline crosses it, as seed 004's rig does.
  out.fov_width = std::min(2 * wp, 2 * A + 80) + 20;
  out.fov_height = L + 20;
  out.table_z = -th - table_gap;
  out.radius = std::sqrt(wp * wp + 0.25 * L * L + std::pow(th + table_gap, 2)) + 5;

  out.truth = [=](const ScanFrame& f) {
    nlohmann::json t;
    nlohmann::json jl = nlohmann::json::array();
    for (const auto& q : line) jl.push_back(f.jpoint(q));
    t["curve"] = std::move(jl);
    t["path"] = path;
    t["gap_mm"] = gap;
    t["s_amplitude_mm"] = A;
    t["seam_length_mm"] = L;
    t["plate_thickness_mm"] = th;
    t["top_plane"] = f.jplane(Vector3d::UnitZ(), Vector3d::Zero());
    return t;
  };
  return out;
}

}  // namespace wb::sim
