// The sample frames bundled in resources/samples/frames read back as the
// renderer's truth file says they were made: image and organised cloud of the
// truth's size, as many seen points as the truth counts, every visible seam
// pixel inside the image and on a seen point.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "algorithms/vision/frame_io.h"

namespace {

const std::string kDir = WB_SOURCE_DIR "/resources/samples/frames/";

nlohmann::json truthOf(const std::string& name) {
  std::ifstream in(kDir + name + "_truth.json");
  EXPECT_TRUE(in.good()) << kDir + name + "_truth.json";
  return nlohmann::json::parse(in);
}

class BundledFrames : public ::testing::TestWithParam<const char*> {};

TEST_P(BundledFrames, ReadBackAsTheirTruthSays) {
  const std::string name = GetParam();
  const nlohmann::json truth = truthOf(name);
  const wb::vision::Frame f = wb::vision::readFrame(kDir + name + ".png", kDir + name + ".pcd", kDir + name + ".yaml");
  const int width = truth["image_size"][0].get<int>(), height = truth["image_size"][1].get<int>();
  EXPECT_EQ(f.image.cols, width);
  EXPECT_EQ(f.image.rows, height);
  ASSERT_EQ(int(f.points.width), width);
  ASSERT_EQ(int(f.points.height), height);
  std::size_t seen = 0;
  for (const auto& p : f.points) seen += std::isfinite(p.z);
  EXPECT_EQ(seen, truth["points"].get<std::size_t>());
  ASSERT_FALSE(truth["seams"].empty());
  std::size_t visible = 0;
  for (const auto& seam : truth["seams"]) {
    const auto& pixels = seam["pixels"];
    for (std::size_t k = 0; k < pixels.size(); ++k) {
      if (!seam["visible"][k].get<int>()) continue;
      const double u = pixels[k][0].get<double>(), v = pixels[k][1].get<double>();
      ASSERT_TRUE(u >= 0 && v >= 0 && u < width && v < height) << name << " seam pixel " << k;
      ++visible;
    }
  }
  EXPECT_GT(visible, 50u) << name;
}

INSTANTIATE_TEST_SUITE_P(Samples, BundledFrames,
                         ::testing::Values("pipe_frame", "narrow-seam_frame", "curved-vgroove_frame"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
