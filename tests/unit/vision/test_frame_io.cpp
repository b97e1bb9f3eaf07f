// Frame, intrinsics, stereo, image and depth files. Inputs are written by
// hand or by OpenCV's own cv::imwrite / cv::FileStorage; frames written by us
// are read back by PCL's reader (pcl_io) and OpenCV's cv::imread.
#include <pcl/io/pcd_io.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "algorithms/core/atomic_file.h"
#include "algorithms/vision/frame_io.h"
#include "io_test_util.h"

namespace wb::vision {
namespace {

using test::inputErrorOf;
using test::ScratchDir;
using test::writeBytes;

// An intrinsics file as OpenCV's calibration samples write it (hand-written text).
const char* const kCamYaml =
    "%YAML:1.0\n---\n"
    "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
    "   data: [ 500., 0., 1.5, 0., 400., 1., 0., 0., 1. ]\n"
    "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n"
    "   data: [ 0., 0., 0., 0., 0. ]\n"
    "image_width: 4\nimage_height: 3\ndepth_scale_mm: 0.5\n";

const char* const kStereoYaml =
    "%YAML:1.0\n---\nimage_width: 4\nimage_height: 3\n"
    "K1: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 500., 0., 1.5, 0., 500., 1., 0., 0., 1. ]\n"
    "D1: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n   data: [ -0.1, 0.01, 0., 0., 0. ]\n"
    "K2: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 510., 0., 1.5, 0., 510., 1., 0., 0., 1. ]\n"
    "D2: !!opencv-matrix\n   rows: 1\n   cols: 4\n   dt: d\n   data: [ 0., 0., 0., 0. ]\n"
    "R: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 0., -1., 0., 1., 0., 0., 0., 0., 1. ]\n"
    "T: !!opencv-matrix\n   rows: 3\n   cols: 1\n   dt: d\n   data: [ -120., 0.5, 2. ]\n";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

void expectOneLine(const std::string& message, const std::string& mention) {
  EXPECT_NE(message.find(mention), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

// OpenCV 4.6's parser never returns on these (found by fuzz_frame_files):
// one line after the time limit, not a hang.
TEST(Stereo, FilesOpenCvsParserHangsOnAreRefused) {
  expectOneLine(inputErrorOf([] { parseStereo("%YAML:1.\n---t:3\nK --\ng", "s.yaml"); }), "did not finish");
  expectOneLine(inputErrorOf([] { parseIntrinsics("%YAML:1.0\n--- t:3\nK --\ng", "i.yaml"); }), "i.yaml");
}

TEST(Intrinsics, ReadsOpenCvsLayout) {
  const CameraIntrinsics c = parseIntrinsics(kCamYaml, "cam.yaml");
  EXPECT_EQ(c.fx(), 500);
  EXPECT_EQ(c.fy(), 400);
  EXPECT_EQ(c.cx(), 1.5);
  EXPECT_EQ(c.cy(), 1);
  EXPECT_EQ(c.width, 4);
  EXPECT_EQ(c.height, 3);
  EXPECT_EQ(c.depth_scale_mm, 0.5);
  EXPECT_EQ(c.distortion, std::vector<double>(5, 0.0));
  // depth_scale_mm is optional; a plain list is a matrix of one row.
  const CameraIntrinsics d = parseIntrinsics(
      replaced(replaced(kCamYaml, "depth_scale_mm: 0.5\n", ""),
               "!!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n   data: [ 0., 0., 0., 0., 0. ]", "[0.1, 0, 0, 0]"),
      "cam.yaml");
  EXPECT_EQ(d.depth_scale_mm, 1.0);
  EXPECT_EQ(d.distortion, (std::vector<double>{0.1, 0, 0, 0}));
}

TEST(Intrinsics, WriteReadRoundTripAndOpenCvReadsIt) {
  ScratchDir dir;
  CameraIntrinsics c;
  c.K << 1234.5678901234, 0, 640.25, 0, 1230.125, 480.75, 0, 0, 1;
  c.distortion = {-0.2, 0.05, 0.001, -0.002, 0.0003};
  c.width = 1280, c.height = 960, c.depth_scale_mm = 0.125;
  writeIntrinsics(c, dir.file("cam.yaml"));
  const CameraIntrinsics r = readIntrinsics(dir.file("cam.yaml"));
  EXPECT_EQ(r.K, c.K);
  EXPECT_EQ(r.distortion, c.distortion);
  EXPECT_EQ(r.width, c.width);
  EXPECT_EQ(r.height, c.height);
  EXPECT_EQ(r.depth_scale_mm, c.depth_scale_mm);
  cv::FileStorage fs(dir.file("cam.yaml"), cv::FileStorage::READ);
  cv::Mat K;
  fs["camera_matrix"] >> K;
  EXPECT_EQ(K.at<double>(0, 0), 1234.5678901234);
  EXPECT_EQ(int(fs["image_width"]), 1280);
  EXPECT_EQ(dir.entries().size(), 1u);
}

TEST(Intrinsics, BadFilesGiveOneLineNamingFileAndProblem) {
  auto err = [](const std::string& text) { return inputErrorOf([&] { parseIntrinsics(text, "cam.yaml"); }); };
  expectOneLine(err(replaced(kCamYaml, "camera_matrix", "camera_matrixx")), "cam.yaml: missing key camera_matrix");
  expectOneLine(err(replaced(kCamYaml, "image_height: 3\n", "")), "cam.yaml: missing key image_height");
  expectOneLine(err(replaced(kCamYaml, "rows: 3\n   cols: 3", "rows: 1\n   cols: 9")),
                "camera_matrix must be a 3 x 3 matrix, found 1 x 9");
  expectOneLine(err(replaced(kCamYaml, "rows: 3\n   cols: 3", "rows: 3\n   cols: 2")), "holds 9 values");
  expectOneLine(err(replaced(kCamYaml, "rows: 3\n   cols: 3", "rows: 100000\n   cols: 100000")), "at most 64 x 64");
  expectOneLine(err(replaced(kCamYaml, "cols: 5\n   dt: d\n   data: [ 0., 0., 0., 0., 0. ]",
                             "cols: 3\n   dt: d\n   data: [ 0., 0., 0. ]")),
                "distortion_coefficients must have 4, 5 or 8 values, not 3");
  expectOneLine(err(replaced(kCamYaml, "image_width: 4", "image_width: four")), "image_width is not a whole number");
  expectOneLine(err(replaced(kCamYaml, "500., 0., 1.5", "-500., 0., 1.5")), "camera_matrix is not a camera matrix");
  expectOneLine(err(""), "cam.yaml: file is empty");
  expectOneLine(err("camera_matrix: [1, 2\n  oops: {"), "cam.yaml: not a valid OpenCV FileStorage");
  expectOneLine(inputErrorOf([] { readIntrinsics("/nonexistent/cam.yaml"); }), "/nonexistent/cam.yaml: cannot open");
}

TEST(Stereo, ReadsCvStereoCalibrateKeys) {
  const StereoCalibration s = parseStereo(kStereoYaml, "stereo.yaml");
  EXPECT_EQ(s.left.fx(), 500);
  EXPECT_EQ(s.right.fx(), 510);
  EXPECT_EQ(s.left.distortion[0], -0.1);
  EXPECT_EQ(s.right.distortion.size(), 4u);
  EXPECT_EQ(s.R(0, 1), -1);
  EXPECT_EQ(s.R(1, 0), 1);
  EXPECT_EQ(s.T, Eigen::Vector3d(-120, 0.5, 2));
  EXPECT_EQ(s.left.width, 4);
  EXPECT_EQ(s.right.height, 3);
}

TEST(Stereo, BadFilesGiveOneLine) {
  auto err = [](const std::string& text) { return inputErrorOf([&] { parseStereo(text, "stereo.yaml"); }); };
  expectOneLine(
      err(replaced(kStereoYaml,
                   "R: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 0., -1., 0., 1., 0., 0., "
                   "0., 0., 1. ]",
                   "R: !!opencv-matrix\n   rows: 2\n   cols: 2\n   dt: d\n   data: [ 0., -1., 1., 0. ]")),
      "stereo.yaml: R must be a 3 x 3 matrix, found 2 x 2");
  expectOneLine(err(replaced(kStereoYaml, "data: [ 0., -1., 0., 1., 0., 0., 0., 0., 1. ]",
                             "data: [ 0., -2., 0., 1., 0., 0., 0., 0., 1. ]")),
                "R is not a rotation");
  expectOneLine(err(replaced(kStereoYaml, "data: [ 0., -1., 0., 1., 0., 0., 0., 0., 1. ]",
                             "data: [ 0., 1., 0., 1., 0., 0., 0., 0., 1. ]")),
                "det R = -1");  // a reflection
  expectOneLine(err(replaced(kStereoYaml, "rows: 3\n   cols: 1\n   dt: d\n   data: [ -120., 0.5, 2. ]",
                             "rows: 2\n   cols: 1\n   dt: d\n   data: [ -120., 0.5 ]")),
                "T must hold 3 values");
  expectOneLine(err(replaced(kStereoYaml, "K2:", "K3:")), "missing key K2");
  expectOneLine(err(replaced(kStereoYaml, "510., 0., 1.5", "0., 0., 1.5")), "K2/D2: camera_matrix is not");
}

// A 4 x 3 grey image whose pixel (u, v) holds 10 v + u.
cv::Mat testImage() {
  cv::Mat m(3, 4, CV_8UC1);
  for (int v = 0; v < 3; ++v)
    for (int u = 0; u < 4; ++u) m.at<std::uint8_t>(v, u) = std::uint8_t(10 * v + u);
  return m;
}

TEST(Depth, SixteenBitPngTimesScaleBackProjected) {
  ScratchDir dir;
  writeBytes(dir.file("cam.yaml"), kCamYaml);
  ASSERT_TRUE(cv::imwrite(dir.file("f.png"), testImage()));
  cv::Mat depth(3, 4, CV_16UC1, cv::Scalar(2000));  // x 0.5 mm = 1000 mm
  depth.at<std::uint16_t>(1, 2) = 0;                // no depth
  depth.at<std::uint16_t>(2, 3) = 3000;             // 1500 mm
  ASSERT_TRUE(cv::imwrite(dir.file("f_depth.png"), depth));
  const Frame f = readFrame(dir.file("f.png"), dir.file("f_depth.png"), dir.file("cam.yaml"));
  ASSERT_EQ(f.points.width, 4u);
  ASSERT_EQ(f.points.height, 3u);
  EXPECT_EQ(f.image.type(), CV_8UC1);
  EXPECT_EQ(f.image.at<std::uint8_t>(2, 1), 21);
  // Hand computation: x = (u - 1.5) / 500 * z, y = (v - 1) / 400 * z.
  const pcl::PointXYZ p = f.points.at(0, 0);
  EXPECT_FLOAT_EQ(p.x, -1.5f / 500 * 1000);
  EXPECT_FLOAT_EQ(p.y, -1.0f / 400 * 1000);
  EXPECT_FLOAT_EQ(p.z, 1000);
  const pcl::PointXYZ q = f.points.at(3, 2);
  EXPECT_FLOAT_EQ(q.x, 1.5f / 500 * 1500);
  EXPECT_FLOAT_EQ(q.y, 1.0f / 400 * 1500);
  EXPECT_FLOAT_EQ(q.z, 1500);
  EXPECT_TRUE(std::isnan(f.points.at(2, 1).z));
  int finite = 0;
  for (const auto& pt : f.points) finite += std::isfinite(pt.z);
  EXPECT_EQ(finite, 11);
}

TEST(Depth, FloatTiffInMillimetres) {
  ScratchDir dir;
  writeBytes(dir.file("cam.yaml"), kCamYaml);
  ASSERT_TRUE(cv::imwrite(dir.file("f.png"), testImage()));
  cv::Mat depth(3, 4, CV_32FC1, cv::Scalar(812.25f));
  depth.at<float>(0, 1) = std::numeric_limits<float>::quiet_NaN();
  depth.at<float>(2, 0) = 0;
  ASSERT_TRUE(cv::imwrite(dir.file("f_depth.tiff"), depth));
  ASSERT_EQ(cv::imread(dir.file("f_depth.tiff"), cv::IMREAD_UNCHANGED).type(), CV_32FC1);
  const Frame f = readFrame(dir.file("f.png"), dir.file("f_depth.tiff"), dir.file("cam.yaml"));
  EXPECT_TRUE(std::isnan(f.points.at(1, 0).x));
  EXPECT_TRUE(std::isnan(f.points.at(0, 2).x));
  EXPECT_FLOAT_EQ(f.points.at(3, 1).x, float(1.5 / 500 * 812.25));
  EXPECT_FLOAT_EQ(f.points.at(3, 1).y, 0);
  EXPECT_FLOAT_EQ(f.points.at(3, 1).z, 812.25f);
}

TEST(Depth, WrongTypeOrSizeIsRefused) {
  ScratchDir dir;
  writeBytes(dir.file("cam.yaml"), kCamYaml);
  ASSERT_TRUE(cv::imwrite(dir.file("f.png"), testImage()));
  ASSERT_TRUE(cv::imwrite(dir.file("grey8.png"), testImage()));
  expectOneLine(inputErrorOf([&] { readFrame(dir.file("f.png"), dir.file("grey8.png"), dir.file("cam.yaml")); }),
                dir.file("grey8.png") + ": depth image is 8-bit unsigned, 1 channel; expected 16-bit");
  ASSERT_TRUE(cv::imwrite(dir.file("small_depth.png"), cv::Mat(2, 4, CV_16UC1, cv::Scalar(1000))));
  expectOneLine(
      inputErrorOf([&] { readFrame(dir.file("f.png"), dir.file("small_depth.png"), dir.file("cam.yaml")); }),
      dir.file("small_depth.png") + ": the depth image is 4 x 2 but the image " + dir.file("f.png") + " is 4 x 3");
  ASSERT_TRUE(cv::imwrite(dir.file("big.png"), cv::Mat(4, 5, CV_8UC1, cv::Scalar(1))));
  expectOneLine(inputErrorOf([&] { readFrame(dir.file("big.png"), dir.file("f.png"), dir.file("cam.yaml")); }),
                dir.file("big.png") + ": the image is 5 x 4 pixels but " + dir.file("cam.yaml") + " says 4 x 3");
}

TEST(Images, TypesDecompressionBombsAndTruncation) {
  ScratchDir dir;
  ASSERT_TRUE(cv::imwrite(dir.file("c.png"), cv::Mat(3, 4, CV_8UC3, cv::Scalar(1, 2, 3))));
  EXPECT_EQ(readImage(dir.file("c.png")).type(), CV_8UC3);
  ASSERT_TRUE(cv::imwrite(dir.file("g16.png"), cv::Mat(3, 4, CV_16UC1, cv::Scalar(60000))));
  EXPECT_EQ(readImage(dir.file("g16.png")).at<std::uint16_t>(2, 3), 60000);
  ASSERT_TRUE(cv::imwrite(dir.file("a.png"), cv::Mat(3, 4, CV_8UC4, cv::Scalar(1, 2, 3, 4))));
  EXPECT_EQ(readImage(dir.file("a.png")).type(), CV_8UC3);
  ASSERT_TRUE(cv::imwrite(dir.file("f.tiff"), cv::Mat(3, 4, CV_32FC1, cv::Scalar(1))));
  expectOneLine(inputErrorOf([&] { readImage(dir.file("f.tiff")); }), "image is 32-bit float, 1 channel");

  // A PNG whose header claims 20000 x 20000 pixels: refused before decoding.
  const std::string png = readFile(dir.file("c.png"));
  std::string bomb = png;
  const unsigned char big[8] = {0, 0, 0x4e, 0x20, 0, 0, 0x4e, 0x20};
  bomb.replace(16, 8, reinterpret_cast<const char*>(big), 8);
  writeBytes(dir.file("bomb.png"), bomb);
  expectOneLine(inputErrorOf([&] { readImage(dir.file("bomb.png")); }),
                "image of 20000 x 20000 pixels is larger than 100 megapixels");
  writeBytes(dir.file("cut.png"), png.substr(0, png.size() - 20));
  expectOneLine(inputErrorOf([&] { readImage(dir.file("cut.png")); }), dir.file("cut.png") + ": truncated PNG");
  writeBytes(dir.file("junk.png"), "not an image at all");
  expectOneLine(inputErrorOf([&] { readImage(dir.file("junk.png")); }),
                dir.file("junk.png") + ": not a PNG, TIFF or JPEG file");
  // A PNG whose pixel data is damaged: its CRC no longer matches.
  std::string garbled = png;
  const std::size_t idat = garbled.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  for (std::size_t i = idat + 4; i < idat + 12; ++i) garbled[i] = char(0xff);
  writeBytes(dir.file("garbled.png"), garbled);
  expectOneLine(inputErrorOf([&] { readImage(dir.file("garbled.png")); }),
                "damaged PNG: the IDAT chunk at byte " + std::to_string(idat - 4) + " fails its CRC check");
  // PGM and the other formats OpenCV knows are not read (a PGM header can claim any size).
  writeBytes(dir.file("huge.pgm"), "P5\n30000 30000\n255\n");
  expectOneLine(inputErrorOf([&] { readImage(dir.file("huge.pgm")); }), "not a PNG, TIFF or JPEG file");
  // JPEG (calibration images often are): read; its frame header's size checked before decoding, as a PNG's.
  ASSERT_TRUE(cv::imwrite(dir.file("g.jpg"), cv::Mat(30, 40, CV_8UC1, cv::Scalar(90))));
  const cv::Mat jpeg = readImage(dir.file("g.jpg"));
  EXPECT_EQ(jpeg.cols, 40);
  EXPECT_EQ(jpeg.rows, 30);
  EXPECT_EQ(readGreyImage(dir.file("g.jpg")).type(), CV_8UC1);
  std::string jbomb = readFile(dir.file("g.jpg"));
  std::size_t sof = std::string::npos;
  for (std::size_t i = 2; i + 1 < jbomb.size(); ++i)
    if (static_cast<unsigned char>(jbomb[i]) == 0xFF && static_cast<unsigned char>(jbomb[i + 1]) == 0xC0) {
      sof = i;
      break;
    }
  ASSERT_NE(sof, std::string::npos);
  const unsigned char huge[4] = {0xEA, 0x60, 0xEA, 0x60};  // 60000 x 60000, by hand
  jbomb.replace(sof + 5, 4, reinterpret_cast<const char*>(huge), 4);
  writeBytes(dir.file("bomb.jpg"), jbomb);
  expectOneLine(inputErrorOf([&] { readImage(dir.file("bomb.jpg")); }),
                "image of 60000 x 60000 pixels is larger than 100 megapixels");
  writeBytes(dir.file("cut.jpg"), jbomb.substr(0, sof + 4));
  expectOneLine(inputErrorOf([&] { readImage(dir.file("cut.jpg")); }), dir.file("cut.jpg") + ": truncated JPEG");
  writeBytes(dir.file("empty.png"), "");
  expectOneLine(inputErrorOf([&] { readImage(dir.file("empty.png")); }), "empty");
}

Frame testFrame() {
  Frame f;
  f.intrinsics = parseIntrinsics(kCamYaml, "cam.yaml");
  f.image = testImage();
  f.points = pcl::PointCloud<pcl::PointXYZ>(4, 3);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < 3; ++v)
    for (int u = 0; u < 4; ++u) f.points.at(u, v) = pcl::PointXYZ(float(u) - 1.5f, float(v) - 1, 900.5f + float(u));
  f.points.at(1, 1) = pcl::PointXYZ(nan, nan, nan);
  f.points.at(3, 0) = pcl::PointXYZ(nan, nan, nan);
  f.points.is_dense = false;
  return f;
}

TEST(Frames, WriteReadRoundTripReadByPclAndOpenCv) {
  ScratchDir dir;
  const Frame f = testFrame();
  const std::string prefix = dir.file("frame");
  writeFrame(prefix, f);
  EXPECT_EQ(dir.entries().size(), 3u);

  // PCL's reader: organised 4 x 3, NaN at the same two pixels, the same values elsewhere.
  pcl::PointCloud<pcl::PointXYZ> theirs;
  ASSERT_EQ(pcl::io::loadPCDFile(prefix + ".pcd", theirs), 0);
  ASSERT_EQ(theirs.width, 4u);
  ASSERT_EQ(theirs.height, 3u);
  for (int v = 0; v < 3; ++v)
    for (int u = 0; u < 4; ++u) {
      const auto& a = f.points.at(u, v);
      const auto& b = theirs.at(u, v);
      if (std::isnan(a.x)) {
        EXPECT_TRUE(std::isnan(b.x) && std::isnan(b.y) && std::isnan(b.z)) << u << "," << v;
      } else {
        EXPECT_EQ(a.x, b.x) << u << "," << v;
        EXPECT_EQ(a.y, b.y) << u << "," << v;
        EXPECT_EQ(a.z, b.z) << u << "," << v;
      }
    }
  const cv::Mat img = cv::imread(prefix + ".png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(img.type(), CV_8UC1);
  EXPECT_EQ(cv::countNonZero(img != f.image), 0);

  const Frame r = readFrame(prefix + ".png", prefix + ".pcd", prefix + ".yaml");
  EXPECT_EQ(r.intrinsics.K, f.intrinsics.K);
  EXPECT_EQ(r.intrinsics.depth_scale_mm, 0.5);
  EXPECT_EQ(cv::countNonZero(r.image != f.image), 0);
  ASSERT_EQ(r.points.width, 4u);
  ASSERT_EQ(r.points.height, 3u);
  for (std::size_t i = 0; i < 12; ++i) {
    EXPECT_EQ(std::isnan(r.points[i].x), std::isnan(f.points[i].x)) << i;
    if (!std::isnan(f.points[i].x)) {
      EXPECT_EQ(r.points[i].z, f.points[i].z) << i;
    }
  }
}

TEST(Frames, NothingIsWrittenWhenSizesDisagree) {
  ScratchDir dir;
  Frame f = testFrame();
  f.image = cv::Mat(3, 5, CV_8UC1, cv::Scalar(0));
  expectOneLine(inputErrorOf([&] { writeFrame(dir.file("frame"), f); }), "the image is 5 x 3 pixels");
  f = testFrame();
  f.points = pcl::PointCloud<pcl::PointXYZ>(4, 2);
  expectOneLine(inputErrorOf([&] { writeFrame(dir.file("frame"), f); }), "the point map is 4 x 2");
  f = testFrame();
  f.image = cv::Mat(3, 4, CV_32FC1, cv::Scalar(0));
  expectOneLine(inputErrorOf([&] { writeFrame(dir.file("frame"), f); }), "image is 32-bit float");
  // The folder does not exist: the first file cannot be written, none is left.
  expectOneLine(inputErrorOf([&] { writeFrame(dir.file("missing/frame"), testFrame()); }), "cannot create a file");
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Frames, ACloudThatIsNotOrganisedIsRefused) {
  ScratchDir dir;
  writeBytes(dir.file("cam.yaml"), kCamYaml);
  ASSERT_TRUE(cv::imwrite(dir.file("f.png"), testImage()));
  std::string pcd =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 12\nHEIGHT 1\nPOINTS 12\n"
      "DATA ascii\n";
  for (int i = 0; i < 12; ++i) pcd += "1 2 3\n";
  writeBytes(dir.file("list.pcd"), pcd);
  expectOneLine(inputErrorOf([&] { readFrame(dir.file("f.png"), dir.file("list.pcd"), dir.file("cam.yaml")); }),
                dir.file("list.pcd") + ": the cloud is not organised");
}

TEST(StereoPairs, WriteReadRoundTripAndSizeChecks) {
  ScratchDir dir;
  StereoPair p;
  p.calibration = parseStereo(kStereoYaml, "stereo.yaml");
  p.left = testImage();
  p.right = testImage() + 5;
  writeStereoPair(p, dir.file("left.png"), dir.file("right.png"), dir.file("stereo.yaml"));
  const StereoPair r = readStereoPair(dir.file("left.png"), dir.file("right.png"), dir.file("stereo.yaml"));
  EXPECT_EQ(r.calibration.R, p.calibration.R);
  EXPECT_EQ(r.calibration.T, p.calibration.T);
  EXPECT_EQ(r.calibration.right.K, p.calibration.right.K);
  EXPECT_EQ(r.right.at<std::uint8_t>(2, 3), 28);
  ASSERT_TRUE(cv::imwrite(dir.file("wide.png"), cv::Mat(3, 6, CV_8UC1, cv::Scalar(0))));
  expectOneLine(
      inputErrorOf([&] { readStereoPair(dir.file("left.png"), dir.file("wide.png"), dir.file("stereo.yaml")); }),
      dir.file("wide.png") + ": the image is 6 x 3 pixels but " + dir.file("stereo.yaml") + " says 4 x 3");
}

}  // namespace
}  // namespace wb::vision
