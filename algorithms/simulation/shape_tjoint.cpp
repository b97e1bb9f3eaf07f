// T-joint with fillet bead(s), after seed 002 (Fig. 11: rib plate on a base
// plate, the welding angle between them, the leg height h along the rib and
// the leg width b along the base, both measured from the root line).
#include <cmath>

#include "algorithms/core/error.h"
#include "algorithms/simulation/sim_shapes.h"

namespace wb::sim {

std::vector<ParamDecl> tjointParams() {
  return {
      Param::real("weld_length_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Weld length"))
          .unit("mm")
          .range(10, 2000)
          .step(10)
          .byDefault(150)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Length of the plates and of the weld along the joint.")),
      Param::real("base_width_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Base plate width"))
          .unit("mm")
          .range(10, 2000)
          .step(5)
          .byDefault(120)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Width of the base plate across the joint (the rib stands in its "
                                  "middle).")),
      Param::real("base_thickness_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Base plate thickness"))
          .unit("mm")
          .range(0.5, 200)
          .step(0.5)
          .byDefault(8)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Thickness of the base plate.")),
      Param::real("rib_height_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Rib plate height"))
          .unit("mm")
          .range(2, 1000)
          .step(5)
          .byDefault(60)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Height of the rib plate above the base, along the rib.")),
      Param::real("rib_thickness_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Rib plate thickness"))
          .unit("mm")
          .range(0.5, 200)
          .step(0.5)
          .byDefault(8)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Thickness of the rib plate.")),
      Param::real("angle_deg")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Welding angle"))
          .unit("deg")
          .range(60, 120)
          .step(0.5)
          .byDefault(90)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Angle between the rib and the base on the weld side (90 = square joint).")),
      Param::real("leg_height_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Leg height"))
          .unit("mm")
          .range(0.2, 100)
          .step(0.1)
          .byDefault(6)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Leg height h at the start of the weld: root line to the toe on the rib, along "
                                  "the rib.")),
      Param::real("leg_width_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Leg width"))
          .unit("mm")
          .range(0.2, 100)
          .step(0.1)
          .byDefault(6)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Leg width b at the start of the weld: root line to the toe on the base, along "
                                  "the base.")),
      Param::real("leg_height_end_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Leg height at the end"))
          .unit("mm")
          .range(0, 100)
          .step(0.1)
          .byDefault(0)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Leg height at the end of the weld, varying linearly from the start; 0 = same as "
                                  "at the start.")),
      Param::real("leg_width_end_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Leg width at the end"))
          .unit("mm")
          .range(0, 100)
          .step(0.1)
          .byDefault(0)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Leg width at the end of the weld, varying linearly from the start; 0 = same as at "
                                  "the start.")),
      Param::real("convexity_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Convexity"))
          .unit("mm")
          .range(-20, 20)
          .step(0.1)
          .byDefault(0.5)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "How far the bead's circular arc through the two toes bulges out beyond their "
                                  "straight line at its middle; negative = concave.")),
      Param::integer("clamps")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Clamps"))
          .range(0, 10)
          .byDefault(0)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Clamp pads (20 mm along the weld, 25 mm across, 15 mm high) pressing the base "
                                  "plate's edge on the weld side, spread evenly along the weld.")),
      Param::integer("spatter")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Spatter"))
          .range(0, 2000)
          .byDefault(0)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Weld spatter: this many half-buried balls (0.2-0.8 mm radius) on the base plate "
                                  "and the rib beside the bead, at least 2 mm beyond its toes.")),
      Param::integer("tacks")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Tack welds"))
          .range(0, 20)
          .byDefault(0)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Tack welds holding the rib on its far side: this many short fillets (10 mm "
                                  "long, 3 mm legs) spread along the joint.")),
      Param::boolean("second_part")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Second part"))
          .byDefault(false)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Another plate in view, 10 mm beside the base plate's far edge: as long as the "
                                  "weld, 60 mm wide and 6 mm thicker, on the same table.")),
      Param::boolean("both_sides")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Beads on both sides"))
          .byDefault(false)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Weld the far side of the rib too (with the same legs).")),
  };
}

ShapeBuild buildTJoint(const nlohmann::json& p, std::mt19937_64& rng, const std::string& source) {
  const double L = p["weld_length_mm"].get<double>();
  const double W = p["base_width_mm"].get<double>();
  const double tb = p["base_thickness_mm"].get<double>();
  const double hr = p["rib_height_mm"].get<double>();
  const double tr = p["rib_thickness_mm"].get<double>();
  const double angle_deg = p["angle_deg"].get<double>();
  const double a = angle_deg * M_PI / 180;
  const double h0 = p["leg_height_mm"].get<double>();
  const double b0 = p["leg_width_mm"].get<double>();
  const double h1 = p["leg_height_end_mm"].get<double>() > 0 ? p["leg_height_end_mm"].get<double>() : h0;
  const double b1 = p["leg_width_end_mm"].get<double>() > 0 ? p["leg_width_end_mm"].get<double>() : b0;
  const double conv = p["convexity_mm"].get<double>();
  const bool both = p["both_sides"].get<bool>();
  const double table_gap = p["table_gap_mm"].get<double>();
  const int clamps = p["clamps"].get<int>();
  const int spatter = p["spatter"].get<int>();
  const int tacks = p["tacks"].get<int>();
  const bool second_part = p["second_part"].get<bool>();

  const double ca = std::cos(a), sa = std::sin(a);
  const Vector3d u_rib(ca, 0, sa);     // up the rib face from the root line
  const Vector3d n_rib(sa, 0, -ca);    // rib face normal, towards the weld side
  const double x_far_root = -tr / sa;  // far face of the rib meets the base top here
  const double x_mid = 0.5 * x_far_root;
  const double base_lo = x_mid - 0.5 * W, base_hi = x_mid + 0.5 * W;

  // Plausibility: the bead must sit on the plates, and the arc must be a bead.
  const double hmax = std::max(h0, h1), bmax = std::max(b0, b1);
  if (hmax >= hr - 0.5)
    badCombination(source, "leg height " + formatNumber(hmax) +
                               " mm must be below rib_height_mm = " + formatNumber(hr) + " minus 0.5 mm");
  if (bmax + std::max(0.0, hmax * ca) >= base_hi - 0.5)
    badCombination(source, "leg width " + formatNumber(bmax) + " mm does not fit on the base plate: base_width_mm = " +
                               formatNumber(W) + " leaves " + formatNumber(base_hi) + " mm beside the rib");
  if (both && bmax - std::min(0.0, hmax * ca) >= x_far_root - base_lo - 0.5)
    badCombination(source, "leg width " + formatNumber(bmax) + " mm does not fit on the far side of the base plate");
  // Clamp pads overhang the weld side's edge by 5 mm and reach 20 mm onto the plate.
  const double clamp_lo = base_hi - 20, clamp_len = 20;
  if (clamps > 0 && clamp_lo < bmax + std::max(0.0, hmax * ca) + 5)
    badCombination(source, "clamps need 5 mm of base plate between the bead's toe and the clamp pads, which reach " +
                               formatNumber(20.0) + " mm onto the plate: base_width_mm = " + formatNumber(W) +
                               " is too narrow");
  if (clamps * clamp_len > L)
    badCombination(source, std::to_string(clamps) + " clamps of " + formatNumber(clamp_len) +
                               " mm do not fit along a weld of " + formatNumber(L) + " mm");
  if (tacks > 0 && both)
    badCombination(source, "tack welds sit on the rib's far side, which both_sides welds: choose one");
  if (tacks * 10.0 > L)
    badCombination(
        source, std::to_string(tacks) + " tack welds of 10 mm do not fit along a weld of " + formatNumber(L) + " mm");
  if (tacks > 0 && 3.5 >= x_far_root - base_lo)
    badCombination(source, "tack welds need 3.5 mm of base plate beyond the rib's far face");
  if (spatter > 0 && (base_hi - 2 - 0.8 < bmax + std::max(0.0, hmax * ca) + 2 || hr - 2 - 0.8 < hmax + 2))
    badCombination(source, "no room for spatter beyond the toes on the plates");
  for (double s : {0.0, L}) {
    const double h = s == 0 ? h0 : h1, b = s == 0 ? b0 : b1;
    const double chord = std::sqrt(h * h + b * b - 2 * h * b * ca);
    if (std::abs(conv) > 0.25 * chord)
      badCombination(source, "convexity_mm = " + formatNumber(conv) +
                                 " is more than a quarter of the toe-to-toe "
                                 "distance " +
                                 formatNumber(chord) + " mm: that is not a fillet bead");
  }

  ShapeBuild out;
  const int base_label = out.addLabel("base_plate");
  const int rib_label = out.addLabel("rib_plate");
  const int bead_label = out.addLabel("bead");
  const int far_bead_label = both ? out.addLabel("far_bead") : -1;

  out.scene.primitives.push_back(makeBox(base_label, Vector3d(x_mid, 0, -0.5 * tb), Eigen::Matrix3d::Identity(),
                                         Vector3d(0.5 * W, 0.5 * L, 0.5 * tb)));
  auto rib = std::make_unique<ConvexPolyhedron>(rib_label);
  rib->addHalfSpace(n_rib, Vector3d::Zero());
  rib->addHalfSpace(-n_rib, -tr * n_rib);
  rib->addHalfSpace(u_rib, hr * u_rib);
  rib->addHalfSpace(-Vector3d::UnitZ(), Vector3d(0, 0, -0.5 * tb));  // foot inside the base plate
  rib->addHalfSpace(Vector3d::UnitY(), Vector3d(0, 0.5 * L, 0));
  rib->addHalfSpace(-Vector3d::UnitY(), Vector3d(0, -0.5 * L, 0));
  out.scene.primitives.push_back(std::move(rib));

  BeadShape near;
  near.x_root = 0;
  near.side = 1;
  near.angle_rad = a;
  near.y0 = -0.5 * L;
  near.length = L;
  near.h0 = h0;
  near.h1 = h1;
  near.b0 = b0;
  near.b1 = b1;
  near.convexity = conv;
  out.scene.primitives.push_back(std::make_unique<FilletBead>(bead_label, near));
  if (both) {
    BeadShape far = near;  // mirrored: the far side's angle is the supplement
    far.x_root = x_far_root;
    far.side = -1;
    far.angle_rad = M_PI - a;
    out.scene.primitives.push_back(std::make_unique<FilletBead>(far_bead_label, far));
  }

  // Tack welds: short far-side fillets (the far side's angle is the supplement).
  const int tack_label = tacks > 0 ? out.addLabel("tack") : -1;
  for (int k = 0; k < tacks; ++k) {
    BeadShape tack = near;
    tack.x_root = x_far_root;
    tack.side = -1;
    tack.angle_rad = M_PI - a;
    tack.y0 = -0.5 * L + L * (k + 0.5) / tacks - 5;
    tack.length = 10;
    tack.h0 = tack.h1 = tack.b0 = tack.b1 = 3;
    tack.convexity = 0.3;
    out.scene.primitives.push_back(std::make_unique<FilletBead>(tack_label, tack));
  }
  // A second part: a thicker plate beside the base plate, on the same table.
  if (second_part) {
    const int part_label = out.addLabel("second_part");
    const double t2 = tb + 6;
    out.scene.primitives.push_back(makeBox(part_label, Vector3d(base_lo - 10 - 30, 0, -tb - table_gap + 0.5 * t2),
                                           Eigen::Matrix3d::Identity(), Vector3d(30, 0.5 * L, 0.5 * t2)));
  }

  const int clamp_label = clamps > 0 ? out.addLabel("clamp") : -1;
  for (int k = 0; k < clamps; ++k) {
    const double yc = -0.5 * L + L * (k + 0.5) / clamps;
    out.scene.primitives.push_back(makeBox(clamp_label, Vector3d(clamp_lo + 12.5, yc, 7.5), Eigen::Matrix3d::Identity(),
                                           Vector3d(12.5, 0.5 * clamp_len, 7.5)));
  }
  // Spatter: balls centred on the plates' surfaces (half buried), on the weld
  // side, from 2 mm beyond the toes to 2 mm short of the plates' far edges
  // (and of the clamps), half on the base and half on the rib.
  const int spatter_label = spatter > 0 ? out.addLabel("spatter") : -1;
  for (int k = 0; k < spatter; ++k) {
    const double r = uniform(rng, 0.2, 0.8);
    const double y = uniform(rng, -0.5 * L + 2, 0.5 * L - 2);
    Vector3d c;
    if (k % 2 == 0) {
      const double x_hi = clamps > 0 ? clamp_lo - 2 : base_hi - 2;
      c = Vector3d(uniform(rng, bmax + std::max(0.0, hmax * ca) + 2, x_hi - r), y, 0);
    } else {
      c = uniform(rng, hmax + 2, hr - 2 - r) * u_rib + Vector3d(0, y, 0);
    }
    out.scene.primitives.push_back(std::make_unique<Sphere>(spatter_label, c, r));
  }

  out.target = Vector3d(0.5 * b0 * 1.0, 0, 0) + 0.5 * h0 * u_rib;
  out.fov_width = L + 30;
  out.fov_height = std::min(W, 2 * hr) + 40;
  out.table_z = -tb - table_gap;
  const double reach = std::max(base_hi, -base_lo + (second_part ? 70 : 0));
  out.radius = std::sqrt(std::pow(reach + 10, 2) + 0.25 * L * L + std::pow(hr + tb, 2));

  out.truth = [=](const ScanFrame& f) {
    nlohmann::json t;
    auto throatAt = [&](double h, double b) {
      const double chord = std::sqrt(h * h + b * b - 2 * h * b * ca);
      return h * b * sa / chord;
    };
    // Means along the weld: legs are linear (exact), the throat is not
    // (Simpson on 2000 intervals, far below any measurement's resolution).
    const int n_int = 2000;
    double throat_sum = 0;
    for (int k = 0; k <= n_int; ++k) {
      const double f_s = double(k) / n_int;
      const double w = (k == 0 || k == n_int) ? 1 : (k % 2 ? 4 : 2);
      throat_sum += w * throatAt(h0 + (h1 - h0) * f_s, b0 + (b1 - b0) * f_s);
    }
    t["angle_deg"] = angle_deg;
    t["leg_height_mm"] = 0.5 * (h0 + h1);
    t["leg_width_mm"] = 0.5 * (b0 + b1);
    t["throat_mm"] = throat_sum / (3.0 * n_int);
    t["convexity_mm"] = conv;
    t["rib_plane"] = f.jplane(n_rib, Vector3d::Zero());
    t["base_plane"] = f.jplane(Vector3d::UnitZ(), Vector3d::Zero());
    t["rib_far_plane"] = f.jplane(-n_rib, -tr * n_rib);
    t["rib_top_plane"] = f.jplane(u_rib, hr * u_rib);
    t["base_bottom_plane"] = f.jplane(-Vector3d::UnitZ(), Vector3d(0, 0, -tb));
    const Vector3d start(0, -0.5 * L, 0);
    t["joint_line"] = f.jline(start, Vector3d::UnitY());
    t["weld_length_mm"] = L;
    t["both_sides"] = both;
    t["base_thickness_mm"] = tb;
    t["rib_thickness_mm"] = tr;
    t["rib_height_mm"] = hr;
    t["base_width_mm"] = W;
    t["tacks"] = tacks;
    t["second_part"] = second_part;
    nlohmann::json slices = nlohmann::json::array();
    const int n = std::max(1, static_cast<int>(std::lround(L)));
    for (int k = 0; k <= n; ++k) {
      const double s = L * k / n;
      const double h = near.legHeight(s), b = near.legWidth(s);
      const Vector3d root = start + s * Vector3d::UnitY();
      slices.push_back({{"s_mm", s},
                        {"leg_height_mm", h},
                        {"leg_width_mm", b},
                        {"throat_mm", throatAt(h, b)},
                        {"convexity_mm", conv},
                        {"root", f.jpoint(root)},
                        {"toe_rib", f.jpoint(root + h * u_rib)},
                        {"toe_base", f.jpoint(root + b * Vector3d::UnitX())}});
    }
    t["slices"] = std::move(slices);
    return t;
  };
  return out;
}

}  // namespace wb::sim
