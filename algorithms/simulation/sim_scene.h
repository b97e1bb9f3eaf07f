#pragma once
// A scene made ready for casting (internal header): the validated options,
// the built part with its table, the camera placed, and the scanner's range
// model. The scan (scan_simulator.cpp) and the rendered frames
// (frame_simulator.cpp) share it, so a frame sees exactly what the scan sees.
#include <Eigen/Geometry>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "algorithms/simulation/sim_shapes.h"

namespace wb::sim {

// Gaussian by Box-Muller on our own uniforms (one spare kept).
class NormalSource {
 public:
  explicit NormalSource(std::mt19937_64& rng) : rng_(rng) {}
  double next();

 private:
  std::mt19937_64& rng_;
  bool has_spare_ = false;
  double spare_ = 0;
};

// The scanner's return along a ray: incidence dropout, range noise along the
// ray, outliers moved along the ray (so a return always stays on its pixel's ray).
struct RangeModel {
  double noise = 0, outlier_fraction = 0, power = 1, cos_max = 0;
  bool dropout = true;
  explicit RangeModel(const nlohmann::json& p);
  // False when the return is dropped; else the noisy range `t` and whether it is an outlier.
  bool sample(const Ray& ray, const Hit& hit, std::mt19937_64& rng, NormalSource& normal, double& t,
              bool& outlier) const;
};

struct PreparedScene {
  std::string shape, source;
  nlohmann::json params;  // validated, defaults filled
  std::uint64_t seed = 0;
  ShapeBuild build;
  int table_label = -1;
  // The camera: centre and axes (x right, y down, z forward) in the part frame;
  // pixel (u, v) looks along part_T_camera.linear() * ((u - cx) / f, (v - cy) / f, 1)
  // with cx = (width - 1) / 2, cy = (height - 1) / 2.
  Eigen::Isometry3d part_T_camera = Eigen::Isometry3d::Identity();
  int width = 0, height = 0;
  double focal = 1;
  double depth_limit = 0;                                         // beyond the scanner's depth of field
  Eigen::Isometry3d scan_T_part = Eigen::Isometry3d::Identity();  // the scan's output frame
};

// Validates `params` against simulatorDecl(shape), builds the part (and the
// table) and places the camera. Throws InputError as simulate() does.
PreparedScene prepareScene(const std::string& shape, const nlohmann::json& params);

}  // namespace wb::sim
