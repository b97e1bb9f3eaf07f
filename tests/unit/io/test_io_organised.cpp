// Organised clouds stay organised (issue 14 item 1): the real organised PCL
// scenes read with their width, height and each kept point's pixel, checked
// against PCL's own reader; written back organised and read by PCL again.
#include <pcl/io/pcd_io.h>

#include <filesystem>
#include <numeric>

#include "algorithms/io/cloud_io.h"
#include "io_test_util.h"

namespace wb::test {
namespace {

std::string dataset(const std::string& name) { return std::string(WB_SHARED_DATASETS) + "/pcl/" + name; }

bool finite(const pcl::PointXYZ& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

const char* const kOrganised[] = {"table_scene_mug_stereo_textured.pcd", "milk_cartoon_all_small_clorox.pcd"};

TEST(OrganisedPcd, PixelsMatchPclsGrid) {
  for (const char* name : kOrganised) {
    const std::string path = dataset(name);
    ASSERT_TRUE(std::filesystem::exists(path)) << "missing test data " << path;
    pcl::PointCloud<pcl::PointXYZ> theirs;
    ASSERT_EQ(pcl::io::loadPCDFile(path, theirs), 0) << path;
    ASSERT_EQ(theirs.width, 640u);
    ASSERT_EQ(theirs.height, 480u);

    const auto ours = readCloud(path);
    EXPECT_TRUE(ours->isOrganised());
    EXPECT_EQ(ours->width, 640u);
    EXPECT_EQ(ours->height, 480u);
    ASSERT_EQ(ours->pixel.size(), ours->size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < theirs.size(); ++i) {
      if (!finite(theirs[i])) continue;
      ASSERT_LT(k, ours->size()) << path;
      ASSERT_EQ(ours->pixel[k], i) << path << " point " << k;
      ASSERT_EQ((*ours->points)[k].x, theirs[i].x);
      ASSERT_EQ((*ours->points)[k].z, theirs[i].z);
      ++k;
    }
    EXPECT_EQ(k, ours->size()) << path;
    EXPECT_GT(ours->dropped, 0u) << path;
  }
}

TEST(OrganisedPcd, WrittenOrganisedPclReadsTheSameGridAndNaNs) {
  ScratchDir dir;
  for (const char* name : kOrganised) {
    const std::string path = dataset(name);
    ASSERT_TRUE(std::filesystem::exists(path)) << "missing test data " << path;
    pcl::PointCloud<pcl::PointXYZ> original;
    ASSERT_EQ(pcl::io::loadPCDFile(path, original), 0);
    const auto ours = readCloud(path);
    for (PcdEncoding e : {PcdEncoding::Binary, PcdEncoding::BinaryCompressed, PcdEncoding::Ascii}) {
      const std::string out = dir.file("organised.pcd");
      writePcd(*ours, out, e, PcdLayout::Organised);
      pcl::PointCloud<pcl::PointXYZ> back;
      ASSERT_EQ(pcl::io::loadPCDFile(out, back), 0) << name << " encoding " << int(e);
      ASSERT_EQ(back.width, 640u);
      ASSERT_EQ(back.height, 480u);
      for (std::size_t i = 0; i < original.size(); ++i) {
        ASSERT_EQ(finite(back[i]), finite(original[i])) << name << " pixel " << i << " encoding " << int(e);
        if (finite(original[i])) {
          ASSERT_EQ(back[i].x, original[i].x);
          ASSERT_EQ(back[i].y, original[i].y);
          ASSERT_EQ(back[i].z, original[i].z);
        }
      }
      // And our reader gives back the same pixels and colours.
      const auto again = readCloud(out);
      EXPECT_EQ(again->width, 640u);
      EXPECT_EQ(again->height, 480u);
      EXPECT_EQ(again->pixel, ours->pixel);
      EXPECT_EQ(again->rgb, ours->rgb);
    }
  }
}

TEST(OrganisedPcd, SubsetKeepsPixelsAndAMaskWritesNaNElsewhere) {
  ScratchDir dir;
  const std::string path = dataset("milk_cartoon_all_small_clorox.pcd");
  ASSERT_TRUE(std::filesystem::exists(path)) << "missing test data " << path;
  const auto ours = readCloud(path);
  // An image mask: the left half of the image (column < 320).
  Indices left;
  for (std::size_t k = 0; k < ours->size(); ++k)
    if (ours->pixel[k] % 640 < 320) left.push_back(int(k));
  const auto half = ours->subset(left);
  EXPECT_EQ(half->width, 640u);
  EXPECT_EQ(half->height, 480u);
  ASSERT_EQ(half->pixel.size(), left.size());
  for (std::size_t j = 0; j < left.size(); ++j) ASSERT_EQ(half->pixel[j], ours->pixel[std::size_t(left[j])]);

  writePcd(*half, dir.file("half.pcd"), PcdEncoding::Binary, PcdLayout::Organised);
  pcl::PointCloud<pcl::PointXYZ> theirs, original;
  ASSERT_EQ(pcl::io::loadPCDFile(dir.file("half.pcd"), theirs), 0);
  ASSERT_EQ(pcl::io::loadPCDFile(path, original), 0);
  ASSERT_EQ(theirs.width, 640u);
  ASSERT_EQ(theirs.height, 480u);
  for (std::uint32_t r = 0; r < 480; ++r)
    for (std::uint32_t c = 0; c < 640; ++c) {
      const bool expected = c < 320 && finite(original.at(c, r));
      ASSERT_EQ(finite(theirs.at(c, r)), expected) << c << "," << r;
    }
}

TEST(OrganisedPcd, UnorganisedStaysUnorganisedAndCannotBeWrittenOrganised) {
  const std::string path = dataset("bun0.pcd");
  ASSERT_TRUE(std::filesystem::exists(path)) << "missing test data " << path;
  const auto c = readCloud(path);
  EXPECT_FALSE(c->isOrganised());
  EXPECT_TRUE(c->pixel.empty());
  ScratchDir dir;
  const std::string message =
      inputErrorOf([&] { writePcd(*c, dir.file("o.pcd"), PcdEncoding::Binary, PcdLayout::Organised); });
  EXPECT_NE(message.find("not organised"), std::string::npos) << message;
  EXPECT_TRUE(dir.entries().empty());
}

TEST(OrganisedPcd, HandMadeAsciiGrid) {
  // 3 x 2, NaN at pixels 1 and 4: kept points are pixels 0, 2, 3, 5.
  const std::string text =
      "VERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 3\nHEIGHT 2\n"
      "POINTS 6\nDATA ascii\n0 0 1 10\nnan nan nan 11\n2 0 1 12\n0 1 1 13\n1 nan 1 14\n2 1 1 15\n";
  const auto c = parsePcd(text, "grid.pcd");
  EXPECT_EQ(c->width, 3u);
  EXPECT_EQ(c->height, 2u);
  EXPECT_EQ(c->pixel, (std::vector<std::uint32_t>{0, 2, 3, 5}));
  EXPECT_EQ(c->intensity, (std::vector<float>{10, 12, 13, 15}));
  EXPECT_EQ(c->dropped, 2u);
  // Points that share a pixel are not an organised cloud.
  Cloud twice = *c;
  twice.pixel[1] = 0;
  ScratchDir dir;
  EXPECT_NE(inputErrorOf([&] {
              writePcd(twice, dir.file("o.pcd"), PcdEncoding::Binary, PcdLayout::Organised);
            }).find("share pixel (column 0, row 0)"),
            std::string::npos);
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace wb::test
