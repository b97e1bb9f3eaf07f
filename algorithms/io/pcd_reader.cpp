// PCD reader (PCL's Point Cloud Data format, v0.5-0.7): header, then ascii,
// binary (points stored one after another) or binary_compressed (LZF of the
// fields stored column by column).
#include <algorithm>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "algorithms/io/cloud_io.h"
#include "algorithms/io/io_detail.h"
#include "algorithms/io/lzf.h"

namespace wb {

using namespace io_detail;

namespace {

// Storage type of one field value.
enum class Kind : std::uint8_t { F4, F8, U1, U2, U4, U8, I1, I2, I4, I8 };

bool kindOf(char type, std::uint64_t size, Kind& kind) {
  switch (type) {
    case 'F':
      if (size == 4) return kind = Kind::F4, true;
      if (size == 8) return kind = Kind::F8, true;
      return false;
    case 'U':
      if (size == 1) return kind = Kind::U1, true;
      if (size == 2) return kind = Kind::U2, true;
      if (size == 4) return kind = Kind::U4, true;
      if (size == 8) return kind = Kind::U8, true;
      return false;
    case 'I':
      if (size == 1) return kind = Kind::I1, true;
      if (size == 2) return kind = Kind::I2, true;
      if (size == 4) return kind = Kind::I4, true;
      if (size == 8) return kind = Kind::I8, true;
      return false;
    default:
      return false;
  }
}

bool isFloatKind(Kind k) { return k == Kind::F4 || k == Kind::F8; }

template <class T>
inline T loadRaw(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline double loadNumber(const unsigned char* p, Kind k) {
  switch (k) {
    case Kind::F4:
      return loadRaw<float>(p);
    case Kind::F8:
      return loadRaw<double>(p);
    case Kind::U1:
      return *p;
    case Kind::U2:
      return loadRaw<std::uint16_t>(p);
    case Kind::U4:
      return loadRaw<std::uint32_t>(p);
    case Kind::U8:
      return double(loadRaw<std::uint64_t>(p));
    case Kind::I1:
      return static_cast<std::int8_t>(*p);
    case Kind::I2:
      return loadRaw<std::int16_t>(p);
    case Kind::I4:
      return loadRaw<std::int32_t>(p);
    case Kind::I8:
      return double(loadRaw<std::int64_t>(p));
  }
  return 0;
}

inline float loadFloat(const unsigned char* p, Kind k) {
  if (k == Kind::F4) return loadRaw<float>(p);  // the usual case first
  return static_cast<float>(loadNumber(p, k));
}

struct PcdField {
  std::string name;
  std::uint64_t size = 0;
  char type = 0;
  std::uint64_t count = 1;
  Kind kind = Kind::F4;
  std::uint64_t offset = 0;      // within a binary point record
  std::uint64_t firstToken = 0;  // index of its first value on an ascii line
};

enum class PcdData { Ascii, Binary, Compressed };

struct PcdHeader {
  std::vector<PcdField> fields;
  std::uint64_t width = 0, height = 1, points = 0;
  bool hasWidth = false, hasHeight = false, hasPoints = false;
  PcdData data = PcdData::Ascii;
  std::size_t dataOffset = 0;      // byte offset of the first data byte
  std::size_t lastHeaderLine = 0;  // line number of the DATA line
  std::uint64_t pointSize = 0;     // bytes of one binary record
  std::uint64_t valuesPerPoint = 0;
};

// Where each attribute comes from: index into fields, or -1.
struct PcdRoles {
  int x = -1, y = -1, z = -1, intensity = -1, rgb = -1, r = -1, g = -1, b = -1, nx = -1, ny = -1, nz = -1;
  int label = -1, distance = -1;
  bool hasNormals() const { return nx >= 0 && ny >= 0 && nz >= 0; }
  bool hasChannels() const { return r >= 0 && g >= 0 && b >= 0; }
};

const char* const kKeywords = "VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS or DATA";

PcdHeader parseHeader(std::string_view bytes, const std::string& source) {
  PcdHeader h;
  LineReader lines(bytes, 1, source);
  std::string_view line;
  std::vector<std::string_view> tok;
  std::vector<std::string> names;
  std::vector<std::uint64_t> sizes, counts;
  std::vector<char> types;
  std::size_t fieldsLine = 0, sizeLine = 0, typeLine = 0, countLine = 0, widthLine = 0, heightLine = 0, pointsLine = 0;
  bool sawData = false;
  auto fail = [&](const std::string& what) {
    throwInput(source, "line " + std::to_string(lines.lineNumber()) + ": " + what);
  };
  auto unsignedValue = [&](std::string_view keyword, std::string_view t) {
    std::uint64_t v;
    if (!parseUnsigned(t, v)) fail(std::string(keyword) + " value " + quote(t) + " is not a whole number");
    return v;
  };
  auto single = [&](std::string_view keyword) {
    if (tok.size() != 2)
      fail(std::string(keyword) + " needs exactly one value, found " + std::to_string(tok.size() - 1));
    return unsignedValue(keyword, tok[1]);
  };
  auto once = [&](std::size_t& seenOnLine, std::string_view keyword) {
    if (seenOnLine != 0)
      fail("second " + std::string(keyword) + " line (the first is line " + std::to_string(seenOnLine) + ")");
    seenOnLine = lines.lineNumber();
  };

  while (!sawData && lines.next(line)) {
    const std::string_view t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    splitWhitespace(t, tok);
    const std::string key = toLower(tok[0]);
    if (key == "version") {
      // Any version: the keywords below are what matter.
    } else if (key == "fields" || key == "columns") {
      once(fieldsLine, "FIELDS");
      if (tok.size() < 2) fail("FIELDS names no fields");
      for (std::size_t i = 1; i < tok.size(); ++i) names.emplace_back(tok[i]);
    } else if (key == "size") {
      once(sizeLine, "SIZE");
      for (std::size_t i = 1; i < tok.size(); ++i) sizes.push_back(unsignedValue("SIZE", tok[i]));
    } else if (key == "type") {
      once(typeLine, "TYPE");
      for (std::size_t i = 1; i < tok.size(); ++i) {
        const std::string v = toLower(tok[i]);
        if (v != "f" && v != "u" && v != "i") fail("TYPE value " + quote(tok[i]) + " is not F, U or I");
        types.push_back(char(v[0] - 'a' + 'A'));
      }
    } else if (key == "count") {
      once(countLine, "COUNT");
      for (std::size_t i = 1; i < tok.size(); ++i) {
        const std::uint64_t c = unsignedValue("COUNT", tok[i]);
        if (c == 0 || c > (1u << 24)) fail("COUNT value " + quote(tok[i]) + " must be between 1 and 16777216");
        counts.push_back(c);
      }
    } else if (key == "width") {
      once(widthLine, "WIDTH");
      h.width = single("WIDTH");
      h.hasWidth = true;
    } else if (key == "height") {
      once(heightLine, "HEIGHT");
      h.height = single("HEIGHT");
      h.hasHeight = true;
    } else if (key == "viewpoint") {
      // The sensor pose is not part of wb::Cloud; check only that it is numbers.
      if (tok.size() != 8)
        fail("VIEWPOINT needs 7 values (tx ty tz qw qx qy qz), found " + std::to_string(tok.size() - 1));
      for (std::size_t i = 1; i < tok.size(); ++i) {
        double v = 0;
        if (!parseDouble(tok[i], v)) fail("VIEWPOINT value " + quote(tok[i]) + " is not a number");
      }
    } else if (key == "points") {
      once(pointsLine, "POINTS");
      h.points = single("POINTS");
      h.hasPoints = true;
    } else if (key == "data") {
      if (tok.size() != 2) fail("DATA needs one value: ascii, binary or binary_compressed");
      const std::string v = toLower(tok[1]);
      if (v == "ascii")
        h.data = PcdData::Ascii;
      else if (v == "binary")
        h.data = PcdData::Binary;
      else if (v == "binary_compressed")
        h.data = PcdData::Compressed;
      else
        fail("DATA must be ascii, binary or binary_compressed, found " + quote(tok[1]));
      sawData = true;
      h.dataOffset = lines.offset();
      h.lastHeaderLine = lines.lineNumber();
    } else {
      fail("unknown header keyword " + quote(tok[0]) + " (expected " + kKeywords + ")");
    }
  }
  if (!sawData)
    throwInput(source, "not a complete PCD header: no DATA line (the file ends after line " +
                           std::to_string(lines.lineNumber()) + ")");

  auto headerFail = [&](const std::string& what) { throwInput(source, "PCD header: " + what); };
  if (names.empty()) headerFail("no FIELDS line");
  if (sizeLine == 0) headerFail("no SIZE line");
  if (typeLine == 0) headerFail("no TYPE line");
  auto sameCount = [&](std::size_t n, const char* keyword, std::size_t line) {
    if (n != names.size())
      headerFail(std::string(keyword) + " on line " + std::to_string(line) + " has " + std::to_string(n) +
                 " values but FIELDS on line " + std::to_string(fieldsLine) + " names " + std::to_string(names.size()) +
                 " fields");
  };
  sameCount(sizes.size(), "SIZE", sizeLine);
  sameCount(types.size(), "TYPE", typeLine);
  if (countLine != 0)
    sameCount(counts.size(), "COUNT", countLine);
  else
    counts.assign(names.size(), 1);

  std::uint64_t offset = 0, tokens = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    PcdField f;
    f.name = names[i];
    f.size = sizes[i];
    f.type = types[i];
    f.count = counts[i];
    if (!kindOf(f.type, f.size, f.kind))
      headerFail("field " + quote(f.name) + " has TYPE " + f.type + " with SIZE " + std::to_string(f.size) +
                 " (expected F with 4 or 8, U or I with 1, 2, 4 or 8)");
    f.offset = offset;
    f.firstToken = tokens;
    offset += f.size * f.count;  // sizes <= 8 and counts <= 2^24: no overflow
    tokens += f.count;
    h.fields.push_back(std::move(f));
  }
  h.pointSize = offset;
  h.valuesPerPoint = tokens;

  if (!h.hasWidth && !h.hasPoints) headerFail("neither WIDTH nor POINTS gives the number of points");
  if (!h.hasWidth) {
    h.width = h.points;
    h.height = 1;
  }
  std::uint64_t wh = 0;
  if (__builtin_mul_overflow(h.width, h.height, &wh))
    headerFail("WIDTH " + std::to_string(h.width) + " x HEIGHT " + std::to_string(h.height) + " is too large");
  if (!h.hasPoints) h.points = wh;
  if (wh != h.points)
    headerFail("POINTS " + std::to_string(h.points) + " (line " + std::to_string(pointsLine) +
               ") but WIDTH x HEIGHT = " + std::to_string(h.width) + " x " + std::to_string(h.height) + " = " +
               std::to_string(wh));
  return h;
}

PcdRoles findRoles(const PcdHeader& h, const std::string& source) {
  PcdRoles r;
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    const std::string name = toLower(h.fields[i].name);
    const int idx = int(i);
    auto take = [&](int& slot) {
      if (slot < 0) slot = idx;  // a repeated name: the first one wins, as in PCL
    };
    if (name == "x")
      take(r.x);
    else if (name == "y")
      take(r.y);
    else if (name == "z")
      take(r.z);
    else if (name == "intensity")
      take(r.intensity);
    else if ((name == "rgb" || name == "rgba") && h.fields[i].size == 4)
      take(r.rgb);
    else if (name == "r" || name == "red")
      take(r.r);
    else if (name == "g" || name == "green")
      take(r.g);
    else if (name == "b" || name == "blue")
      take(r.b);
    else if (name == "normal_x" || name == "nx")
      take(r.nx);
    else if (name == "normal_y" || name == "ny")
      take(r.ny);
    else if (name == "normal_z" || name == "nz")
      take(r.nz);
    else if (name == "label")
      take(r.label);
    else if (name == "distance")
      take(r.distance);
    // Anything else (curvature, padding "_", ...) is skipped.
  }
  if (r.x < 0 || r.y < 0 || r.z < 0) {
    std::string list;
    for (const auto& f : h.fields) list += (list.empty() ? "" : " ") + f.name;
    throwInput(source, "PCD header: FIELDS (" + list + ") lacks x, y and z");
  }
  return r;
}

// Where field values of point i are: base + i * stride (binary and the
// columns of binary_compressed alike).
struct Column {
  const unsigned char* base = nullptr;
  std::size_t stride = 0;
  Kind kind = Kind::F4;
  const unsigned char* at(std::size_t i) const { return base + i * stride; }
};

struct Columns {
  Column x, y, z, intensity, rgb, r, g, b, nx, ny, nz, label, distance;
};

// Finite test on the exponent bits, combined without branches.
inline bool finite3(float x, float y, float z) {
  std::uint32_t a, b, c;
  std::memcpy(&a, &x, 4);
  std::memcpy(&b, &y, 4);
  std::memcpy(&c, &z, 4);
  constexpr std::uint32_t kExp = 0x7f800000u;
  return ((a & kExp) != kExp) & ((b & kExp) != kExp) & ((c & kExp) != kExp);
}

// How x y z are stored: any types; three 4-byte floats; three adjacent 4-byte floats (x y z in a record).
enum class XyzLayout { Generic, F4, F4Adjacent };

// Pass 1 reads x y z through this iterator: std::vector::assign allocates
// once and constructs each point straight from the file's bytes, so the
// 16-byte points are written once (resize() would first write default
// points: a whole extra pass over ~40 MB). Dereferencing counts non-finite
// points; each element is dereferenced at least once, so a zero count means
// that every point is finite.
template <XyzLayout kLayout>
class XyzIterator {
 public:
  using iterator_category = std::random_access_iterator_tag;
  using value_type = pcl::PointXYZ;
  using difference_type = std::ptrdiff_t;
  using pointer = void;
  using reference = pcl::PointXYZ;
  XyzIterator(const Columns* c, std::size_t i, std::size_t* nonFinite) : c_(c), i_(i), nonFinite_(nonFinite) {}
  pcl::PointXYZ operator*() const {
    float x, y, z;
    if constexpr (kLayout == XyzLayout::F4Adjacent) {
      float xyz[3];
      std::memcpy(xyz, c_->x.at(i_), 12);
      x = xyz[0], y = xyz[1], z = xyz[2];
    } else if constexpr (kLayout == XyzLayout::F4) {
      x = loadRaw<float>(c_->x.at(i_));
      y = loadRaw<float>(c_->y.at(i_));
      z = loadRaw<float>(c_->z.at(i_));
    } else {
      x = loadFloat(c_->x.at(i_), c_->x.kind);
      y = loadFloat(c_->y.at(i_), c_->y.kind);
      z = loadFloat(c_->z.at(i_), c_->z.kind);
    }
    *nonFinite_ += !finite3(x, y, z);
    return pcl::PointXYZ(x, y, z);
  }
  XyzIterator& operator++() { return ++i_, *this; }
  XyzIterator operator++(int) {
    XyzIterator t = *this;
    return ++i_, t;
  }
  XyzIterator& operator--() { return --i_, *this; }
  XyzIterator operator--(int) {
    XyzIterator t = *this;
    return --i_, t;
  }
  XyzIterator& operator+=(difference_type d) { return i_ += std::size_t(d), *this; }
  XyzIterator& operator-=(difference_type d) { return i_ -= std::size_t(d), *this; }
  XyzIterator operator-(difference_type d) const { return XyzIterator(c_, i_ - std::size_t(d), nonFinite_); }
  pcl::PointXYZ operator[](difference_type d) const { return *(*this + d); }
  XyzIterator operator+(difference_type d) const { return XyzIterator(c_, i_ + std::size_t(d), nonFinite_); }
  difference_type operator-(const XyzIterator& o) const { return difference_type(i_) - difference_type(o.i_); }
  bool operator==(const XyzIterator& o) const { return i_ == o.i_; }
  bool operator!=(const XyzIterator& o) const { return i_ != o.i_; }
  bool operator<(const XyzIterator& o) const { return i_ < o.i_; }
  bool operator>(const XyzIterator& o) const { return i_ > o.i_; }
  bool operator<=(const XyzIterator& o) const { return i_ <= o.i_; }
  bool operator>=(const XyzIterator& o) const { return i_ >= o.i_; }

 private:
  const Columns* c_;
  std::size_t i_;
  std::size_t* nonFinite_;
};

// Reads x y z of points [0, n) into pts, dropping non-finite ones; returns how many were dropped.
template <XyzLayout kLayout>
std::size_t convertXyz(const Columns& c, std::size_t n,
                       std::vector<pcl::PointXYZ, Eigen::aligned_allocator<pcl::PointXYZ>>& pts, Progress& progress) {
  constexpr std::size_t kChunk = std::size_t(1) << 20;  // progress and cancellation every ~1 M points
  std::size_t nonFinite = 0;
  pts.clear();
  reserveLarge(pts, n);
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    if (begin != 0) {
      progress.checkCancelled();
      progress.setProgress(0.8 * double(begin) / double(n));
    }
    const std::size_t end = std::min(n, begin + kChunk);
    // Within capacity: insert at the end constructs in place, no reallocation.
    pts.insert(pts.end(), XyzIterator<kLayout>(&c, begin, &nonFinite), XyzIterator<kLayout>(&c, end, &nonFinite));
  }
  if (nonFinite == 0) return 0;
  // Organised clouds: move the finite points to the front, without a branch per point.
  std::size_t kept = 0;
  pcl::PointXYZ* p = pts.data();
  for (std::size_t i = 0; i < n; ++i) {
    p[kept] = p[i];
    kept += finite3(p[i].x, p[i].y, p[i].z);
  }
  pts.resize(kept);
  return n - kept;
}

// Pass 2, one per attribute: f(source index, destination index) for the kept points.
template <class F>
void forKept(const Columns& c, std::size_t n, bool anyDropped, const F& f) {
  if (!anyDropped) {
    for (std::size_t i = 0; i < n; ++i) f(i, i);
    return;
  }
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (finite3(loadFloat(c.x.at(i), c.x.kind), loadFloat(c.y.at(i), c.y.kind), loadFloat(c.z.at(i), c.z.kind)))
      f(i, k++);
}

// Organised files (HEIGHT > 1): the pixel of each kept point, in file order
// (row-major), without a branch per point. Unorganised files skip this.
void keepPixels(const Columns& c, std::size_t n, bool anyDropped, Cloud& cloud) {
  auto& pixel = cloud.pixel;
  reserveLarge(pixel, n);
  pixel.resize(n);
  std::uint32_t* out = pixel.data();
  if (!anyDropped) {
    for (std::size_t i = 0; i < n; ++i) out[i] = std::uint32_t(i);
    return;
  }
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    out[k] = std::uint32_t(i);
    k += finite3(loadFloat(c.x.at(i), c.x.kind), loadFloat(c.y.at(i), c.y.kind), loadFloat(c.z.at(i), c.z.kind));
  }
  pixel.resize(k);
}

void convertBinary(const Columns& c, const PcdRoles& roles, std::size_t n, bool organised, Cloud& cloud,
                   Progress& progress) {
  auto& pts = cloud.points->points;
  const bool allF4 = c.x.kind == Kind::F4 && c.y.kind == Kind::F4 && c.z.kind == Kind::F4;
  const bool adjacent = allF4 && c.y.base == c.x.base + 4 && c.z.base == c.x.base + 8 && c.x.stride == c.y.stride &&
                        c.x.stride == c.z.stride;
  cloud.dropped = adjacent ? convertXyz<XyzLayout::F4Adjacent>(c, n, pts, progress)
                  : allF4  ? convertXyz<XyzLayout::F4>(c, n, pts, progress)
                           : convertXyz<XyzLayout::Generic>(c, n, pts, progress);
  const std::size_t kept = pts.size();
  const bool anyDropped = cloud.dropped != 0;
  if (organised) keepPixels(c, n, anyDropped, cloud);

  if (roles.intensity >= 0) {
    reserveLarge(cloud.intensity, kept);
    cloud.intensity.resize(kept);
    float* out = cloud.intensity.data();
    forKept(c, n, anyDropped,
            [&](std::size_t i, std::size_t k) { out[k] = loadFloat(c.intensity.at(i), c.intensity.kind); });
  }
  if (roles.rgb >= 0 || roles.hasChannels()) {
    reserveLarge(cloud.rgb, kept);
    cloud.rgb.resize(kept);
    std::uint32_t* out = cloud.rgb.data();
    if (roles.rgb >= 0) {
      // Packed rgb/rgba, float or integer typed: the same 4 bytes, 0xAARRGGBB; alpha dropped.
      forKept(c, n, anyDropped,
              [&](std::size_t i, std::size_t k) { out[k] = loadRaw<std::uint32_t>(c.rgb.at(i)) & 0xffffffu; });
    } else {
      const bool isFloat = isFloatKind(c.r.kind);
      forKept(c, n, anyDropped, [&](std::size_t i, std::size_t k) {
        out[k] = packRgb(colourChannel(loadNumber(c.r.at(i), c.r.kind), isFloat),
                         colourChannel(loadNumber(c.g.at(i), c.g.kind), isFloat),
                         colourChannel(loadNumber(c.b.at(i), c.b.kind), isFloat));
      });
    }
  }
  if (roles.label >= 0) {
    reserveLarge(cloud.label, kept);
    cloud.label.resize(kept);
    std::uint32_t* out = cloud.label.data();
    forKept(c, n, anyDropped,
            [&](std::size_t i, std::size_t k) { out[k] = labelValue(loadNumber(c.label.at(i), c.label.kind)); });
  }
  if (roles.distance >= 0) {
    reserveLarge(cloud.distance, kept);
    cloud.distance.resize(kept);
    float* out = cloud.distance.data();
    forKept(c, n, anyDropped,
            [&](std::size_t i, std::size_t k) { out[k] = loadFloat(c.distance.at(i), c.distance.kind); });
  }
  if (roles.hasNormals()) {
    reserveLarge(cloud.normals, kept);
    cloud.normals.resize(kept);
    Eigen::Vector3f* out = cloud.normals.data();
    forKept(c, n, anyDropped, [&](std::size_t i, std::size_t k) {
      out[k] = Eigen::Vector3f(loadFloat(c.nx.at(i), c.nx.kind), loadFloat(c.ny.at(i), c.ny.kind),
                               loadFloat(c.nz.at(i), c.nz.kind));
    });
  }
}

template <class PlaceField>
Columns columnsFor(const PcdHeader& h, const PcdRoles& roles, const PlaceField& placeField) {
  Columns c;
  auto set = [&](Column& col, int field) {
    if (field >= 0) col = placeField(h.fields[std::size_t(field)]);
  };
  set(c.x, roles.x);
  set(c.y, roles.y);
  set(c.z, roles.z);
  set(c.intensity, roles.intensity);
  set(c.rgb, roles.rgb);
  set(c.r, roles.r);
  set(c.g, roles.g);
  set(c.b, roles.b);
  set(c.nx, roles.nx);
  set(c.ny, roles.ny);
  set(c.nz, roles.nz);
  set(c.label, roles.label);
  set(c.distance, roles.distance);
  return c;
}

[[noreturn]] void throwTruncated(const std::string& source, const PcdHeader& h, std::uint64_t need,
                                 std::size_t available) {
  throwInput(source, "truncated: header says " + std::to_string(h.points) + " points of " +
                         std::to_string(h.pointSize) + " bytes (" + std::to_string(need) + " bytes) but only " +
                         std::to_string(available) + " bytes follow the header at byte offset " +
                         std::to_string(h.dataOffset));
}

void readBinary(std::string_view bytes, const PcdHeader& h, const PcdRoles& roles, const std::string& source,
                Cloud& cloud, Progress& progress) {
  const std::size_t available = bytes.size() - h.dataOffset;
  std::uint64_t need = 0;
  if (__builtin_mul_overflow(h.points, h.pointSize, &need)) need = std::numeric_limits<std::uint64_t>::max();
  if (need > available) throwTruncated(source, h, need, available);
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data()) + h.dataOffset;
  const Columns c = columnsFor(h, roles, [&](const PcdField& f) {
    return Column{data + f.offset, std::size_t(h.pointSize), f.kind};
  });
  convertBinary(c, roles, std::size_t(h.points), cloud.isOrganised(), cloud, progress);
}

void readCompressed(std::string_view bytes, const PcdHeader& h, const PcdRoles& roles, const std::string& source,
                    Cloud& cloud, Progress& progress) {
  const std::size_t available = bytes.size() - h.dataOffset;
  if (available < 8)
    throwInput(source, "truncated: binary_compressed data starts with two 4-byte sizes but only " +
                           std::to_string(available) + " bytes follow the header at byte offset " +
                           std::to_string(h.dataOffset));
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data()) + h.dataOffset;
  const std::uint64_t compressedSize = loadRaw<std::uint32_t>(data);
  const std::uint64_t uncompressedSize = loadRaw<std::uint32_t>(data + 4);
  // Padding fields ("_") are not stored in compressed data (PCL drops them).
  std::uint64_t storedPointSize = 0;
  for (const auto& f : h.fields)
    if (f.name != "_") storedPointSize += f.size * f.count;
  std::uint64_t need = 0;
  const bool overflow = __builtin_mul_overflow(h.points, storedPointSize, &need);
  if (overflow || need != uncompressedSize)
    throwInput(source, "binary_compressed: the data says it holds " + std::to_string(uncompressedSize) +
                           " bytes but the header's " + std::to_string(h.points) + " points of " +
                           std::to_string(storedPointSize) + " bytes need " +
                           (overflow ? std::string("more than 2^64") : std::to_string(need)));
  if (compressedSize > available - 8)
    throwInput(source, "truncated: binary_compressed data says " + std::to_string(compressedSize) +
                           " compressed bytes but only " + std::to_string(available - 8) +
                           " bytes follow at byte offset " + std::to_string(h.dataOffset + 8));
  // An LZF back reference of 3 bytes makes at most 264: anything claiming
  // more is corrupt, and must not make us allocate gigabytes.
  if (uncompressedSize > compressedSize * 88 + 64)
    throwInput(source, "binary_compressed: " + std::to_string(compressedSize) + " compressed bytes cannot hold " +
                           std::to_string(uncompressedSize) + " bytes: the data is corrupt");

  std::unique_ptr<unsigned char[]> buf(new unsigned char[std::max<std::uint64_t>(uncompressedSize, 1)]);
  adviseHugePages(buf.get(), uncompressedSize);
  const auto r = lzf::decompress(data + 8, compressedSize, buf.get(), uncompressedSize);
  if (!r.ok || r.written != uncompressedSize)
    throwInput(source, "binary_compressed: corrupt data at byte offset " +
                           std::to_string(h.dataOffset + 8 + r.inputOffset) + " (" +
                           (r.ok ? "decompresses to " + std::to_string(r.written) + " bytes instead of " +
                                       std::to_string(uncompressedSize)
                                 : std::string(r.problem)) +
                           ")");
  // Fields are stored column by column: all x, then all y, ...
  std::vector<std::uint64_t> columnStart(h.fields.size(), 0);
  std::uint64_t start = 0;
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    columnStart[i] = start;
    if (h.fields[i].name != "_") start += h.fields[i].size * h.fields[i].count * h.points;
  }
  const Columns c = columnsFor(h, roles, [&](const PcdField& f) {
    const std::size_t i = std::size_t(&f - h.fields.data());
    return Column{buf.get() + columnStart[i], std::size_t(f.size * f.count), f.kind};
  });
  convertBinary(c, roles, std::size_t(h.points), cloud.isOrganised(), cloud, progress);
}

void readAscii(std::string_view bytes, const PcdHeader& h, const PcdRoles& roles, const std::string& source,
               Cloud& cloud, Progress& progress) {
  const std::string_view body = bytes.substr(h.dataOffset);
  LineReader lines(body, h.lastHeaderLine + 1, source);
  const bool wantI = roles.intensity >= 0, wantPacked = roles.rgb >= 0;
  const bool wantChannels = !wantPacked && roles.hasChannels(), wantN = roles.hasNormals();
  const bool wantL = roles.label >= 0, wantD = roles.distance >= 0;
  // Each value takes at least two bytes ("0 "): never reserve more than the file can hold.
  const std::size_t n = std::size_t(std::min<std::uint64_t>(h.points, body.size() / (2 * h.valuesPerPoint) + 1));
  auto& pts = cloud.points->points;
  reserveLarge(pts, n);
  if (wantI) cloud.intensity.reserve(n);
  if (wantPacked || wantChannels) cloud.rgb.reserve(n);
  if (wantN) cloud.normals.reserve(n);
  if (wantL) cloud.label.reserve(n);
  if (wantD) cloud.distance.reserve(n);
  const bool organised = cloud.isOrganised();
  if (organised) cloud.pixel.reserve(n);

  std::vector<std::string_view> tok;
  std::string_view line;
  std::uint64_t read = 0;
  auto fail = [&](const std::string& what) {
    throwInput(source, "line " + std::to_string(lines.lineNumber()) + ": " + what);
  };
  auto number = [&](int field) {
    const PcdField& f = h.fields[std::size_t(field)];
    const std::string_view t = tok[f.firstToken];
    double v = 0;
    if (!parseDouble(t, v)) fail("value " + quote(t) + " of field " + quote(f.name) + " is not a number");
    return v;
  };
  while (read < h.points && lines.next(line)) {
    if (trim(line).empty()) continue;
    tick(progress, std::size_t(read), std::size_t(h.points));
    ++read;
    if (splitWhitespace(line, tok) != h.valuesPerPoint)
      fail("expected " + std::to_string(h.valuesPerPoint) + " values (as FIELDS, COUNT say), found " +
           std::to_string(tok.size()) + ": " + quote(line));
    const float x = float(number(roles.x)), y = float(number(roles.y)), z = float(number(roles.z));
    float intensity = 0;
    std::uint32_t rgb = 0;
    Eigen::Vector3f normal;
    if (wantI) intensity = float(number(roles.intensity));
    if (wantPacked) {
      // PCL writes a float "rgb" field as the integer of its bits; older files wrote the float itself.
      const PcdField& f = h.fields[std::size_t(roles.rgb)];
      const std::string_view t = tok[f.firstToken];
      std::uint64_t bits;
      double v = 0;
      if (parseUnsigned(t, bits)) {
        rgb = std::uint32_t(bits);
      } else if (parseDouble(t, v)) {
        if (isFloatKind(f.kind)) {
          const float fv = float(v);
          std::memcpy(&rgb, &fv, 4);
        } else {
          rgb = v > 0 && v < 4294967296.0 ? std::uint32_t(v) : 0;
        }
      } else {
        fail("value " + quote(t) + " of field " + quote(f.name) + " is not a number");
      }
      rgb &= 0xffffffu;
    }
    if (wantChannels) {
      const bool isFloat = isFloatKind(h.fields[std::size_t(roles.r)].kind);
      rgb = packRgb(colourChannel(number(roles.r), isFloat), colourChannel(number(roles.g), isFloat),
                    colourChannel(number(roles.b), isFloat));
    }
    if (wantN) normal = Eigen::Vector3f(float(number(roles.nx)), float(number(roles.ny)), float(number(roles.nz)));
    const std::uint32_t label = wantL ? labelValue(number(roles.label)) : 0;
    const float distance = wantD ? float(number(roles.distance)) : 0.0f;
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) continue;
    if (organised) cloud.pixel.push_back(std::uint32_t(read - 1));
    pts.emplace_back(x, y, z);
    if (wantI) cloud.intensity.push_back(intensity);
    if (wantPacked || wantChannels) cloud.rgb.push_back(rgb);
    if (wantN) cloud.normals.push_back(normal);
    if (wantL) cloud.label.push_back(label);
    if (wantD) cloud.distance.push_back(distance);
  }
  if (read < h.points)
    throwInput(source, "truncated: header says " + std::to_string(h.points) + " points but only " +
                           std::to_string(read) + " data lines follow the header (which ends on line " +
                           std::to_string(h.lastHeaderLine) + ")");
  cloud.dropped = std::size_t(h.points) - pts.size();
}

}  // namespace

std::shared_ptr<Cloud> parsePcd(std::string_view bytes, const std::string& source, Progress& progress) {
  if (bytes.empty()) throwInput(source, "file is empty");
  const PcdHeader h = parseHeader(bytes, source);
  const PcdRoles roles = findRoles(h, source);
  auto cloud = std::make_shared<Cloud>();
  cloud->source = source;
  if (h.height > 1 && h.width > 0) {
    // Pixels are 32-bit (row * width + column).
    if (h.points > std::numeric_limits<std::uint32_t>::max())
      throwInput(source, "PCD header: an organised cloud of " + std::to_string(h.width) + " x " +
                             std::to_string(h.height) + " points is too large (at most 2^32 points)");
    cloud->width = std::uint32_t(h.width);
    cloud->height = std::uint32_t(h.height);
  }
  switch (h.data) {
    case PcdData::Ascii:
      readAscii(bytes, h, roles, source, *cloud, progress);
      break;
    case PcdData::Binary:
      readBinary(bytes, h, roles, source, *cloud, progress);
      break;
    case PcdData::Compressed:
      readCompressed(bytes, h, roles, source, *cloud, progress);
      break;
  }
  finishCloud(*cloud);
  progress.setProgress(1.0);
  return cloud;
}

}  // namespace wb
