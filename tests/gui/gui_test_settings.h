#pragma once
// The settings of a GUI test run: never the user's. QSettings go to a
// temporary folder, start empty (the first-start tour marked done when the
// test does not look at it), and the interface is in English so that tests
// can read its texts.
#include <QSettings>
#include <QString>

#include "app/gui/language.h"

namespace wb::test {

inline bool useTemporarySettings(const QString& folder, bool firstStartDone) {
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, folder);
  QSettings().clear();
  if (firstStartDone) QSettings().setValue("firstStartDone", true);
  return Language::apply(QStringLiteral("en"));
}

}  // namespace wb::test
