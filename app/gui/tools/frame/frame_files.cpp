#include "app/gui/tools/frame/frame_files.h"

#include <QDir>
#include <QFileInfo>

#include "algorithms/core/error.h"

namespace wb {

namespace {

const char* const kStereoNames[] = {"left.png", "right.png", "stereo.yaml"};

QString existing(const QDir& dir, const QString& name) {
  const QFileInfo info(dir.filePath(name));
  return info.isFile() ? info.absoluteFilePath() : QString();
}

bool hasStereo(const QDir& dir) {
  for (const char* name : kStereoNames)
    if (existing(dir, QLatin1String(name)).isEmpty()) return false;
  return true;
}

FrameFiles stereoIn(const QDir& dir) {
  FrameFiles files;
  files.left = existing(dir, QLatin1String(kStereoNames[0]));
  files.right = existing(dir, QLatin1String(kStereoNames[1]));
  files.stereo = existing(dir, QLatin1String(kStereoNames[2]));
  return files;
}

// NAME.png's cloud or depth image and intrinsics, those that exist.
FrameFiles frameNamed(const QDir& dir, const QString& name) {
  FrameFiles files;
  files.image = existing(dir, name + QStringLiteral(".png"));
  for (const char* suffix : {".pcd", "_depth.png", "_depth.tiff", "_depth.tif"}) {
    files.cloud = existing(dir, name + QLatin1String(suffix));
    if (!files.cloud.isEmpty()) break;
  }
  files.intrinsics = existing(dir, name + QStringLiteral(".yaml"));
  return files;
}

}  // namespace

FrameFiles findFrameFiles(const QString& path) {
  const QFileInfo info(path);
  if (!info.exists()) throw InputError(path.toStdString() + ": no such file or folder");
  if (info.isDir()) {
    const QDir dir(info.absoluteFilePath());
    if (hasStereo(dir)) return stereoIn(dir);
    for (const QString& png : dir.entryList({QStringLiteral("*.png")}, QDir::Files, QDir::Name)) {
      const FrameFiles files = frameNamed(dir, QFileInfo(png).completeBaseName());
      if (!files.cloud.isEmpty() && !files.intrinsics.isEmpty()) return files;
    }
    throw InputError(path.toStdString() +
                     ": holds no frame (NAME.png with NAME.pcd or NAME_depth.png, and NAME.yaml) and no stereo pair "
                     "(left.png, right.png and stereo.yaml)");
  }
  const QDir dir = info.absoluteDir();
  const QString name = info.completeBaseName(), suffix = info.suffix().toLower();
  const bool stereoFile =
      (suffix == QLatin1String("yaml") && name == QLatin1String("stereo")) ||
      (suffix == QLatin1String("png") && (name == QLatin1String("left") || name == QLatin1String("right")) &&
       existing(dir, name + QStringLiteral(".yaml")).isEmpty());
  if (stereoFile && hasStereo(dir)) return stereoIn(dir);
  FrameFiles files;
  if (suffix == QLatin1String("pcd") || suffix == QLatin1String("yaml")) {
    files = frameNamed(dir, name);
  } else {
    // The image itself, whatever its extension; its depth image is not an image of the frame.
    QString base = name;
    if (base.endsWith(QLatin1String("_depth")) && !existing(dir, base.chopped(6) + QStringLiteral(".png")).isEmpty())
      base.chop(6);
    files = frameNamed(dir, base);
    if (base == name) files.image = info.absoluteFilePath();
  }
  if (suffix == QLatin1String("pcd")) files.cloud = info.absoluteFilePath();
  if (suffix == QLatin1String("yaml")) files.intrinsics = info.absoluteFilePath();
  return files;
}

}  // namespace wb
