#include "widgets/view/cloud_colours.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace wb {

Rgb8 heightColour(float t) {
  // Evenly spaced stops; linear interpolation between them.
  static const float kStops[][3] = {
      {40, 90, 255}, {0, 200, 255}, {60, 220, 90}, {255, 220, 0}, {240, 50, 30},
  };
  constexpr int kLast = 4;
  if (!(t > 0)) t = 0;  // also catches NaN
  if (t > 1) t = 1;
  const float x = t * kLast;
  const int i = std::min(static_cast<int>(x), kLast - 1);
  const float f = x - static_cast<float>(i);
  Rgb8 c;
  auto mix = [&](int k) {
    return static_cast<std::uint8_t>(std::lround(kStops[i][k] + (kStops[i + 1][k] - kStops[i][k]) * f));
  };
  c.r = mix(0);
  c.g = mix(1);
  c.b = mix(2);
  return c;
}

HeightRange robustHeightRange(const Cloud& cloud, const Indices& sample) {
  const auto& pts = *cloud.points;
  std::vector<float> z;
  if (sample.empty()) {
    z.reserve(pts.size());
    for (const auto& p : pts) z.push_back(p.z);
  } else {
    z.reserve(sample.size());
    for (int i : sample) z.push_back(pts[i].z);
  }
  HeightRange r;
  if (z.empty()) return r;
  const std::size_t lo = z.size() / 100, hi = z.size() - 1 - z.size() / 100;
  std::nth_element(z.begin(), z.begin() + lo, z.end());
  r.lo = z[lo];
  std::nth_element(z.begin(), z.begin() + hi, z.end());
  r.hi = z[hi];
  if (!(r.hi - r.lo > 1e-6f)) {
    r.lo -= 0.5f;
    r.hi = r.lo + 1.0f;
  }
  return r;
}

std::vector<std::uint8_t> heightColours(const Cloud& cloud, const HeightRange& range) {
  // A 1024-entry table: the lookup is what the loop over millions of points costs.
  constexpr int kTable = 1024;
  static const std::vector<Rgb8> table = [] {
    std::vector<Rgb8> t(kTable);
    for (int k = 0; k < kTable; ++k) t[k] = heightColour(static_cast<float>(k) / (kTable - 1));
    return t;
  }();
  const auto& pts = *cloud.points;
  std::vector<std::uint8_t> out(3 * pts.size());
  const float scale = (kTable - 1) / (range.hi - range.lo);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const float v = (pts[i].z - range.lo) * scale;
    const int k = v <= 0 ? 0 : (v >= kTable - 1 ? kTable - 1 : static_cast<int>(v));
    out[3 * i] = table[k].r;
    out[3 * i + 1] = table[k].g;
    out[3 * i + 2] = table[k].b;
  }
  return out;
}

void colourByClass(const std::uint8_t* classes, std::size_t n, const ClassColours& colours,
                   const std::uint8_t* base_rgb, std::uint8_t* out, const int* gather) {
  // The table as 3 bytes an entry, so that each point is one 3-byte copy from
  // either the table or the base colours (a select, no per-class branches).
  std::uint8_t table[256 * 3];
  for (std::size_t c = 0; c < 256; ++c) std::memcpy(table + 3 * c, &colours.rgb[c], 3);
  auto one = [&](std::size_t k, std::size_t i) {
    const std::uint8_t c = classes[i];
    const std::uint8_t* src = colours.base[c] ? base_rgb + 3 * i : table + 3 * std::size_t(c);
    std::memcpy(out + 3 * k, src, 3);
  };
  if (gather)
    for (std::size_t k = 0; k < n; ++k) one(k, std::size_t(gather[k]));
  else
    for (std::size_t k = 0; k < n; ++k) one(k, k);
}

std::vector<std::uint8_t> binClasses(const std::vector<float>& values, double lo, double hi) {
  std::vector<std::uint8_t> out(values.size());
  const float base = float(lo), scale = float(256.0 / (hi > lo ? hi - lo : 1e-6));
  for (std::size_t k = 0; k < values.size(); ++k) {
    const float v = (values[k] - base) * scale;
    out[k] = !(v > 0) ? 0 : (v >= 255 ? 255 : static_cast<std::uint8_t>(v));  // !(v > 0) also catches NaN
  }
  return out;
}

const ClassColours& heightBinColours() {
  static const ClassColours colours = [] {
    ClassColours c;
    for (int k = 0; k < 256; ++k) c.rgb[std::size_t(k)] = heightColour((float(k) + 0.5f) / 256.0f);
    return c;
  }();
  return colours;
}

}  // namespace wb
