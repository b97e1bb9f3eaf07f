#pragma once
// The files of a frame or a stereo pair, found by name from any one of them
// or from their folder (File > Open frame…, a dropped folder):
//   frame   NAME.png (the image) + NAME.pcd (organised) or NAME_depth.png /
//           .tiff / .tif (depth) + NAME.yaml (intrinsics), as the bundled
//           samples and `weldbench-cli simulate` write them;
//   stereo  left.png + right.png + stereo.yaml in one folder.
// A folder holding several frames gives the first by name.
#include <QString>

namespace wb {

struct FrameFiles {
  QString image, cloud, intrinsics;  // a frame; a part not found by name stays empty
  QString left, right, stereo;       // a stereo pair (all three set)
  bool isStereo() const { return !stereo.isEmpty(); }
};

// What `path` (an image, a frame's PCD or YAML, a stereo.yaml, or a folder)
// belongs to. A folder with neither a frame nor a pair throws InputError
// naming it and what it should hold; a file that does not exist too.
FrameFiles findFrameFiles(const QString& path);

}  // namespace wb
