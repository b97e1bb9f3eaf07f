#pragma once
// Where a save dialog starts (issue 21, item 7): in the folder of the scan the
// result was made from, with a name proposed from the scan's: the T-joint
// report of tjoint.pcd is tjoint_report.html beside it, the cone blocks'
// user frame cones_ucs.json. Every save dialog of the pages, the workbench
// and the main window starts from here.
#include <QString>

namespace wb {

// The folder of `scanPath` (a file the result was made from: a scan, a plan,
// robot poses), absolute; the home folder when there is no such file (an
// empty path, or a description such as "synthetic T-joint": a relative path
// counts only when the file exists).
QString proposedSaveFolder(const QString& scanPath);

// "<scan folder>/<scan base name>_<suffix>", e.g. ("/data/cones.pcd",
// "ucs.json") -> "/data/cones_ucs.json"; "<home>/<suffix>" without a scan.
// The base name is the file name without its last extension
// ("scan.v2.pcd" -> "scan.v2").
QString proposedSavePath(const QString& scanPath, const QString& suffix);

// `name` as a safe part of a file name: letters, digits, '-', '_' and '.'
// kept, every other run of characters one '_', none at either end
// ("Voxel grid (1,326)" -> "Voxel_grid_1_326"); "layer" when nothing is left.
QString fileNamePart(const QString& name);

}  // namespace wb
