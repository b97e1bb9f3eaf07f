#pragma once
// The one way the pages print a measured number in fixed notation.
#include <QLocale>
#include <QString>
#include <cmath>

namespace wb {

// `v` with `decimals` digits after the decimal mark, in the UI language's
// locale (QLocale(), set by the language switch: "3,32" in German) and
// without group separators, like the spin boxes; "–" for a value that is not
// finite (not measured), and no minus sign on a value that rounds to zero
// ("0.00", not "-0.00"). The CLI, JSON, CSV and recipes use the C locale
// (algorithms/core/number_text.h), never this.
inline QString fixedText(double v, int decimals) {
  if (!std::isfinite(v)) return QStringLiteral("–");
  QLocale locale;
  locale.setNumberOptions(QLocale::OmitGroupSeparator);
  const QString text = locale.toString(v, 'f', decimals);
  return text.startsWith(locale.negativeSign()) && locale.toDouble(text) == 0 ? text.mid(1) : text;
}

// `v` in the UI language's locale with up to `digits` significant digits ('g').
inline QString numberText(double v, int digits = 6) {
  QLocale locale;
  locale.setNumberOptions(QLocale::OmitGroupSeparator);
  return locale.toString(v, 'g', digits);
}

}  // namespace wb
