// Text clouds: XYZ, ASC, CSV, PTS and TXT. One point a line; the delimiter
// (semicolon, comma, tab or spaces) and the meaning of the columns are
// detected unless given: a header row naming them ("x,y,z,intensity",
// "//X Y Z R G B"), or else the column count (3 = x y z, 4 = + intensity,
// 6 = + colour or normals, 7 = + intensity and colour as in PTS,
// 9 = + colour and normals). Lines starting with '#', '//' or '%' are comments.
#include <algorithm>
#include <string>
#include <vector>

#include "algorithms/io/cloud_io.h"
#include "algorithms/io/io_detail.h"

namespace wb {

using namespace io_detail;

namespace {

enum class Col : std::uint8_t { X, Y, Z, Intensity, R, G, B, NX, NY, NZ, Skip, Ambiguous };

const char* const kKnownColumns = "x, y, z, intensity, r, g, b, nx, ny, nz, skip";

// The role a header or option name stands for; Skip when unknown and `known` is set false.
Col roleOfName(std::string_view raw, bool& known) {
  std::string n = toLower(trim(raw));
  if (n.size() >= 2 && (n.front() == '"' || n.front() == '\'') && n.back() == n.front()) n = n.substr(1, n.size() - 2);
  known = true;
  if (n == "x") return Col::X;
  if (n == "y") return Col::Y;
  if (n == "z") return Col::Z;
  if (n == "intensity" || n == "i" || n == "scalar_intensity" || n == "reflectance") return Col::Intensity;
  if (n == "r" || n == "red") return Col::R;
  if (n == "g" || n == "green") return Col::G;
  if (n == "b" || n == "blue") return Col::B;
  if (n == "nx" || n == "normal_x" || n == "normalx") return Col::NX;
  if (n == "ny" || n == "normal_y" || n == "normaly") return Col::NY;
  if (n == "nz" || n == "normal_z" || n == "normalz") return Col::NZ;
  known = n == "skip" || n == "_";
  return Col::Skip;
}

bool isCommentLine(std::string_view t) {
  return !t.empty() && (t.front() == '#' || t.front() == '%' || (t.size() >= 2 && t[0] == '/' && t[1] == '/'));
}
std::string_view stripComment(std::string_view t) {
  if (t.size() >= 2 && t[0] == '/' && t[1] == '/') return trim(t.substr(2));
  if (!t.empty() && (t.front() == '#' || t.front() == '%')) return trim(t.substr(1));
  return t;
}

bool startsLikeNumber(std::string_view t) {
  if (t.empty()) return false;
  const char c = t.front();
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}

char detectDelimiter(std::string_view line) {
  if (line.find(';') != std::string_view::npos) return ';';
  if (line.find(',') != std::string_view::npos) return ',';
  if (line.find('\t') != std::string_view::npos) return '\t';
  return ' ';
}

// Splits a line into trimmed fields; ' ' means runs of spaces and tabs. A
// single trailing delimiter ("1,2,3,") does not make an extra column.
void splitFields(std::string_view line, char delimiter, std::vector<std::string_view>& out) {
  if (delimiter == ' ') {
    splitWhitespace(line, out);
    return;
  }
  out.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t d = line.find(delimiter, start);
    if (d == std::string_view::npos) {
      out.push_back(trim(line.substr(start)));
      break;
    }
    out.push_back(trim(line.substr(start, d - start)));
    start = d + 1;
  }
  if (out.size() > 1 && out.back().empty()) out.pop_back();
}

std::string describeLayout(const std::vector<Col>& roles) {
  static const char* const names[] = {"x", "y", "z", "intensity", "r", "g", "b", "nx", "ny", "nz", "skip", "?"};
  std::string s;
  for (const Col c : roles) s += (s.empty() ? "" : ",") + std::string(names[int(c)]);
  return s;
}

// Checks that x, y, z are there once and colour/normal triples are complete.
void checkRoles(const std::vector<Col>& roles, const std::string& source, const std::string& where) {
  int seen[int(Col::Ambiguous) + 1] = {};
  for (const Col c : roles)
    if (c != Col::Skip && c != Col::Ambiguous && seen[int(c)]++)
      throwInput(source, where + ": column " + describeLayout({c}) + " appears twice (" + describeLayout(roles) + ")");
  if (!seen[int(Col::X)] || !seen[int(Col::Y)] || !seen[int(Col::Z)])
    throwInput(source, where + " must name x, y and z (it gives " + describeLayout(roles) + ")");
  const int rgb = seen[int(Col::R)] + seen[int(Col::G)] + seen[int(Col::B)];
  const int nrm = seen[int(Col::NX)] + seen[int(Col::NY)] + seen[int(Col::NZ)];
  if (rgb != 0 && rgb != 3) throwInput(source, where + " names only part of r, g, b (" + describeLayout(roles) + ")");
  if (nrm != 0 && nrm != 3)
    throwInput(source, where + " names only part of nx, ny, nz (" + describeLayout(roles) + ")");
}

std::vector<Col> rolesFromCount(std::size_t n) {
  using C = Col;
  switch (n) {
    case 3:
      return {C::X, C::Y, C::Z};
    case 4:
      return {C::X, C::Y, C::Z, C::Intensity};
    case 6:
      return {C::X, C::Y, C::Z, C::Ambiguous, C::Ambiguous, C::Ambiguous};
    case 7:
      return {C::X, C::Y, C::Z, C::Intensity, C::R, C::G, C::B};
    case 9:
      return {C::X, C::Y, C::Z, C::R, C::G, C::B, C::NX, C::NY, C::NZ};
    default:
      return {};
  }
}

bool looksLikeCount(std::string_view t, std::uint64_t& n) { return parseUnsigned(t, n); }

}  // namespace

std::shared_ptr<Cloud> parseTextCloud(std::string_view text, const std::string& source, const CloudReadOptions& options,
                                      Progress& progress) {
  if (text.size() >= 3 && std::memcmp(text.data(), "\xEF\xBB\xBF", 3) == 0) text.remove_prefix(3);  // UTF-8 BOM
  if (text.empty()) throwInput(source, "file is empty");
  std::string format = toLower(options.format);
  if (format.empty()) {
    format = lowerExtension(source);
    if (!format.empty()) format.erase(0, 1);
  }
  const bool isPts = format == "pts";

  // ---- layout given by the caller ----
  std::vector<Col> roles;
  const bool rolesGiven = !options.columns.empty();
  if (rolesGiven) {
    std::vector<std::string_view> names;
    splitFields(options.columns, ',', names);
    for (const auto& n : names) {
      bool known;
      std::vector<std::string_view> parts;  // "x y z" with spaces is fine too
      splitWhitespace(n, parts);
      if (parts.empty()) throwInput(source, "columns option " + quote(options.columns) + " has an empty name");
      for (const auto& p : parts) {
        roles.push_back(roleOfName(p, known));
        if (!known)
          throwInput(source, "columns option: unknown column " + quote(p) + " (known: " + kKnownColumns + ")");
      }
    }
    checkRoles(roles, source, "the columns option");
  }

  // ---- delimiter ----
  char delimiter = options.delimiter;
  if (delimiter == 0) {
    LineReader probe(text, 1, source);
    std::string_view line, headerCandidate;
    std::vector<std::string_view> tok;
    for (int looked = 0; looked < 1000 && probe.next(line);) {
      const std::string_view t = trim(line);
      if (t.empty()) continue;
      ++looked;
      if (startsLikeNumber(t)) {
        splitWhitespace(t, tok);
        const bool countLine = tok.size() == 1 && t.find_first_of(",;") == std::string_view::npos;
        if (!countLine) {
          delimiter = detectDelimiter(t);
          break;
        }
      } else if (headerCandidate.empty()) {
        headerCandidate = stripComment(t);
      }
    }
    if (delimiter == 0) delimiter = detectDelimiter(headerCandidate);
  }
  if (delimiter == '\n' || delimiter == '\r') delimiter = ' ';

  // Count lines to reserve once, not grow.
  std::size_t lineCount = 1;
  const char terminator = lineTerminator(text);
  for (const char *p = text.data(), *end = p + text.size();
       (p = static_cast<const char*>(std::memchr(p, terminator, std::size_t(end - p)))) != nullptr; ++p)
    ++lineCount;

  auto cloud = std::make_shared<Cloud>();
  cloud->source = source;
  auto& pts = cloud->points->points;
  std::vector<float> ambiguous[3];

  LineReader lines(text, 1, source);
  std::string_view line;
  std::vector<std::string_view> fields;
  std::vector<float> values;
  std::size_t headerLine = 0, firstDataLine = 0;
  bool sawHeader = false, sawCount = false, reserved = false;
  bool wantI = false, wantRgb = false, wantN = false, wantAmbiguous = false;
  int xi = -1, yi = -1, zi = -1, ii = -1, ri = -1, gi = -1, bi = -1, nxi = -1, nyi = -1, nzi = -1;
  std::uint64_t declaredCount = 0;

  auto at = [&](std::size_t column) {
    return "line " + std::to_string(lines.lineNumber()) + ", column " + std::to_string(column + 1);
  };
  auto setLayout = [&](std::vector<Col> r) {
    roles = std::move(r);
    values.assign(roles.size(), 0.0f);
    for (std::size_t k = 0; k < roles.size(); ++k) {
      const int i = int(k);
      switch (roles[k]) {
        case Col::X:
          xi = i;
          break;
        case Col::Y:
          yi = i;
          break;
        case Col::Z:
          zi = i;
          break;
        case Col::Intensity:
          ii = i;
          break;
        case Col::R:
          ri = i;
          break;
        case Col::G:
          gi = i;
          break;
        case Col::B:
          bi = i;
          break;
        case Col::NX:
          nxi = i;
          break;
        case Col::NY:
          nyi = i;
          break;
        case Col::NZ:
          nzi = i;
          break;
        case Col::Skip:
          break;
        case Col::Ambiguous:
          if (ri < 0)
            ri = i;
          else if (gi < 0)
            gi = i;
          else
            bi = i;
          break;
      }
    }
    wantI = ii >= 0;
    wantAmbiguous = std::count(roles.begin(), roles.end(), Col::Ambiguous) == 3;
    wantRgb = !wantAmbiguous && ri >= 0;
    wantN = nxi >= 0;
  };
  auto reserveAll = [&](std::size_t n) {
    reserved = true;
    reserveLarge(pts, n);
    if (wantI) reserveLarge(cloud->intensity, n);
    if (wantRgb) reserveLarge(cloud->rgb, n);
    if (wantN) reserveLarge(cloud->normals, n);
    if (wantAmbiguous)
      for (auto& a : ambiguous) reserveLarge(a, n);
  };
  auto parseValue = [&](std::string_view t, float& out) {
    if (parseFloat(t, out)) return true;
    // Semicolon files from locales with a decimal comma: "1,5;2,25;3".
    if (delimiter != ',' && t.size() < 64 && t.find(',') != std::string_view::npos) {
      char buf[64];
      std::memcpy(buf, t.data(), t.size());
      std::replace(buf, buf + t.size(), ',', '.');
      return parseFloat(std::string_view(buf, t.size()), out);
    }
    return false;
  };

  while (lines.next(line)) {
    const std::string_view t = trim(line);
    if (t.empty()) continue;
    if ((lines.lineNumber() & 0xfffff) == 0) {
      progress.checkCancelled();
      progress.setProgress(double(lines.offset()) / double(text.size()));
    }
    const bool comment = isCommentLine(t);
    if (firstDataLine == 0) {
      // Before the first point: comments, one header row, a PTS count line.
      const std::string_view content = comment ? stripComment(t) : t;
      splitFields(content, delimiter, fields);
      // A header spaced "x y z" above comma-separated data.
      if (fields.size() == 1 && delimiter != ' ' && !startsLikeNumber(content)) splitWhitespace(content, fields);
      // A data row has numbers in every column (with the columns given: in every column not skipped).
      bool allNumbers = !fields.empty();
      float scratch;
      const bool byRoles = rolesGiven && fields.size() == roles.size();
      for (std::size_t k = 0; k < fields.size(); ++k)
        if (!byRoles || roles[k] != Col::Skip) allNumbers = allNumbers && parseValue(fields[k], scratch);
      if (!allNumbers) {
        std::vector<Col> named;
        for (const auto& f : fields) {
          bool known;
          named.push_back(roleOfName(f, known));
        }
        const bool namesXyz = std::count(named.begin(), named.end(), Col::X) > 0 &&
                              std::count(named.begin(), named.end(), Col::Y) > 0 &&
                              std::count(named.begin(), named.end(), Col::Z) > 0;
        // With the columns given, any first row of names is the header (it may say "East North Height").
        if (!sawHeader && (namesXyz || (rolesGiven && !comment))) {
          sawHeader = true;
          headerLine = lines.lineNumber();
          if (!rolesGiven) {
            checkRoles(named, source, "header row on line " + std::to_string(headerLine));
            setLayout(std::move(named));
          }
          continue;
        }
        if (comment) continue;
        throwInput(source, "line " + std::to_string(lines.lineNumber()) +
                               ": expected numbers or a header row naming x, y and z, found " + quote(t));
      }
      if (comment) continue;
      std::uint64_t n;
      if (fields.size() == 1 && !sawCount && looksLikeCount(fields[0], n)) {
        // PTS: the first line is the number of points.
        sawCount = true;
        declaredCount = n;
        continue;
      }
      firstDataLine = lines.lineNumber();
      if (rolesGiven && values.empty()) setLayout(roles);
      if (roles.empty()) {
        std::vector<Col> byCount = rolesFromCount(fields.size());
        if (byCount.empty())
          throwInput(source, "line " + std::to_string(firstDataLine) + ": " + std::to_string(fields.size()) +
                                 " columns, and no header row names them: cannot tell which is which (3 = x y z, "
                                 "4 = x y z intensity, 6 = x y z r g b or x y z nx ny nz, 7 = x y z intensity r g b, "
                                 "9 = x y z r g b nx ny nz); give the column order");
        setLayout(std::move(byCount));
      }
    } else {
      if (comment) continue;
      splitFields(t, delimiter, fields);
    }
    if (!reserved) {
      // Lines left is an upper bound; a PTS count, when smaller, is the likely size.
      const std::size_t linesLeft = lineCount - lines.lineNumber() + 1;
      reserveAll(sawCount && declaredCount < linesLeft ? std::size_t(declaredCount) : linesLeft);
    }

    std::uint64_t n;
    if (fields.size() == 1 && isPts && roles.size() > 1 && looksLikeCount(fields[0], n)) continue;  // next PTS section
    if (fields.size() != roles.size()) {
      const std::string why = rolesGiven  ? "as the columns option gives"
                              : sawHeader ? "as the header row on line " + std::to_string(headerLine) + " names"
                                          : "as the first data line, line " + std::to_string(firstDataLine) + ", has";
      throwInput(source, "line " + std::to_string(lines.lineNumber()) + ": expected " + std::to_string(roles.size()) +
                             " columns (" + why + "), found " + std::to_string(fields.size()) + ": " + quote(t));
    }
    for (std::size_t k = 0; k < roles.size(); ++k) {
      if (roles[k] == Col::Skip) continue;
      if (fields[k].empty()) throwInput(source, at(k) + ": empty value in " + quote(t));
      if (!parseValue(fields[k], values[k]))
        throwInput(source, at(k) + ": " + quote(fields[k]) + " is not a number, in " + quote(t));
    }
    const float x = values[std::size_t(xi)], y = values[std::size_t(yi)], z = values[std::size_t(zi)];
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      ++cloud->dropped;
      continue;
    }
    pts.emplace_back(x, y, z);
    if (wantI) cloud->intensity.push_back(values[std::size_t(ii)]);
    if (wantRgb) {
      unsigned c[3];
      const int idx[3] = {ri, gi, bi};
      for (int k = 0; k < 3; ++k) {
        const float v = values[std::size_t(idx[k])];
        if (!(v >= 0 && v <= 255 && v == std::floor(v)))
          throwInput(source, at(std::size_t(idx[k])) + ": colour value " + quote(fields[std::size_t(idx[k])]) +
                                 " is not a whole number from 0 to 255, in " + quote(t));
        c[k] = unsigned(v);
      }
      cloud->rgb.push_back(packRgb(c[0], c[1], c[2]));
    }
    if (wantN)
      cloud->normals.emplace_back(values[std::size_t(nxi)], values[std::size_t(nyi)], values[std::size_t(nzi)]);
    if (wantAmbiguous) {
      ambiguous[0].push_back(values[std::size_t(ri)]);
      ambiguous[1].push_back(values[std::size_t(gi)]);
      ambiguous[2].push_back(values[std::size_t(bi)]);
    }
  }

  if (firstDataLine == 0 && !sawHeader && !sawCount)
    throwInput(source, "no points: the file has only blank or comment lines");

  if (wantAmbiguous) {
    // Six columns: colour when every value of the last three is a whole
    // number in 0..255 (and they are not all unit vectors such as 0 0 1),
    // normals otherwise.
    bool colour = true, allUnit = true;
    for (std::size_t i = 0; i < ambiguous[0].size() && (colour || allUnit); ++i) {
      float sq = 0;
      for (const auto& a : ambiguous) {
        const float v = a[i];
        colour = colour && v >= 0 && v <= 255 && v == std::floor(v);
        sq += v * v;
      }
      allUnit = allUnit && sq == 1.0f;
    }
    const std::size_t n = ambiguous[0].size();
    if (colour && !allUnit) {
      cloud->rgb.resize(n);
      for (std::size_t i = 0; i < n; ++i)
        cloud->rgb[i] = packRgb(unsigned(ambiguous[0][i]), unsigned(ambiguous[1][i]), unsigned(ambiguous[2][i]));
    } else {
      cloud->normals.resize(n);
      for (std::size_t i = 0; i < n; ++i)
        cloud->normals[i] = Eigen::Vector3f(ambiguous[0][i], ambiguous[1][i], ambiguous[2][i]);
    }
  }
  finishCloud(*cloud);
  progress.setProgress(1.0);
  return cloud;
}

}  // namespace wb
