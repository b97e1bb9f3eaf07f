// PLY reader (Stanford polygon format): the vertex element's x y z and the
// optional intensity, colour and normal properties. Other elements (faces,
// edges) are skipped when they come first and ignored after the vertices.
#include <algorithm>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/io/cloud_io.h"
#include "algorithms/io/io_detail.h"

namespace wb {

using namespace io_detail;

namespace {

enum class PlyType : std::uint8_t { I8, U8, I16, U16, I32, U32, F32, F64 };

bool plyTypeOf(std::string_view name, PlyType& t) {
  const std::string n = toLower(name);
  if (n == "char" || n == "int8")
    t = PlyType::I8;
  else if (n == "uchar" || n == "uint8")
    t = PlyType::U8;
  else if (n == "short" || n == "int16")
    t = PlyType::I16;
  else if (n == "ushort" || n == "uint16")
    t = PlyType::U16;
  else if (n == "int" || n == "int32")
    t = PlyType::I32;
  else if (n == "uint" || n == "uint32")
    t = PlyType::U32;
  else if (n == "float" || n == "float32")
    t = PlyType::F32;
  else if (n == "double" || n == "float64")
    t = PlyType::F64;
  else
    return false;
  return true;
}

std::size_t sizeOf(PlyType t) {
  switch (t) {
    case PlyType::I8:
    case PlyType::U8:
      return 1;
    case PlyType::I16:
    case PlyType::U16:
      return 2;
    case PlyType::I32:
    case PlyType::U32:
    case PlyType::F32:
      return 4;
    case PlyType::F64:
      return 8;
  }
  return 1;
}

bool isFloatType(PlyType t) { return t == PlyType::F32 || t == PlyType::F64; }

template <class T>
inline T loadEndian(const unsigned char* p, bool swap) {
  unsigned char b[sizeof(T)];
  if (swap) {
    for (std::size_t k = 0; k < sizeof(T); ++k) b[k] = p[sizeof(T) - 1 - k];
    p = b;
  }
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline double loadValue(const unsigned char* p, PlyType t, bool swap) {
  switch (t) {
    case PlyType::I8:
      return static_cast<std::int8_t>(*p);
    case PlyType::U8:
      return *p;
    case PlyType::I16:
      return loadEndian<std::int16_t>(p, swap);
    case PlyType::U16:
      return loadEndian<std::uint16_t>(p, swap);
    case PlyType::I32:
      return loadEndian<std::int32_t>(p, swap);
    case PlyType::U32:
      return loadEndian<std::uint32_t>(p, swap);
    case PlyType::F32:
      return loadEndian<float>(p, swap);
    case PlyType::F64:
      return loadEndian<double>(p, swap);
  }
  return 0;
}

inline float loadFloat(const unsigned char* p, PlyType t, bool swap) {
  if (t == PlyType::F32 && !swap) {
    float v;
    std::memcpy(&v, p, 4);
    return v;
  }
  return static_cast<float>(loadValue(p, t, swap));
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::F32;
  bool isList = false;
  PlyType countType = PlyType::U8;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> props;
  std::size_t line = 0;
  bool hasLists() const {
    return std::any_of(props.begin(), props.end(), [](const PlyProperty& p) { return p.isList; });
  }
  std::size_t fixedSize() const {
    std::size_t s = 0;
    for (const auto& p : props) s += sizeOf(p.type);
    return s;
  }
};

enum class PlyFormat { Ascii, BinaryLittle, BinaryBig };

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  std::size_t dataOffset = 0;
  std::size_t lastHeaderLine = 0;
};

PlyHeader parseHeader(std::string_view bytes, const std::string& source) {
  PlyHeader h;
  LineReader lines(bytes, 1, source);
  std::string_view line;
  std::vector<std::string_view> tok;
  auto fail = [&](const std::string& what) {
    throwInput(source, "line " + std::to_string(lines.lineNumber()) + ": " + what);
  };
  if (!lines.next(line) || trim(line) != "ply")
    fail("not a PLY file: the first line is " + quote(line) + ", not 'ply'");
  bool sawFormat = false, sawEnd = false;
  while (!sawEnd && lines.next(line)) {
    if (splitWhitespace(line, tok) == 0) continue;
    const std::string key = toLower(tok[0]);
    if (key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      if (sawFormat) fail("second format line");
      if (tok.size() != 3)
        fail("expected 'format ascii|binary_little_endian|binary_big_endian 1.0', found " + quote(line));
      const std::string f = toLower(tok[1]);
      if (f == "ascii")
        h.format = PlyFormat::Ascii;
      else if (f == "binary_little_endian")
        h.format = PlyFormat::BinaryLittle;
      else if (f == "binary_big_endian")
        h.format = PlyFormat::BinaryBig;
      else
        fail("unknown format " + quote(tok[1]) + " (expected ascii, binary_little_endian or binary_big_endian)");
      sawFormat = true;
    } else if (key == "element") {
      if (tok.size() != 3) fail("expected 'element NAME COUNT', found " + quote(line));
      PlyElement e;
      e.name = std::string(tok[1]);
      e.line = lines.lineNumber();
      if (!parseUnsigned(tok[2], e.count)) fail("element count " + quote(tok[2]) + " is not a whole number");
      h.elements.push_back(std::move(e));
    } else if (key == "property") {
      if (h.elements.empty()) fail("property before any element");
      PlyProperty p;
      if (tok.size() >= 2 && toLower(tok[1]) == "list") {
        if (tok.size() != 5) fail("expected 'property list COUNT_TYPE ITEM_TYPE NAME', found " + quote(line));
        p.isList = true;
        if (!plyTypeOf(tok[2], p.countType) || isFloatType(p.countType))
          fail("list count type " + quote(tok[2]) + " is not an integer type");
        if (!plyTypeOf(tok[3], p.type)) fail("unknown property type " + quote(tok[3]));
        p.name = std::string(tok[4]);
      } else {
        if (tok.size() != 3) fail("expected 'property TYPE NAME', found " + quote(line));
        if (!plyTypeOf(tok[1], p.type))
          fail("unknown property type " + quote(tok[1]) +
               " (expected char, uchar, short, ushort, int, uint, float, double or int8 ... float64)");
        p.name = std::string(tok[2]);
      }
      h.elements.back().props.push_back(std::move(p));
    } else if (key == "end_header") {
      sawEnd = true;
    } else {
      fail("unknown header line " + quote(line) +
           " (expected format, comment, obj_info, element, property or end_header)");
    }
  }
  if (!sawEnd) throwInput(source, "not a complete PLY header: no end_header line");
  if (!sawFormat) throwInput(source, "PLY header: no format line");
  h.dataOffset = lines.offset();
  h.lastHeaderLine = lines.lineNumber();
  return h;
}

// "100 vertices", "3 faces", "2 camera items" for messages.
std::string itemsOf(const PlyElement& e) {
  const std::string n = std::to_string(e.count);
  if (e.name == "vertex") return n + " vertices";
  if (e.name == "face") return n + " faces";
  return n + " " + e.name + " items";
}

struct VertexRoles {
  int x = -1, y = -1, z = -1, intensity = -1, r = -1, g = -1, b = -1, nx = -1, ny = -1, nz = -1;
  int label = -1, distance = -1;
  bool hasColour() const { return r >= 0 && g >= 0 && b >= 0; }
  bool hasNormals() const { return nx >= 0 && ny >= 0 && nz >= 0; }
};

VertexRoles findRoles(const PlyElement& v, const std::string& source) {
  VertexRoles r;
  for (std::size_t i = 0; i < v.props.size(); ++i) {
    if (v.props[i].isList) continue;
    const std::string n = toLower(v.props[i].name);
    const int idx = int(i);
    auto take = [&](int& slot) {
      if (slot < 0) slot = idx;
    };
    if (n == "x")
      take(r.x);
    else if (n == "y")
      take(r.y);
    else if (n == "z")
      take(r.z);
    else if (n == "intensity" || n == "scalar_intensity")
      take(r.intensity);
    else if (n == "red" || n == "r" || n == "diffuse_red")
      take(r.r);
    else if (n == "green" || n == "g" || n == "diffuse_green")
      take(r.g);
    else if (n == "blue" || n == "b" || n == "diffuse_blue")
      take(r.b);
    else if (n == "nx" || n == "normal_x")
      take(r.nx);
    else if (n == "ny" || n == "normal_y")
      take(r.ny);
    else if (n == "nz" || n == "normal_z")
      take(r.nz);
    else if (n == "label" || n == "scalar_label")
      take(r.label);
    else if (n == "distance" || n == "scalar_distance")
      take(r.distance);
  }
  if (r.x < 0 || r.y < 0 || r.z < 0)
    throwInput(source, "PLY header: element vertex (line " + std::to_string(v.line) + ") has no x, y and z properties");
  return r;
}

// Appends one vertex (or counts it dropped) from its property values.
struct VertexSink {
  Cloud& cloud;
  const VertexRoles& roles;
  bool wantI, wantRgb, wantN, wantL, wantD, rgbFloat;
  VertexSink(Cloud& c, const VertexRoles& r, const PlyElement& v, std::size_t reserve)
      : cloud(c),
        roles(r),
        wantI(r.intensity >= 0),
        wantRgb(r.hasColour()),
        wantN(r.hasNormals()),
        wantL(r.label >= 0),
        wantD(r.distance >= 0),
        rgbFloat(r.hasColour() && isFloatType(v.props[std::size_t(r.r)].type)) {
    reserveLarge(cloud.points->points, reserve);
    if (wantI) reserveLarge(cloud.intensity, reserve);
    if (wantRgb) reserveLarge(cloud.rgb, reserve);
    if (wantN) reserveLarge(cloud.normals, reserve);
    if (wantL) reserveLarge(cloud.label, reserve);
    if (wantD) reserveLarge(cloud.distance, reserve);
  }
  // value(prop index) -> double
  template <class Value>
  void add(const Value& value) {
    const float x = float(value(roles.x)), y = float(value(roles.y)), z = float(value(roles.z));
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      ++cloud.dropped;
      return;
    }
    cloud.points->points.emplace_back(x, y, z);
    if (wantI) cloud.intensity.push_back(float(value(roles.intensity)));
    if (wantRgb)
      cloud.rgb.push_back(packRgb(colourChannel(value(roles.r), rgbFloat), colourChannel(value(roles.g), rgbFloat),
                                  colourChannel(value(roles.b), rgbFloat)));
    if (wantN) cloud.normals.emplace_back(float(value(roles.nx)), float(value(roles.ny)), float(value(roles.nz)));
    if (wantL) cloud.label.push_back(labelValue(value(roles.label)));
    if (wantD) cloud.distance.push_back(float(value(roles.distance)));
  }
};

// ---- binary ---------------------------------------------------------------

// Walks one item of an element with list properties; fills the offset of each
// property from `pos` and returns the item's size, or 0 if it runs past `end`.
std::size_t walkItem(const PlyElement& e, const unsigned char* pos, const unsigned char* end, bool swap,
                     std::vector<std::size_t>& offsets) {
  std::size_t off = 0;
  const std::size_t avail = std::size_t(end - pos);
  for (std::size_t k = 0; k < e.props.size(); ++k) {
    const PlyProperty& p = e.props[k];
    offsets[k] = off;
    if (!p.isList) {
      off += sizeOf(p.type);
      if (off > avail) return 0;
      continue;
    }
    const std::size_t cs = sizeOf(p.countType);
    if (off + cs > avail) return 0;
    const double n = loadValue(pos + off, p.countType, swap);
    off += cs;
    if (n < 0) return 0;
    const std::size_t items = std::size_t(n), bytes = items * sizeOf(p.type);
    if (bytes > avail - off) return 0;
    off += bytes;
  }
  return off;
}

void readBinary(std::string_view bytes, const PlyHeader& h, const std::string& source, Cloud& cloud,
                Progress& progress) {
  const bool bigHost = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;
  const bool swap = (h.format == PlyFormat::BinaryBig) != bigHost;
  const auto* begin = reinterpret_cast<const unsigned char*>(bytes.data());
  const unsigned char* end = begin + bytes.size();
  const unsigned char* pos = begin + h.dataOffset;
  auto where = [&](const unsigned char* p) {
    return std::to_string(p - begin) + (p == begin + h.dataOffset ? " (just after the header)" : "");
  };
  for (const PlyElement& e : h.elements) {
    const bool isVertex = e.name == "vertex";
    const std::size_t avail = std::size_t(end - pos);
    if (!e.hasLists()) {
      const std::size_t stride = e.fixedSize();
      std::uint64_t need = 0;
      if (__builtin_mul_overflow(e.count, std::uint64_t(stride), &need))
        need = std::numeric_limits<std::uint64_t>::max();
      if (need > avail)
        throwInput(source, "truncated: header says " + itemsOf(e) + " of " + std::to_string(stride) + " bytes (" +
                               std::to_string(need) + " bytes) but only " + std::to_string(avail) +
                               " bytes follow at byte offset " + where(pos));
      if (isVertex) {
        const VertexRoles roles = findRoles(e, source);
        std::vector<std::size_t> offsets(e.props.size());
        std::size_t o = 0;
        for (std::size_t k = 0; k < e.props.size(); ++k) offsets[k] = o, o += sizeOf(e.props[k].type);
        VertexSink sink(cloud, roles, e, std::size_t(e.count));
        const unsigned char* rec = pos;
        for (std::size_t i = 0; i < e.count; ++i, rec += stride) {
          tick(progress, i, std::size_t(e.count));
          sink.add([&](int k) { return loadValue(rec + offsets[std::size_t(k)], e.props[std::size_t(k)].type, swap); });
        }
        return;  // anything after the vertices is not needed
      }
      pos += need;
      continue;
    }
    // Elements with lists: item by item.
    std::vector<std::size_t> offsets(e.props.size());
    std::optional<VertexRoles> roles;
    std::optional<VertexSink> sink;
    if (isVertex) {
      roles = findRoles(e, source);
      // Each item has at least one byte per property: do not reserve past the file.
      sink.emplace(cloud, *roles, e, std::size_t(std::min<std::uint64_t>(e.count, avail / e.props.size() + 1)));
    }
    for (std::uint64_t i = 0; i < e.count; ++i) {
      tick(progress, std::size_t(i), std::size_t(e.count));
      const std::size_t size = walkItem(e, pos, end, swap, offsets);
      if (size == 0)
        throwInput(source, "truncated: " + e.name + " item " + std::to_string(i) + " of " + itemsOf(e) +
                               " (declared on line " + std::to_string(e.line) +
                               ") runs past the end of the file at byte offset " + where(pos));
      if (sink)
        sink->add([&](int k) { return loadValue(pos + offsets[std::size_t(k)], e.props[std::size_t(k)].type, swap); });
      pos += size;
    }
    if (isVertex) return;
  }
}

// ---- ascii ----------------------------------------------------------------

void readAscii(std::string_view bytes, const PlyHeader& h, const std::string& source, Cloud& cloud,
               Progress& progress) {
  LineReader lines(bytes.substr(h.dataOffset), h.lastHeaderLine + 1, source);
  std::string_view line;
  std::vector<std::string_view> tok;
  std::vector<std::size_t> tokenOf;
  auto fail = [&](const std::string& what) {
    throwInput(source, "line " + std::to_string(lines.lineNumber()) + ": " + what);
  };
  for (const PlyElement& e : h.elements) {
    const bool isVertex = e.name == "vertex";
    std::optional<VertexRoles> roles;
    std::optional<VertexSink> sink;
    if (isVertex) {
      roles = findRoles(e, source);
      // A value takes at least two bytes ("0 "): do not reserve past the file.
      const std::size_t rest = bytes.size() - h.dataOffset;
      sink.emplace(cloud, *roles, e, std::size_t(std::min<std::uint64_t>(e.count, rest / (2 * e.props.size()) + 1)));
    }
    tokenOf.assign(e.props.size(), 0);
    std::uint64_t done = 0;
    while (done < e.count) {
      if (!lines.next(line))
        throwInput(source, "truncated: header says " + itemsOf(e) + " (line " + std::to_string(e.line) + ") but only " +
                               std::to_string(done) + " lines of them follow the header");
      if (splitWhitespace(line, tok) == 0) continue;
      tick(progress, std::size_t(done), std::size_t(e.count));
      ++done;
      // Token index of each property (lists make it vary per line).
      std::size_t t = 0;
      for (std::size_t k = 0; k < e.props.size(); ++k) {
        if (t >= tok.size())
          fail(e.name + " line has " + std::to_string(tok.size()) +
               " values, too few for its properties: " + quote(line));
        tokenOf[k] = t;
        if (!e.props[k].isList) {
          ++t;
          continue;
        }
        std::uint64_t n;
        if (!parseUnsigned(tok[t], n)) fail("list length " + quote(tok[t]) + " is not a whole number");
        if (n > tok.size() - t - 1)
          fail("list " + quote(e.props[k].name) + " says " + std::to_string(n) + " values but the line has only " +
               std::to_string(tok.size() - t - 1) + " more: " + quote(line));
        t += 1 + std::size_t(n);
      }
      if (t != tok.size())
        fail(e.name + " line has " + std::to_string(tok.size()) + " values, expected " + std::to_string(t) + ": " +
             quote(line));
      if (!sink) continue;
      sink->add([&](int k) {
        const std::string_view s = tok[tokenOf[std::size_t(k)]];
        double v = 0;
        if (!parseDouble(s, v))
          fail("value " + quote(s) + " of property " + quote(e.props[std::size_t(k)].name) + " is not a number");
        return v;
      });
    }
    if (isVertex) return;
  }
}

}  // namespace

std::shared_ptr<Cloud> parsePly(std::string_view bytes, const std::string& source, Progress& progress) {
  if (bytes.empty()) throwInput(source, "file is empty");
  const PlyHeader h = parseHeader(bytes, source);
  const auto vertex =
      std::find_if(h.elements.begin(), h.elements.end(), [](const PlyElement& e) { return e.name == "vertex"; });
  if (vertex == h.elements.end()) throwInput(source, "PLY header: no vertex element");
  if (vertex->props.empty())
    throwInput(source, "PLY header: element vertex (line " + std::to_string(vertex->line) + ") has no properties");
  for (const auto& e : h.elements)
    if (e.props.empty() && e.count > 0 && &e < &*vertex)
      throwInput(source, "PLY header: element " + e.name + " (line " + std::to_string(e.line) +
                             ") has items but no properties");
  auto cloud = std::make_shared<Cloud>();
  cloud->source = source;
  if (h.format == PlyFormat::Ascii)
    readAscii(bytes, h, source, *cloud, progress);
  else
    readBinary(bytes, h, source, *cloud, progress);
  finishCloud(*cloud);
  progress.setProgress(1.0);
  return cloud;
}

}  // namespace wb
