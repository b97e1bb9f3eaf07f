#include "app/gui/document.h"

namespace wb {

Document::Document(QObject* parent) : QObject(parent) { setObjectName(QStringLiteral("document")); }

void Document::setScan(const QString& path, CloudPtr scan, double scale) {
  scanPath_ = path;
  scan_ = std::move(scan);
  scanScale_ = scale;
  emit scanChanged();
}

}  // namespace wb
