// PLY writer: binary little endian or ascii, vertices only.
#include <ostream>
#include <string>

#include "algorithms/core/atomic_file.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/io/io_detail.h"

namespace wb {

using namespace io_detail;

void writePly(const Cloud& c, std::ostream& out, bool binary) {
  checkWritable(c);
  const auto& pts = c.points->points;
  const std::size_t n = pts.size();
  const bool hasI = c.hasIntensity(), hasRgb = c.hasRgb(), hasN = c.hasNormals();
  const bool hasL = c.hasLabel(), hasD = c.hasDistance();
  std::string header = std::string("ply\nformat ") + (binary ? "binary_little_endian" : "ascii") +
                       " 1.0\ncomment WeldBench\nelement vertex " + std::to_string(n) +
                       "\nproperty float x\nproperty float y\nproperty float z\n";
  if (hasI) header += "property float intensity\n";
  if (hasRgb) header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (hasN) header += "property float nx\nproperty float ny\nproperty float nz\n";
  if (hasL) header += "property uint label\n";
  if (hasD) header += "property float distance\n";
  header += "end_header\n";
  out.write(header.data(), std::streamsize(header.size()));

  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the binary PLY writer assumes a little-endian host");
  ChunkWriter w(out);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t rgb = hasRgb ? c.rgb[k] : 0;
    const unsigned char channels[3] = {std::uint8_t(rgb >> 16), std::uint8_t(rgb >> 8), std::uint8_t(rgb)};
    if (binary) {
      const float xyz[3] = {pts[k].x, pts[k].y, pts[k].z};
      w.pod(xyz);
      if (hasI) w.pod(c.intensity[k]);
      if (hasRgb) w.pod(channels);
      if (hasN) w.append(c.normals[k].data(), 3 * sizeof(float));
      if (hasL) w.pod(c.label[k]);
      if (hasD) w.pod(c.distance[k]);
      continue;
    }
    w.number(pts[k].x), w.put(' '), w.number(pts[k].y), w.put(' '), w.number(pts[k].z);
    if (hasI) w.put(' '), w.number(c.intensity[k]);
    if (hasRgb)
      for (const unsigned char ch : channels) w.put(' '), w.number(std::uint64_t(ch));
    if (hasN)
      for (int d = 0; d < 3; ++d) w.put(' '), w.number(c.normals[k][d]);
    if (hasL) w.put(' '), w.number(std::uint64_t(c.label[k]));
    if (hasD) w.put(' '), w.number(c.distance[k]);
    w.put('\n');
  }
}

void writePly(const Cloud& cloud, const std::string& path, bool binary) {
  writeFileAtomically(path, [&](std::ostream& out) { writePly(cloud, out, binary); });
}

}  // namespace wb
