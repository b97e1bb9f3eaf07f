#pragma once
// Per-point colours for the cloud view: 3 bytes (R, G, B) per point. Kept
// free of VTK so that previews (inlier/outlier, cluster id, distance) can
// compute colours on a worker thread and hand them to CloudView.
#include <array>
#include <cstdint>
#include <vector>

#include "algorithms/core/cloud.h"

namespace wb {

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
};

// The height colour map: t in [0, 1] (clamped) runs blue, cyan, green,
// yellow, red; it stays bright so every height reads on the dark background.
Rgb8 heightColour(float t);

// The z range that the height colours span: the 1st and 99th percentiles of
// z over `sample` (indices into the cloud; all points when empty), so that a
// few outliers do not squeeze every other point into one colour. A flat
// cloud gets a range of 1 mm around its height.
struct HeightRange {
  float lo = 0, hi = 1;
};
HeightRange robustHeightRange(const Cloud& cloud, const Indices& sample);

// Colours every point of the cloud by its z through heightColour; returns
// 3 * cloud.size() bytes.
std::vector<std::uint8_t> heightColours(const Cloud& cloud, const HeightRange& range);

// Preview colours by class: one byte a point (e.g. 0 removed, 1 kept) picks
// its colour from a 256-entry table; a class marked `base` keeps the point's
// base colour (its height colour) instead. A third of the bytes of RGB per
// point to compute and pass on, and no per-point decisions beyond a lookup.
struct ClassColours {
  std::array<Rgb8, 256> rgb{};
  std::array<bool, 256> base{};
};
// out[3k..3k+2] = the colour of point i = (gather ? gather[k] : k), k < n:
// colours.rgb[classes[i]], or base_rgb[3i..3i+2] when that class is `base`.
void colourByClass(const std::uint8_t* classes, std::size_t n, const ClassColours& colours,
                   const std::uint8_t* base_rgb, std::uint8_t* out, const int* gather = nullptr);

// A scalar preview (distance to a model) by class: `values` quantised into
// 256 equal bins over [lo, hi] (below lo, and NaN, in bin 0; above hi in bin
// 255), one byte a point, so that it goes through the class path too.
std::vector<std::uint8_t> binClasses(const std::vector<float>& values, double lo, double hi);
// The table for binClasses: heightColour at the 256 bin centres, (c + 0.5) / 256,
// so a point's colour is within half a bin of heightColour((v - lo) / (hi - lo)).
const ClassColours& heightBinColours();

}  // namespace wb
