#include "algorithms/vision/frame_io.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/io/io_detail.h"  // lowerExtension, the cloud readers' extension rule

namespace wb::vision {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

// cv::Exception's err without OpenCV's file/line prefix, on one line.
std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

std::string sizeText(int w, int h) { return std::to_string(w) + " x " + std::to_string(h); }

std::string typeText(int type) {
  const int depth = CV_MAT_DEPTH(type), channels = CV_MAT_CN(type);
  static const char* const kDepth[] = {"8-bit unsigned", "8-bit signed", "16-bit unsigned", "16-bit signed",
                                       "32-bit integer", "32-bit float", "64-bit float",    "16-bit float"};
  return std::string(depth >= 0 && depth < 8 ? kDepth[depth] : "unknown") + ", " + std::to_string(channels) +
         (channels == 1 ? " channel" : " channels");
}

// ---- FileStorage -----------------------------------------------------------

// OpenCV 4.6's YAML parser can loop forever on malformed text (fuzz_frame_files
// found two such files, one with text after a "---" marker). So the text is
// first parsed in a child process with a time limit, and parsed here only when
// that child finished: a hostile file costs at most the limit, never a hang.
// These files are a few hundred bytes; the second parse costs microseconds.
bool fileStorageFinishes(std::string_view text) {
  constexpr int kLimitMs = 2000;
  int fds[2];
  if (::pipe(fds) != 0) return true;  // no pipe, no check: parse as OpenCV does
  const std::string copy(text);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]), ::close(fds[1]);
    return true;
  }
  if (pid == 0) {
    ::close(fds[0]);
    try {
      cv::FileStorage fs(copy, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    } catch (...) {
    }
    const char done = 1;
    const ssize_t wrote = ::write(fds[1], &done, 1);
    ::_exit(wrote == 1 ? 0 : 1);
  }
  ::close(fds[1]);
  pollfd p{fds[0], POLLIN, 0};
  int ready;
  do ready = ::poll(&p, 1, kLimitMs);
  while (ready < 0 && errno == EINTR);
  char done = 0;
  const bool finished = ready > 0 && ::read(fds[0], &done, 1) == 1 && done == 1;  // EOF: the parser crashed
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  ::close(fds[0]);
  return finished;
}

// Parses FileStorage text (YAML; FileStorage's XML or JSON also work) and
// hands its root to `read`; OpenCV's own errors become one-line InputErrors.
template <class F>
auto withFileStorage(std::string_view text, const std::string& source, const F& read) {
  if (text.empty()) throwInput(source, "file is empty");
  if (!fileStorageFinishes(text))
    throwInput(source, "not a valid OpenCV FileStorage (YAML) file: OpenCV's parser did not finish on it");
  try {
    cv::FileStorage fs(std::string(text), cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!fs.isOpened()) throwInput(source, "not an OpenCV FileStorage (YAML) file");
    const cv::FileNode root = fs.root();
    if (!root.isMap()) throwInput(source, "not an OpenCV FileStorage file of keys and values");
    return read(root);
  } catch (const InputError&) {
    throw;
  } catch (const cv::Exception& e) {
    throwInput(source, "not a valid OpenCV FileStorage (YAML) file: " + oneLine(e.err));
  } catch (const std::exception& e) {
    // FileStorage's parser lets std::length_error and the like out on some malformed files (found by fuzzing).
    throwInput(source, std::string("not a valid OpenCV FileStorage (YAML) file (") + e.what() + ")");
  }
}

bool isNumber(const cv::FileNode& n) { return n.isInt() || n.isReal(); }

// A matrix key: an !!opencv-matrix (rows, cols, data), or a plain list read as
// one row. Parsed by hand so that a file claiming huge sizes allocates nothing.
struct Numbers {
  int rows = 0, cols = 0;
  std::vector<double> v;
  double at(int r, int c) const { return v[std::size_t(r * cols + c)]; }
};

Numbers readNumbers(const cv::FileNode& root, const char* key, const std::string& source) {
  const cv::FileNode n = root[key];
  if (n.empty()) throwInput(source, std::string("missing key ") + key);
  Numbers m;
  cv::FileNode data = n;
  if (n.isMap()) {
    const cv::FileNode rows = n["rows"], cols = n["cols"];
    if (!rows.isInt() || !cols.isInt())
      throwInput(source, std::string(key) + " is not an opencv-matrix (rows, cols and data)");
    m.rows = int(rows), m.cols = int(cols);
    data = n["data"];
    if (m.rows < 0 || m.cols < 0 || m.rows > 64 || m.cols > 64)
      throwInput(source, std::string(key) + " has " + std::to_string(m.rows) + " x " + std::to_string(m.cols) +
                             " values (rows x cols); expected at most 64 x 64");
  } else if (!n.isSeq()) {
    throwInput(source, std::string(key) + " is not a matrix or a list of numbers");
  }
  if (!data.isSeq()) throwInput(source, std::string(key) + " has no data list");
  const std::size_t count = data.size();
  if (!n.isMap()) {
    if (count > 64) throwInput(source, std::string(key) + " has " + std::to_string(count) + " values; at most 64");
    m.rows = count ? 1 : 0, m.cols = int(count);
  }
  if (count != std::size_t(m.rows) * std::size_t(m.cols))
    throwInput(source, std::string(key) + " says " + sizeText(m.rows, m.cols) + " (rows x cols) but holds " +
                           std::to_string(count) + " values");
  m.v.reserve(count);
  for (const cv::FileNode& e : data) {
    if (!isNumber(e)) throwInput(source, std::string(key) + " holds a value that is not a number");
    m.v.push_back(double(e));
  }
  return m;
}

template <int Rows, int Cols>
Eigen::Matrix<double, Rows, Cols> readMatrixOf(const cv::FileNode& root, const char* key, const std::string& source) {
  const Numbers m = readNumbers(root, key, source);
  if (m.rows != Rows || m.cols != Cols)
    throwInput(source, std::string(key) + " must be a " + std::to_string(Rows) + " x " + std::to_string(Cols) +
                           " matrix, found " + sizeText(m.rows, m.cols) + " (rows x cols)");
  Eigen::Matrix<double, Rows, Cols> out;
  for (int r = 0; r < Rows; ++r)
    for (int c = 0; c < Cols; ++c) out(r, c) = m.at(r, c);
  return out;
}

Eigen::Matrix3d readMatrix3(const cv::FileNode& root, const char* key, const std::string& source) {
  return readMatrixOf<3, 3>(root, key, source);
}

std::vector<double> readVector(const cv::FileNode& root, const char* key, const std::string& source) {
  const Numbers m = readNumbers(root, key, source);
  if (m.rows > 1 && m.cols > 1)
    throwInput(source, std::string(key) + " must be one row or one column, found " + sizeText(m.rows, m.cols) +
                           " (rows x cols)");
  return m.v;
}

int readSize(const cv::FileNode& root, const char* key, const std::string& source) {
  const cv::FileNode n = root[key];
  if (n.empty()) throwInput(source, std::string("missing key ") + key);
  if (!n.isInt()) throwInput(source, std::string(key) + " is not a whole number");
  const int v = int(n);
  if (v <= 0 || v > 1000000) throwInput(source, std::string(key) + " = " + std::to_string(v) + " is not in 1..1000000");
  return v;
}

CameraIntrinsics readCamera(const cv::FileNode& root, const char* kKey, const char* dKey, const std::string& source) {
  CameraIntrinsics c;
  c.K = readMatrix3(root, kKey, source);
  c.distortion = readVector(root, dKey, source);
  c.width = readSize(root, "image_width", source);
  c.height = readSize(root, "image_height", source);
  const cv::FileNode s = root["depth_scale_mm"];
  if (!s.empty()) {
    if (!isNumber(s)) throwInput(source, "depth_scale_mm is not a number");
    c.depth_scale_mm = double(s);
  }
  // validate() names camera_matrix and distortion_coefficients; the stereo keys are K1 D1 / K2 D2.
  try {
    c.validate("");
  } catch (const InputError& e) {
    const bool mono = std::string(kKey) == "camera_matrix";
    throwInput(source, (mono ? std::string() : std::string(kKey) + "/" + dKey + ": ") + e.what());
  }
  return c;
}

cv::Mat toMat(const Eigen::MatrixXd& m) {
  cv::Mat out(int(m.rows()), int(m.cols()), CV_64F);
  for (int r = 0; r < out.rows; ++r)
    for (int c = 0; c < out.cols; ++c) out.at<double>(r, c) = m(r, c);
  return out;
}

// Distortion as OpenCV's calibration writes it: one row (5 zeros when there is none).
cv::Mat distortionMat(const std::vector<double>& d) {
  cv::Mat out = cv::Mat::zeros(1, d.empty() ? 5 : int(d.size()), CV_64F);
  for (std::size_t i = 0; i < d.size(); ++i) out.at<double>(0, int(i)) = d[i];
  return out;
}

template <class F>
std::string fileStorageText(const std::string& path, const F& write) {
  try {
    cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    write(fs);
    return fs.releaseAndGetString();
  } catch (const cv::Exception& e) {
    throwInput(path, "cannot write YAML: " + oneLine(e.err));
  }
}

std::string intrinsicsText(const CameraIntrinsics& c, const std::string& path) {
  c.validate(path);
  return fileStorageText(path, [&](cv::FileStorage& fs) {
    fs << "camera_matrix" << toMat(c.K);
    fs << "distortion_coefficients" << distortionMat(c.distortion);
    fs << "image_width" << c.width << "image_height" << c.height;
    fs << "depth_scale_mm" << c.depth_scale_mm;
  });
}

void validateStereo(const StereoCalibration& s, const std::string& source) {
  s.left.validate(source);
  s.right.validate(source);
  if (s.left.width != s.right.width || s.left.height != s.right.height)
    throwInput(source, "the two cameras' image sizes differ (" + sizeText(s.left.width, s.left.height) + " and " +
                           sizeText(s.right.width, s.right.height) + ")");
  const double orthogonality = (s.R.transpose() * s.R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!s.R.allFinite() || !(orthogonality < 1e-4) || !(s.R.determinant() > 0))
    throwInput(source, "R is not a rotation (R^T R = I within 1e-4 and det R = +1 expected; |R^T R - I| = " +
                           formatNumber(orthogonality) + ", det R = " + formatNumber(s.R.determinant()) + ")");
  if (!s.T.allFinite()) throwInput(source, "T holds a non-finite value");
}

// ---- Images ----------------------------------------------------------------

std::uint32_t loadBe32(const unsigned char* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3];
}

void checkPixelCount(std::uint64_t w, std::uint64_t h, const std::string& source) {
  if (w * h > kMaxImagePixels)
    throwInput(source, "image of " + std::to_string(w) + " x " + std::to_string(h) + " pixels is larger than " +
                           std::to_string(kMaxImagePixels / 1000000) + " megapixels");
}

// PNG's CRC-32 (ISO 3309, as zlib's), table-driven.
std::uint32_t pngCrc(const unsigned char* p, std::size_t n) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xffffffffu;
  for (std::size_t i = 0; i < n; ++i) c = table[(c ^ p[i]) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

// PNG: the size from IHDR, and every chunk inside the file and intact (its
// CRC) up to IEND, so that truncated and damaged files are refused here with
// one line (libpng would print its own complaint on stderr first).
void checkPng(std::string_view bytes, const std::string& source) {
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() < 33 || loadBe32(b + 8) != 13 || std::memcmp(b + 12, "IHDR", 4) != 0)
    throwInput(source, "not a PNG file: no IHDR chunk at its start");
  checkPixelCount(loadBe32(b + 16), loadBe32(b + 20), source);
  std::size_t pos = 8;
  while (true) {
    if (bytes.size() - pos < 12)
      throwInput(source,
                 "truncated PNG: the file ends at byte " + std::to_string(bytes.size()) + " before its IEND chunk");
    const std::uint64_t len = loadBe32(b + pos);
    if (len > bytes.size() - pos - 12)
      throwInput(source, "truncated PNG: a chunk at byte " + std::to_string(pos) + " claims " + std::to_string(len) +
                             " bytes but the file ends at byte " + std::to_string(bytes.size()));
    if (pngCrc(b + pos + 4, std::size_t(len) + 4) != loadBe32(b + pos + 8 + len))
      throwInput(source, "damaged PNG: the " + std::string(reinterpret_cast<const char*>(b + pos + 4), 4) +
                             " chunk at byte " + std::to_string(pos) + " fails its CRC check");
    if (std::memcmp(b + pos + 4, "IEND", 4) == 0) return;
    pos += 12 + std::size_t(len);
  }
}

// A checked PNG (checkPng) with only the chunks that make its pixels (IHDR, PLTE, tRNS, IDAT, IEND), or empty
// when it has no others. libpng prints its own warnings on stderr about ancillary chunks ("libpng warning: gAMA:
// gamma value out of range", "iCCP: known incorrect sRGB profile") that OpenCV does not use for the pixels anyway.
std::string pngPixelChunks(std::string_view bytes) {
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  auto isPixelChunk = [&](std::size_t pos) {
    for (const char* t : {"IHDR", "PLTE", "tRNS", "IDAT", "IEND"})
      if (std::memcmp(b + pos + 4, t, 4) == 0) return true;
    return false;
  };
  bool other = false;
  for (std::size_t pos = 8;; pos += 12 + std::size_t(loadBe32(b + pos))) {
    other = other || !isPixelChunk(pos);
    if (std::memcmp(b + pos + 4, "IEND", 4) == 0) break;
  }
  if (!other) return {};
  std::string kept(bytes.substr(0, 8));
  for (std::size_t pos = 8;; pos += 12 + std::size_t(loadBe32(b + pos))) {
    const std::size_t size = 12 + std::size_t(loadBe32(b + pos));
    if (isPixelChunk(pos)) kept.append(bytes.substr(pos, size));
    if (std::memcmp(b + pos + 4, "IEND", 4) == 0) break;
  }
  return kept;
}

// TIFF: the size from the first IFD's ImageWidth (256) and ImageLength (257) tags.
void checkTiff(std::string_view bytes, const std::string& source) {
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  const bool big = b[0] == 'M';
  auto u16 = [&](std::size_t at) { return big ? unsigned(b[at] << 8 | b[at + 1]) : unsigned(b[at + 1] << 8 | b[at]); };
  auto u32 = [&](std::size_t at) {
    return big ? loadBe32(b + at)
               : (std::uint32_t(b[at + 3]) << 24) | (std::uint32_t(b[at + 2]) << 16) | (std::uint32_t(b[at + 1]) << 8) |
                     b[at];
  };
  if (bytes.size() < 8 || u16(2) != 42) throwInput(source, "not a classic TIFF file (BigTIFF is not read)");
  const std::uint64_t ifd = u32(4);
  if (ifd + 2 > bytes.size()) throwInput(source, "truncated TIFF: its first directory lies beyond the file's end");
  const unsigned entries = u16(std::size_t(ifd));
  std::uint64_t w = 0, h = 0;
  for (unsigned i = 0; i < entries; ++i) {
    const std::uint64_t at = ifd + 2 + 12ull * i;
    if (at + 12 > bytes.size()) throwInput(source, "truncated TIFF: its first directory runs past the file's end");
    const unsigned tag = u16(std::size_t(at)), type = u16(std::size_t(at) + 2);
    const std::uint64_t value = type == 3 ? u16(std::size_t(at) + 8) : type == 4 ? u32(std::size_t(at) + 8) : 0;
    if (tag == 256) w = value;
    if (tag == 257) h = value;
  }
  if (w == 0 || h == 0) throwInput(source, "TIFF without ImageWidth and ImageLength in its first directory");
  checkPixelCount(w, h, source);
}

// A JPEG's size from its first start-of-frame segment (SOF0-SOF15 but DHT, JPG and DAC), walked
// segment by segment from SOI; a file without one, or whose segments run past its end, is refused.
void checkJpeg(std::string_view bytes, const std::string& source) {
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  std::size_t at = 2;
  while (at + 4 <= bytes.size()) {
    if (b[at] != 0xFF) throwInput(source, "corrupt JPEG: no segment marker where one must be");
    const unsigned marker = b[at + 1];
    if (marker == 0xFF) {  // fill byte
      ++at;
      continue;
    }
    if (marker == 0xD8 || (marker >= 0xD0 && marker <= 0xD7) || marker == 0x01) {
      at += 2;
      continue;
    }
    const std::size_t length = std::size_t(b[at + 2]) << 8 | b[at + 3];
    if (length < 2 || at + 2 + length > bytes.size()) throwInput(source, "truncated JPEG: a segment runs past the end");
    const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) {
      if (length < 7) throwInput(source, "corrupt JPEG: its frame header is too short");
      const std::uint64_t h = std::uint64_t(b[at + 5]) << 8 | b[at + 6], w = std::uint64_t(b[at + 7]) << 8 | b[at + 8];
      if (w == 0 || h == 0) throwInput(source, "JPEG without a width and height in its frame header");
      checkPixelCount(w, h, source);
      return;
    }
    if (marker == 0xD9 || marker == 0xDA) break;  // end of image, or scan data before any frame header
    at += 2 + length;
  }
  throwInput(source, "corrupt JPEG: no frame header (SOF) before its image data");
}

cv::Mat decodeRaw(std::string_view bytes, const std::string& source) {
  if (bytes.empty()) throwInput(source, "file is empty");
  // PNG, TIFF and JPEG only: their sizes are checked before decoding, and
  // OpenCV's other decoders (PxM, EXR, HDR, ...) are kept away from user files.
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  std::string pixelChunks;
  if (bytes.size() >= 8 && std::memcmp(b, "\x89PNG\r\n\x1a\n", 8) == 0) {
    checkPng(bytes, source);
    pixelChunks = pngPixelChunks(bytes);
    if (!pixelChunks.empty()) bytes = pixelChunks;
  } else if (bytes.size() >= 4 && (std::memcmp(b, "II", 2) == 0 || std::memcmp(b, "MM", 2) == 0)) {
    checkTiff(bytes, source);
  } else if (bytes.size() >= 4 && b[0] == 0xFF && b[1] == 0xD8) {
    checkJpeg(bytes, source);  // calibration images are often JPEG
  } else {
    throwInput(source, "not a PNG, TIFF or JPEG file");
  }
  if (bytes.size() > std::size_t(std::numeric_limits<int>::max()))
    throwInput(source, "image file of " + std::to_string(bytes.size()) + " bytes is larger than 2 GB");
  cv::Mat m;
  try {
    const cv::Mat buf(1, int(bytes.size()), CV_8U, const_cast<char*>(bytes.data()));
    m = cv::imdecode(buf, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throwInput(source, "cannot decode the image: " + oneLine(e.err));
  }
  if (m.empty()) throwInput(source, "cannot decode the image (corrupt PNG or TIFF data)");
  return m;
}

cv::Mat checkedImage(cv::Mat m, const std::string& source) {
  if (m.type() == CV_8UC4) {
    cv::Mat bgr;
    cv::cvtColor(m, bgr, cv::COLOR_BGRA2BGR);
    return bgr;
  }
  if (m.type() != CV_8UC1 && m.type() != CV_16UC1 && m.type() != CV_8UC3)
    throwInput(source,
               "image is " + typeText(m.type()) + "; expected 8- or 16-bit grey or 8-bit colour (1 or 3 channels)");
  return m;
}

void checkFrameImageType(const cv::Mat& m, const std::string& source) {
  if (m.empty()) throwInput(source, "the image is empty");
  if (m.type() != CV_8UC1 && m.type() != CV_16UC1 && m.type() != CV_8UC3)
    throwInput(source, "image is " + typeText(m.type()) + "; expected 8- or 16-bit grey or 8-bit colour");
}

// Writes each (path, bytes) atomically; if one fails, removes those already written.
void writeAllOrNothing(const std::vector<std::pair<std::string, std::string>>& files) {
  std::size_t written = 0;
  try {
    for (const auto& [path, bytes] : files) {
      writeFileAtomically(path, bytes);
      ++written;
    }
  } catch (...) {
    for (std::size_t i = 0; i < written; ++i) std::remove(files[i].first.c_str());
    throw;
  }
}

void checkSizeAgainst(int w, int h, const CameraIntrinsics& c, const std::string& what, const std::string& source,
                      const std::string& intrinsicsSource) {
  if (w != c.width || h != c.height)
    throwInput(source, what + " is " + sizeText(w, h) + " pixels but " + intrinsicsSource + " says " +
                           sizeText(c.width, c.height) + " (image_width x image_height)");
}

}  // namespace

std::string encodeImage(const cv::Mat& m, const std::string& ext, const std::string& path) {
  std::vector<unsigned char> buf;
  try {
    if (!cv::imencode(ext, m, buf)) throwInput(path, "cannot encode the image as " + ext);
  } catch (const cv::Exception& e) {
    throwInput(path, "cannot encode the image as " + ext + ": " + oneLine(e.err));
  }
  return std::string(buf.begin(), buf.end());
}

// ---- Intrinsics and stereo -------------------------------------------------

CameraIntrinsics parseIntrinsics(std::string_view text, const std::string& source) {
  return withFileStorage(text, source, [&](const cv::FileNode& root) {
    return readCamera(root, "camera_matrix", "distortion_coefficients", source);
  });
}

CameraIntrinsics readIntrinsics(const std::string& path) { return parseIntrinsics(readFile(path), path); }

void writeIntrinsics(const CameraIntrinsics& intrinsics, const std::string& path) {
  writeFileAtomically(path, intrinsicsText(intrinsics, path));
}

StereoCalibration parseStereo(std::string_view text, const std::string& source) {
  return withFileStorage(text, source, [&](const cv::FileNode& root) {
    StereoCalibration s;
    s.left = readCamera(root, "K1", "D1", source);
    s.right = readCamera(root, "K2", "D2", source);
    s.R = readMatrix3(root, "R", source);
    const std::vector<double> T = readVector(root, "T", source);
    if (T.size() != 3) throwInput(source, "T must hold 3 values (mm), found " + std::to_string(T.size()));
    s.T = Eigen::Vector3d(T[0], T[1], T[2]);
    if (!root["R1"].empty() || !root["P1"].empty()) {
      StereoRectification r;
      r.R1 = readMatrix3(root, "R1", source);
      r.R2 = readMatrix3(root, "R2", source);
      r.P1 = readMatrixOf<3, 4>(root, "P1", source);
      r.P2 = readMatrixOf<3, 4>(root, "P2", source);
      r.Q = readMatrixOf<4, 4>(root, "Q", source);
      s.rectification = r;
    }
    validateStereo(s, source);
    return s;
  });
}

StereoCalibration readStereo(const std::string& path) { return parseStereo(readFile(path), path); }

std::string stereoText(const StereoCalibration& s, const std::string& path) {
  validateStereo(s, path);
  return fileStorageText(path, [&](cv::FileStorage& fs) {
    fs << "image_width" << s.left.width << "image_height" << s.left.height;
    fs << "K1" << toMat(s.left.K) << "D1" << distortionMat(s.left.distortion);
    fs << "K2" << toMat(s.right.K) << "D2" << distortionMat(s.right.distortion);
    fs << "R" << toMat(s.R) << "T" << toMat(s.T);
    if (s.rectification) {
      const StereoRectification& r = *s.rectification;
      fs << "R1" << toMat(r.R1) << "R2" << toMat(r.R2) << "P1" << toMat(r.P1) << "P2" << toMat(r.P2) << "Q"
         << toMat(r.Q);
    }
  });
}

void writeStereo(const StereoCalibration& stereo, const std::string& path) {
  writeFileAtomically(path, stereoText(stereo, path));
}

StereoPair readStereoPair(const std::string& leftPath, const std::string& rightPath, const std::string& stereoPath) {
  StereoPair p;
  p.calibration = readStereo(stereoPath);
  p.left = readImage(leftPath);
  checkSizeAgainst(p.left.cols, p.left.rows, p.calibration.left, "the image", leftPath, stereoPath);
  p.right = readImage(rightPath);
  checkSizeAgainst(p.right.cols, p.right.rows, p.calibration.right, "the image", rightPath, stereoPath);
  p.source = leftPath + " + " + rightPath;
  return p;
}

void writeStereoPair(const StereoPair& pair, const std::string& leftPath, const std::string& rightPath,
                     const std::string& stereoPath) {
  const std::string yaml = stereoText(pair.calibration, stereoPath);
  checkFrameImageType(pair.left, leftPath);
  checkFrameImageType(pair.right, rightPath);
  checkSizeAgainst(pair.left.cols, pair.left.rows, pair.calibration.left, "the left image", leftPath, stereoPath);
  checkSizeAgainst(pair.right.cols, pair.right.rows, pair.calibration.right, "the right image", rightPath, stereoPath);
  writeAllOrNothing({{leftPath, encodeImage(pair.left, io_detail::lowerExtension(leftPath), leftPath)},
                     {rightPath, encodeImage(pair.right, io_detail::lowerExtension(rightPath), rightPath)},
                     {stereoPath, yaml}});
}

// ---- Images and depth ------------------------------------------------------

cv::Mat decodeImage(std::string_view bytes, const std::string& source) {
  return checkedImage(decodeRaw(bytes, source), source);
}

cv::Mat readImage(const std::string& path) { return decodeImage(readFile(path), path); }

cv::Mat readGreyImage(const std::string& path) {
  cv::Mat image = readImage(path);
  if (image.channels() == 3) cv::cvtColor(image, image, cv::COLOR_BGR2GRAY);
  if (image.depth() == CV_16U) image.convertTo(image, CV_8U, 1.0 / 257);
  return image;
}

cv::Mat readDepth(const std::string& path, const CameraIntrinsics& intrinsics) {
  const cv::Mat raw = decodeRaw(readFile(path), path);
  cv::Mat mm(raw.rows, raw.cols, CV_32F);
  if (raw.type() == CV_16UC1) {
    const float scale = float(intrinsics.depth_scale_mm);
    for (int r = 0; r < raw.rows; ++r) {
      const std::uint16_t* in = raw.ptr<std::uint16_t>(r);
      float* out = mm.ptr<float>(r);
      for (int c = 0; c < raw.cols; ++c) out[c] = in[c] == 0 ? kNan : float(in[c]) * scale;
    }
  } else if (raw.type() == CV_32FC1) {
    for (int r = 0; r < raw.rows; ++r) {
      const float* in = raw.ptr<float>(r);
      float* out = mm.ptr<float>(r);
      // No depth: 0, NaN, and (nonsense for a camera) negative or infinite values.
      for (int c = 0; c < raw.cols; ++c) out[c] = std::isfinite(in[c]) && in[c] > 0 ? in[c] : kNan;
    }
  } else {
    throwInput(path, "depth image is " + typeText(raw.type()) +
                         "; expected 16-bit unsigned grey (PNG, times depth_scale_mm) or 32-bit float (TIFF, mm)");
  }
  return mm;
}

pcl::PointCloud<pcl::PointXYZ> depthToPoints(const cv::Mat& depthMm, const CameraIntrinsics& intrinsics,
                                             const std::string& source) {
  if (depthMm.type() != CV_32FC1) throwInput(source, "depth is " + typeText(depthMm.type()) + ", not 32-bit float");
  checkSizeAgainst(depthMm.cols, depthMm.rows, intrinsics, "the depth image", source, "the intrinsics");
  pcl::PointCloud<pcl::PointXYZ> pts(std::uint32_t(depthMm.cols), std::uint32_t(depthMm.rows));
  pts.is_dense = false;
  for (int v = 0; v < depthMm.rows; ++v) {
    const float* d = depthMm.ptr<float>(v);
    for (int u = 0; u < depthMm.cols; ++u) {
      pcl::PointXYZ& p = pts.at(u, v);
      if (std::isnan(d[u])) {
        p = pcl::PointXYZ(kNan, kNan, kNan);
        continue;
      }
      const Eigen::Vector3d x = intrinsics.backProject(u, v, d[u]);
      p = pcl::PointXYZ(float(x.x()), float(x.y()), float(x.z()));
    }
  }
  return pts;
}

// ---- Frames ----------------------------------------------------------------

std::shared_ptr<Cloud> frameCloud(const Frame& frame) {
  auto cloud = std::make_shared<Cloud>();
  cloud->source = frame.source;
  const auto& grid = frame.points;
  cloud->width = grid.width;
  cloud->height = grid.height;
  if (grid.height <= 1) cloud->width = cloud->height = 0;  // a list, not a grid
  cloud->points->reserve(grid.size());
  if (cloud->isOrganised()) cloud->pixel.reserve(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const pcl::PointXYZ& p = grid[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      ++cloud->dropped;
      continue;
    }
    cloud->points->push_back(p);
    if (cloud->isOrganised()) cloud->pixel.push_back(std::uint32_t(i));
  }
  cloud->points->width = std::uint32_t(cloud->points->size());
  cloud->points->height = 1;
  cloud->points->is_dense = true;
  return cloud;
}

Indices roiPointIndices(const Cloud& cloud, const cv::Rect& roi, const cv::Mat& mask) {
  Indices out;
  if (!cloud.isOrganised()) return out;
  const bool useMask = !mask.empty();
  if (useMask && (mask.type() != CV_8UC1 || mask.cols != static_cast<int>(cloud.width) ||
                  mask.rows != static_cast<int>(cloud.height)))
    throwInput("ROI mask", "must be CV_8UC1 and the cloud's size (" + std::to_string(cloud.width) + " x " +
                               std::to_string(cloud.height) + ")");
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const int u = static_cast<int>(cloud.pixel[i] % cloud.width), v = static_cast<int>(cloud.pixel[i] / cloud.width);
    if (roi.contains(cv::Point(u, v)) && (!useMask || mask.at<std::uint8_t>(v, u))) out.push_back(static_cast<int>(i));
  }
  return out;
}

pcl::PointCloud<pcl::PointXYZ> organisedPoints(const Cloud& cloud) {
  if (!cloud.isOrganised()) throwInput(cloud.source, "the cloud is not organised (HEIGHT 1): no pixel grid");
  pcl::PointCloud<pcl::PointXYZ> grid(cloud.width, cloud.height, pcl::PointXYZ(kNan, kNan, kNan));
  grid.is_dense = false;
  for (std::size_t k = 0; k < cloud.size(); ++k) grid[cloud.pixel[k]] = (*cloud.points)[k];
  return grid;
}

Frame readFrame(const std::string& imagePath, const std::string& cloudOrDepthPath, const std::string& intrinsicsPath) {
  Frame f;
  f.source = imagePath;
  f.intrinsics = readIntrinsics(intrinsicsPath);
  f.image = readImage(imagePath);
  checkSizeAgainst(f.image.cols, f.image.rows, f.intrinsics, "the image", imagePath, intrinsicsPath);
  auto sameAsImage = [&](std::uint32_t w, std::uint32_t h, const std::string& what) {
    if (int(w) != f.image.cols || int(h) != f.image.rows)
      throwInput(cloudOrDepthPath, what + " is " + sizeText(int(w), int(h)) + " but the image " + imagePath + " is " +
                                       sizeText(f.image.cols, f.image.rows));
  };
  if (io_detail::lowerExtension(cloudOrDepthPath) == ".pcd") {
    const auto cloud = readCloud(cloudOrDepthPath);
    if (!cloud->isOrganised())
      throwInput(cloudOrDepthPath,
                 "the cloud is not organised (HEIGHT 1); a frame needs WIDTH x HEIGHT = the image's " +
                     sizeText(f.image.cols, f.image.rows));
    sameAsImage(cloud->width, cloud->height, "the organised cloud (WIDTH x HEIGHT)");
    f.points = organisedPoints(*cloud);
  } else {
    const cv::Mat depth = readDepth(cloudOrDepthPath, f.intrinsics);
    sameAsImage(std::uint32_t(depth.cols), std::uint32_t(depth.rows), "the depth image");
    f.points = depthToPoints(depth, f.intrinsics, cloudOrDepthPath);
  }
  return f;
}

void writeFrame(const std::string& prefix, const Frame& frame) {
  const std::string png = prefix + ".png", pcd = prefix + ".pcd", yaml = prefix + ".yaml";
  // Everything is checked and encoded in memory before the first file is written.
  const std::string yamlText = intrinsicsText(frame.intrinsics, yaml);
  checkFrameImageType(frame.image, png);
  checkSizeAgainst(frame.image.cols, frame.image.rows, frame.intrinsics, "the image", png, "the intrinsics");
  if (frame.points.height <= 1 || int(frame.points.width) != frame.image.cols ||
      int(frame.points.height) != frame.image.rows)
    throwInput(pcd, "the point map is " + sizeText(int(frame.points.width), int(frame.points.height)) +
                        " but the image is " + sizeText(frame.image.cols, frame.image.rows) +
                        " (a frame's points are organised, pixel for pixel)");
  if (frame.points.size() != std::size_t(frame.points.width) * frame.points.height)
    throwInput(pcd, "the point map holds " + std::to_string(frame.points.size()) + " points, not width x height");
  std::ostringstream cloudBytes;
  try {
    writePcd(*frameCloud(frame), cloudBytes, PcdEncoding::Binary, PcdLayout::Organised);
  } catch (const InputError& e) {
    throwInput(pcd, e.what());
  }
  writeAllOrNothing({{png, encodeImage(frame.image, ".png", png)}, {pcd, cloudBytes.str()}, {yaml, yamlText}});
}

}  // namespace wb::vision
