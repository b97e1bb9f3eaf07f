// Two plates with a V-groove between them (seed 003 §2.2.2: opening angle
// 45 +- 5 deg, depth 8-12 mm, groove points Pt1-Pt4). Each plate is convex:
// its bevel from the top edge down to the root face, then the vertical root
// face down to the plate bottom.
#include <cmath>

#include "algorithms/core/error.h"
#include "algorithms/simulation/sim_shapes.h"

namespace wb::sim {

std::vector<ParamDecl> vgrooveParams() {
  return {
      Param::real("opening_angle_deg")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Opening angle"))
          .unit("deg")
          .range(5, 150)
          .step(1)
          .byDefault(45)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Included angle between the two bevels.")),
      Param::real("depth_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Groove depth"))
          .unit("mm")
          .range(0.5, 200)
          .step(0.5)
          .byDefault(10)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Depth of the bevels, from the plate top to the root faces.")),
      Param::real("root_face_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Root face"))
          .unit("mm")
          .range(0, 100)
          .step(0.5)
          .byDefault(2)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Height of the vertical root faces below the bevels (plate thickness = depth + root "
                                  "face).")),
      Param::real("root_gap_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Root gap"))
          .unit("mm")
          .range(0, 50)
          .step(0.5)
          .byDefault(1)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Gap between the two root faces.")),
      Param::real("plate_width_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Plate width"))
          .unit("mm")
          .range(5, 2000)
          .step(5)
          .byDefault(60)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Width of each plate, from its root face outwards.")),
      Param::real("weld_length_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Weld length"))
          .unit("mm")
          .range(10, 2000)
          .step(10)
          .byDefault(150)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Length of the plates along the groove.")),
  };
}

ShapeBuild buildVGroove(const nlohmann::json& p, std::mt19937_64& /*rng*/, const std::string& source) {
  const double opening_deg = p["opening_angle_deg"].get<double>();
  const double half = 0.5 * opening_deg * M_PI / 180;
  const double d = p["depth_mm"].get<double>(), f = p["root_face_mm"].get<double>();
  const double g = p["root_gap_mm"].get<double>(), wp = p["plate_width_mm"].get<double>();
  const double L = p["weld_length_mm"].get<double>();
  const double table_gap = p["table_gap_mm"].get<double>();
  const double th = d + f;
  const double bevel_w = d * std::tan(half);
  if (wp < bevel_w + 5)
    badCombination(source, "plate_width_mm = " + formatNumber(wp) + " must exceed the bevel's width " +
                               formatNumber(bevel_w) + " mm by 5 mm");

  // Cross-section corners (x, z) at y; left = -x.
  auto corner = [=](int k, double y) {
    switch (k) {
      case 1:
        return Vector3d(-0.5 * g - bevel_w, y, 0);
      case 2:
        return Vector3d(-0.5 * g, y, -d);
      case 3:
        return Vector3d(0.5 * g, y, -d);
      default:
        return Vector3d(0.5 * g + bevel_w, y, 0);
    }
  };
  // Bevel normals out of the material, into the groove.
  const Vector3d n_left(std::cos(half), 0, std::sin(half)), n_right(-std::cos(half), 0, std::sin(half));

  ShapeBuild out;
  const int left_label = out.addLabel("left_plate");
  const int right_label = out.addLabel("right_plate");
  for (int side : {-1, 1}) {
    auto plate = std::make_unique<ConvexPolyhedron>(side < 0 ? left_label : right_label);
    plate->addHalfSpace(side < 0 ? n_left : n_right, corner(side < 0 ? 2 : 3, 0));
    plate->addHalfSpace(Vector3d(-side, 0, 0), Vector3d(side * 0.5 * g, 0, 0));  // root face
    plate->addHalfSpace(Vector3d(side, 0, 0), Vector3d(side * (0.5 * g + wp), 0, 0));
    plate->addHalfSpace(Vector3d::UnitZ(), Vector3d::Zero());
    plate->addHalfSpace(-Vector3d::UnitZ(), Vector3d(0, 0, -th));
    plate->addHalfSpace(Vector3d::UnitY(), Vector3d(0, 0.5 * L, 0));
    plate->addHalfSpace(-Vector3d::UnitY(), Vector3d(0, -0.5 * L, 0));
    out.scene.primitives.push_back(std::move(plate));
  }
  out.target = Vector3d(0, 0, -0.5 * d);
  out.fov_width = L + 20;
  out.fov_height = std::min(g + 2 * wp, 2 * bevel_w + g + 80) + 20;
  out.table_z = -th - table_gap;
  out.radius = std::sqrt(std::pow(0.5 * g + wp, 2) + 0.25 * L * L + std::pow(th + table_gap, 2)) + 5;

  out.truth = [=](const ScanFrame& fr) {
    nlohmann::json t;
    t["opening_angle_deg"] = opening_deg;
    t["depth_mm"] = d;
    t["root_gap_mm"] = g;
    t["root_face_mm"] = f;
    t["plate_thickness_mm"] = th;
    t["weld_length_mm"] = L;
    t["groove_area_mm2"] = d * (g + bevel_w) + f * g;
    t["side_planes"] = {fr.jplane(n_left, corner(2, 0)), fr.jplane(n_right, corner(3, 0))};
    t["top_plane"] = fr.jplane(Vector3d::UnitZ(), Vector3d::Zero());
    t["root_line"] = fr.jline(Vector3d(0, -0.5 * L, -d), Vector3d::UnitY());
    t["groove_direction"] = fr.jdir(Vector3d::UnitY());
    t["corner_points"] = {{"Pt1", fr.jpoint(corner(1, 0))},
                          {"Pt2", fr.jpoint(corner(2, 0))},
                          {"Pt3", fr.jpoint(corner(3, 0))},
                          {"Pt4", fr.jpoint(corner(4, 0))}};
    return t;
  };
  return out;
}

}  // namespace wb::sim
