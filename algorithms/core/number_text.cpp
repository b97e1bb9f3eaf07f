#include "algorithms/core/number_text.h"

#include <locale.h>
#include <stdlib.h>

namespace wb {

double strtodC(const std::string& s) {
  static const locale_t c = ::newlocale(LC_ALL_MASK, "C", locale_t(0));
  return ::strtod_l(s.c_str(), nullptr, c);
}

}  // namespace wb
