// Orthogonal pipe intersection (seed 001 Eqs. 4-7). In the paper's frame the
// branch pipe is x^2 + y^2 = r1^2 (axis z) and the main pipe x^2 + z^2 = r2^2
// (axis y); their intersecting line is x = r1 cos a, y = r1 sin a,
// z = sqrt(r2^2 - (r1 cos a)^2). With the branch no larger than the main pipe
// (r1 = r <= R = r2) z is real for every a, so the saddle is the full turn
// a in [0, 360) deg; Eq. 7's limits apply only when r1 > r2.
#include <cmath>

#include "algorithms/core/error.h"
#include "algorithms/simulation/sim_shapes.h"

namespace wb::sim {

std::vector<ParamDecl> saddleParams() {
  return {
      Param::real("main_radius_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Main pipe radius"))
          .unit("mm")
          .range(2, 1000)
          .step(1)
          .byDefault(50)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Outer radius R of the main (horizontal) pipe.")),
      Param::real("branch_radius_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Branch pipe radius"))
          .unit("mm")
          .range(1, 1000)
          .step(1)
          .byDefault(30)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Outer radius r <= R of the branch (vertical) pipe.")),
      Param::real("main_length_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Main pipe length"))
          .unit("mm")
          .range(10, 5000)
          .step(10)
          .byDefault(300)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Length of the main pipe (closed ends).")),
      Param::real("branch_length_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Branch pipe length"))
          .unit("mm")
          .range(5, 5000)
          .step(10)
          .byDefault(120)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Height of the branch pipe's closed end above the main pipe's axis.")),
  };
}

ShapeBuild buildSaddle(const nlohmann::json& p, std::mt19937_64& /*rng*/, const std::string& source) {
  const double R = p["main_radius_mm"].get<double>(), r = p["branch_radius_mm"].get<double>();
  const double lm = p["main_length_mm"].get<double>(), lb = p["branch_length_mm"].get<double>();
  const double table_gap = p["table_gap_mm"].get<double>();
  if (r > R)
    badCombination(source, "branch_radius_mm = " + formatNumber(r) +
                               " is larger than main_radius_mm = " + formatNumber(R) + " (Eqs. 4-7 need r <= R)");
  if (lb < R + 1)
    badCombination(source, "branch_length_mm = " + formatNumber(lb) +
                               " must reach at least 1 mm above the main "
                               "pipe (main_radius_mm = " +
                               formatNumber(R) + ")");
  if (lm < 2 * r + 2)
    badCombination(source, "main_length_mm = " + formatNumber(lm) + " is shorter than the branch pipe's diameter");

  ShapeBuild out;
  const int main_label = out.addLabel("main_pipe");
  const int branch_label = out.addLabel("branch_pipe");
  out.scene.primitives.push_back(
      std::make_unique<Cylinder>(main_label, Vector3d::Zero(), Vector3d::UnitY(), R, 0.5 * lm));
  out.scene.primitives.push_back(
      std::make_unique<Cylinder>(branch_label, Vector3d(0, 0, 0.5 * lb), Vector3d::UnitZ(), r, 0.5 * lb));
  out.target = Vector3d(0, 0, 0.5 * (R + std::sqrt(R * R - r * r)));
  out.fov_width = out.fov_height = 2 * (R + r) + 60;
  out.table_z = -R - table_gap;
  out.radius = std::sqrt(0.25 * lm * lm + std::pow(lb + R + table_gap, 2)) + 5;

  {
    // For frames: the seam band along the same curve as the truth's.
    SeamCurve seam{"intersection", {}, 1.5};
    for (int k = 0; k <= 360; ++k) {
      const double a = k * M_PI / 180, x = r * std::cos(a), y = r * std::sin(a);
      seam.points.emplace_back(x, y, std::sqrt(std::max(0.0, R * R - x * x)));
    }
    out.seams.push_back(std::move(seam));
  }
  out.pixel_classes = {2, 3};

  out.truth = [=](const ScanFrame& f) {
    nlohmann::json t;
    nlohmann::json curve = nlohmann::json::array();
    for (int k = 0; k < 360; ++k) {
      const double a = k * M_PI / 180;
      const double x = r * std::cos(a), y = r * std::sin(a);
      curve.push_back(f.jpoint(Vector3d(x, y, std::sqrt(std::max(0.0, R * R - x * x)))));
    }
    t["curve"] = std::move(curve);
    t["main_radius_mm"] = R;
    t["branch_radius_mm"] = r;
    t["main_axis"] = f.jline(Vector3d::Zero(), Vector3d::UnitY());
    t["branch_axis"] = f.jline(Vector3d::Zero(), Vector3d::UnitZ());
    t["saddle_drop_mm"] = R - std::sqrt(R * R - r * r);
    t["main_length_mm"] = lm;
    t["branch_length_mm"] = lb;
    return t;
  };
  return out;
}

}  // namespace wb::sim
