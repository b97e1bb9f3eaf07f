// The real PCL test clouds in WB_SHARED_DATASETS, compared point by point
// with PCL's own reader (pcl_io, linked into this test only), and our
// writers' files read back by PCL.
#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <filesystem>

#include "algorithms/io/cloud_io.h"
#include "io_test_util.h"

namespace wb::test {
namespace {

std::string dataset(const std::string& name) { return std::string(WB_SHARED_DATASETS) + "/pcl/" + name; }

// A missing data file fails the test: the data lives in the repository (tests/data).
#define REQUIRE_DATA(path) ASSERT_TRUE(std::filesystem::exists(path)) << "missing test data " << path

struct Expected {
  const char* file;
  std::size_t headerPoints;  // POINTS line of the file's header
  const char* data;          // DATA line
};
// Header values as written in the files (`head -11 FILE`).
const Expected kFiles[] = {
    {"table_scene_mug_stereo_textured.pcd", 307200, "binary_compressed"},
    {"milk_cartoon_all_small_clorox.pcd", 307200, "binary_compressed"},
    {"sac_plane_test.pcd", 3283, "ascii"},
    {"bun0.pcd", 397, "ascii"},
};

bool finite(const pcl::PointXYZ& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

TEST(PclFiles, PointsAndDroppedCountsMatchPcl) {
  for (const Expected& e : kFiles) {
    const std::string path = dataset(e.file);
    REQUIRE_DATA(path);
    pcl::PCLPointCloud2 blob;
    ASSERT_EQ(pcl::io::loadPCDFile(path, blob), 0) << path;
    ASSERT_EQ(std::size_t(blob.width) * blob.height, e.headerPoints) << path;
    pcl::PointCloud<pcl::PointXYZ> theirs;
    pcl::fromPCLPointCloud2(blob, theirs);
    std::vector<pcl::PointXYZ> finitePoints;
    for (const auto& p : theirs)
      if (finite(p)) finitePoints.push_back(p);

    const auto ours = readCloud(path);
    EXPECT_EQ(ours->size(), finitePoints.size()) << path;
    EXPECT_EQ(ours->dropped, e.headerPoints - finitePoints.size()) << path;
    ASSERT_EQ(ours->size(), finitePoints.size());
    for (std::size_t i = 0; i < ours->size(); ++i) {
      ASSERT_EQ((*ours->points)[i].x, finitePoints[i].x) << path << " point " << i;
      ASSERT_EQ((*ours->points)[i].y, finitePoints[i].y) << path << " point " << i;
      ASSERT_EQ((*ours->points)[i].z, finitePoints[i].z) << path << " point " << i;
    }
    EXPECT_EQ(ours->points->width, ours->size());
    EXPECT_EQ(ours->points->height, 1u);
    EXPECT_TRUE(ours->points->is_dense);
  }
}

TEST(PclFiles, OrganisedSceneWithNaNs) {
  const std::string path = dataset("table_scene_mug_stereo_textured.pcd");
  REQUIRE_DATA(path);
  const auto ours = readCloud(path);
  // An organised stereo scan has holes: some points must be dropped, most kept.
  EXPECT_GT(ours->dropped, 0u);
  EXPECT_GT(ours->size(), 100000u);
  EXPECT_EQ(ours->size() + ours->dropped, 640u * 480u);
  EXPECT_TRUE(ours->hasRgb());
  EXPECT_FALSE(ours->hasNormals());
}

TEST(PclFiles, ColoursMatchPcl) {
  for (const char* name : {"table_scene_mug_stereo_textured.pcd", "milk_cartoon_all_small_clorox.pcd"}) {
    const std::string path = dataset(name);
    REQUIRE_DATA(path);
    pcl::PointCloud<pcl::PointXYZRGBA> theirs;
    ASSERT_EQ(pcl::io::loadPCDFile(path, theirs), 0);
    std::vector<std::uint32_t> colours;
    for (const auto& p : theirs)
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
        colours.push_back((std::uint32_t(p.r) << 16) | (std::uint32_t(p.g) << 8) | p.b);
    const auto ours = readCloud(path);
    ASSERT_TRUE(ours->hasRgb()) << name;
    ASSERT_EQ(ours->rgb.size(), colours.size()) << name;
    std::size_t differ = 0, nonGrey = 0;
    for (std::size_t i = 0; i < colours.size(); ++i) {
      differ += ours->rgb[i] != colours[i];
      const std::uint32_t c = colours[i];
      nonGrey += ((c >> 16) & 0xff) != (c & 0xff);
    }
    EXPECT_EQ(differ, 0u) << name;
    EXPECT_GT(nonGrey, colours.size() / 10) << name << ": a real colour scene, not all grey";
  }
}

TEST(PclFiles, NormalsMatchPcl) {
  for (const char* name : {"bun0.pcd", "sac_plane_test.pcd"}) {
    const std::string path = dataset(name);
    REQUIRE_DATA(path);
    pcl::PointCloud<pcl::PointNormal> theirs;
    ASSERT_EQ(pcl::io::loadPCDFile(path, theirs), 0);
    const auto ours = readCloud(path);
    ASSERT_TRUE(ours->hasNormals()) << name;
    ASSERT_FALSE(ours->hasRgb()) << name;
    ASSERT_EQ(ours->normals.size(), theirs.size()) << name;
    // A point whose normal could not be estimated keeps its (finite) position and a NaN normal, as in PCL.
    auto same = [](float a, float b) { return a == b || (std::isnan(a) && std::isnan(b)); };
    for (std::size_t i = 0; i < theirs.size(); ++i) {
      ASSERT_TRUE(same(ours->normals[i].x(), theirs[i].normal_x)) << name << " " << i;
      ASSERT_TRUE(same(ours->normals[i].y(), theirs[i].normal_y)) << name << " " << i;
      ASSERT_TRUE(same(ours->normals[i].z(), theirs[i].normal_z)) << name << " " << i;
    }
  }
}

// Our writers' files, read by PCL: an independent check of the headers, the
// column layout and the LZF compressor.
TEST(PclFiles, PclReadsOurPcdAndPlyFiles) {
  const std::string path = dataset("table_scene_mug_stereo_textured.pcd");
  REQUIRE_DATA(path);
  // Every 10th point: PCL's ascii readers are slow, and 17 000 real points are plenty.
  const auto full = readCloud(path);
  Indices every10th;
  for (std::size_t i = 0; i < full->size(); i += 10) every10th.push_back(int(i));
  auto cloud = full->subset(every10th);
  cloud->intensity.resize(cloud->size());
  cloud->normals.resize(cloud->size());
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    cloud->intensity[i] = float(i % 1000) * 0.5f;
    cloud->normals[i] = Eigen::Vector3f(float(i % 3), 0.25f, -1.0f);
  }
  ScratchDir dir;
  // Fields found by name in PCL's raw records (PCL's PLY reader keeps "nx" and packs red/green/blue into "rgb").
  auto check = [&](const pcl::PCLPointCloud2& blob, const std::string& what) {
    ASSERT_EQ(std::size_t(blob.width) * blob.height, cloud->size()) << what;
    auto offsetOf = [&](std::initializer_list<const char*> names) {
      for (const auto& f : blob.fields)
        for (const char* n : names)
          if (f.name == n) return int(f.offset);
      ADD_FAILURE() << what << ": PCL sees no field " << *names.begin();
      return -1;
    };
    const int ox = offsetOf({"x"}), oy = offsetOf({"y"}), oz = offsetOf({"z"}), oi = offsetOf({"intensity"});
    const int onx = offsetOf({"normal_x", "nx"}), ony = offsetOf({"normal_y", "ny"}),
              onz = offsetOf({"normal_z", "nz"});
    const int orgb = offsetOf({"rgb", "rgba"});
    if (ox < 0 || oy < 0 || oz < 0 || oi < 0 || onx < 0 || ony < 0 || onz < 0 || orgb < 0) return;
    auto f32 = [&](std::size_t i, int off) {
      float v;
      std::memcpy(&v, &blob.data[i * blob.point_step + std::size_t(off)], 4);
      return v;
    };
    for (std::size_t i = 0; i < cloud->size(); ++i) {
      ASSERT_EQ(f32(i, ox), (*cloud->points)[i].x) << what << " " << i;
      ASSERT_EQ(f32(i, oy), (*cloud->points)[i].y) << what << " " << i;
      ASSERT_EQ(f32(i, oz), (*cloud->points)[i].z) << what << " " << i;
      ASSERT_EQ(f32(i, oi), cloud->intensity[i]) << what << " " << i;
      ASSERT_EQ(f32(i, onx), cloud->normals[i].x()) << what << " " << i;
      ASSERT_EQ(f32(i, ony), cloud->normals[i].y()) << what << " " << i;
      ASSERT_EQ(f32(i, onz), cloud->normals[i].z()) << what << " " << i;
      std::uint32_t rgb;
      std::memcpy(&rgb, &blob.data[i * blob.point_step + std::size_t(orgb)], 4);
      ASSERT_EQ(rgb & 0xffffffu, cloud->rgb[i]) << what << " " << i;
    }
  };
  for (const auto enc : {PcdEncoding::Ascii, PcdEncoding::Binary, PcdEncoding::BinaryCompressed}) {
    const std::string out = dir.file("ours.pcd");
    writePcd(*cloud, out, enc);
    pcl::PCLPointCloud2 blob;
    ASSERT_EQ(pcl::io::loadPCDFile(out, blob), 0) << "encoding " << int(enc);
    check(blob, "pcd encoding " + std::to_string(int(enc)));
  }
  for (const bool binary : {true, false}) {
    const std::string out = dir.file("ours.ply");
    writePly(*cloud, out, binary);
    pcl::PCLPointCloud2 blob;
    ASSERT_EQ(pcl::io::loadPLYFile(out, blob), 0);
    check(blob, binary ? "ply binary" : "ply ascii");
  }
}

}  // namespace
}  // namespace wb::test
