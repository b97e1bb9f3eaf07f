// Cone calibration blocks (seed 003 §3.1, Fig. 26): cylinders standing on
// the table whose top face is a concave cone; the apexes PA, PB, PC define the
// user frame. The cone surface is PV.u = |PV| cos(half angle) (Eq. 7).
#include <algorithm>
#include <cmath>

#include "algorithms/core/error.h"
#include "algorithms/simulation/sim_shapes.h"

namespace wb::sim {

std::vector<ParamDecl> conesParams() {
  return {
      Param::integer("count")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Blocks"))
          .range(3, 12)
          .byDefault(3)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Number of cone blocks.")),
      Param::real("block_radius_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Block radius"))
          .unit("mm")
          .range(2, 200)
          .step(1)
          .byDefault(20)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Radius of the cylindrical blocks.")),
      Param::real("block_height_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Block height"))
          .unit("mm")
          .range(2, 500)
          .step(1)
          .byDefault(30)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Height of the blocks (bottom to the top face).")),
      Param::real("half_angle_deg")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Cone half-angle"))
          .unit("deg")
          .range(10, 80)
          .step(1)
          .byDefault(45)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Half of the cone's apex angle.")),
      Param::real("cone_depth_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Cone depth"))
          .unit("mm")
          .range(0.5, 500)
          .step(1)
          .byDefault(12)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Depth of the apex below the top face.")),
      Param::real("area_width_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Area width"))
          .unit("mm")
          .range(20, 5000)
          .step(10)
          .byDefault(300)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Size along x of the area the seed places the blocks in.")),
      Param::real("area_depth_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Area depth"))
          .unit("mm")
          .range(20, 5000)
          .step(10)
          .byDefault(200)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Size along y of the area the seed places the blocks in.")),
      Param::text("positions")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Block positions"))
          .unit("mm")
          .byDefault("")
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Block centres as x,y pairs separated by ';' (e.g. '0,0;120,10;40,90'); empty = "
                                  "chosen from the seed in the area, forming a scalene triangle.")),
  };
}

namespace {

double triangleArea(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d u = b - a, v = c - a;
  return 0.5 * (u.x() * v.y() - u.y() * v.x());
}

}  // namespace

ShapeBuild buildCones(const nlohmann::json& p, std::mt19937_64& rng, const std::string& source) {
  const int count = p["count"].get<int>();
  const double R = p["block_radius_mm"].get<double>();
  const double H = p["block_height_mm"].get<double>();
  const double half_angle_deg = p["half_angle_deg"].get<double>();
  const double half = half_angle_deg * M_PI / 180;
  const double depth = p["cone_depth_mm"].get<double>();
  const double aw = p["area_width_mm"].get<double>(), ad = p["area_depth_mm"].get<double>();
  const double table_gap = p["table_gap_mm"].get<double>();
  if (depth >= H - 0.5)
    badCombination(source, "cone_depth_mm = " + formatNumber(depth) +
                               " must be at least 0.5 mm less than "
                               "block_height_mm = " +
                               formatNumber(H));
  const double r_open = depth * std::tan(half);
  if (r_open > R)
    badCombination(source, "the cone's opening radius cone_depth_mm * tan(half_angle_deg) = " + formatNumber(r_open) +
                               " mm is larger than block_radius_mm = " + formatNumber(R));

  std::vector<Eigen::Vector2d> c(count);
  const std::string text = p["positions"].get<std::string>();
  if (!text.empty()) {
    std::size_t start = 0;
    std::vector<Eigen::Vector2d> given;
    while (start <= text.size()) {
      const std::size_t end = std::min(text.find(';', start), text.size());
      const auto xy = parseNumberList(text.substr(start, end - start), source, "positions");
      if (xy.size() != 2)
        badCombination(source, "positions: block " + std::to_string(given.size() + 1) + " has " +
                                   std::to_string(xy.size()) + " numbers, expected x,y");
      given.emplace_back(xy[0], xy[1]);
      start = end + 1;
    }
    if (static_cast<int>(given.size()) != count)
      badCombination(
          source, "positions lists " + std::to_string(given.size()) + " blocks but count = " + std::to_string(count));
    c = given;
    for (int i = 0; i < count; ++i)
      for (int j = 0; j < i; ++j)
        if ((c[i] - c[j]).norm() < 2 * R + 1)
          badCombination(source, "positions: blocks " + std::to_string(j + 1) + " and " + std::to_string(i + 1) +
                                     " overlap (centres closer than the block diameter plus 1 mm)");
    if (std::abs(triangleArea(c[0], c[1], c[2])) < 0.05 * (c[1] - c[0]).squaredNorm())
      badCombination(source, "positions: the first three blocks are nearly in a line");
  } else {
    // Rejection sampling: apart by a diameter plus 15 mm, the first three a
    // fat triangle whose sides differ by 10 mm or more (matchable by shape).
    const double xm = 0.5 * aw - R - 5, ym = 0.5 * ad - R - 5;
    if (xm <= 0 || ym <= 0) badCombination(source, "the area is too small for blocks of this radius");
    bool ok = false;
    for (int attempt = 0; attempt < 100000 && !ok; ++attempt) {
      for (auto& q : c) q = Eigen::Vector2d(uniform(rng, -xm, xm), uniform(rng, -ym, ym));
      ok = true;
      for (int i = 0; i < count && ok; ++i)
        for (int j = 0; j < i && ok; ++j) ok = (c[i] - c[j]).norm() >= 2 * R + 15;
      if (!ok) continue;
      const double s0 = (c[1] - c[0]).norm(), s1 = (c[2] - c[1]).norm(), s2 = (c[0] - c[2]).norm();
      ok = std::abs(triangleArea(c[0], c[1], c[2])) >= 0.1 * (2 * xm) * (2 * ym) && std::abs(s0 - s1) >= 10 &&
           std::abs(s1 - s2) >= 10 && std::abs(s2 - s0) >= 10;
    }
    if (!ok) badCombination(source, "cannot place " + std::to_string(count) + " blocks in the area; enlarge it");
  }
  // PA, PB, PC counter-clockwise seen from above, so that the user frame's Z
  // = (PB-PA) x (PC-PA) points up.
  if (triangleArea(c[0], c[1], c[2]) < 0) std::swap(c[1], c[2]);

  ShapeBuild out;
  const int label = out.addLabel("cone_block");
  std::vector<Vector3d> apexes;
  double extent_x = 0, extent_y = 0;
  for (const auto& q : c) {
    auto block = std::make_unique<ConeBlock>(label, Vector3d(q.x(), q.y(), 0), Vector3d::UnitZ(), R, H, depth, half);
    apexes.push_back(block->apex());
    out.scene.primitives.push_back(std::move(block));
    extent_x = std::max(extent_x, std::abs(q.x()) + R);
    extent_y = std::max(extent_y, std::abs(q.y()) + R);
  }
  out.target = Vector3d(0, 0, H);
  out.fov_width = 2 * extent_y + 40;
  out.fov_height = 2 * extent_x + 40;
  out.table_z = -table_gap;
  out.radius = std::sqrt(extent_x * extent_x + extent_y * extent_y + std::pow(H + table_gap, 2)) + 5;

  out.truth = [=](const ScanFrame& f) {
    nlohmann::json t;
    nlohmann::json cones = nlohmann::json::array();
    for (int i = 0; i < count; ++i)
      cones.push_back({{"apex", f.jpoint(apexes[i])},
                       {"axis", f.jdir(Vector3d::UnitZ())},
                       {"half_angle_deg", half_angle_deg},
                       {"radius_mm", R},
                       {"height_mm", H},
                       {"depth_mm", depth},
                       {"top_center", f.jpoint(Vector3d(c[i].x(), c[i].y(), H))}});
    t["cones"] = std::move(cones);
    const Vector3d pa = f.point(apexes[0]), pb = f.point(apexes[1]), pc = f.point(apexes[2]);
    const Vector3d x = (pb - pa).normalized();
    const Vector3d z = (pb - pa).cross(pc - pa).normalized();
    const Vector3d y = z.cross(x);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<3, 1>(0, 0) = x;
    m.block<3, 1>(0, 1) = y;
    m.block<3, 1>(0, 2) = z;
    m.block<3, 1>(0, 3) = pa;
    t["camera_T_ucs"] = jmatrix(m);
    t["triangle_sides_mm"] = {(pb - pa).norm(), (pc - pb).norm(), (pa - pc).norm()};
    return t;
  };
  return out;
}

}  // namespace wb::sim
