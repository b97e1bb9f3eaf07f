#pragma once
// The simulator's shapes (internal header): each builds its solids in the
// part frame, says where the camera should look and writes its truth in the
// scan frame once the camera is placed.
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "algorithms/core/params.h"
#include "algorithms/simulation/sim_geometry.h"

namespace wb::sim {

// Maps part-frame geometry to the scan frame and writes it as JSON.
struct ScanFrame {
  Eigen::Isometry3d scan_T_part = Eigen::Isometry3d::Identity();
  Vector3d point(const Vector3d& p) const { return scan_T_part * p; }
  Vector3d dir(const Vector3d& v) const { return scan_T_part.linear() * v; }
  nlohmann::json jpoint(const Vector3d& p) const;
  nlohmann::json jdir(const Vector3d& v) const;
  // [a,b,c,d] of the plane through p with normal n (part frame).
  nlohmann::json jplane(const Vector3d& n, const Vector3d& p) const;
  nlohmann::json jline(const Vector3d& p, const Vector3d& d) const;
};

nlohmann::json jvec(const Vector3d& v);
nlohmann::json jmatrix(const Eigen::Matrix4d& m);

// A seam that frames draw and report: a dense polyline in the part frame, in
// order along the seam.
struct SeamCurve {
  std::string name;
  std::vector<Vector3d> points;
  double width_mm = 0;         // width of its band in the image (the weld, the gap); 0 = reported, not drawn
  std::vector<double> widths;  // per point instead of width_mm, when not empty
  double width(std::size_t i) const { return widths.empty() ? width_mm : widths[i]; }
};

struct ShapeBuild {
  Scene scene;
  std::vector<std::string> labels;           // surface names; a primitive's label indexes this
  Vector3d target = Vector3d::Zero();        // the point the camera looks at (part frame)
  double fov_width = 100, fov_height = 100;  // default field of view at the working distance
  double radius = 100;                       // the part lies within this distance of `target`
  double table_z = 0;                        // table top (part frame), below the part's underside by table_gap_mm
  std::function<nlohmann::json(const ScanFrame&)> truth;
  // For frames: the seams, and per surface label its pixel class (wb::PixelClass
  // as an int; empty = plate A for the first label, weld for "bead" labels,
  // plate B for the others).
  std::vector<SeamCurve> seams;
  std::vector<int> pixel_classes;
  // Optional: part points (part frame) that belong to the weld class, e.g. a groove's faces.
  std::function<bool(const Vector3d&)> in_weld;

  int addLabel(const std::string& name);
};

// Per-shape defaults of the common scan options.
struct ViewDefaults {
  double distance_mm = 400, tilt_deg = 0, azimuth_deg = 0, table_gap_mm = 0;
};

using ShapeBuilder = ShapeBuild (*)(const nlohmann::json& params, std::mt19937_64& rng, const std::string& source);

struct ShapeInfo {
  const char* name;
  ViewDefaults view;
  std::vector<ParamDecl> (*params)();
  ShapeBuilder build;
};

std::vector<ParamDecl> tjointParams();
std::vector<ParamDecl> meshParams();
std::vector<ParamDecl> conesParams();
std::vector<ParamDecl> saddleParams();
std::vector<ParamDecl> vgrooveParams();
std::vector<ParamDecl> pipeParams();
std::vector<ParamDecl> narrowSeamParams();
std::vector<ParamDecl> curvedVGrooveParams();
ShapeBuild buildTJoint(const nlohmann::json& p, std::mt19937_64& rng, const std::string& source);
ShapeBuild buildMesh(const nlohmann::json& p, std::mt19937_64& rng, const std::string& source);
ShapeBuild buildCones(const nlohmann::json& p, std::mt19937_64& rng, const std::string& source);
ShapeBuild buildSaddle(const nlohmann::json& p, std::mt19937_64& rng, const std::string& source);
ShapeBuild buildVGroove(const nlohmann::json& p, std::mt19937_64& rng, const std::string& source);
ShapeBuild buildPipe(const nlohmann::json& p, std::mt19937_64& rng, const std::string& source);
ShapeBuild buildNarrowSeam(const nlohmann::json& p, std::mt19937_64& rng, const std::string& source);
ShapeBuild buildCurvedVGroove(const nlohmann::json& p, std::mt19937_64& rng, const std::string& source);

// Our own distributions, so results do not depend on the standard library.
double uniform01(std::mt19937_64& rng);                      // [0, 1)
double uniform(std::mt19937_64& rng, double lo, double hi);  // [lo, hi)
std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream);

// "1, 2.5, 3" -> numbers; throws InputError naming source and key.
std::vector<double> parseNumberList(const std::string& text, const std::string& source, const std::string& key);

// Throws InputError("<source>: <shape>: <problem>").
[[noreturn]] void badCombination(const std::string& source, const std::string& problem);

}  // namespace wb::sim
