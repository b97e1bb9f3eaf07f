#pragma once
// Helpers for the cloud I/O tests: a scratch folder, raw files, byte builders.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "algorithms/core/cloud.h"
#include "algorithms/core/error.h"
#include "algorithms/io/cloud_io.h"

namespace wb::test {

class ScratchDir {
 public:
  ScratchDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "wb_io_XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(path_)) names.push_back(e.path().filename().string());
    return names;
  }

 private:
  std::filesystem::path path_;
};

inline void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

// Appends the bytes of a value, little or big endian, built by hand (not by the writer under test).
template <class T>
void put(std::string& out, T v, bool bigEndian = false) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof v);
  if (bigEndian)
    for (std::size_t k = sizeof(T); k-- > 0;) out.push_back(char(b[k]));
  else
    out.append(reinterpret_cast<const char*>(b), sizeof b);
}

// The message of the InputError that `f` throws ("" and a test failure if none).
template <class F>
std::string inputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected InputError, nothing was thrown";
  return "";
}

inline pcl::PointXYZ P(float x, float y, float z) { return pcl::PointXYZ(x, y, z); }

// A small cloud with awkward values: negative, tiny, large, many digits.
// Read options that keep every finite value: makeCloud's extreme coordinates
// (3.4e37, 1.2e8) test the writers' exactness, and the default read drops them
// as beyond any camera (CloudReadOptions::max_coordinate).
inline CloudReadOptions exactReadOptions() {
  CloudReadOptions o;
  o.max_coordinate = std::numeric_limits<double>::infinity();
  return o;
}

inline Cloud makeCloud(bool intensity, bool rgb, bool normals) {
  Cloud c;
  const float xyz[][3] = {{0.0f, 0.0f, 0.0f},
                          {1.5f, -2.25f, 3.125f},
                          {-1234.5678f, 1e-7f, 98765.4321f},
                          {0.1f, 0.2f, 0.3f},
                          {3.4e37f, -1.17549435e-38f, 7.0f},
                          {-0.0f, 123456789.0f, -5e-3f}};
  for (const auto& p : xyz) c.points->push_back(P(p[0], p[1], p[2]));
  if (intensity) c.intensity = {0.0f, 1.0f, -2048.0f, 0.333333343f, 65535.0f, 1e-3f};
  if (rgb) c.rgb = {0x000000u, 0xffffffu, 0xff0000u, 0x00ff00u, 0x0000ffu, 0x123456u};
  if (normals)
    c.normals = {Eigen::Vector3f(0, 0, 1),       Eigen::Vector3f(1, 0, 0),
                 Eigen::Vector3f(0.6f, 0.8f, 0), Eigen::Vector3f(-0.57735f, 0.57735f, -0.57735f),
                 Eigen::Vector3f(0, -1, 0),      Eigen::Vector3f(0.1f, 0.2f, 0.97467943f)};
  return c;
}

inline void expectSameCloud(const Cloud& expected, const Cloud& got, const std::string& what) {
  ASSERT_EQ(expected.size(), got.size()) << what;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ((*expected.points)[i].x, (*got.points)[i].x) << what << " point " << i;
    EXPECT_EQ((*expected.points)[i].y, (*got.points)[i].y) << what << " point " << i;
    EXPECT_EQ((*expected.points)[i].z, (*got.points)[i].z) << what << " point " << i;
  }
  EXPECT_EQ(expected.intensity, got.intensity) << what;
  EXPECT_EQ(expected.rgb, got.rgb) << what;
  EXPECT_EQ(expected.label, got.label) << what;
  EXPECT_EQ(expected.distance, got.distance) << what;
  ASSERT_EQ(expected.normals.size(), got.normals.size()) << what;
  for (std::size_t i = 0; i < expected.normals.size(); ++i)
    EXPECT_EQ(expected.normals[i], got.normals[i]) << what << " normal " << i;
  EXPECT_EQ(got.dropped, 0u) << what;
}

}  // namespace wb::test
