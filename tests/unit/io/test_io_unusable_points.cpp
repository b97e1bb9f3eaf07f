// Points no stage can use are dropped on reading and counted, like NaN
// (issue 20): coordinates beyond CloudReadOptions::max_coordinate (near
// FLT_MAX they abort FLANN's kd-tree), and (0, 0, 0) invalid pixels when
// asked. Also: classic-Mac CR-only line endings, and devices that never end.
#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "algorithms/core/error.h"
#include "algorithms/io/cloud_io.h"
#include "io_test_util.h"

namespace wb::test {
namespace {

TEST(UnusablePoints, FarCoordinatesAreDroppedAndCounted) {
  // Two ordinary points, one at 3e38 (finite, near FLT_MAX), one at -2e7 in z.
  const auto c = parseCloud("1 2 3\n3e38 0 0\n4 5 6\n0 0 -2e7\n", "far.xyz");
  ASSERT_EQ(c->size(), 2u);
  EXPECT_EQ((*c->points)[1].x, 4.0f);
  EXPECT_EQ(c->dropped, 2u);
  EXPECT_EQ(c->dropped_far, 2u);
  EXPECT_EQ(c->dropped_zero, 0u);
}

TEST(UnusablePoints, TheLimitIsAnOption) {
  CloudReadOptions o;
  o.max_coordinate = 100;  // 101 is beyond, 100 is not
  const auto c = parseCloud("100 0 0\n0 101 0\n-100 -100 -100\n", "lim.xyz", o);
  ASSERT_EQ(c->size(), 2u);
  EXPECT_EQ(c->dropped_far, 1u);
  o.max_coordinate = 0;
  EXPECT_THROW(parseCloud("1 2 3\n", "lim.xyz", o), InputError);
}

TEST(UnusablePoints, NanAndFarAddUp) {
  const auto c = parseCloud("nan 1 1\n1 1 1\n1e30 1 1\n", "mix.xyz");
  ASSERT_EQ(c->size(), 1u);
  EXPECT_EQ(c->dropped, 2u);  // one NaN, one far
  EXPECT_EQ(c->dropped_far, 1u);
}

TEST(UnusablePoints, ZerosOnlyWhenAsked) {
  const std::string s = "0 0 0\n1 2 3\n0 0 0\n0 0 5\n";
  EXPECT_EQ(parseCloud(s, "z.xyz")->size(), 4u);
  CloudReadOptions o;
  o.drop_zeros = true;
  const auto c = parseCloud(s, "z.xyz", o);
  ASSERT_EQ(c->size(), 2u);  // (0, 0, 5) is a real point
  EXPECT_EQ((*c->points)[1].z, 5.0f);
  EXPECT_EQ(c->dropped_zero, 2u);
  EXPECT_EQ(c->dropped, 2u);
}

TEST(UnusablePoints, AttributesStayWithTheirPoints) {
  const auto c = parseCloud("x y z intensity\n1 1 1 10\n2e9 1 1 20\n3 3 3 30\n", "i.xyz");
  ASSERT_EQ(c->size(), 2u);
  EXPECT_EQ(c->intensity, (std::vector<float>{10, 30}));
}

TEST(LineEndings, CarriageReturnOnly) {
  // Classic Mac text: three points, not one point with six extra columns.
  const auto c = parseCloud("1 2 3\r4 5 6\r7 8 9\r", "mac.xyz");
  ASSERT_EQ(c->size(), 3u);
  EXPECT_EQ((*c->points)[2].x, 7.0f);
  EXPECT_FALSE(c->hasRgb() || c->hasNormals());
  const auto h = parseCloud("x,y,z\r1,2,3\r4,5,6", "mac.csv");
  ASSERT_EQ(h->size(), 2u);
  EXPECT_EQ((*h->points)[1].z, 6.0f);
}

TEST(LineEndings, CrlfAndLfUnchanged) {
  EXPECT_EQ(parseCloud("1 2 3\r\n4 5 6\r\n", "dos.xyz")->size(), 2u);
  EXPECT_EQ(parseCloud("1 2 3\n4 5 6\n", "unix.xyz")->size(), 2u);
}

TEST(EndlessDevice, DevZeroIsRefusedNotReadForever) {
  // /dev/zero never ends: the reader stops at its bound with one message.
  try {
    readCloud("/dev/zero", [] {
      CloudReadOptions o;
      o.format = "pcd";
      return o;
    }());
    FAIL() << "read /dev/zero";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wb::test
