#include "widgets/save_path.h"

#include <QDir>
#include <QFileInfo>

namespace wb {

namespace {

// The scan's file info when `scanPath` names a file in a folder that exists.
bool scanFile(const QString& scanPath, QFileInfo& info) {
  if (scanPath.isEmpty()) return false;
  info = QFileInfo(scanPath);
  // A relative path only when it names a file here: "synthetic T-joint" is a description.
  return !info.fileName().isEmpty() && (info.isFile() || (info.isAbsolute() && info.absoluteDir().exists()));
}

}  // namespace

QString proposedSaveFolder(const QString& scanPath) {
  QFileInfo info;
  return scanFile(scanPath, info) ? info.absolutePath() : QDir::homePath();
}

QString proposedSavePath(const QString& scanPath, const QString& suffix) {
  QFileInfo info;
  if (!scanFile(scanPath, info)) return QDir(QDir::homePath()).filePath(suffix);
  const QString base = info.completeBaseName();
  return QDir(info.absolutePath()).filePath(base.isEmpty() ? suffix : base + QLatin1Char('_') + suffix);
}

QString fileNamePart(const QString& name) {
  QString out;
  bool gap = false;
  for (const QChar c : name) {
    if (c.isLetterOrNumber() || c == QLatin1Char('-') || c == QLatin1Char('_') || c == QLatin1Char('.')) {
      if (gap && !out.isEmpty()) out += QLatin1Char('_');
      out += c;
      gap = false;
    } else {
      gap = true;
    }
  }
  return out.isEmpty() ? QStringLiteral("layer") : out;
}

}  // namespace wb
