#pragma once
// Reading and writing point clouds (DESIGN §3). Formats: PCD (ascii, binary,
// binary_compressed), PLY (ascii, binary little/big endian), text
// XYZ/ASC/CSV/PTS/TXT (delimiter and column order detected, or given).
// Non-finite points, points beyond CloudReadOptions::max_coordinate and (when
// asked) points at the origin are dropped and counted in Cloud::dropped. Every error is
// an InputError naming the file and, where it helps, the line or byte offset
// and what was expected.
//
// A cloud whose points are all non-finite is still a valid, empty cloud
// (size() == 0, dropped == the points in the file): the caller decides
// whether that is an error.
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "algorithms/core/cloud.h"
#include "algorithms/core/progress.h"

namespace wb {

class AtomicFileSet;

struct CloudReadOptions {
  // Text clouds: column names in order, comma separated, e.g. "x,y,z,intensity"
  // or "x,y,z,r,g,b,nx,ny,nz"; "skip" ignores a column. Empty = detect.
  std::string columns;
  // Text clouds: delimiter; 0 = detect (comma, semicolon, tab or spaces).
  char delimiter = 0;
  // Format override ("pcd", "ply", "xyz", "csv", "asc", "pts", "txt"); empty = by extension.
  std::string format;
  // Points with a coordinate beyond this magnitude (in the file's units) are
  // dropped and counted (Cloud::dropped_far), like NaN: no camera sees 10 km,
  // and values near FLT_MAX abort FLANN's kd-tree and overflow every sum.
  double max_coordinate = 1e7;
  // Drop points at exactly (0, 0, 0), the invalid-pixel value many cameras
  // write instead of NaN (counted in Cloud::dropped_zero).
  bool drop_zeros = false;
};

std::shared_ptr<Cloud> readCloud(const std::string& path, const CloudReadOptions& options = {},
                                 Progress& progress = Progress::none());

// The same readers on bytes already in memory (for the fuzzers, and for data
// that does not come from a file). `source` names the data in messages; its
// extension picks the format in parseCloud unless options.format is set.
std::shared_ptr<Cloud> parseCloud(std::string_view bytes, const std::string& source,
                                  const CloudReadOptions& options = {}, Progress& progress = Progress::none());
std::shared_ptr<Cloud> parsePcd(std::string_view bytes, const std::string& source,
                                Progress& progress = Progress::none());
std::shared_ptr<Cloud> parsePly(std::string_view bytes, const std::string& source,
                                Progress& progress = Progress::none());
std::shared_ptr<Cloud> parseTextCloud(std::string_view text, const std::string& source,
                                      const CloudReadOptions& options = {}, Progress& progress = Progress::none());

// The file extensions readCloud knows, lower case with the dot (".pcd", ...),
// and the same as one string for messages and file dialogs.
const std::vector<std::string>& knownCloudExtensions();
std::string knownCloudExtensionList();

enum class PcdEncoding { Ascii, Binary, BinaryCompressed };
// Dense: the points one after another (WIDTH = points, HEIGHT 1). Organised:
// the cloud's width x height grid (Cloud::isOrganised), each point at its
// pixel and NaN x y z where there is none, as PCL writes organised clouds; an
// InputError if the cloud is not organised.
enum class PcdLayout { Dense, Organised };
// Writers are atomic (temporary file, then rename). PCD fields: x y z
// [intensity] [rgb (uint32 0x00RRGGBB)] [normal_x normal_y normal_z]; PLY
// vertex properties: float x y z [float intensity] [uchar red green blue]
// [float nx ny nz]. Values are written exactly (binary, or shortest
// round-trip decimal in ascii).
void writePcd(const Cloud& cloud, const std::string& path, PcdEncoding encoding = PcdEncoding::Binary,
              PcdLayout layout = PcdLayout::Dense);
void writePly(const Cloud& cloud, const std::string& path, bool binary = true);
// By extension: .pcd (binary) or .ply (binary); anything else is an InputError.
void writeCloud(const Cloud& cloud, const std::string& path);
// The same as one file of `files`, written with the others at their commit().
void writeCloud(const Cloud& cloud, const std::string& path, AtomicFileSet& files);
// InputError unless `path` ends in .pcd or .ply: for a check before the work.
void checkCloudOutputName(const std::string& path);

// The writers' bodies on a stream (what the file functions above wrap).
void writePcd(const Cloud& cloud, std::ostream& out, PcdEncoding encoding = PcdEncoding::Binary,
              PcdLayout layout = PcdLayout::Dense);
void writePly(const Cloud& cloud, std::ostream& out, bool binary = true);

}  // namespace wb
