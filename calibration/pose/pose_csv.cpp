#include "calibration/pose/pose_csv.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/number_text.h"

namespace wb::calib {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  std::string t = s.substr(a, b - a);
  if (t.size() >= 2 && t.front() == '"' && t.back() == '"') t = t.substr(1, t.size() - 2);
  return t;
}

// As the cloud files read numbers (no hex; an underflow is 0 or the denormal, an overflow inf, which the pose's
// own checks refuse).
bool parseNumber(const std::string& text, double& v) { return parseNumberText(text, v); }

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

struct Line {
  int number;
  std::string text;
};

// Non-blank, non-comment lines with their numbers; strips a UTF-8 BOM and CR.
std::vector<Line> contentLines(const std::string& text) {
  std::vector<Line> out;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (n == 1 && line.size() >= 3 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line = line.substr(3);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    out.push_back({n, line});
  }
  return out;
}

int findColumn(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

bool hasAll(const std::vector<std::string>& header, const std::vector<std::string>& names) {
  for (const auto& n : names)
    if (findColumn(header, n) < 0) return false;
  return true;
}

}  // namespace

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  const bool has_delim = line.find_first_of(",;\t") != std::string::npos;
  std::string field;
  auto flush = [&] { out.push_back(trim(field)), field.clear(); };
  if (has_delim) {
    for (char c : line) {
      if (c == ',' || c == ';' || c == '\t')
        flush();
      else
        field += c;
    }
    flush();
  } else {
    std::istringstream in(line);
    while (in >> field) out.push_back(trim(field));
    field.clear();
  }
  return out;
}

PoseCsv parsePoseCsv(const std::string& text, const std::string& source, std::optional<PoseConvention> convention) {
  const std::vector<Line> lines = contentLines(text);
  if (lines.empty()) throwInput(source, "the file is empty (expected a header row and one pose per line)");
  std::vector<std::string> header = splitCsvLine(lines[0].text);
  for (auto& h : header) h = lower(h);
  for (const auto& h : header) {
    double v;
    if (parseNumber(h, v))
      throwInput(source, "line " + std::to_string(lines[0].number) +
                             ": expected a header row naming the columns (e.g. x,y,z,qw,qx,qy,qz), found numbers");
  }

  // The convention: given, or read from the column names.
  PoseConvention conv;
  if (convention) {
    conv = *convention;
  } else if (hasAll(header, poseValueNames(PoseConvention::Quaternion))) {
    conv = PoseConvention::Quaternion;
  } else if (hasAll(header, poseValueNames(PoseConvention::Matrix))) {
    conv = PoseConvention::Matrix;
  } else if (hasAll(header, poseValueNames(PoseConvention::Rpy))) {
    conv = PoseConvention::Rpy;
  } else if (hasAll(header, poseValueNames(PoseConvention::UR))) {
    conv = PoseConvention::UR;
  } else if (hasAll(header, poseValueNames(PoseConvention::Kuka))) {
    throwInput(source,
               "columns x,y,z,a,b,c need a rotation convention: choose the robot pose convention (kuka, "
               "fanuc/yaskawa/rpy or ur)");
  } else {
    throwInput(source, "the header '" + joined(header) +
                           "' names no pose columns (expected x,y,z,qw,qx,qy,qz; x,y,z,a,b,c with a chosen convention; "
                           "or m00..m33)");
  }

  // Column index of each value; a,b,c stand in for any 6-value convention's angles.
  const std::vector<std::string> names = poseValueNames(conv);
  std::vector<int> cols;
  for (std::size_t k = 0; k < names.size(); ++k) {
    int c = findColumn(header, names[k]);
    if (c < 0 && poseValueCount(conv) == 6 && k >= 3) c = findColumn(header, std::string(1, char('a' + (k - 3))));
    if (c < 0)
      throwInput(source, "missing column '" + names[k] + "' for convention " + poseConventionName(conv) +
                             " (header: " + joined(header) + "; expected " + joined(names) + ")");
    cols.push_back(c);
  }

  PoseCsv out;
  out.convention = conv;
  for (std::size_t li = 1; li < lines.size(); ++li) {
    const auto fields = splitCsvLine(lines[li].text);
    const std::string where = "line " + std::to_string(lines[li].number);
    if (fields.size() < header.size())
      throwInput(source, where + " has " + std::to_string(fields.size()) + " values but the header has " +
                             std::to_string(header.size()) + " columns");
    std::vector<double> values;
    for (std::size_t k = 0; k < cols.size(); ++k) {
      double v;
      const std::string& f = fields[cols[k]];
      if (!parseNumber(f, v))
        throwInput(source, where + ", column " + header[cols[k]] + ": '" + f + "' is not a number");
      values.push_back(v);
    }
    out.poses.push_back(poseFromValues(values, conv, source + " " + where));
    out.lines.push_back(lines[li].number);
  }
  if (out.poses.empty()) throwInput(source, "the file has a header but no poses");
  return out;
}

PoseCsv readPoseCsv(const std::string& path, std::optional<PoseConvention> convention) {
  return parsePoseCsv(readFile(path), path, convention);
}

std::string formatPoseCsv(const PoseList& poses, PoseConvention convention) {
  std::string s;
  const auto names = poseValueNames(convention);
  for (std::size_t k = 0; k < names.size(); ++k) s += (k ? "," : "") + names[k];
  s += "\n";
  for (const auto& p : poses) {
    const auto v = poseToValues(p, convention);
    for (std::size_t k = 0; k < v.size(); ++k) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.10g", v[k]);
      s += (k ? "," : "") + std::string(buf);
    }
    s += "\n";
  }
  return s;
}

std::vector<Eigen::Vector3d> parsePointsCsv(const std::string& text, const std::string& source) {
  const std::vector<Line> lines = contentLines(text);
  if (lines.empty()) throwInput(source, "the file is empty (expected x,y,z per line)");
  std::vector<std::string> first = splitCsvLine(lines[0].text);
  int cx = 0, cy = 1, cz = 2;
  std::size_t begin = 0, width = 3;
  double v;
  if (!first.empty() && !parseNumber(first[0], v)) {  // a header
    for (auto& h : first) h = lower(h);
    cx = findColumn(first, "x");
    cy = findColumn(first, "y");
    cz = findColumn(first, "z");
    if (cx < 0 || cy < 0 || cz < 0) throwInput(source, "the header '" + joined(first) + "' lacks a column x, y or z");
    begin = 1;
    width = first.size();
  }
  std::vector<Eigen::Vector3d> out;
  for (std::size_t li = begin; li < lines.size(); ++li) {
    const auto f = splitCsvLine(lines[li].text);
    const std::string where = "line " + std::to_string(lines[li].number);
    if (f.size() < std::max<std::size_t>(width, 3))
      throwInput(source, where + " has " + std::to_string(f.size()) + " values, expected " +
                             std::to_string(std::max<std::size_t>(width, 3)));
    Eigen::Vector3d p;
    const int idx[3] = {cx, cy, cz};
    for (int k = 0; k < 3; ++k) {
      if (!parseNumber(f[idx[k]], p[k]) || !std::isfinite(p[k]))
        throwInput(source, where + ": '" + f[idx[k]] + "' is not a finite number");
    }
    out.push_back(p);
  }
  if (out.empty()) throwInput(source, "the file has no points");
  return out;
}

std::vector<Eigen::Vector3d> readPointsCsv(const std::string& path) { return parsePointsCsv(readFile(path), path); }

std::string formatPointsCsv(const std::vector<Eigen::Vector3d>& points) {
  std::string s = "x,y,z\n";
  char buf[128];
  for (const auto& p : points) {
    std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.6f\n", p.x(), p.y(), p.z());
    s += buf;
  }
  return s;
}

}  // namespace wb::calib
