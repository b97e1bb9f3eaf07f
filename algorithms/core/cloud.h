#pragma once
// The point cloud every stage reads. Geometry lives in a pcl::PointCloud so
// that PCL's classes take it without a copy; optional per-point attributes
// sit beside it, each either empty or exactly one value per point.
// Invariant: every point is finite (readers drop NaN/Inf and count them).
// A cloud read from an organised source (a PCD with HEIGHT > 1, a depth
// image) remembers its grid: width x height and each kept point's pixel, so
// that an image mask selects points and a point maps back to its pixel.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace wb {

using Indices = std::vector<int>;  // same as pcl::Indices with PCL's default index type

struct Cloud {
  Cloud();
  pcl::PointCloud<pcl::PointXYZ>::Ptr points;  // never null
  std::vector<float> intensity;                // empty or one per point
  std::vector<std::uint32_t> rgb;              // 0x00RRGGBB; empty or one per point
  std::vector<Eigen::Vector3f> normals;        // empty or one per point
  // What a recipe found (DESIGN §3, PCL's `label` field and a `distance`
  // scalar field): the point's model or cluster, 1 + its position in the
  // stage's JSON list, 0 = none; its signed distance to that model in mm.
  // Read from a file's fields of those names too, and carried through.
  std::vector<std::uint32_t> label;  // empty or one per point
  std::vector<float> distance;       // empty or one per point
  std::string source;                // file name or description, for messages
  std::size_t dropped = 0;           // points dropped while reading: non-finite, far and zero ones
  std::size_t dropped_far = 0;       // of those, beyond CloudReadOptions::max_coordinate
  std::size_t dropped_zero = 0;      // of those, at (0, 0, 0) with CloudReadOptions::drop_zeros
  // Organisation: the grid the points came from (0 x 0 = unorganised) and,
  // when organised, one pixel per point (row * width + column), distinct.
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint32_t> pixel;

  std::size_t size() const { return points->size(); }
  bool empty() const { return points->empty(); }
  bool hasIntensity() const { return !intensity.empty(); }
  bool hasRgb() const { return !rgb.empty(); }
  bool hasNormals() const { return !normals.empty(); }
  bool hasLabel() const { return !label.empty(); }
  bool hasDistance() const { return !distance.empty(); }
  bool isOrganised() const { return width != 0; }

  // Field names for messages and pass-through: x y z [intensity] [r g b]
  // [normal_x normal_y normal_z] [label] [distance].
  std::vector<std::string> fieldNames() const;
  bool hasField(const std::string& name) const;
  // Value of a named field at point i (field must exist: see hasField).
  float field(const std::string& name, std::size_t i) const;

  // A new cloud with the listed points, their attributes and their pixels.
  std::shared_ptr<Cloud> subset(const Indices& idx) const;
  // Throws std::logic_error if an attribute has the wrong length (pixel: one
  // per point when organised, none otherwise; each inside the grid).
  void checkConsistent() const;
};

using CloudPtr = std::shared_ptr<const Cloud>;

struct Bounds {
  Eigen::Vector3f min = Eigen::Vector3f::Zero();
  Eigen::Vector3f max = Eigen::Vector3f::Zero();
  float extent() const { return (max - min).maxCoeff(); }
};
// Axis-aligned bounds of the listed points (all when idx is null); zero for an empty set.
Bounds computeBounds(const Cloud& cloud, const Indices* idx = nullptr);

// Unit guess of DESIGN §3: a cloud whose largest extent is under 5 units is
// probably in metres. Returns "m" or "mm".
std::string guessUnit(const Bounds& b);

}  // namespace wb
