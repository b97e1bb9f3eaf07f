#include "app/gui/language.h"

#include <QApplication>
#include <QFile>
#include <QFont>
#include <QFontDatabase>
#include <QTranslator>
#include <QWidget>

#include "widgets/retranslate.h"

// The .qm files are in a resource of the static library weldbench_translations;
// a static library's resource must be registered by hand.
static void initTranslationResource() { Q_INIT_RESOURCE(weldbench_translations); }

namespace wb {

namespace {

QString& currentCode() {
  static QString code = QStringLiteral("en");
  return code;
}

QLocale localeFor(const QString& code) {
  if (code == QLatin1String("de")) return QLocale(QLocale::German, QLocale::Germany);
  if (code == QLatin1String("zh_CN")) return QLocale(QLocale::Chinese, QLocale::China);
  return QLocale(QLocale::English, QLocale::UnitedStates);
}

// Under Xvfb or on a bare system the default font (DejaVu Sans) has no CJK
// glyphs. Fontconfig usually falls back on its own; substituting a CJK family
// that is installed makes it certain. Packages: fonts-wqy-microhei or fonts-noto-cjk.
void ensureCjkFont() {
  static bool done = false;
  if (done) return;
  done = true;
  const QStringList cjk = QFontDatabase().families(QFontDatabase::SimplifiedChinese);
  const QStringList preferred = {QStringLiteral("Noto Sans CJK SC"), QStringLiteral("WenQuanYi Micro Hei"),
                                 QStringLiteral("Source Han Sans SC"), QStringLiteral("Droid Sans Fallback")};
  QStringList found;
  for (const QString& family : preferred)
    if (cjk.contains(family)) found << family;
  if (found.isEmpty() && !cjk.isEmpty()) found << cjk.first();
  if (found.isEmpty()) return;
  const QString base = QApplication::font().family();
  QFont::insertSubstitutions(base, found);
}

}  // namespace

QStringList Language::codes() { return {QStringLiteral("en"), QStringLiteral("de"), QStringLiteral("zh_CN")}; }

QString Language::nativeName(const QString& code) {
  if (code == QLatin1String("de")) return QStringLiteral("Deutsch");
  if (code == QLatin1String("zh_CN")) return QStringLiteral("中文");
  return QStringLiteral("English");
}

QString Language::normalise(const QString& code) {
  const QString c = code.trimmed().toLower().replace('-', '_');
  if (c == QLatin1String("en") || c.startsWith(QLatin1String("en_"))) return QStringLiteral("en");
  if (c == QLatin1String("de") || c.startsWith(QLatin1String("de_"))) return QStringLiteral("de");
  if (c == QLatin1String("zh") || c == QLatin1String("zh_cn") || c == QLatin1String("zh_hans"))
    return QStringLiteral("zh_CN");
  return QString();
}

bool Language::apply(const QString& requested) {
  const QString code = normalise(requested);
  if (code.isEmpty()) return false;
  initTranslationResource();
  QTranslator* next = nullptr;
  if (code != QLatin1String("en")) {
    next = new QTranslator;
    if (!next->load(QStringLiteral(":/i18n/weldbench_%1.qm").arg(code))) {
      delete next;
      return false;
    }
    if (code == QLatin1String("zh_CN")) ensureCjkFont();
  }
  // The default locale first, then every window's (widgets made before keep the locale they were made with):
  // spin boxes, tables and labels write and read numbers in the language's locale. Then the translator and one
  // LanguageChange, which Qt passes on to every widget; changeEvent retranslates.
  const QLocale locale = localeFor(code);
  QLocale::setDefault(locale);
  for (QWidget* w : QApplication::topLevelWidgets()) w->setLocale(locale);
  setLanguageTranslator(next);
  currentCode() = code;
  QEvent change(QEvent::LanguageChange);
  QCoreApplication::sendEvent(qApp, &change);
  return true;
}

QString Language::current() { return currentCode(); }

QLocale Language::locale() { return localeFor(currentCode()); }

}  // namespace wb
