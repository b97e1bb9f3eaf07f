#include "app/gui/gui_setup.h"

#include <QVTKOpenGLNativeWidget.h>

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QSurfaceFormat>

namespace wb {

void initGuiApplication() {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QCoreApplication::setOrganizationName(QStringLiteral("WeldBench"));
  QCoreApplication::setApplicationName(QStringLiteral("weldbench"));
  QCoreApplication::setApplicationVersion(QStringLiteral(WB_VERSION));
}

QStringList sampleScanCandidates() {
  const QString file = QStringLiteral("tjoint.pcd");
  const QString exeDir = QCoreApplication::applicationDirPath();
  return {
      QDir::cleanPath(exeDir + QStringLiteral("/samples/") + file),
      QDir::cleanPath(exeDir + QStringLiteral("/../share/weldbench/samples/") + file),
      QDir::cleanPath(QStringLiteral(WB_SOURCE_DIR "/resources/samples/") + file),
  };
}

QString findSampleScan() {
  for (const QString& path : sampleScanCandidates())
    if (QFileInfo(path).isFile()) return path;
  return QString();
}

QStringList readmeCandidates() {
  const QString exeDir = QCoreApplication::applicationDirPath();
  return {
      QDir::cleanPath(exeDir + QStringLiteral("/../share/doc/weldbench/README.md")),
      QDir::cleanPath(QStringLiteral(WB_SOURCE_DIR "/README.md")),
  };
}

QString findReadme() {
  for (const QString& path : readmeCandidates())
    if (QFileInfo(path).isFile()) return path;
  return QString();
}

}  // namespace wb
