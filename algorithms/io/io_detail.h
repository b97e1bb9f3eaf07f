#pragma once
// Internal helpers of the cloud readers and writers; not part of the public API.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>
#include <system_error>

#include "algorithms/core/cloud.h"
#include "algorithms/core/error.h"
#include "algorithms/core/number_text.h"
#include "algorithms/core/progress.h"

namespace wb::io_detail {

// The whole content of a file, read in one go into one buffer.
class FileBytes {
 public:
  // Throws InputError "<path>: cannot open file (...)", "... is a directory", "... file is empty".
  explicit FileBytes(const std::string& path);
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;
  std::string_view view() const { return {data_, size_}; }

 private:
  void allocate(std::size_t bytes);
  struct Free {
    void operator()(char* p) const { std::free(p); }
  };
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  std::unique_ptr<char, Free> buffer_;
};

// Asks the kernel to back a large, not yet touched buffer with huge pages:
// a fresh 41 MB point array otherwise costs ~10 000 page faults (DESIGN §6).
void adviseHugePages(const void* data, std::size_t bytes);

template <class Vector>
void reserveLarge(Vector& v, std::size_t n) {
  v.reserve(n);
  adviseHugePages(v.data(), n * sizeof(typename Vector::value_type));
}

// Number parsing in the C locale, whole token only (the one parser of numbers as text: see
// algorithms/core/number_text.h). Accepts a leading '+', "nan" and "inf" (the caller decides what non-finite
// values mean).
inline bool parseDouble(std::string_view s, double& out) { return parseNumberText(s, out); }
inline bool parseFloat(std::string_view s, float& out) {
  double d;
  if (!parseDouble(s, d)) return false;
  out = static_cast<float>(d);
  return true;
}
inline bool parseUnsigned(std::string_view s, std::uint64_t& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// A printable excerpt of user text for messages: quoted, control and non-ASCII
// bytes as \xNN, cut after `max` characters.
std::string quote(std::string_view s, std::size_t max = 60);

// Lower-case extension with the dot ("scan.PCD" -> ".pcd"), empty when none.
std::string lowerExtension(const std::string& path);
std::string toLower(std::string_view s);

inline bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
inline std::string_view trim(std::string_view s) {
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
  return s;
}

// Splits on runs of spaces/tabs into `out`; returns the number of tokens.
template <class Container>
std::size_t splitWhitespace(std::string_view line, Container& out) {
  out.clear();
  std::size_t i = 0, n = line.size();
  while (true) {
    while (i < n && isSpace(line[i])) ++i;
    if (i >= n) break;
    const std::size_t start = i;
    while (i < n && !isSpace(line[i])) ++i;
    out.push_back(line.substr(start, i - start));
  }
  return out.size();
}

// Walks a text one line at a time ('\n', '\r\n' or a lone '\r' end a line);
// line numbers start at 1.
// The line terminator of a text: '\r' when its first line ends in a lone CR
// (classic Mac files), '\n' otherwise (LF and CRLF; the CR is trimmed). Decided
// once from the first line, so the hot loop stays one memchr a line.
inline char lineTerminator(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') return '\n';
    if (text[i] == '\r') return i + 1 < text.size() && text[i + 1] == '\n' ? '\n' : '\r';
  }
  return '\n';
}

// The longest line a text cloud, an ASCII PCD/PLY body or a header may have: far beyond any point's or
// header's line, and what keeps a file without line breaks (a 100 MB "line" took 12 s and 1.2 GB to be
// refused, issue 20 §3) from being split into tokens at all.
constexpr std::size_t kMaxTextLineBytes = std::size_t(1) << 20;

class LineReader {
 public:
  // `source` names the file in the message of a line longer than kMaxTextLineBytes.
  explicit LineReader(std::string_view text, std::size_t firstLineNumber = 1, std::string source = {})
      : text_(text), terminator_(lineTerminator(text)), nextNumber_(firstLineNumber), source_(std::move(source)) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const char* begin = text_.data() + pos_;
    const std::size_t rest = text_.size() - pos_;
    const void* nl = std::memchr(begin, terminator_, std::min(rest, kMaxTextLineBytes + 2));
    if (!nl && rest > kMaxTextLineBytes + 1)
      throwInput(source_.empty() ? std::string("input") : source_,
                 "line " + std::to_string(nextNumber_) + " is longer than " + std::to_string(kMaxTextLineBytes >> 20) +
                     " MiB: not a text cloud or header (a binary file, or a file without line breaks)");
    std::size_t len = nl ? std::size_t(static_cast<const char*>(nl) - begin) : rest;
    pos_ += nl ? len + 1 : len;
    if (len > 0 && begin[len - 1] == '\r') --len;
    line = std::string_view(begin, len);
    number_ = nextNumber_++;
    return true;
  }
  std::size_t lineNumber() const { return number_; }  // of the line last returned
  std::size_t offset() const { return pos_; }         // byte offset of the next line
  char terminator() const { return terminator_; }

 private:
  std::string_view text_;
  char terminator_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
  std::size_t nextNumber_;
  std::string source_;
};

// Calls progress every 2^20 items (about 1 M points), as the stages do.
inline void tick(Progress& progress, std::size_t done, std::size_t total) {
  if ((done & 0xfffff) == 0 && done != 0) {
    progress.checkCancelled();
    progress.setProgress(total ? double(done) / double(total) : 0.0);
  }
}

// Sets the pcl::PointCloud bookkeeping once all points are in: the points are
// a list (dropping non-finite points breaks PCL's row/column layout); an
// organised file's grid is kept in Cloud::width, height and pixel instead.
void finishCloud(Cloud& cloud);

// 0x00RRGGBB from three channel values.
inline std::uint32_t packRgb(unsigned r, unsigned g, unsigned b) {
  return (std::uint32_t(r & 0xff) << 16) | (std::uint32_t(g & 0xff) << 8) | std::uint32_t(b & 0xff);
}

// One colour channel from a separate red/green/blue value: integer types hold
// 0..255, float types 0..1 (the convention of the tools that write floats).
inline unsigned colourChannel(double v, bool isFloat) {
  if (isFloat) v *= 255.0;
  if (!(v > 0)) return 0;  // also NaN
  if (v >= 255) return 255;
  return unsigned(std::lround(v));
}

// A label field's value as the cloud keeps it: a whole number in
// [0, 2^32 - 1]; negative, NaN or fractional values of a float-typed field
// are taken as 0 (no label) or rounded.
inline std::uint32_t labelValue(double v) {
  if (!(v > 0)) return 0;
  if (v >= 4294967295.0) return 0xffffffffu;
  return std::uint32_t(std::llround(v));
}

// Buffered binary/text output to a stream in large chunks (the writers'
// per-point appends stay in memory; the stream sees ~1 MB writes).
class ChunkWriter {
 public:
  explicit ChunkWriter(std::ostream& out) : out_(out) { buf_.reserve(kChunk + 256); }
  ~ChunkWriter() { flush(); }
  void append(const void* data, std::size_t n) {
    buf_.append(static_cast<const char*>(data), n);
    if (buf_.size() >= kChunk) flush();
  }
  void append(std::string_view s) { append(s.data(), s.size()); }
  void put(char c) {
    buf_.push_back(c);
    if (buf_.size() >= kChunk) flush();
  }
  template <class T>
  void pod(const T& v) {
    append(&v, sizeof v);
  }
  // Shortest decimal that reads back as exactly this float.
  void number(float v) {
    char tmp[32];
    const auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
    append(tmp, std::size_t(r.ptr - tmp));
  }
  void number(std::uint64_t v) {
    char tmp[32];
    const auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
    append(tmp, std::size_t(r.ptr - tmp));
  }
  void flush() {
    if (!buf_.empty()) out_.write(buf_.data(), std::streamsize(buf_.size()));
    buf_.clear();
  }

 private:
  static constexpr std::size_t kChunk = 1 << 20;
  std::ostream& out_;
  std::string buf_;
};

// Checks the attribute lengths before writing; a bad cloud is a programming error.
void checkWritable(const Cloud& cloud);

}  // namespace wb::io_detail
