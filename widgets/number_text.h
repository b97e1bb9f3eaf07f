#pragma once
// The one way the pages print a measured number in fixed notation.
#include <QString>
#include <cmath>

namespace wb {

// `v` with `decimals` digits after the point (C locale, as in the CLI's
// output and the reports); "–" for a value that is not finite (not
// measured), and no minus sign on a value that rounds to zero ("0.00", not
// "-0.00").
inline QString fixedText(double v, int decimals) {
  if (!std::isfinite(v)) return QStringLiteral("–");
  const QString text = QString::number(v, 'f', decimals);
  return text.startsWith(QLatin1Char('-')) && text.toDouble() == 0 ? text.mid(1) : text;
}

}  // namespace wb
