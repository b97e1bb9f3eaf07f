#include "calibration/ucs/taught_points.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/number_text.h"

namespace wb::ucs {

namespace {

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t\r\"");
  if (b == std::string::npos) return "";
  const std::size_t e = s.find_last_not_of(" \t\r\"");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line, char delim) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(delim, start);
    out.push_back(trim(line.substr(start, end == std::string::npos ? std::string::npos : end - start)));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

}  // namespace

std::string defaultPointName(std::size_t index) {
  static const char* kFirst[] = {"PA", "PB", "PC"};
  return index < 3 ? kFirst[index] : "P" + std::to_string(index + 1);
}

std::vector<TaughtPoint> parseTaughtPoints(const std::string& text, const std::string& source) {
  std::vector<TaughtPoint> out;
  int col_x = -1, col_y = -1, col_z = -1, col_name = -1;
  std::size_t columns = 0;
  char delim = ',';
  bool have_header = false;
  std::size_t line_no = 0, pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') {
      if (end == text.size()) break;
      continue;
    }
    const std::string where = source + ": line " + std::to_string(line_no);
    if (!have_header) {
      delim = t.find(',') != std::string::npos ? ',' : t.find(';') != std::string::npos ? ';' : '\t';
      const auto names = split(t, delim);
      columns = names.size();
      for (std::size_t c = 0; c < names.size(); ++c) {
        const std::string n = lower(names[c]);
        int* slot = n == "x"                        ? &col_x
                    : n == "y"                      ? &col_y
                    : n == "z"                      ? &col_z
                    : (n == "name" || n == "label") ? &col_name
                                                    : nullptr;
        if (!slot)
          throw InputError(where + ": unknown column '" + names[c] +
                           "' in the header (expected x, y, z and "
                           "optionally name)");
        if (*slot >= 0) throw InputError(where + ": column '" + names[c] + "' appears twice in the header");
        *slot = int(c);
      }
      if (col_x < 0 || col_y < 0 || col_z < 0)
        throw InputError(where + ": the header must name the columns x, y, z (got '" + t + "')");
      have_header = true;
      if (end == text.size()) break;
      continue;
    }
    const auto fields = split(t, delim);
    if (fields.size() != columns)
      throw InputError(where + ": " + std::to_string(fields.size()) + " fields, the header has " +
                       std::to_string(columns));
    TaughtPoint p;
    p.line = line_no;
    const int cols[3] = {col_x, col_y, col_z};
    for (int k = 0; k < 3; ++k) {
      const std::string& f = fields[std::size_t(cols[k])];
      double v = 0;
      if (!parseNumberText(f, v) || !std::isfinite(v))
        throw InputError(where + ", column " + std::to_string(cols[k] + 1) + " (" + "xyz"[k] +
                         "): expected a finite number in mm, got '" + f + "'");
      p.position(k) = v;
    }
    p.name = col_name >= 0 && !fields[std::size_t(col_name)].empty() ? fields[std::size_t(col_name)]
                                                                     : defaultPointName(out.size());
    out.push_back(std::move(p));
    if (end == text.size()) break;
  }
  if (!have_header) throw InputError(source + ": empty; expected a header x,y,z and one row per taught point");
  return out;
}

std::vector<TaughtPoint> readTaughtPoints(const std::string& path) { return parseTaughtPoints(readFile(path), path); }

}  // namespace wb::ucs
