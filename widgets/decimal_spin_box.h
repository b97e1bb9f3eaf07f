#pragma once
// A QDoubleSpinBox that writes numbers in its locale (the UI language's:
// "5,5 mm" in German) and reads either '.' or ',' as the decimal point
// (issue 21 item 2: "5,5" typed in an English-made spin box became 55, and
// "5.5" in a German one would too, the other mark being the locale's group
// separator). A spin box never shows group separators, so the other mark can
// only be meant as the decimal point; it is replaced as it is typed.
#include <QDoubleSpinBox>
#include <QLocale>

namespace wb {

class DecimalSpinBox : public QDoubleSpinBox {
 public:
  using QDoubleSpinBox::QDoubleSpinBox;

  QValidator::State validate(QString& input, int& pos) const override {
    const QString point = locale().decimalPoint();
    const QChar other = point == QLatin1String(",") ? QLatin1Char('.') : QLatin1Char(',');
    const int from = input.startsWith(prefix()) ? prefix().size() : 0;
    const int to = input.endsWith(suffix()) ? input.size() - suffix().size() : input.size();
    for (int i = from; i < to; ++i)
      if (input[i] == other) input[i] = point[0];
    return QDoubleSpinBox::validate(input, pos);
  }
};

}  // namespace wb
