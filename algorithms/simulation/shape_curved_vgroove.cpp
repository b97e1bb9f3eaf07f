// A curved V-groove whose width and area vary along it (seed 003 §3.2: curved
// welds, multi-layer multi-bead filling). Part frame: plates' top z = 0, the
// groove along y from -L/2 to L/2, its centre line x = c(y) = A sin(2 pi y / L);
// at y the root gap is g(y), linear from root_gap_mm to root_gap_end_mm, and
// the bevel depth d(y) linear from depth_mm to depth_end_mm (0: constant); the
// bevels rise from the root faces' top (z = -d(y)) at half the opening angle
// from the vertical, so the section in the plane y = const has top width
// g + 2 d tan(a/2) and area d (g + d tan(a/2)) + f g (f the root face at the
// deepest end; the plates are max d + f thick), as the straight vgroove's.
// Plate A is the left one (x < c(y)). The feature points Pt1 (left top edge),
// Pt2 (left bevel / root face), Pt3, Pt4 (right) run along the groove as
// curves; a cutting plane across the groove meets each curve once.
#include <cmath>

#include "algorithms/core/error.h"
#include "algorithms/simulation/sim_shapes.h"

namespace wb::sim {

std::vector<ParamDecl> curvedVGrooveParams() {
  std::vector<ParamDecl> p = vgrooveParams();  // angle, depth, root face and gap, plate width, length
  p.push_back(Param::real("root_gap_end_mm")
                  .label(QT_TRANSLATE_NOOP("wb::Params", "Root gap at the end"))
                  .unit("mm")
                  .range(0, 50)
                  .step(0.5)
                  .byDefault(3)
                  .help(QT_TRANSLATE_NOOP("wb::Params",
                                          "Root gap at the groove's far end; it changes linearly from root_gap_mm, so "
                                          "the width and area vary along the groove.")));
  p.push_back(Param::real("depth_end_mm")
                  .label(QT_TRANSLATE_NOOP("wb::Params", "Groove depth at the end"))
                  .unit("mm")
                  .range(0, 200)
                  .step(0.5)
                  .byDefault(0)
                  .help(QT_TRANSLATE_NOOP("wb::Params",
                                          "Bevel depth at the groove's far end; it changes linearly from depth_mm (0: "
                                          "the same depth all along).")));
  p.push_back(Param::real("curve_amplitude_mm")
                  .label(QT_TRANSLATE_NOOP("wb::Params", "Curve amplitude"))
                  .unit("mm")
                  .range(0, 500)
                  .step(1)
                  .byDefault(10)
                  .help(QT_TRANSLATE_NOOP("wb::Params",
                                          "Sideways amplitude of the groove's centre line (one sine period over its "
                                          "length).")));
  return p;
}

ShapeBuild buildCurvedVGroove(const nlohmann::json& p, std::mt19937_64& /*rng*/, const std::string& source) {
  const double opening_deg = p["opening_angle_deg"].get<double>();
  const double tan_half = std::tan(0.5 * opening_deg * M_PI / 180);
  const double d = p["depth_mm"].get<double>(), f = p["root_face_mm"].get<double>();
  const double g0 = p["root_gap_mm"].get<double>(), g1 = p["root_gap_end_mm"].get<double>();
  const double wp = p["plate_width_mm"].get<double>(), L = p["weld_length_mm"].get<double>();
  const double A = p["curve_amplitude_mm"].get<double>(), table_gap = p["table_gap_mm"].get<double>();
  const double d1 = p["depth_end_mm"].get<double>() > 0 ? p["depth_end_mm"].get<double>() : d;
  const double d_max = std::max(d, d1);
  const double th = d_max + f, bevel_w = d_max * tan_half, g_max = std::max(g0, g1);
  if (wp < bevel_w + 0.5 * g_max + 5)
    badCombination(source, "plate_width_mm = " + formatNumber(wp) + " must exceed the bevel's width " +
                               formatNumber(bevel_w) + " mm and half the root gap by 5 mm");

  ShapeBuild out;
  const int a_label = out.addLabel("left_plate");
  const int b_label = out.addLabel("right_plate");
  out.pixel_classes = {2, 3};
  out.in_weld = [](const Vector3d& q) { return q.z() < -1e-6; };  // inside the groove, below the top surface
  SeamPlateShape shape;
  shape.gap0 = g0;
  shape.gap1 = g1;
  shape.amplitude = A;
  shape.wavelength = L;
  shape.half_length = 0.5 * L;
  shape.outer = A + 0.5 * g_max + wp;
  shape.thickness = th;
  shape.bevel_depth = d;
  shape.bevel_depth_end = d1;
  shape.bevel_tan = tan_half;
  for (int side : {-1, 1}) {
    shape.side = side;
    out.scene.primitives.push_back(std::make_unique<SeamPlate>(side < 0 ? a_label : b_label, shape));
  }
  // The root line; its band is the root gap, so that what is seen through the
  // gap is labelled weld too (the groove's faces are, through in_weld).
  SeamCurve root_seam{"root", {}, 0, {}};
  const int n = static_cast<int>(std::ceil(L / 0.05));
  // Pt1..Pt4 at y, part frame.
  auto feature = [shape, tan_half](int k, double y) {
    const double c = shape.c(y), g = shape.gap(y), dy = shape.depth(y), w = dy * tan_half;
    switch (k) {
      case 1:
        return Vector3d(c - 0.5 * g - w, y, 0);
      case 2:
        return Vector3d(c - 0.5 * g, y, -dy);
      case 3:
        return Vector3d(c + 0.5 * g, y, -dy);
      default:
        return Vector3d(c + 0.5 * g + w, y, 0);
    }
  };
  for (int k = 0; k <= n; ++k) {
    const double y = -0.5 * L + L * k / n;
    root_seam.points.emplace_back(shape.c(y), y, -shape.depth(y));
    root_seam.widths.push_back(shape.gap(y));
  }
  const std::vector<Vector3d> root = root_seam.points;
  out.seams.push_back(std::move(root_seam));
  out.target = Vector3d(0, 0, -0.5 * d);
  out.fov_width = 2 * (A + bevel_w + 0.5 * g_max) + 60;  // across the groove: seen along the image's columns
  out.fov_height = L + 20;
  out.table_z = -th - table_gap;
  out.radius = std::sqrt(std::pow(shape.outer, 2) + 0.25 * L * L + std::pow(th + table_gap, 2)) + 5;

  out.truth = [=](const ScanFrame& fr) {
    nlohmann::json t;
    nlohmann::json jr = nlohmann::json::array();
    for (const auto& q : root) jr.push_back(fr.jpoint(q));
    t["curve"] = std::move(jr);
    nlohmann::json edges = nlohmann::json::object();
    for (int k = 1; k <= 4; ++k) {
      nlohmann::json e = nlohmann::json::array();
      for (int i = 0; i <= n; ++i) e.push_back(fr.jpoint(feature(k, -0.5 * L + L * i / n)));
      edges["Pt" + std::to_string(k)] = std::move(e);
    }
    t["edges"] = std::move(edges);
    nlohmann::json sections = nlohmann::json::array();
    for (double y = -0.5 * L; y <= 0.5 * L + 1e-9; y += 2) {
      const double g = shape.gap(y), dy = shape.depth(y), w = dy * tan_half;
      nlohmann::json sec = {{"y_mm", y},
                            {"centre", fr.jpoint(Vector3d(shape.c(y), y, 0))},
                            {"root_gap_mm", g},
                            {"depth_mm", dy},
                            {"top_width_mm", g + 2 * w},
                            {"area_mm2", dy * (g + w) + (th - dy) * g}};
      for (int k = 1; k <= 4; ++k) sec["Pt" + std::to_string(k)] = fr.jpoint(feature(k, y));
      sections.push_back(std::move(sec));
    }
    t["sections"] = std::move(sections);
    t["opening_angle_deg"] = opening_deg;
    t["depth_mm"] = d;
    t["depth_end_mm"] = d1;
    t["root_face_mm"] = f;
    t["root_gap_mm"] = g0;
    t["root_gap_end_mm"] = g1;
    t["curve_amplitude_mm"] = A;
    t["plate_thickness_mm"] = th;
    t["weld_length_mm"] = L;
    t["top_plane"] = fr.jplane(Vector3d::UnitZ(), Vector3d::Zero());
    return t;
  };
  return out;
}

}  // namespace wb::sim
